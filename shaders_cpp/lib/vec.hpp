#pragma once
// GLSL's vector and matrix types over a lane type, so that one shader source is both the
// one-pixel program a student steps through (Float = float: vec3<float> is three floats) and
// the program the engine runs on W pixels at once (Float = simd::F<W>: each component holds W
// pixels' values, as a GPU's SIMD unit runs one invocation per lane).
//
// Every operation is spelled out component by component in a fixed order (dot is
// (x*x' + y*y') + z*z', as glm sums it), and the build turns off FMA contraction, so a
// float instantiation and a lane instantiation round identically: the lanes reproduce the
// scalar shader bit for bit by construction, not by a second copy kept equal by hand.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "simd/lanes.hpp"

namespace tessera::shaders {
inline namespace TESSERA_ISA_NAMESPACE {

using simd::abs;
using simd::all;
using simd::any;
using simd::clamp;
using simd::IntOf;
using simd::kScalar;
using simd::kWidth;
using simd::MaskOf;
using simd::max;
using simd::min;
using simd::select;
using simd::sqrt;

template <class T>
struct vec2 {
    T x, y;
};

template <class T>
struct vec3 {
    T x, y, z;
    vec3() = default;
    vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
    // glm's vector, or a uniform (one value for every lane) as a per-lane value.
    vec3(const glm::vec3& v) : x(T{} + v.x), y(T{} + v.y), z(T{} + v.z) {}
    // One pixel's vector as glm's (for the trace and the engine).
    template <class U = T, class = std::enable_if_t<kScalar<U>>>
    operator glm::vec3() const {
        return {x, y, z};
    }
};

template <class T>
struct vec4 {
    T x, y, z, w;
    vec3<T> xyz() const { return {x, y, z}; }
};

template <class T> inline vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> inline vec3<T> operator*(const vec3<T>& a, const vec3<T>& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
template <class T> inline vec3<T> operator/(const vec3<T>& a, const vec3<T>& b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }
template <class T> inline vec3<T> operator-(const vec3<T>& a) { return {-a.x, -a.y, -a.z}; }
// Vector and scalar (a per-lane value, or a uniform float broadcast to every lane).
template <class T, class S> inline vec3<T> operator*(const vec3<T>& a, S s) { return {a.x * s, a.y * s, a.z * s}; }
template <class T, class S> inline vec3<T> operator*(S s, const vec3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T, class S> inline vec3<T> operator/(const vec3<T>& a, S s) { return {a.x / s, a.y / s, a.z / s}; }
template <class T> inline vec3<T>& operator+=(vec3<T>& a, const vec3<T>& b) { return a = a + b; }

template <class T> inline vec4<T> operator*(const vec4<T>& a, const vec4<T>& b) { return {a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w}; }

template <class T> inline T dot(const vec3<T>& a, const vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
inline vec3<T> cross(const vec3<T>& a, const vec3<T>& b) {
    return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}
template <class T> inline T length(const vec3<T>& a) { return sqrt(dot(a, a)); }
// a / |a|; a zero vector gives NaN, as GLSL's normalize (callers that can meet one guard it).
template <class T> inline vec3<T> normalize(const vec3<T>& a) { return a / length(a); }

template <class T, class M>
inline vec3<T> select(M mask, const vec3<T>& a, const vec3<T>& b) {
    return {simd::select(mask, a.x, b.x), simd::select(mask, a.y, b.y), simd::select(mask, a.z, b.z)};
}

// Column-major, as GLSL and glm: m[0] is the first column.
template <class T>
struct mat3 {
    vec3<T> col[3];
    mat3() = default;
    mat3(const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2) : col{c0, c1, c2} {}
    const vec3<T>& operator[](int c) const { return col[c]; }
};

// m * v = m[0] v.x + m[1] v.y + m[2] v.z, summed left to right.
template <class T, class V>
inline vec3<T> operator*(const mat3<T>& m, const vec3<V>& v) {
    return {m.col[0].x * v.x + m.col[1].x * v.y + m.col[2].x * v.z, m.col[0].y * v.x + m.col[1].y * v.y + m.col[2].y * v.z,
            m.col[0].z * v.x + m.col[1].z * v.y + m.col[2].z * v.z};
}

// A uniform matrix (one for every lane) times a per-lane point (x, y, z, 1): the rows the
// caller needs, each summed as glm sums mat4 * vec4, (c0 x + c1 y) + (c2 z + c3).
template <class T>
inline vec4<T> transform_point(const glm::mat4& m, const vec3<T>& p) {
    const auto row = [&](int r) { return (m[0][r] * p.x + m[1][r] * p.y) + (m[2][r] * p.z + m[3][r]); };
    return {row(0), row(1), row(2), row(3)};
}

// A unit vector perpendicular to unit n (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited", JCGT 6(1)): continuous and branch-free for every n.
template <class Float>
vec3<Float> any_perpendicular(const vec3<Float>& n) {
    const Float sign = simd::sign_of(n.z);
    const Float a = -1.0f / (sign + n.z);
    const Float b = n.x * n.y * a;
    return {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::shaders
