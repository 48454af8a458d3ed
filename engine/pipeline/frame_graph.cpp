#include "pipeline/frame_graph.hpp"

#include <algorithm>
#include <chrono>

#include "core/error.hpp"

namespace tessera {

FramePlan plan_frame(const std::vector<std::unique_ptr<Pass>>& passes, const FrameContext& frame,
                     const std::vector<std::string>& requested) {
    FramePlan plan;
    std::set<std::string> needed(requested.begin(), requested.end());
    std::set<std::string> produced;
    for (auto it = passes.rbegin(); it != passes.rend(); ++it) {
        Pass& pass = **it;
        const PassDesc desc = pass.describe(frame);
        if (const std::string why = pass.skip_reason(frame); !why.empty()) {
            plan.skipped.push_back({desc.name, why});
            continue;
        }
        PlannedPass p{&pass, desc.name, {}};
        for (const auto& out : desc.outputs)
            if (needed.count(out.name)) p.outputs.insert(out.name);
        if (p.outputs.empty()) {
            plan.skipped.push_back({desc.name, "no requested output needs it"});
            continue;
        }
        p.outputs.insert(desc.always_written.begin(), desc.always_written.end());
        for (const auto& out : desc.outputs)
            if (p.outputs.count(out.name)) plan.buffers.push_back(out);
        produced.insert(p.outputs.begin(), p.outputs.end());
        needed.insert(desc.inputs.begin(), desc.inputs.end());
        plan.passes.push_back(std::move(p));
    }
    std::reverse(plan.passes.begin(), plan.passes.end());
    std::reverse(plan.skipped.begin(), plan.skipped.end());
    for (const auto& r : requested)
        if (!produced.count(r)) throw InputError("--outputs " + r + ": no pass produces it with these settings");
    return plan;
}

void run_plan(const FramePlan& plan, FrameContext& frame) {
    for (const PlannedPass& p : plan.passes) {
        const auto t0 = std::chrono::steady_clock::now();
        p.pass->run(frame, p.outputs);
        const auto t1 = std::chrono::steady_clock::now();
        frame.report.passes.push_back({p.name, std::chrono::duration<double, std::milli>(t1 - t0).count()});
    }
    frame.report.skipped = plan.skipped;
}

}  // namespace tessera
