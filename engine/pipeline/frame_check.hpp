#pragma once
// The frame check as the frame goes (the check itself: pipeline/frame_checks.hpp): what a
// frame carries so that its passes can check the buffers they touch while those are in cache.
#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "shaders_cpp/lib/invocation.hpp"

namespace tessera {

struct FrameBuffers;
struct RenderSettings;
struct Scene;
class ThreadPool;

struct FrameCheckFailure {
    std::string buffer, problem;
    int x = 0, y = 0;
    std::string message;  // the whole report, with the commands to reproduce it
};

// The buffers checked, in the order a failure is reported (the first with a bad texel).
enum class CheckedBuffer { Position, Normal, Ssao, SsaoBlur, Lighting };
inline constexpr int kCheckedBuffers = 5;

// The check, done as the frame goes. A pass scans blocks of a buffer it has just written or
// read, while they are in its core's cache: a separate scan of the finished frame reads about
// 45 MB from memory at 720p, about 2 ms on two threads (measured), as long as the blur and
// composite passes together. Whatever no pass scanned is scanned at the end. Each buffer keeps
// the least (row, column) of a bad texel over all the blocks scanned, so the answer is the
// first bad texel in row-major order whichever threads scanned which blocks.
class FrameCheck {
public:
    FrameCheck();
    // Scans one block of the buffer (any thread; blocks may overlap). A missing buffer is skipped.
    void scan(const FrameBuffers& buffers, CheckedBuffer which, const shaders::Block& block);
    // Says every texel of the buffer has been scanned (between parallel loops, not during one).
    void mark_scanned(CheckedBuffer which) { scanned_[static_cast<std::size_t>(which)] = true; }
    bool scanned(CheckedBuffer which) const { return scanned_[static_cast<std::size_t>(which)]; }
    // Scans what no pass scanned (in parallel on `pool`, if any) and reports the first failure.
    std::optional<FrameCheckFailure> finish(const FrameBuffers& buffers, const Scene& scene, const RenderSettings& settings,
                                            ThreadPool* pool);

private:
    std::array<std::atomic<std::uint64_t>, kCheckedBuffers> first_;  // row << 32 | column; all ones: none found
    std::array<bool, kCheckedBuffers> scanned_{};
};

}  // namespace tessera
