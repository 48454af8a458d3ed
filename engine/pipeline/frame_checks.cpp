#include "pipeline/frame_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "pipeline/frame_check_rules.hpp"

namespace tessera {
namespace {

// The stage whose shader wrote each buffer, for --break-pixel.
const char* stage_of(const std::string& buffer) {
    if (buffer == "ssao") return "ssao";
    if (buffer == "ssao_blur") return "blur";
    if (buffer == "lighting") return "lighting";
    return "gbuffer";
}

constexpr std::uint64_t kNone = ~std::uint64_t{0};

using check::Finite, check::UnitInterval, check::UnitNormal, check::texel_bad;

// The least row << 32 | column of a bad texel in the block, or kNone.
template <class Rule, class T>
std::uint64_t first_bad(const Image<T>& img, const shaders::Block& block) {
    constexpr int C = static_cast<int>(sizeof(T) / sizeof(float));
    const int x0 = std::max(0, block.i_begin), x1 = std::min(img.width(), block.i_end);
    for (int y = std::max(0, block.j_begin); y < std::min(img.height(), block.j_end); ++y) {
        const float* row = reinterpret_cast<const float*>(&img.at(0, y));
        if (x1 <= x0 || !check::any_bad_row(Rule::kId, C, row + C * x0, x1 - x0)) continue;
        for (int x = x0; x < x1; ++x)
            if (texel_bad<Rule, C>(row + C * x)) return static_cast<std::uint64_t>(y) << 32 | static_cast<std::uint32_t>(x);
    }
    return kNone;
}

// Calls fn(rule, image, name) for the buffer, if the frame has it: the one list of what is
// checked, by which rule, under which name.
template <class Fn>
void with_buffer(const FrameBuffers& b, CheckedBuffer which, const Fn& fn) {
    switch (which) {
    case CheckedBuffer::Position: if (b.position) fn(Finite{}, *b.position, "position"); break;
    case CheckedBuffer::Normal: if (b.normal) fn(UnitNormal{}, *b.normal, "normal"); break;
    case CheckedBuffer::Ssao: if (b.ssao) fn(UnitInterval{}, *b.ssao, "ssao"); break;
    case CheckedBuffer::SsaoBlur: if (b.ssao_blur) fn(UnitInterval{}, *b.ssao_blur, "ssao_blur"); break;
    case CheckedBuffer::Lighting: if (b.lighting) fn(Finite{}, *b.lighting, "lighting"); break;
    }
}

}  // namespace

std::string settings_as_options(const RenderSettings& s) {
    const RenderSettings d;
    std::ostringstream o;
    o << " --width " << s.width << " --height " << s.height;
    if (s.camera >= 0) o << " --camera " << s.camera;
    if (s.ssao.method != d.ssao.method) o << " --ssao-method " << ao_method_name(s.ssao.method);
    if (!s.ssao.enabled) o << " --no-ssao";
    if (s.ssao.samples != d.ssao.samples) o << " --ssao-samples " << s.ssao.samples;
    if (s.ssao.radius != d.ssao.radius) o << " --ssao-radius " << s.ssao.radius;
    if (s.ssao.bias != d.ssao.bias) o << " --ssao-bias " << s.ssao.bias;
    if (s.ssao.kernel == shaders::KernelShape::Unbiased) o << " --ssao-kernel unbiased";
    if (s.ssao.kernel == shaders::KernelShape::Sphere) o << " --ssao-kernel sphere";
    if (!s.ssao.noise) o << " --ssao-noise none";
    if (s.ssao.half_resolution) o << " --ssao-resolution half";
    if (s.ssao.center_offset != d.ssao.center_offset) o << " --ssao-center-offset " << s.ssao.center_offset;
    if (s.ssao.thickness != d.ssao.thickness) o << " --ssao-thickness " << s.ssao.thickness;
    if (s.ssao.seed != d.ssao.seed) o << " --seed " << s.ssao.seed;
    if (s.blur == BlurMode::None) o << " --blur none";
    if (s.blur == BlurMode::Bilateral) o << " --blur bilateral";
    if (s.depth == DepthMode::Reversed) o << " --depth reversed";
    if (!s.camera_relative) o << " --no-camera-relative";
    if (!s.cull_back_faces) o << " --no-cull";
    if (s.exposure != d.exposure) o << " --exposure " << s.exposure;
    if (s.ambient != d.ambient) o << " --ambient " << s.ambient;
    if (s.ao_apply == shaders::AoApply::All) o << " --ao-apply all";
    return o.str();
}

FrameCheck::FrameCheck() {
    for (auto& f : first_) f.store(kNone, std::memory_order_relaxed);
}

void FrameCheck::scan(const FrameBuffers& b, CheckedBuffer which, const shaders::Block& block) {
    with_buffer(b, which, [&]<class Rule, class T>(Rule, const Image<T>& img, const char*) {
        const std::uint64_t found = first_bad<Rule>(img, block);
        std::atomic<std::uint64_t>& first = first_[static_cast<std::size_t>(which)];
        std::uint64_t seen = first.load(std::memory_order_relaxed);
        while (found < seen && !first.compare_exchange_weak(seen, found, std::memory_order_relaxed)) {
        }
    });
}

std::optional<FrameCheckFailure> FrameCheck::finish(const FrameBuffers& b, const Scene& scene, const RenderSettings& settings,
                                                    ThreadPool* pool) {
    FrameCheckFailure f;
    bool failed = false;
    for (int i = 0; i < kCheckedBuffers && !failed; ++i) {
        const auto which = static_cast<CheckedBuffer>(i);
        if (!scanned(which)) {
            constexpr int kBand = 32;
            const int bands = (settings.height + kBand - 1) / kBand;
            auto band = [&](std::size_t k) {
                const int y0 = static_cast<int>(k) * kBand;
                scan(b, which, shaders::Block{0, settings.width, y0, std::min(settings.height, y0 + kBand), 1});
            };
            if (pool) pool->parallel_for(static_cast<std::size_t>(bands), band);
            else for (std::size_t k = 0; k < static_cast<std::size_t>(bands); ++k) band(k);
            mark_scanned(which);
        }
        const std::uint64_t first = first_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
        if (first == kNone) continue;
        failed = true;
        f.x = static_cast<int>(first & 0xffffffffu), f.y = static_cast<int>(first >> 32);
        with_buffer(b, which, [&]<class Rule, class T>(Rule, const Image<T>& img, const char* name) {
            f.buffer = name;
            f.problem = Rule::why(reinterpret_cast<const float*>(&img.at(f.x, f.y)));
        });
    }
    if (!failed) return std::nullopt;
    const std::string options = settings_as_options(settings);
    std::ostringstream m;
    m << "internal check failed: " << f.buffer << " at pixel (" << f.x << ", " << f.y << ") " << f.problem << ".\n"
      << "  explain this one pixel:  tessera trace " << scene.source << options << " --pixel " << f.x << "," << f.y << "\n"
      << "  stop in its shader:      gdb -x scripts/gdb/tessera.gdb --args build/debug/engine/tessera render " << scene.source << options
      << " --threads 0 --break-pixel " << f.x << "," << f.y << ":" << stage_of(f.buffer);
    f.message = m.str();
    return f;
}

std::optional<FrameCheckFailure> check_frame(const FrameBuffers& b, const Scene& scene, const RenderSettings& settings,
                                             ThreadPool* pool) {
    return FrameCheck().finish(b, scene, settings, pool);
}

}  // namespace tessera
