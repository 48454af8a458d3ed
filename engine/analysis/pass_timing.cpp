#include "analysis/pass_timing.hpp"

#include <algorithm>
#include <chrono>

namespace tessera::analysis {

std::string stage_of(const std::string& pass) { return pass == "ssao_kernel" ? "ssao" : pass; }

PassTimes time_passes(const Scene& scene, const RenderSettings& settings, ThreadPool& pool, int frames, int warmup,
                      const std::function<void(const FrameResult&)>& each) {
    PassTimes t;
    for (int i = 0; i < warmup + frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const FrameResult f = render_frame(scene, settings, pool);
        const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (each) each(f);
        if (i < warmup) continue;
        std::map<std::string, double> sums;
        double total = 0.0;
        for (const auto& p : f.report.passes) {
            const std::string stage = stage_of(p.name);
            if (std::find(t.stages.begin(), t.stages.end(), stage) == t.stages.end()) t.stages.push_back(stage);
            sums[stage] += p.ms;
            total += p.ms;
        }
        // What the frame spends outside its passes: planning, allocating and clearing buffers,
        // and the frame check (engine/pipeline/frame_checks.cpp). The frame is the wall time of
        // the whole render_frame call, as glref's frame time is.
        if (std::find(t.stages.begin(), t.stages.end(), "other") == t.stages.end()) t.stages.push_back("other");
        sums["other"] = std::max(0.0, wall - total);
        for (const auto& [stage, ms] : sums) t.ms[stage].push_back(ms);
        t.frame_ms.push_back(wall);
        t.triangles = f.report.triangles.submitted;
    }
    return t;
}

}  // namespace tessera::analysis
