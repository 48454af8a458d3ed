// Every heap byte this test program allocates, counted: malloc, calloc, realloc, free and the
// aligned allocators are interposed (an executable's definitions take precedence over libc's,
// and forward to glibc's __libc_* entry points), so that the live total and its peak are known
// exactly, at the size the allocator really hands out (malloc_usable_size), whichever thread
// allocates. operator new and delete reach them through libstdc++; the rasterizer's set-up
// blocks (core/trivial_array.hpp) call realloc directly, as OpenImageIO's C code may. Only this program counts; the
// renderer's own binaries use libc's allocator as it is.
#include "heap_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>

#include <malloc.h>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {

std::atomic<std::int64_t> g_live{0}, g_peak{0};

void add(std::int64_t n) {
    const std::int64_t now = g_live.fetch_add(n, std::memory_order_relaxed) + n;
    std::int64_t peak = g_peak.load(std::memory_order_relaxed);
    while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
    }
}

std::int64_t usable(void* p) { return p ? static_cast<std::int64_t>(malloc_usable_size(p)) : 0; }

void* counted(void* p) {
    add(usable(p));
    return p;
}

}  // namespace

namespace tessera::test {

HeapCount heap_count() { return {g_live.load(), g_peak.load()}; }
void reset_heap_peak() { g_peak.store(g_live.load()); }

}  // namespace tessera::test

extern "C" {

void* malloc(std::size_t n) { return counted(__libc_malloc(n)); }
void* calloc(std::size_t n, std::size_t size) { return counted(__libc_calloc(n, size)); }
void free(void* p) {
    add(-usable(p));
    __libc_free(p);
}
void* realloc(void* p, std::size_t n) {
    const std::int64_t before = usable(p);
    void* q = __libc_realloc(p, n);
    if (q || n == 0) add(usable(q) - before);  // (a failed realloc leaves p as it was)
    return q;
}
void* memalign(std::size_t alignment, std::size_t n) { return counted(__libc_memalign(alignment, n)); }
void* aligned_alloc(std::size_t alignment, std::size_t n) { return counted(__libc_memalign(alignment, n)); }
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
    if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
    void* p = counted(__libc_memalign(alignment, n));
    if (!p && n) return ENOMEM;
    *out = p;
    return 0;
}

}  // extern "C"
