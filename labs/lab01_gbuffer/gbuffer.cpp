// Lab 1: the geometry pass. Edit this file only; see README.md in this folder.
//
// The fragment shader's `Float` is float for one pixel (what you step through) and a vector
// of W pixels' values when tessera render runs fast: the same code for both. Where one pixel
// would branch on its own value, compute both sides and pick per lane with select(mask, a, b);
// a branch on a uniform (u.double_sided) or on the triangle (in.front_facing) is fine.
#include "shaders_cpp/gbuffer.hpp"

#include <glm/geometric.hpp>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"
#include "shaders_cpp/texture.hpp"

namespace tessera::shaders {

// The vertex shader runs one vertex at a time, so only the base object (the one with the
// scalar instantiations) compiles it; the others hold only this file's lane instantiations.
#if TESSERA_ISA_IS_BASE
GBufferVertexOutput gbuffer_vertex(const GBufferVertexInput& in, const GBufferUniforms& u) {
    GBufferVertexOutput out;
    // Given: object space -> clip space, so the rasterizer has something to draw.
    out.clip_position = u.projection * u.model_view * glm::vec4(in.position, 1.0f);
    // TODO 1: the vertex's position in view space (README, "Background": the space the
    // G-buffer stores, the camera at the origin looking down -Z).
    out.varyings.view_position = glm::vec3(0.0f);
    // TODO 2: the view-space normal, by the matrix that keeps normals perpendicular to the
    // surface under non-uniform scale (the lecture's "normal matrix"; it is in the uniforms).
    out.varyings.view_normal = glm::vec3(0.0f, 0.0f, 1.0f);
    // TODO 3: the texture coordinates and the vertex colour (COLOR_0), for the rasterizer to
    // interpolate.
    out.varyings.uv = glm::vec2(0.0f);
    return out;
}
#endif

template <class Float>
GBufferFragmentOut<Float> gbuffer_fragment(const GBufferFragmentIn<Float>& in, const GBufferUniforms& u) {
    GBufferFragmentOut<Float> out;
    // TODO 4: the G-buffer stores the surface's view-space position at this fragment.
    out.view_position = vec3<Float>(glm::vec3(0.0f));
    // TODO 5: the stored normal has unit length and the interpolated normal's direction
    // (interpolation shortens it). Where it has no usable direction (zero, so small that its
    // length is not reliable, or NaN: bad input data), store (0, 0, 1), towards the camera, so
    // that no NaN reaches SSAO and lighting. Decide per lane (select).
    // TODO 6: a double-sided material seen from behind shows its back face (glTF 2.0, 3.9.5):
    // its normal must face the camera's side of the surface.
    out.view_normal = vec3<Float>(glm::vec3(0.0f, 0.0f, 1.0f));
    // TODO 7: glTF's base colour, and its emission, where the material has a texture for them
    // (glTF 2.0, 3.9.2 and 3.9.6: a factor and a texture combine; sample() in
    // shaders_cpp/lib/texture.hpp reads a texture at the fragment's uv, filtered over the
    // footprint its derivatives uv_dx and uv_dy give). The vertex colour in.color0 (white
    // where the mesh has none) multiplies the base colour too.
    // TODO 8: the baked ambient occlusion, where the material has an occlusion texture: its red
    // channel, moved toward 1 (unoccluded) as u.occlusion_strength goes to 0 (glTF 2.0, 3.9.4).
    out.albedo = vec4<Float>{Float{} + u.base_color.r, Float{} + u.base_color.g, Float{} + u.base_color.b, Float{} + u.base_color.a};
    out.emissive = vec3<Float>(u.emissive);
    (void)in;
    return out;
}
TESSERA_SCALAR_ONLY(template GBufferFragmentOut<float> gbuffer_fragment<float>(const GBufferFragmentIn<float>&, const GBufferUniforms&);)

}  // namespace tessera::shaders

// Given: how the engine runs your shaders (the vertex shader over a mesh's vertices, the
// fragment shader over runs of pixels) and stores what they return.
#include "shaders_cpp/gbuffer_entry.inl"
