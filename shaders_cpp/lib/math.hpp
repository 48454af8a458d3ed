#pragma once
// The transcendental functions the shaders use, written once over the lane type: exp2, log2,
// pow, exp, and the sRGB transfer curve built on them. Only +, -, *, /, comparisons and bit
// operations appear, each correctly rounded by IEEE 754, so a pixel gets the same bits from
// the scalar shader and from every lane width, on every CPU and C library (libm's powf
// differs between glibc versions, and between glibc and macOS).
//
// Accuracy (tests/unit/test_shader_math.cpp measures it against double precision): exp2 and
// log2 within 2 ulp; pow within 2e-6 relative for |y log2 x| <= 64, ample for a specular lobe
// or an 8-bit sRGB code.
#include "shaders_cpp/lib/vec.hpp"

namespace tessera::shaders {
inline namespace TESSERA_ISA_NAMESPACE {

// pi and pi/2, rounded to float once, for every shader.
inline constexpr float kPi = 3.14159265358979f;
inline constexpr float kHalfPi = 1.57079632679490f;

// Round to the nearest integer (ties to even), for |x| < 2^22; NaN stays NaN.
template <class Float>
inline Float round_nearest(Float x) {
    const Float big = Float{} + 12582912.0f;  // 1.5 * 2^23
    return (x + big) - big;
}

// 2^x where n = round(x) and -126 <= n <= 127 (a normal result, no special values): the
// arithmetic exp2 below and the sRGB curve share. 2^f, f = x - n in [-1/2, 1/2], by its Taylor
// series in f ln 2 to degree 7 (truncation error < 3e-9); 2^n by writing n into the exponent
// field. The series is summed by Estrin's scheme (pairs of terms, then pairs of pairs: Knuth,
// TAOCP vol. 2, 4.6.4), not Horner's: the same polynomial, a dependency chain of 3 multiplies
// instead of 7, which is what bounds the composite and the specular lobe (measured: composite
// 0.89x, lighting 0.93x as long as with Horner at 720p, 1 thread).
template <class Float>
inline Float exp2_normal(Float x, Float n) {
    const Float f = (x - n) * 0.693147180559945f;
    const Float f2 = f * f, f4 = f2 * f2;
    const Float p = ((f + 1.0f) + f2 * (f * (1.0f / 6.0f) + 0.5f)) +
                    f4 * ((f * (1.0f / 120.0f) + 1.0f / 24.0f) + f2 * (f * (1.0f / 5040.0f) + 1.0f / 720.0f));
    const Float scale = simd::from_bits<Float>((simd::to_int(n) + 127) << 23);
    return p * scale;
}

// 2^x. Underflows to 0 below -126 (no denormals) and overflows to +infinity above 128; NaN
// gives NaN.
template <class Float>
inline Float exp2(Float x) {
    const Float xc = clamp(x, Float{} + -127.0f, Float{} + 128.0f);
    const Float n = round_nearest(xc);
    // n = -127 and 128 become 0 and infinity by the selects below.
    Float r = exp2_normal(xc, select(n > -127.0f, n, Float{} + 0.0f));
    r = select(n > -127.0f, r, Float{} + 0.0f);
    r = select(n < 128.0f, r, Float{} + __builtin_inff());
    return select(x == x, r, x);  // NaN stays NaN
}

// log2(x) for a positive normal x (no special values): the arithmetic log2 below and the
// sRGB curve share. x = m 2^e with m in [sqrt(1/2), sqrt(2)); log2 m = 2 atanh(t) / ln 2,
// t = (m - 1) / (m + 1), |t| <= 0.1716, by its odd series to t^11 (truncation error < 2e-10),
// summed by Estrin's scheme in t^2 as exp2_normal's.
template <class Float>
inline Float log2_normal(Float x) {
    const IntOf<Float> bits = simd::bits_of(x);
    // Exponent and mantissa, with the mantissa moved into [sqrt(1/2), sqrt(2)).
    const IntOf<Float> shifted = bits - 0x3f3504f3;  // bits of sqrt(1/2)
    const IntOf<Float> e = shifted >> 23;
    const Float m = simd::from_bits<Float>(bits - e * (1 << 23));  // (a multiply: e may be negative)
    const Float t = (m - 1.0f) / (m + 1.0f);
    const Float t2 = t * t;
    const Float t4 = t2 * t2, t8 = t4 * t4;
    const Float s = ((t2 * (1.0f / 3.0f) + 1.0f) + t4 * (t2 * (1.0f / 7.0f) + 1.0f / 5.0f)) + t8 * (t2 * (1.0f / 11.0f) + 1.0f / 9.0f);
    const Float log2_m = (t * s) * 2.88539008177793f;  // 2 / ln 2
    return simd::to_float<Float>(e) + log2_m;
}

// log2(x) for x > 0 (x = 0 gives -infinity, x < 0 or NaN gives NaN; denormals count as 0).
template <class Float>
inline Float log2(Float x) {
    // Bit arithmetic on a positive normal float only (1 stands in for the rest, whose result
    // the selects at the end replace), so no integer in log2_normal can overflow.
    const Float xs = select(x >= 1.17549435e-38f, min(x, Float{} + 3.40282347e+38f), Float{} + 1.0f);
    Float r = log2_normal(xs);
    r = select(x >= 1.17549435e-38f, r, Float{} - __builtin_inff());  // 0 and denormals
    r = select(x >= 0.0f, r, Float{} + __builtin_nanf(""));           // negatives, NaN
    r = select(x <= 3.40282347e+38f, r, x);                           // +infinity, NaN
    return r;
}

// x^y for x >= 0 (as GLSL's pow, undefined for x < 0: here NaN), as 2^(y log2 x). 0^y is 0
// for y > 0 and 1 for y = 0.
template <class Float>
inline Float pow(Float x, Float y) {
    const Float r = exp2(y * log2(x));
    return select(y == 0.0f, Float{} + 1.0f, select(x == 0.0f, Float{} + 0.0f, r));
}

// e^x.
template <class Float>
inline Float exp(Float x) {
    return exp2(x * 1.44269504088896f);
}

// sin and cos. x = k pi/2 + r with |r| <= pi/4 (pi/2 in three parts, Cody & Waite 1980, so r
// is exact to float precision for |x| up to about 10^4), then the Taylor series of sin r and
// cos r to degree 9 and 8 (truncation error < 3e-9), and the quadrant k picks and signs them.
template <class Float>
inline void sincos(Float x, Float& sin_x, Float& cos_x) {
    const Float k = round_nearest(x * 0.636619772367581f);
    Float r = x - k * 1.5703125f;  // pi/2 = 1.5703125 + 4.83751296997e-4 + 7.54978995489e-8
    r = r - k * 4.83751296997e-4f;
    r = r - k * 7.54978995489e-8f;
    const Float r2 = r * r;
    const Float s = r + r * r2 * (-1.0f / 6.0f + r2 * (1.0f / 120.0f + r2 * (-1.0f / 5040.0f + r2 * (1.0f / 362880.0f))));
    const Float c = 1.0f + r2 * (-0.5f + r2 * (1.0f / 24.0f + r2 * (-1.0f / 720.0f + r2 * (1.0f / 40320.0f))));
    const IntOf<Float> q = simd::to_int(select(k == k, k, Float{} + 0.0f));  // the quadrant (NaN: 0)
    const MaskOf<Float> swap = (q & 1) != 0;
    const Float sin_r = select(swap, c, s), cos_r = select(swap, s, c);
    sin_x = select((q & 2) != 0, -sin_r, sin_r);
    cos_x = select(((q + 1) & 2) != 0, -cos_r, cos_r);
}
template <class Float>
inline Float sin(Float x) {
    Float s, c;
    sincos(x, s, c);
    return s;
}
template <class Float>
inline Float cos(Float x) {
    Float s, c;
    sincos(x, s, c);
    return c;
}

// atan(t) for |t| <= 1: past tan(pi/8), atan t = pi/4 + atan((t - 1)/(t + 1)), which leaves
// |t'| <= tan(pi/8); then the odd series to t^19 (truncation error < 1e-8).
template <class Float>
inline Float atan_unit(Float t) {
    const Float a = abs(t);
    const MaskOf<Float> far = a > 0.414213562f;
    const Float u = select(far, (a - 1.0f) / (a + 1.0f), a);
    const Float u2 = u * u;
    // p = 1 - u^2/3 + u^4/5 - ... - u^18/19, by Horner from the top term.
    Float p = Float{} - 1.0f / 19.0f;
    for (float c : {1.0f / 17.0f, -1.0f / 15.0f, 1.0f / 13.0f, -1.0f / 11.0f, 1.0f / 9.0f, -1.0f / 7.0f, 1.0f / 5.0f, -1.0f / 3.0f, 1.0f})
        p = p * u2 + c;
    const Float r = select(far, 0.785398163f + u * p, u * p);
    return simd::sign_of(t) * r;
}

// GLSL's atan(y, x): the angle of (x, y) in [-pi, pi]; (0, 0) gives 0.
template <class Float>
inline Float atan2(Float y, Float x) {
    const Float ax = abs(x), ay = abs(y);
    const Float hi = max(ax, ay), lo = min(ax, ay);
    Float a = atan_unit(select(hi > 0.0f, lo / hi, Float{} + 0.0f));
    a = select(ay > ax, kHalfPi - a, a);
    a = select(x < 0.0f, kPi - a, a);
    return simd::sign_of(y) * a;
}

// acos(x) for x in [-1, 1] (clamped), as atan2(sqrt((1 - x)(1 + x)), x): accurate near +-1,
// where the series of acos converges slowly.
template <class Float>
inline Float acos(Float x) {
    const Float c = clamp(x, Float{} - 1.0f, Float{} + 1.0f);
    return atan2(sqrt((1.0f - c) * (1.0f + c)), c);
}

// GLSL's smoothstep(0, 1, x): 0 below 0, 1 above 1, the cubic 3t^2 - 2t^3 between.
template <class Float>
inline Float smoothstep01(Float x) {
    const Float t = clamp(x, Float{} + 0.0f, Float{} + 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// The sRGB encoding curve (IEC 61966-2-1): linear [0, 1] to the display's non-linear [0, 1].
// Above 1 it is 1 (a display's [0, 1]); NaN stays NaN. Where the power is taken, c is in
// (0.0031308, 1], so c^(1/2.4) needs none of pow's special values: it is exp2_normal of
// log2_normal, the same arithmetic as pow there, without the selects.
template <class Float>
inline Float linear_to_srgb(Float c) {
    const Float x = select(c > 0.0031308f, min(c, Float{} + 1.0f), Float{} + 1.0f);  // a lane of the other branch: any normal value
    const Float y = log2_normal(x) * (1.0f / 2.4f);
    const Float encoded = 1.055f * exp2_normal(y, round_nearest(y)) - 0.055f;
    return select(c == c, select(c <= 0.0031308f, c * 12.92f, encoded), c);
}

// The sRGB decoding curve: the display's non-linear [0, 1] back to linear.
template <class Float>
inline Float srgb_to_linear(Float c) {
    return select(c <= 0.04045f, c / 12.92f, pow((c + 0.055f) / 1.055f, Float{} + 2.4f));
}

// [0, 1] to an 8-bit code, rounded to nearest; NaN and values out of range clamp.
template <class Float>
inline IntOf<Float> unorm8(Float v) {
    const Float c = select(v > 0.0f, min(v, Float{} + 1.0f), Float{} + 0.0f);
    return simd::to_int(c * 255.0f + 0.5f);
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::shaders
