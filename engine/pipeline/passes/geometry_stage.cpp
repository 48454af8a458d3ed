#include "pipeline/passes/geometry_stage.hpp"

#include <algorithm>
#include <string>

namespace tessera {

void shade_vertices(FrameContext& frame, const std::vector<shaders::GBufferUniforms>& uniforms, const VaryingLayout& layout,
                    std::vector<TrivialArray<glm::vec4>>& clip, std::vector<TrivialArray<float>>& varyings, Reservation& memory,
                    const std::vector<char>& shade, const std::vector<std::uint32_t>& order) {
    constexpr std::size_t kChunk = 4096;
    const auto nv = static_cast<std::size_t>(layout.count);
    std::uint64_t vertices = 0, draws = 0;
    for (std::size_t d = 0; d < clip.size(); ++d)
        if (shade.empty() || shade[d]) vertices += frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)].positions.size(), ++draws;
    memory.add(vertices * (sizeof(glm::vec4) + nv * sizeof(float)) + (vertices / kChunk + draws) * sizeof(std::pair<std::size_t, std::size_t>),
               "shaded vertices (" + std::to_string(vertices) + ")");
    std::vector<std::pair<std::size_t, std::size_t>> items;  // (draw, first vertex)
    items.reserve(static_cast<std::size_t>(vertices / kChunk + draws));
    // (Allocated in `order` too, so that each thread's draws' outputs lie together: allocated
    // in submission order, the two threads' draws alternated in memory, and the vertex stage
    // took 1.25x the samples of a 2-thread profile, as two cores writing interleaved rows run
    // slowly: docs/performance.md, "Thread scaling".)
    for (std::size_t s = 0; s < clip.size(); ++s) {
        const std::size_t d = order.empty() ? s : order.at(s);
        if (!shade.empty() && !shade[d]) continue;
        const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
        clip[d].reserve(mesh.positions.size()), clip[d].extend(mesh.positions.size());
        varyings[d].reserve(mesh.positions.size() * nv), varyings[d].extend(mesh.positions.size() * nv);
        for (std::size_t i = 0; i < mesh.positions.size(); i += kChunk) items.emplace_back(d, i);
    }
    frame.pool.parallel_for(items.size(), [&](std::size_t k) {
        const auto [d, first] = items[k];
        const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
        shaders::gbuffer_vertices(mesh, first, std::min(mesh.positions.size(), first + kChunk), uniforms[d], layout.slots(), nv,
                                  clip[d].data(), varyings[d].data());
    });
}

}  // namespace tessera
