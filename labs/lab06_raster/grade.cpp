// Lab 6 grader: the edge function, the top-left rule, and what they guarantee: every pixel
// of a mesh covered exactly once.
#include <cmath>
#include <cstdio>

#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include "../common/grader.hpp"
#include "core/rng.hpp"
#include "io/image_io.hpp"
#include "raster/coverage_rules.hpp"

using namespace tessera;
using lab::format;
using raster::Coverage;
using raster::Fixed2;

namespace {

constexpr std::int64_t kScale = 256;  // 16.8 fixed point
Fixed2 centre(int px, int py) { return {kScale * px + kScale / 2, kScale * py + kScale / 2}; }
bool covered(Fixed2 a, Fixed2 b, Fixed2 c, int px, int py) { return raster::classify_coverage(a, b, c, centre(px, py)) == Coverage::Inside; }

// A W x H grid of vertices jittered (snapped to whole sub-pixels), each cell split in two:
// a closed mesh, so every pixel centre inside it must be covered exactly once.
struct Mesh {
    std::vector<Fixed2> v;
    std::vector<int> tris;
};
Mesh jittered_grid(int cells, int cell_px, Pcg32& rng) {
    Mesh m;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const bool border = i == 0 || j == 0 || i == cells || j == cells;
            auto jitter = [&] { return border ? 0 : static_cast<std::int64_t>(rng.next_u32() % (kScale * cell_px / 2)) - kScale * cell_px / 4; };
            // Every fourth vertex lands exactly on a pixel centre, to exercise the ties.
            Fixed2 p{kScale * (cell_px * i + 2) + jitter(), kScale * (cell_px * j + 2) + jitter()};
            if ((i + j) % 4 == 1 && !border) p = centre(static_cast<int>(p.x / kScale), static_cast<int>(p.y / kScale));
            m.v.push_back(p);
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const int a = j * (cells + 1) + i, b = a + 1, c = a + cells + 1, d = c + 1;
            if ((i + j) % 2) m.tris.insert(m.tris.end(), {a, b, d, a, d, c});
            else m.tris.insert(m.tris.end(), {a, b, c, b, d, c});
        }
    return m;
}

// The mesh drawn with the student's rules: how many triangles cover each pixel centre, and
// which one: its index, -1 for none, -2 for more than one.
struct MeshCoverage {
    ImageR32F count, owner;
};
MeshCoverage coverage_of(const Mesh& m, int size) {
    MeshCoverage c{ImageR32F(size, size, 0.0f), ImageR32F(size, size, -1.0f)};
    for (std::size_t t = 0; t < m.tris.size(); t += 3)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                if (covered(m.v[static_cast<std::size_t>(m.tris[t])], m.v[static_cast<std::size_t>(m.tris[t + 1])],
                            m.v[static_cast<std::size_t>(m.tris[t + 2])], x, y)) {
                    c.count.at(x, y) += 1.0f;
                    c.owner.at(x, y) = c.owner.at(x, y) == -1.0f ? static_cast<float>(t / 3) : -2.0f;
                }
    return c;
}

