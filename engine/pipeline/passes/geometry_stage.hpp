#pragma once
// The geometry stage the passes that rasterize scene meshes share (the G-buffer pass and the
// forward pass of blended surfaces): which varyings a frame interpolates and how they are
// packed per vertex, and the vertex shader run over every vertex of the draws.
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "pipeline/frame.hpp"
#include "raster/tile_raster.hpp"
#include "shaders_cpp/gbuffer.hpp"

namespace tessera {

// Varyings are packed into a flat float array whose layout depends on what is needed: a
// depth-only frame interpolates nothing, an untextured scene no UVs.
struct VaryingLayout {
    int position = -1, normal = -1, uv = -1, color0 = -1, tangent = -1;  // float offsets, -1 = not interpolated
    int count = 0;
    std::vector<std::string> names;

    void add(int& slot, int size, const char* name) {
        slot = count;
        count += size;
        names.emplace_back(name);
    }
    void pack(const shaders::GBufferVaryings& v, float* out) const {
        if (position >= 0) for (int i = 0; i < 3; ++i) out[position + i] = v.view_position[i];
        if (normal >= 0) for (int i = 0; i < 3; ++i) out[normal + i] = v.view_normal[i];
        if (uv >= 0) for (int i = 0; i < 2; ++i) out[uv + i] = v.uv[i];
        if (color0 >= 0) for (int i = 0; i < 4; ++i) out[color0 + i] = v.color0[i];
        if (tangent >= 0) for (int i = 0; i < 4; ++i) out[tangent + i] = v.view_tangent[i];
    }
    // The fragment shader's input, interpolated here from the corners with the rasterizer's
    // formula (the same bits as Fragment::varyings): reading back the rasterizer's freshly
    // stored array stalls on store-to-load forwarding, and most frames need only some of them.
    shaders::GBufferFragmentIn<float> interpolate(const raster::Fragment& f, bool textured) const {
        const auto n = static_cast<std::size_t>(count);
        auto at = [&](int k) {
            return raster::interpolate_varying(f.barycentric[0], f.barycentric[1], f.barycentric[2], f.corners, n, static_cast<std::size_t>(k));
        };
        shaders::GBufferFragmentIn<float> in{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f}, f.front_facing};
        if (position >= 0) in.view_position = {at(position), at(position + 1), at(position + 2)};
        if (normal >= 0) in.view_normal = {at(normal), at(normal + 1), at(normal + 2)};
        if (uv >= 0 && textured) {
            in.uv = {at(uv), at(uv + 1)};
            const shaders::TriangleGradients g = raster::triangle_gradients(*f.triangle);
            const float* c = f.corners;
            auto d = [&](int k, const float (&dq)[3], float v) {
                return shaders::interpolate_derivative(f.barycentric[0], f.barycentric[1], f.barycentric[2], dq, g.clip_w, c[k],
                                                       c[count + k], c[2 * count + k], v);
            };
            in.uv_dx = {d(uv, g.dq_dx, in.uv.x), d(uv + 1, g.dq_dx, in.uv.y)};
            in.uv_dy = {d(uv, g.dq_dy, in.uv.x), d(uv + 1, g.dq_dy, in.uv.y)};
        }
        if (color0 >= 0) in.color0 = {at(color0), at(color0 + 1), at(color0 + 2), at(color0 + 3)};
        if (tangent >= 0) in.view_tangent = {at(tangent), at(tangent + 1), at(tangent + 2), at(tangent + 3)};
        return in;
    }
};

// The vertex stage: the G-buffer vertex shader over every vertex of each draw d with
// shade[d] (all draws when `shade` is empty), in parallel, in chunks that never span two draws.
// clip[d] and varyings[d] (layout.count floats per vertex) are filled for those draws, their
// bytes counted in `memory` before they are allocated (the caller keeps it as long as them).
void shade_vertices(FrameContext& frame, const std::vector<shaders::GBufferUniforms>& uniforms, const VaryingLayout& layout,
                    std::vector<std::vector<glm::vec4>>& clip, std::vector<std::vector<float>>& varyings, Reservation& memory,
                    const std::vector<char>& shade = {});

}  // namespace tessera
