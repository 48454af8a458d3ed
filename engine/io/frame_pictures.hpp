#pragma once
// Every buffer a frame produced, in pipeline order, with how it is looked at: its 8-bit
// picture (what `tessera render` writes as NAME.png and what `tessera view` shows), whether it
// also has a float file (NAME.exr), and its value at a pixel as text. The one list that the
// frame writer and the live viewer iterate, so the two cannot show a buffer differently.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/renderer.hpp"

namespace tessera::io {

struct FramePicture {
    std::string name;                                 // the file stem: "albedo", "ssao_blur", "final", ...
    // A float buffer's data file (NAME.exr, through image_io); empty for 8-bit buffers.
    std::function<void(const std::filesystem::path&)> write_data;
    std::function<ImageRGBA8()> picture;              // the PNG's pixels
    std::function<std::string(int x, int y)> value;   // the stored value at (x, y), e.g. "0.532" or "(0.1, 0.2, 0.3)"
    int channels = 1;                                 // of the stored value
    int width = 0, height = 0;
    // The stored values whole, `channels` per pixel, rows top first: floats or (8-bit buffers)
    // bytes. The stage viewer's page embeds them (io/viewer.cpp).
    const float* floats = nullptr;
    const std::uint8_t* bytes = nullptr;
    bool full_precision = false;  // digits beyond a half float's matter: depth, the values the depth test compared
};

// The buffers `frame` holds, in pipeline order, which is the order the frame writer writes
// them and the viewers list them. Each entry refers into `frame`, which must outlive it.
std::vector<FramePicture> frame_pictures(const FrameResult& frame);

}  // namespace tessera::io
