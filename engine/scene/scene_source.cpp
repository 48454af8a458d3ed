#include "scene/scene_source.hpp"

#include "scene/cornell.hpp"
#include "scene/gltf_loader.hpp"

namespace tessera {

Scene load_scene(const std::string& name_or_path) {
    if (name_or_path == "cornell") return make_cornell_box();
    return load_gltf(name_or_path);
}

}  // namespace tessera
