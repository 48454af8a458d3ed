#pragma once
// Zeroing memory that is not read again soon without first reading it: a plain store that
// misses the cache reads its 64-byte line from memory before writing it (a read for
// ownership), a non-temporal store of a whole line does not. The G-buffer's background is
// such memory: its clear values, far more than the caches hold, read next by a later pass.
// Non-temporal stores are weakly ordered: the thread that made them calls stream_fence()
// before another thread may read what they wrote.
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tessera::simd {

// Zeroes bytes [p, p + n): the whole 64-byte lines among them by non-temporal stores, the
// partial lines at either end (shared with neighbouring pixels) and short spans by memset.
inline void stream_zero(void* p, std::size_t n) {
#if defined(__SSE2__)
    const auto begin = reinterpret_cast<std::uintptr_t>(p), end = begin + n;
    const std::uintptr_t first = (begin + 63) & ~std::uintptr_t{63}, last = end & ~std::uintptr_t{63};
    if (last > first && last - first >= 256) {
        std::memset(p, 0, first - begin);
        const __m128i zero = _mm_setzero_si128();
        for (std::uintptr_t q = first; q < last; q += 64) {
            __m128i* line = reinterpret_cast<__m128i*>(q);
            _mm_stream_si128(line, zero), _mm_stream_si128(line + 1, zero);
            _mm_stream_si128(line + 2, zero), _mm_stream_si128(line + 3, zero);
        }
        std::memset(reinterpret_cast<void*>(last), 0, end - last);
        return;
    }
#endif
    std::memset(p, 0, n);
}

// Makes this thread's non-temporal stores visible before its later stores (the release of
// its share of a parallel job).
inline void stream_fence() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

}  // namespace tessera::simd
