#pragma once
// The deferred pipeline's passes, in execution order. Each file holds one pass: what it
// declares (inputs, outputs, formats) and how it runs its shader over the frame.
#include <memory>
#include <vector>

#include "pipeline/pass.hpp"

namespace tessera {

std::unique_ptr<Pass> make_gbuffer_pass();
std::unique_ptr<Pass> make_ssao_kernel_pass();
std::unique_ptr<Pass> make_ssao_pass();
std::unique_ptr<Pass> make_blur_pass();
std::unique_ptr<Pass> make_lighting_pass();
std::unique_ptr<Pass> make_blend_pass();
std::unique_ptr<Pass> make_composite_pass();

inline std::vector<std::unique_ptr<Pass>> make_deferred_pipeline() {
    std::vector<std::unique_ptr<Pass>> p;
    p.push_back(make_gbuffer_pass());
    p.push_back(make_ssao_kernel_pass());
    p.push_back(make_ssao_pass());
    p.push_back(make_blur_pass());
    p.push_back(make_lighting_pass());
    p.push_back(make_blend_pass());
    p.push_back(make_composite_pass());
    return p;
}

}  // namespace tessera
