#pragma once
// The stage viewer (`tessera render --viewer`): one self-contained index.html beside the
// images -- no network, no external file -- with every stage's image, zoom, stage toggles, and
// every buffer's value at the pixel under the mouse (or clicked, or named by #click=X,Y).
#include <filesystem>

#include "pipeline/renderer.hpp"

namespace tessera::io {

// Writes dir/index.html from the frame and the PNGs write_frame put in dir.
std::filesystem::path write_viewer(const std::filesystem::path& dir, const FrameResult& frame);

}  // namespace tessera::io
