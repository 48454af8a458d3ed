#pragma once
// A render pass declares, for a given scene and settings, the buffers it reads and writes
// (Falcor's RenderPass::reflect in spirit). The frame graph uses these declarations alone to
// decide what runs and what is allocated; run() receives the subset of its outputs that
// something downstream (or the caller) needs.
#include <set>
#include <string>
#include <vector>

#include "pipeline/frame.hpp"

namespace tessera {

struct BufferDesc {
    std::string name;
    std::string format;  // "r32f", "rgb32f", "rgba32f", "rgba8_srgb", ...
};

struct PassDesc {
    std::string name;
    std::vector<std::string> inputs;
    std::vector<BufferDesc> outputs;
    // Outputs that run() writes whenever it runs, needed downstream or not (e.g. the depth
    // buffer the G-buffer pass tests against).
    std::vector<std::string> always_written;
};

class Pass {
public:
    virtual ~Pass() = default;
    virtual PassDesc describe(const FrameContext& frame) const = 0;
    // Non-empty when the pass does not apply to this frame at all, saying why
    // (e.g. "--no-ssao"); the frame report lists it.
    virtual std::string skip_reason(const FrameContext& frame) const { (void)frame; return {}; }
    virtual void run(FrameContext& frame, const std::set<std::string>& needed_outputs) = 0;
};

}  // namespace tessera
