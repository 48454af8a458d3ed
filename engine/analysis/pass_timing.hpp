#pragma once
// Per-pass times over many frames of one scene, as `tessera bench` and `tessera growth` report
// them: each pass's time in every timed frame, after untimed warm-up frames, on one thread pool
// kept for all of them (as a live application keeps one).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/thread_pool.hpp"
#include "pipeline/renderer.hpp"

namespace tessera::analysis {

struct PassTimes {
    std::vector<std::string> stages;                   // in the order the frame ran them
    std::map<std::string, std::vector<double>> ms;     // per stage, one per timed frame
    std::vector<double> frame_ms;                      // the wall time of each timed frame (render_frame)
    std::uint64_t triangles = 0;                       // submitted to the G-buffer
};

// The frame report's passes folded into the five stages of the lecture (the kernel and noise
// are SSAO's CPU side).
std::string stage_of(const std::string& pass);

// Renders warmup + frames frames; `each`, if given, sees every frame's result (warm-up included).
PassTimes time_passes(const Scene& scene, const RenderSettings& settings, ThreadPool& pool, int frames, int warmup,
                      const std::function<void(const FrameResult&)>& each = {});

}  // namespace tessera::analysis
