#include "pipeline/frame_checks.hpp"

#include <cmath>
#include <sstream>
#include <vector>

namespace tessera {
namespace {

// The stage whose shader wrote each buffer, for --break-pixel.
const char* stage_of(const std::string& buffer) {
    if (buffer == "ssao") return "ssao";
    if (buffer == "ssao_blur") return "blur";
    if (buffer == "lighting") return "lighting";
    return "gbuffer";
}

// The first bad texel in row-major order: bands of rows are scanned in parallel (on `pool`,
// if any) and the earliest band with a hit wins, so the answer does not depend on threads.
template <class T, class Bad>
bool first_bad(const std::optional<Image<T>>& img, const Bad& bad, ThreadPool* pool, int& x, int& y, std::string& problem) {
    if (!img) return false;
    constexpr int kBand = 32;
    struct Hit {
        int x = -1, y = -1;
        std::string problem;
    };
    const int bands = (img->height() + kBand - 1) / kBand;
    std::vector<Hit> hits(static_cast<std::size_t>(bands));
    auto scan = [&](std::size_t band) {
        Hit& h = hits[band];
        const int y1 = std::min(img->height(), static_cast<int>(band + 1) * kBand);
        for (int yy = static_cast<int>(band) * kBand; yy < y1; ++yy)
            for (int xx = 0; xx < img->width(); ++xx)
                if (bad(img->at(xx, yy), h.problem)) {
                    h.x = xx, h.y = yy;
                    return;
                }
    };
    if (pool) {
        pool->parallel_for(hits.size(), scan);
    } else {
        for (std::size_t band = 0; band < hits.size(); ++band) scan(band);
    }
    for (const Hit& h : hits)
        if (h.x >= 0) {
            x = h.x, y = h.y, problem = h.problem;
            return true;
        }
    return false;
}

bool nonfinite(float v) { return !std::isfinite(v); }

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

std::optional<FrameCheckFailure> check_frame(const FrameBuffers& b, const Scene& scene, const RenderSettings& settings,
                                             ThreadPool* pool) {
    FrameCheckFailure f;
    bool failed = false;
    auto check = [&](const char* name, auto& img, auto bad) {
        if (failed) return;
        if (first_bad(img, bad, pool, f.x, f.y, f.problem)) failed = true, f.buffer = name;
    };
    check("position", b.position, [](const glm::vec4& p, std::string& why) {
        return (nonfinite(p.x) || nonfinite(p.y) || nonfinite(p.z)) && (why = "is not finite", true);
    });
    check("normal", b.normal, [](const glm::vec3& n, std::string& why) {
        if (nonfinite(n.x) || nonfinite(n.y) || nonfinite(n.z)) return why = "is not finite", true;
        const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        return std::fabs(len - 1.0f) > 1e-3f && len != 0.0f && (why = "is not unit length (" + std::to_string(len) + ")", true);
    });
    for (const char* name : {"ssao", "ssao_blur"}) {
        const auto& img = std::string(name) == "ssao" ? b.ssao : b.ssao_blur;
        check(name, img, [](float v, std::string& why) {
            return !(v >= 0.0f && v <= 1.0f) && (why = "is " + std::to_string(v) + ", outside [0, 1]", true);
        });
    }
    check("lighting", b.lighting, [](const glm::vec3& c, std::string& why) {
        return (nonfinite(c.x) || nonfinite(c.y) || nonfinite(c.z)) && (why = "is not finite", true);
    });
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

}  // namespace tessera
