#pragma once
// Writes a rendered frame into a directory: each buffer as data (EXR) and as a picture (PNG),
// final.png, and frame.json (the frame report). Only buffers the frame produced are written.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/renderer.hpp"

namespace tessera::io {

// Returns the paths written, in order.
std::vector<std::filesystem::path> write_frame(const std::filesystem::path& dir, const FrameResult& frame);

std::string frame_report_json(const FrameReport& report);

}  // namespace tessera::io
