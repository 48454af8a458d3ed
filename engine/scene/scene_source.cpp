#include "scene/scene_source.hpp"

#include <charconv>

#include "core/error.hpp"
#include "scene/cornell.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/sphere_grid.hpp"
#include "scene/textured_plane.hpp"

namespace tessera {

Scene load_scene(const std::string& name_or_path) {
    if (name_or_path == "cornell") return make_cornell_box();
    if (name_or_path == "plane") return make_textured_plane();
    if (name_or_path == "spheres_grid") return make_sphere_grid();
    constexpr std::string_view grid = "spheres_grid:";
    if (name_or_path.starts_with(grid)) {
        const std::string_view n = std::string_view(name_or_path).substr(grid.size());
        int per_axis = 0;
        const auto [end, error] = std::from_chars(n.data(), n.data() + n.size(), per_axis);
        if (error != std::errc{} || end != n.data() + n.size() || per_axis < 1 || per_axis > kMaxSphereGridPerAxis)
            throw InputError(name_or_path + ": the grid's spheres per axis must be an integer in [1, " +
                             std::to_string(kMaxSphereGridPerAxis) + "]");
        Scene scene = make_sphere_grid(per_axis);
        scene.source = name_or_path;
        return scene;
    }
    return load_gltf(name_or_path);
}

}  // namespace tessera
