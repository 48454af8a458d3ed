#pragma once
// Checks every finished frame for values no correct pipeline produces (NaN or Inf anywhere,
// AO outside [0, 1], a normal that is not unit length), and for the first bad pixel prints
// how to reproduce it for that one pixel, as pbrt's --debugstart does: the `tessera trace`
// command that explains it and the --break-pixel run that stops a debugger in its shader.
#include <optional>
#include <string>

#include "pipeline/frame.hpp"
#include "pipeline/frame_check.hpp"

namespace tessera {

// The whole check on a finished frame at once; with a pool, the buffers are scanned in
// parallel. The answer is the same either way, and the same as FrameCheck's.
std::optional<FrameCheckFailure> check_frame(const FrameBuffers& buffers, const Scene& scene, const RenderSettings& settings,
                                             ThreadPool* pool = nullptr);

// The options that reproduce `settings` on the command line (those that differ from the defaults).
std::string settings_as_options(const RenderSettings& settings);

}  // namespace tessera
