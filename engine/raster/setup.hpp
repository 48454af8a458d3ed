#pragma once
// Triangle setup: the viewport transform, snapping to 16.8 fixed point, the 64-bit edge
// functions and the top-left fill rule (D3D11 functional spec 3.4.2.1; window y grows
// downwards, as in D3D). Everything the per-tile loop needs is precomputed here once per
// triangle, in the spirit of llvmpipe's lp_setup (setup) / lp_rast (tile work) split.
#include <cstdint>

#include <glm/vec4.hpp>

namespace tessera::raster {

struct Viewport {
    int width = 0;
    int height = 0;
    // Window depth = z_ndc * 0.5 + 0.5 (OpenGL, standard) or z_ndc (reversed, z_ndc in [0, 1]).
    bool reversed_depth = false;
};

// 80 bytes, of which the visibility phase reads all but `corners`, `draw` and `primitive`;
// compact because the frame keeps one per visible triangle until its tiles are done (1 M
// triangles: 80 MB). The corners' varyings are not in it (setup_list.hpp).
struct SetupTriangle {
    std::int64_t area;        // twice the signed area, made > 0 by reordering vertices
    std::int32_t x[3], y[3];  // snapped window coordinates, 16.8 fixed point (|X|, |Y| < 2^23: fixed_point.hpp)
    float z[3];               // window depth in [0, 1]
    float inv_w[3];
    std::uint32_t corners;    // where the corners' varyings are (SetupList::corners)
    std::uint32_t draw;
    std::uint32_t primitive;  // the triangle's index in its draw
    std::int16_t min_x, min_y, max_x, max_y;  // pixels whose centres may be covered, clipped to the viewport (< kMaxViewport)
    std::int8_t bias[3];      // 0 for a top or left edge, -1 otherwise (edge i is opposite vertex i)
    bool front_facing;
};
static_assert(sizeof(SetupTriangle) == 80);

enum class CullMode { None, Back };

// Which winding in normalized device coordinates is a front face. glTF 2.0 (3.7.4): counter-
// clockwise, unless the node's global transform has a negative determinant (a mirrored
// instance), which makes its triangles clockwise.
enum class FrontFace { CounterClockwise, Clockwise };
inline FrontFace front_face_of(bool mirrored) { return mirrored ? FrontFace::Clockwise : FrontFace::CounterClockwise; }

enum class SetupResult { Ok, ZeroArea, BackFacing, OutsideViewport };

// A vertex after the perspective divide and the viewport transform, snapped to 16.8 fixed
// point: all that setup needs of a corner. A vertex's is the same in every triangle it
// belongs to, so the front end computes it once per vertex (GPUs do so too, after clipping).
struct WindowVertex {
    std::int32_t x, y;  // 16.8 fixed point, window y down
    float z;            // window depth in [0, 1]
    float inv_w;
};

// The window vertex of a clip-space vertex with w > 0; false if it cannot be snapped (NaN, or
// past kMaxWindowCoordinate, which no vertex the clipper passes is).
bool to_window(const glm::vec4& clip, const Viewport& vp, WindowVertex& out);

// Sets up the triangle (a, b, c) from its window vertices; `front` says which winding faces
// the camera. `order` says which input corner each set-up corner is.
SetupResult setup_triangle(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, const Viewport& vp,
                           CullMode cull, FrontFace front, SetupTriangle& out, int order[3]);
// The same from clip space (w > 0): to_window of each corner (ZeroArea if one fails), then setup.
SetupResult setup_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, const Viewport& vp,
                           CullMode cull, FrontFace front, SetupTriangle& out, int order[3]);

// The edge function of edge i at a sample point given in 16.8 fixed point: positive inside.
// Exact in 64 bits: each factor is below 2^24 in magnitude.
inline std::int64_t edge_value(const SetupTriangle& t, int i, std::int64_t px, std::int64_t py) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    return std::int64_t{t.x[b] - t.x[a]} * (py - t.y[a]) - std::int64_t{t.y[b] - t.y[a]} * (px - t.x[a]);
}

}  // namespace tessera::raster
