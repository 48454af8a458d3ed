#include "scene/scene_source.hpp"

#include "scene/cornell.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/sphere_grid.hpp"
#include "scene/textured_plane.hpp"

namespace tessera {

Scene load_scene(const std::string& name_or_path) {
    if (name_or_path == "cornell") return make_cornell_box();
    if (name_or_path == "plane") return make_textured_plane();
    if (name_or_path == "spheres_grid") return make_sphere_grid();
    return load_gltf(name_or_path);
}

}  // namespace tessera
