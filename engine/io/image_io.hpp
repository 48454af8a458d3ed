#pragma once
// Image files through OpenImageIO: EXR for float buffers, PNG for 8-bit ones, written
// atomically, rows top first.
#include <filesystem>
#include <string>
#include <vector>

#include "core/float_image.hpp"
#include "core/image.hpp"

namespace tessera::io {

// OpenImageIO and OpenEXR run their own thread pools; Tessera's images are small next to
// its own work, and one thread keeps file I/O deterministic and out of ThreadSanitizer's way
// (those libraries are not instrumented). Called once before any image I/O.
void configure_image_library();

// `channels` floats per pixel, row-major, top row first.
void write_exr(const std::filesystem::path& path, int width, int height, int channels, const float* data,
               const std::vector<std::string>& channel_names);
void write_png(const std::filesystem::path& path, int width, int height, int channels, const std::uint8_t* data);

void write_exr(const std::filesystem::path& path, const ImageR32F& image, const std::string& channel = "Y");
void write_exr(const std::filesystem::path& path, const ImageRG32F& image);
void write_exr(const std::filesystem::path& path, const ImageRGB32F& image);
void write_exr(const std::filesystem::path& path, const ImageRGBA32F& image);
void write_png(const std::filesystem::path& path, const ImageRGBA8& image, bool with_alpha = false);
// Channels named R, G, B, A (a fifth and later channel: A again, as OpenEXR allows no gaps).
void write_exr(const std::filesystem::path& path, const FloatImage& image);

// Any image OpenImageIO reads, as floats with all its channels; throws InputError naming the
// file when it cannot be read.
FloatImage read_float_image(const std::filesystem::path& path);

}  // namespace tessera::io
