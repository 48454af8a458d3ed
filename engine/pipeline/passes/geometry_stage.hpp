#pragma once
// The geometry stage the passes that rasterize scene meshes share (the G-buffer pass and the
// forward pass of blended surfaces): which varyings a frame interpolates and how they are
// packed per vertex, and the vertex shader run over every vertex of the draws.
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "core/trivial_array.hpp"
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
    shaders::GBufferSlots slots() const { return {position, normal, uv, color0, tangent}; }
    // The fragment shader's input at fragment f of a draw with uniforms u, interpolated from
    // its corners by the shader's own input stage (shaders::gbuffer_inputs, the lanes' bits):
    // reading back the rasterizer's freshly stored array stalls on store-to-load forwarding,
    // and most frames need only some of them.
    shaders::GBufferFragmentIn<float> interpolate(const raster::Fragment& f, const shaders::GBufferUniforms& u) const {
        shaders::GBufferRun run{f.x, f.y, 1, f.front_facing, {&f.barycentric[0], &f.barycentric[1], &f.barycentric[2]}, f.corners,
                                count, slots(), {}};
        if (uv >= 0 && u.textured()) run.gradients = raster::triangle_gradients(*f.triangle);
        return shaders::gbuffer_inputs(run, u);
    }
};

// The vertex stage: the G-buffer vertex shader over every vertex of each draw d with
// shade[d] (all draws when `shade` is empty), in parallel, in chunks that never span two draws
// (shaders::gbuffer_vertices). clip[d] and varyings[d] (layout.count floats per vertex) are
// filled for those draws, their bytes counted in `memory` before they are allocated (the
// caller keeps it as long as them). They are TrivialArrays: std::vector's resize zeroed their
// 40 bytes per vertex first (the 1 M-triangle grid: 1 % of the G-buffer). The threads take the
// draws in `order` (every draw once; submission order where empty: draw_order.hpp).
void shade_vertices(FrameContext& frame, const std::vector<shaders::GBufferUniforms>& uniforms, const VaryingLayout& layout,
                    std::vector<TrivialArray<glm::vec4>>& clip, std::vector<TrivialArray<float>>& varyings, Reservation& memory,
                    const std::vector<char>& shade = {}, const std::vector<std::uint32_t>& order = {});

}  // namespace tessera
