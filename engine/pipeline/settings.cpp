#include "pipeline/settings.hpp"

#include "simd/isa.hpp"

#include <algorithm>
#include <cmath>

#include <unistd.h>

#include "core/error.hpp"
#include "raster/fixed_point.hpp"

namespace tessera {

const char* ao_method_name(AoMethod method) {
    return method == AoMethod::Gtao ? "gtao" : (method == AoMethod::RayMarch ? "raymarch" : "kernel");
}

const std::vector<std::string>& all_output_names() {
    static const std::vector<std::string> names = {"depth", "position", "normal", "albedo", "emissive", "occlusion", "material", "ssao",
                                                   "ssao_blur", "lighting", "final"};
    return names;
}

std::uint64_t effective_memory_budget(const RenderSettings& s) {
    if (s.memory_budget != 0) return s.memory_budget;
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    const std::uint64_t physical = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                                                         : std::uint64_t{8} << 30;
    return std::min<std::uint64_t>(physical / 4 * 3, std::uint64_t{8} << 30);
}

void validate(const RenderSettings& s) {
    auto bad = [](const std::string& what) { throw InputError(what); };
    if (s.width < 1 || s.width > raster::kMaxViewport)
        bad("--width " + std::to_string(s.width) + ": must be in [1, " + std::to_string(raster::kMaxViewport) + "]");
    if (s.height < 1 || s.height > raster::kMaxViewport)
        bad("--height " + std::to_string(s.height) + ": must be in [1, " + std::to_string(raster::kMaxViewport) + "]");
    using namespace raster;
    const TileSize t = s.tile;
    if (t.width < kMinTileEdge || t.width > kMaxTileWidth || t.height < kMinTileEdge || t.height > kMaxTileHeight ||
        long{t.width} * t.height > kMaxTilePixels)
        bad("--tile " + std::to_string(t.width) + "x" + std::to_string(t.height) + ": width must be in [" + std::to_string(kMinTileEdge) +
            ", " + std::to_string(kMaxTileWidth) + "], height in [" + std::to_string(kMinTileEdge) + ", " +
            std::to_string(kMaxTileHeight) + "], at most " + std::to_string(kMaxTilePixels) + " pixels");
    if (s.lanes != "auto") {
        // Built with append: GCC 12 warns falsely on "literal" + std::string here (bug 105329).
        std::string message = "--lanes ";
        message.append(s.lanes).append(": this CPU runs auto");
        bool found = false;
        for (simd::Isa isa : simd::available_isas()) {
            found = found || simd::isa_name(isa) == s.lanes;
            message.append(", ").append(simd::isa_name(isa));
        }
        if (!found) bad(message);
    }
    if (s.threads > 256) bad("--threads " + std::to_string(s.threads) + ": must be in [0, 256]");
    if (s.ssao.samples < 1 || s.ssao.samples > 1024)
        bad("--ssao-samples " + std::to_string(s.ssao.samples) + ": must be in [1, 1024]");
    if (!(s.ssao.radius > 0.0f) || !std::isfinite(s.ssao.radius)) bad("--ssao-radius: must be a finite number > 0");
    if (!std::isfinite(s.ssao.bias)) bad("--ssao-bias: must be finite");
    if (!(s.ssao.center_offset >= 0.0f && s.ssao.center_offset < 0.5f))
        bad("--ssao-center-offset: must be in [0, 0.5)");
    if (s.anisotropy < 1 || s.anisotropy > 16) bad("--anisotropy " + std::to_string(s.anisotropy) + ": must be in [1, 16]");
    if (!(s.exposure > 0.0f) || !std::isfinite(s.exposure)) bad("--exposure: must be a finite number > 0");
    if (s.break_x >= 0) {
        if (s.break_x >= s.width || s.break_y < 0 || s.break_y >= s.height)
            bad("--break-pixel " + std::to_string(s.break_x) + "," + std::to_string(s.break_y) + ": outside the " +
                std::to_string(s.width) + "x" + std::to_string(s.height) + " image");
        static const std::vector<std::string> stages = {"", "gbuffer", "ssao", "blur", "lighting", "composite"};
        if (std::find(stages.begin(), stages.end(), s.break_stage) == stages.end())
            bad("--break-pixel: unknown stage '" + s.break_stage + "' (gbuffer, ssao, blur, lighting, composite)");
    }
    const auto& known = all_output_names();
    for (const auto& o : s.outputs) {
        if (std::find(known.begin(), known.end(), o) == known.end()) {
            std::string list;
            for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
            bad("--outputs: unknown output '" + o + "' (known: " + list + ")");
        }
        if (!s.ssao.enabled && (o == "ssao" || o == "ssao_blur"))
            bad("--outputs " + o + ": not produced with --no-ssao");
        if (s.blur == BlurMode::None && o == "ssao_blur") bad("--outputs ssao_blur: not produced with --blur none");
    }
}

}  // namespace tessera
