#pragma once
// A fully specified random number generator: PCG32 (O'Neill 2014, pcg32_random_r, the
// "XSH RR" output of a 64-bit LCG). std::uniform_real_distribution is not used because its
// output differs between standard libraries; with PCG32 the SSAO kernel and noise are the
// same numbers on every platform (and the same as ../shared/tools/glref for the same seed).
#include <cstdint>

namespace tessera {

class Pcg32 {
public:
    // Seeding as in pcg32_srandom_r(initstate = seed, initseq = stream).
    explicit Pcg32(std::uint64_t seed, std::uint64_t stream = 54u) {
        inc_ = (stream << 1u) | 1u;
        next_u32();
        state_ += seed;
        next_u32();
    }

    std::uint32_t next_u32() {
        const std::uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    // Uniform in [0, 1): the top 24 bits, so every value is exactly representable in a float.
    float next_float() { return static_cast<float>(next_u32() >> 8) * (1.0f / 16777216.0f); }

private:
    std::uint64_t state_ = 0;
    std::uint64_t inc_ = 0;
};

}  // namespace tessera
