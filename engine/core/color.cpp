#include "core/color.hpp"

#include <algorithm>
#include <array>
#include <cstring>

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

// thresholds[k]: the smallest positive float whose code is > k.
const std::array<float, 255>& srgb8_thresholds() {
    static const std::array<float, 255> t = [] {
        std::array<float, 255> out{};
        for (int k = 0; k < 255; ++k) {
            std::uint32_t lo = 0, hi = to_bits(1.0f);  // code(lo) <= k < code(hi)
            while (hi - lo > 1) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                (unorm8(linear_to_srgb(from_bits(mid))) > k ? hi : lo) = mid;
            }
            out[static_cast<std::size_t>(k)] = from_bits(hi);
        }
        return out;
    }();
    return t;
}

}  // namespace

std::uint8_t linear_to_srgb8(float c) {
    if (!(c > 0.0f)) return 0;  // NaN, zero and negatives, as unorm8 maps them
    const auto& t = srgb8_thresholds();
    return static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), c) - t.begin());
}

}  // namespace tessera
