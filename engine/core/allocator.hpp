#pragma once
// Process-wide allocator policy for a renderer that allocates the same large frame buffers
// frame after frame.
namespace tessera {

// By default glibc serves blocks above ~128 KiB..32 MiB with mmap and returns them to the
// kernel on free, so every frame's buffers are fresh pages the kernel must fault in and zero
// again: measured here, that tripled the G-buffer pass of the second and later frames (135 ms
// against 23 ms at 1280x720; docs/performance.md). Keeping freed memory in the heap lets the
// next frame reuse it. The same effect shows in ../shared/tools/glref's RESULTS.md for
// llvmpipe's bin memory.
void keep_freed_memory_for_reuse();

}  // namespace tessera
