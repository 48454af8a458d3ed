#pragma once
// Builds a frame from the requested outputs: walking the passes backwards from what was
// asked for, a pass runs only if one of its outputs is needed, and then its inputs become
// needed in turn. Everything else is left out, and the report says so.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "pipeline/pass.hpp"

namespace tessera {

struct PlannedPass {
    Pass* pass = nullptr;
    std::string name;
    std::set<std::string> outputs;  // the outputs run() must produce
};

struct FramePlan {
    std::vector<PlannedPass> passes;  // in execution order
    std::vector<SkippedPass> skipped;
    std::vector<BufferDesc> buffers;  // every buffer the planned passes will write
};

FramePlan plan_frame(const std::vector<std::unique_ptr<Pass>>& passes, const FrameContext& frame,
                     const std::vector<std::string>& requested);

void run_plan(const FramePlan& plan, FrameContext& frame);

}  // namespace tessera
