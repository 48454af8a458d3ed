#include "pipeline/passes/draw_order.hpp"

#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>

#include "raster/rasterizer.hpp"

namespace tessera {

std::vector<std::uint32_t> screen_order(const Scene& scene, const std::vector<shaders::GBufferUniforms>& draws, int bands) {
    // Three vertices a draw (its first, middle and last), not its bounds: a mesh keeps none,
    // and for the small instanced draws that make a scene large their mean tells where it lands
    // (on a sphere: its poles and a point of its equator; its top alone put a sphere that lies
    // mostly below a slice's last row above it). A draw of a large mesh covers many bands
    // whatever its place.
    std::vector<std::uint32_t> order(draws.size());
    for (std::size_t d = 0; d < order.size(); ++d) order[d] = static_cast<std::uint32_t>(d);
    std::uint64_t triangles = 0;
    for (std::size_t d = 0; d < draws.size() && d < scene.instances.size(); ++d)
        triangles += scene.meshes[static_cast<std::size_t>(scene.instances[d].mesh)].indices.size() / 3;
    if (2 * triangles < raster::Rasterizer::kItemTriangles * draws.size()) return order;
    std::vector<int> band(draws.size(), bands);
    for (std::size_t d = 0; d < draws.size() && d < scene.instances.size(); ++d) {
        const std::vector<glm::vec3>& p = scene.meshes[static_cast<std::size_t>(scene.instances[d].mesh)].positions;
        if (p.empty()) continue;
        float sum = 0.0f;
        int seen = 0;
        for (const std::size_t i : {std::size_t{0}, p.size() / 2, p.size() - 1}) {
            const glm::vec4 clip = draws[d].projection * (draws[d].model_view * glm::vec4(p[i], 1.0f));
            const float down = 0.5f * (1.0f - clip.y / clip.w);  // 0 at the window's top, 1 at its bottom
            if (clip.w > 0.0f && std::isfinite(down)) sum += std::clamp(down, 0.0f, 1.0f), ++seen;
        }
        // (Clamped before the conversion, which a float past int's range would make undefined.)
        if (seen > 0) band[d] = std::min(static_cast<int>(sum / static_cast<float>(seen) * static_cast<float>(bands)), bands - 1);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return band[a] < band[b]; });
    return order;
}

}  // namespace tessera
