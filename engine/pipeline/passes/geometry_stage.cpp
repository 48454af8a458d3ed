#include "pipeline/passes/geometry_stage.hpp"

#include <algorithm>
#include <string>

namespace tessera {

void shade_vertices(FrameContext& frame, const std::vector<shaders::GBufferUniforms>& uniforms, const VaryingLayout& layout,
                    std::vector<std::vector<glm::vec4>>& clip, std::vector<std::vector<float>>& varyings, Reservation& memory,
                    const std::vector<char>& shade) {
    constexpr std::size_t kChunk = 4096;
    const auto nv = static_cast<std::size_t>(layout.count);
    std::uint64_t vertices = 0, draws = 0;
    for (std::size_t d = 0; d < clip.size(); ++d)
        if (shade.empty() || shade[d]) vertices += frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)].positions.size(), ++draws;
    memory.add(vertices * (sizeof(glm::vec4) + nv * sizeof(float)) + (vertices / kChunk + draws) * sizeof(std::pair<std::size_t, std::size_t>),
               "shaded vertices (" + std::to_string(vertices) + ")");
    std::vector<std::pair<std::size_t, std::size_t>> items;  // (draw, first vertex)
    items.reserve(static_cast<std::size_t>(vertices / kChunk + draws));
    for (std::size_t d = 0; d < clip.size(); ++d) {
        if (!shade.empty() && !shade[d]) continue;
        const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
        clip[d].resize(mesh.positions.size());
        varyings[d].resize(mesh.positions.size() * nv);
        for (std::size_t i = 0; i < mesh.positions.size(); i += kChunk) items.emplace_back(d, i);
    }
    frame.pool.parallel_for(items.size(), [&](std::size_t k) {
        const auto [d, first] = items[k];
        const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
        // The chunk's arrays, once: the compiler cannot keep them across the stores, which
        // may alias any of them.
        const bool uv = !mesh.uv0.empty(), colors = !mesh.colors0.empty(), tangents = !mesh.tangents.empty();
        const shaders::GBufferUniforms& u = uniforms[d];
        glm::vec4* const clip_out = clip[d].data();
        float* const varyings_out = varyings[d].data();
        for (std::size_t i = first; i < std::min(mesh.positions.size(), first + kChunk); ++i) {
            const shaders::GBufferVertexInput in{mesh.positions[i], mesh.normals[i], uv ? mesh.uv0[i] : glm::vec2(0.0f),
                                                 colors ? mesh.colors0[i] : glm::vec4(1.0f),
                                                 tangents ? mesh.tangents[i] : glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)};
            const shaders::GBufferVertexOutput o = shaders::gbuffer_vertex(in, u);
            clip_out[i] = o.clip_position;
            layout.pack(o.varyings, varyings_out + i * nv);
        }
    });
}

}  // namespace tessera