// The edge of triangle `t` whose line passes exactly through pixel (x, y)'s centre, as
// "v3 (2.50, 10.00) -> v7 (10.50, 10.00)", or "" if none does. (A determinant in double: the
// 16.8 coordinates are exact in it.)
std::string edge_through(const Mesh& m, int t, int x, int y) {
    const Fixed2 p = centre(x, y);
    for (int e = 0; e < 3; ++e) {
        const int i = m.tris[static_cast<std::size_t>(3 * t + (e + 1) % 3)], j = m.tris[static_cast<std::size_t>(3 * t + (e + 2) % 3)];
        const Fixed2 a = m.v[static_cast<std::size_t>(i)], b = m.v[static_cast<std::size_t>(j)];
        const glm::dmat2 d(glm::dvec2(b.x - a.x, b.y - a.y), glm::dvec2(p.x - a.x, p.y - a.y));
        if (glm::determinant(d) == 0.0)
            return format("v%d (%.2f, %.2f) -> v%d (%.2f, %.2f)", i, a.x / double(kScale), a.y / double(kScale), j, b.x / double(kScale),
                          b.y / double(kScale));
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab06_raster", "rasterization: edge functions and the top-left rule", argc, argv);
    // What the diagnoses below rely on: whether each rule on its own is right.
    const bool edge_sign_ok = raster::edge_function(Fixed2{0, 0}, Fixed2{512, 0}, Fixed2{0, 256}) > 0;
    struct Case { Fixed2 from, to; bool want; const char* what; };
    const Case cases[] = {{{0, 256}, {0, 0}, true, "an edge going up (a left edge)"},
                          {{0, 0}, {0, 256}, false, "an edge going down (a right edge)"},
                          {{0, 0}, {256, 0}, true, "a horizontal edge going right (a top edge)"},
                          {{256, 0}, {0, 0}, false, "a horizontal edge going left (a bottom edge)"}};
    int rule_right = 0;
    for (const Case& c : cases) rule_right += raster::is_top_left(c.from, c.to) == c.want;
    const Fixed2 ta = centre(0, 0), tb = centre(10, 0), tc = centre(0, 10);
    const bool positive_ok = covered(ta, tb, tc, 2, 2) && !covered(ta, tb, tc, 9, 9);
    const bool negative_ok = covered(ta, tc, tb, 2, 2) && !covered(ta, tc, tb, 9, 9);
    const bool rules_ok = edge_sign_ok && rule_right == 4 && positive_ok && negative_ok;

    g.check(2, "the edge function is the 2D cross product (twice the signed area)", []() -> std::string {
        const Fixed2 a{0, 0}, b{512, 0}, p{0, 256};
        if (raster::edge_function(a, b, p) == -512 * 256)
            return lab::mistake("edge-function-negated", "the edge function has the wrong sign",
                                "edge (0,0)->(512,0), point (0,256) below it on the y-down screen: -131072, expected +131072 = (b - a) x (p - a)");
        if (raster::edge_function(a, b, p) != 512 * 256) return format("edge (0,0)->(512,0), point (0,256): %lld, expected %d",
                                                                         static_cast<long long>(raster::edge_function(a, b, p)), 512 * 256);
        if (raster::edge_function(b, a, p) != -512 * 256) return "swapping the edge's ends must negate the edge function";
        if (raster::edge_function(a, b, {1000, 0}) != 0) return "a point on the edge's line must give 0";
        return "";
    });
    g.check(2, "the top-left rule: left edges go up, top edges go right", [&]() -> std::string {
        if (rule_right == 0)
            return lab::mistake("top-left-inverted", "the fill rule is inverted: that is the bottom-right rule",
                                "edges going up and edges going right are top-left on Tessera's y-down screen (Direct3D 11, 3.4.2.1)");
        for (const Case& c : cases)
            if (raster::is_top_left(c.from, c.to) != c.want) return format("%s: is_top_left should be %s", c.what, c.want ? "true" : "false");
        return "";
    });
    g.check(1, "a zero-area triangle covers nothing", []() -> std::string {
        return raster::classify_coverage(Fixed2{0, 0}, Fixed2{512, 512}, Fixed2{1024, 1024}, Fixed2{256, 256}) == Coverage::Degenerate
                   ? ""
                   : lab::mistake("degenerate-covers", "a zero-area triangle is not rejected",
                                  "three collinear vertices, (0,0) (2,2) (4,4), must give Coverage::Degenerate: a line has no inside");
    });
    g.check(1, "samples outside a triangle are outside, in either winding", [&]() -> std::string {
        const Fixed2 a = centre(0, 0), b = centre(10, 0), c = centre(0, 10);
        if (positive_ok && !negative_ok)
            return lab::mistake("one-winding", "a triangle wound the other way is not drawn",
                                "(0,0) (10,0) (0,10) covers pixel (2, 2), but (0,0) (0,10) (10,0) does not: make the winding one way round first");
        if (covered(a, b, c, 9, 9) || covered(a, c, b, 9, 9)) return "pixel (9, 9) is outside the triangle (0,0) (10,0) (0,10)";
        if (!covered(a, b, c, 2, 2) || !covered(a, c, b, 2, 2)) return "pixel (2, 2) is inside the triangle (0,0) (10,0) (0,10), in both windings";
        return "";
    });
    g.check(3, "a sample exactly on an edge shared by two triangles belongs to exactly one", [&]() -> std::string {
        // Pairs of triangles sharing an edge that passes through pixel centres: the centres
        // strictly between the edge's ends must be covered exactly once.
        const Fixed2 p00 = centre(0, 0), p40 = centre(4, 0), p04 = centre(0, 4), p44 = centre(4, 4), p20 = centre(2, 0), p24 = centre(2, 4);
        const Fixed2 p02 = centre(0, 2), p42 = centre(4, 2);
        struct Pair { Fixed2 t1[3], t2[3]; int on_edge[3][2]; const char* what; };
        const Pair pairs[] = {{{p00, p40, p44}, {p00, p44, p04}, {{1, 1}, {2, 2}, {3, 3}}, "the diagonal of a square"},
                              {{p00, p44, p40}, {p00, p04, p44}, {{1, 1}, {2, 2}, {3, 3}}, "the diagonal, other winding"},
                              {{p00, p20, p24}, {p20, p40, p24}, {{2, 1}, {2, 2}, {2, 3}}, "a vertical edge"},
                              {{p02, p20, p42}, {p02, p42, p24}, {{1, 2}, {2, 2}, {3, 2}}, "a horizontal edge"}};
        for (const Pair& q : pairs)
            for (const auto& xy : q.on_edge) {
                const int n = covered(q.t1[0], q.t1[1], q.t1[2], xy[0], xy[1]) + covered(q.t2[0], q.t2[1], q.t2[2], xy[0], xy[1]);
                if (n == 1) continue;
                const std::string evidence = format("pixel (%d, %d), on %s, is covered by %d triangles", xy[0], xy[1], q.what, n);
                if (!rules_ok) return evidence + (n == 0 ? ": a crack" : ": covered twice");
                return n == 0 ? lab::mistake("tie-outside", "a sample exactly on an edge is left out by both triangles (a crack)",
                                             evidence + "; a zero edge function is a tie: the top-left rule gives it to one of them")
                              : lab::mistake("tie-inside", "a sample exactly on an edge is taken by both triangles (a double hit)",
                                             evidence + "; a zero edge function is a tie: the top-left rule gives it to one of them");
            }
        return "";
    });

    Pcg32 rng(6);
    const Mesh mesh = jittered_grid(8, 8, rng);
    const MeshCoverage drawn = coverage_of(mesh, 64);
    const ImageR32F& count = drawn.count;
    g.check(4, "a closed mesh covers every pixel inside it exactly once: no cracks, no double hits", [&]() -> std::string {
        // Draw it: grey = once, red = crack, blue = twice or more.
        ImageRGBA8 picture(64, 64);
        int cracks = 0, doubles = 0, cx = -1, cy = -1, dx = -1, dy = -1;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const int n = static_cast<int>(count.at(x, y));
                const bool inside = x >= 2 && y >= 2;  // the mesh spans x, y in [2, 66] pixels
                picture.at(x, y) = n == 1 ? glm::u8vec4(170, 170, 170, 255) : n == 0 ? glm::u8vec4(inside ? 255 : 0, 0, 0, 255) : glm::u8vec4(40, 80, 255, 255);
                if (inside && n == 0 && cracks++ == 0) cx = x, cy = y;
                if (n > 1 && doubles++ == 0) dx = x, dy = y;
            }
        io::write_png(g.out_dir() / "coverage.png", picture);
        if (cracks) return format("%d pixels are covered by no triangle (cracks), the first at (%d, %d); see %s", cracks, cx, cy,
                                  (g.out_dir() / "coverage.png").string().c_str());
        if (doubles) return format("%d pixels are covered twice, the first at (%d, %d); see %s", doubles, dx, dy,
                                   (g.out_dir() / "coverage.png").string().c_str());
        return "";
    });
    g.compare(3, "the mesh's coverage equals the reference rasterizer's", lab::to_float_image(count), "coverage", 0.0f);
    // Scotty3D's fragment check: every pixel of the mesh against the triangle the reference gives
    // it to, each wrong one classified and traced to the edge responsible.
    const ImageR32F& owner = drawn.owner;
    const ImageR32F want = lab::to_r32f(g.input("owner", [&] { return lab::to_float_image(owner); }));
    g.check(3, "each pixel belongs to the triangle the reference gives it to (missing, overlapping, extra, wrong triangle)", [&]() -> std::string {
        enum { Right, Missing, Overlapping, Extra, WrongTriangle };
        const char* names[] = {"right", "MISSING", "OVERLAPPING", "EXTRA", "WRONG TRIANGLE"};
        const glm::u8vec4 colours[] = {{170, 170, 170, 255}, {255, 0, 0, 255}, {40, 80, 255, 255}, {255, 220, 0, 255}, {255, 0, 255, 255}};
        int counts[5] = {}, fx = -1, fy = -1, first = Right;
        ImageRGBA8 picture(64, 64);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const int got = static_cast<int>(owner.at(x, y)), ref = static_cast<int>(want.at(x, y));
                const int k = got == ref ? Right : got == -2 ? Overlapping : got == -1 ? Missing : ref == -1 ? Extra : WrongTriangle;
                picture.at(x, y) = got == -1 && ref == -1 ? glm::u8vec4(0, 0, 0, 255) : colours[k];
                ++counts[k];
                if (k != Right && first == Right) first = k, fx = x, fy = y;
            }
        const auto path = g.out_dir() / "fragments.png";
        io::write_png(path, picture);
        if (first == Right) return "";
        std::string m = format("%d right, %d MISSING, %d OVERLAPPING, %d EXTRA, %d WRONG TRIANGLE (see %s: grey right, red missing, "
                               "blue overlapping, yellow extra, magenta wrong triangle). First: pixel (%d, %d) is %s",
                               counts[Right], counts[Missing], counts[Overlapping], counts[Extra], counts[WrongTriangle],
                               path.string().c_str(), fx, fy, names[first]);
        const int ref = static_cast<int>(want.at(fx, fy));
        const std::string edge = ref >= 0 ? edge_through(mesh, ref, fx, fy) : "";
        if (ref >= 0) m += format("; the reference gives it to triangle %d", ref);
        if (!edge.empty()) m += ", and it lies exactly on that triangle's edge " + edge + ": a tie the fill rule decides";
        if (counts[WrongTriangle] > 0 && counts[Missing] + counts[Overlapping] + counts[Extra] == 0 && edge_sign_ok && rule_right == 0)
            return lab::mistake("top-left-inverted", "every tie goes to the other triangle: the fill rule is inverted", m);
        return m;
    });
    return g.finish();
}
