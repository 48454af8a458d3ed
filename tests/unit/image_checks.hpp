#pragma once
// Checks on rendered buffers that several test suites share.
#include <cmath>
#include <optional>
#include <type_traits>

#include "core/image.hpp"

namespace tessera::test {

// Texels (channels, for vector texels) that are NaN or infinite.
template <class T>
int count_nonfinite(const Image<T>& img) {
    int bad = 0;
    for (const auto& t : img.texels()) {
        if constexpr (std::is_same_v<T, float>) bad += !std::isfinite(t);
        else
            for (int c = 0; c < T::length(); ++c) bad += !std::isfinite(static_cast<float>(t[c]));
    }
    return bad;
}

// The same for a buffer a frame may not have allocated (then 0).
template <class T>
int count_nonfinite(const std::optional<Image<T>>& img) {
    return img ? count_nonfinite(*img) : 0;
}

}  // namespace tessera::test
