#include "analysis/pass_timing.hpp"

#include <algorithm>

namespace tessera::analysis {

std::string stage_of(const std::string& pass) { return pass == "ssao_kernel" ? "ssao" : pass; }

PassTimes time_passes(const Scene& scene, const RenderSettings& settings, ThreadPool& pool, int frames, int warmup,
                      const std::function<void(const FrameResult&)>& each) {
    PassTimes t;
    for (int i = 0; i < warmup + frames; ++i) {
        const FrameResult f = render_frame(scene, settings, pool);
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
        for (const auto& [stage, ms] : sums) t.ms[stage].push_back(ms);
        t.frame_ms.push_back(total);
        t.triangles = f.report.triangles.submitted;
    }
    return t;
}

}  // namespace tessera::analysis
