#include "core/color.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <vector>

namespace tessera {

const float* srgb8_to_linear_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = srgb_to_linear(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table.data();
}

}  // namespace tessera

namespace tessera {
namespace {

float from_bits(std::uint32_t b) {
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}
std::uint32_t to_bits(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

// The 255 linear values where the 8-bit code steps up: threshold[k] is the smallest positive
// float whose code exceeds k (found by bisection over float bit patterns, exact because the
// encoding is monotonic).
//
// To find a value's place among them without a search, floats are grouped into buckets by
// their top bits (exponent and 8 mantissa bits, so a bucket spans at most 2^-8 of its value).
// Near 1 one code step spans 0.9 % of the value and everywhere else more, so a bucket holds
// at most one threshold: the code is the bucket's first code, plus one past that threshold.
struct Srgb8Encoder {
    static constexpr int kShift = 15;
    std::array<float, 256> threshold{};  // [255] = +infinity: code 255 never steps up
    std::uint32_t first_bucket = 0;
    std::vector<std::uint8_t> bucket_code;  // the code of the smallest float of each bucket

    Srgb8Encoder() {
        for (int k = 0; k < 255; ++k) {
            std::uint32_t lo = 0, hi = to_bits(1.0f);  // code(lo) <= k < code(hi)
            while (hi - lo > 1) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                (unorm8(linear_to_srgb(from_bits(mid))) > k ? hi : lo) = mid;
            }
            threshold[static_cast<std::size_t>(k)] = from_bits(hi);
        }
        threshold[255] = std::numeric_limits<float>::infinity();
        first_bucket = to_bits(threshold[0]) >> kShift;
        const std::uint32_t last_bucket = to_bits(1.0f) >> kShift;
        for (std::uint32_t b = first_bucket; b <= last_bucket; ++b) {
            const float smallest = from_bits(b << kShift);
            bucket_code.push_back(static_cast<std::uint8_t>(std::upper_bound(threshold.begin(), threshold.end() - 1, smallest) - threshold.begin()));
        }
    }
};

const Srgb8Encoder kSrgb8;

}  // namespace

std::uint8_t linear_to_srgb8(float c) {
    if (!(c >= kSrgb8.threshold[0])) return 0;  // NaN, negatives, zero and up to the first step
    if (c >= 1.0f) return 255;
    unsigned code = kSrgb8.bucket_code[(to_bits(c) >> Srgb8Encoder::kShift) - kSrgb8.first_bucket];
    while (code < 255 && c >= kSrgb8.threshold[code]) ++code;  // at most once (see above)
    return static_cast<std::uint8_t>(code);
}

}  // namespace tessera
