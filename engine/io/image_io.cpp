#include "io/image_io.hpp"

#include <algorithm>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace tessera::io {
namespace {

void write_with(const std::filesystem::path& path, const char* format, const OIIO::ImageSpec& spec, const void* data) {
    write_atomically(path, [&](const std::string& tmp) {
        // The format is named explicitly because the temporary name has no image extension.
        auto out = OIIO::ImageOutput::create(format);
        if (!out) throw InputError(path.string() + ": OpenImageIO has no '" + format + "' writer");
        if (!out->open(tmp, spec)) throw InputError(path.string() + ": cannot open for writing: " + out->geterror());
        if (!out->write_image(spec.format, data)) throw InputError(path.string() + ": write failed: " + out->geterror());
        if (!out->close()) throw InputError(path.string() + ": close failed: " + out->geterror());
    });
}

}  // namespace

void configure_image_library() {
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", 0);  // 0: OpenEXR reads and writes on the calling thread
}

void write_exr(const std::filesystem::path& path, int width, int height, int channels, const float* data,
               const std::vector<std::string>& channel_names) {
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
    spec.channelnames = channel_names;
    spec.alpha_channel = -1;
    for (int i = 0; i < channels; ++i)
        if (channel_names[static_cast<std::size_t>(i)] == "A") spec.alpha_channel = i;
    spec.attribute("compression", "zip");
    write_with(path, "openexr", spec, data);
}

void write_png(const std::filesystem::path& path, int width, int height, int channels, const std::uint8_t* data) {
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    write_with(path, "png", spec, data);
}

void write_exr(const std::filesystem::path& path, const ImageR32F& image, const std::string& channel) {
    write_exr(path, image.width(), image.height(), 1, image.data(), {channel});
}

void write_exr(const std::filesystem::path& path, const ImageRG32F& image) {
    write_exr(path, image.width(), image.height(), 2, &image.data()->x, {"R", "G"});
}

void write_exr(const std::filesystem::path& path, const ImageRGB32F& image) {
    write_exr(path, image.width(), image.height(), 3, &image.data()->x, {"R", "G", "B"});
}

void write_exr(const std::filesystem::path& path, const ImageRGBA32F& image) {
    write_exr(path, image.width(), image.height(), 4, &image.data()->x, {"R", "G", "B", "A"});
}

void write_png(const std::filesystem::path& path, const ImageRGBA8& image, bool with_alpha) {
    if (with_alpha) {
        write_png(path, image.width(), image.height(), 4, &image.data()->x);
        return;
    }
    std::vector<std::uint8_t> rgb;
    rgb.reserve(image.texels().size() * 3);
    for (const auto& t : image.texels()) rgb.insert(rgb.end(), {t.r, t.g, t.b});
    write_png(path, image.width(), image.height(), 3, rgb.data());
}

void write_exr(const std::filesystem::path& path, const FloatImage& image) {
    std::vector<std::string> names;
    for (int c = 0; c < image.channels; ++c) names.push_back(std::string(1, "RGBA"[std::min(c, 3)]));
    write_exr(path, image.width, image.height, image.channels, image.data.data(), names);
}

FloatImage read_float_image(const std::filesystem::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw InputError(path.string() + ": cannot read the image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    FloatImage img{spec.width, spec.height, spec.nchannels, {}};
    img.data.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.data.data()))
        throw InputError(path.string() + ": cannot read the image: " + in->geterror());
    return img;
}

}  // namespace tessera::io
