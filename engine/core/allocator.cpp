#include "core/allocator.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace tessera {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__) && defined(M_MMAP_MAX)
    // Every block from the heap instead of mmap (M_MMAP_THRESHOLD cannot go past 32 MiB, and a
    // 1080p position buffer is 33 MB), and no trimming of the heap's top on free.
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    // One arena for every thread: a worker's arena is a set of mmap'd heaps that glibc unmaps
    // once they empty, so the set-up triangles a worker allocates each frame (tens of MB for a
    // million triangles) page-faulted in afresh every frame.
    mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace tessera
