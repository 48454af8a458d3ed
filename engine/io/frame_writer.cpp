#include "io/frame_writer.hpp"

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/frame_pictures.hpp"
#include "io/image_io.hpp"

namespace tessera::io {

std::string frame_report_json(const FrameReport& r) {
    nlohmann::ordered_json j;
    j["scene"] = r.scene;
    j["camera"] = r.camera;
    j["width"] = r.width;
    j["height"] = r.height;
    j["threads"] = r.threads;
    j["tile"] = {{"width", r.tile.width}, {"height", r.tile.height}};
    j["depth"] = r.depth_mode;
    j["passes"] = nlohmann::ordered_json::array();
    for (const auto& p : r.passes) j["passes"].push_back({{"name", p.name}, {"ms", p.ms}});
    j["skipped_passes"] = nlohmann::ordered_json::array();
    for (const auto& s : r.skipped) j["skipped_passes"].push_back({{"pass", s.name}, {"reason", s.reason}});
    j["left_out"] = nlohmann::ordered_json::array();
    for (const auto& l : r.left_out) j["left_out"].push_back({{"what", l.what}, {"reason", l.reason}});
    j["buffers"] = nlohmann::ordered_json::array();
    std::uint64_t total = 0;
    for (const auto& b : r.buffers) {
        j["buffers"].push_back({{"name", b.name}, {"format", b.format}, {"bytes", b.bytes}});
        total += b.bytes;
    }
    j["buffer_bytes_total"] = total;
    j["memory_estimate_bytes"] = r.memory_estimate;
    // Every reservation of the frame's memory ledger, in order (a pass's are released at its end).
    j["memory_reservations"] = nlohmann::ordered_json::array();
    for (const auto& [what, bytes] : r.memory_parts) j["memory_reservations"].push_back({{"what", what}, {"bytes", bytes}});
    j["varyings"] = r.varyings;
    j["shader_paths"] = nlohmann::ordered_json::object();
    for (const auto& [stage, path] : r.shader_paths) j["shader_paths"][stage] = path;
    j["triangles"] = {{"submitted", r.triangles.submitted},
                      {"culled", r.triangles.culled},
                      {"clipped", r.triangles.clipped},
                      {"binned", r.triangles.binned},
                      {"nonfinite_dropped", r.triangles.nonfinite}};
    return j.dump(2) + "\n";
}

std::vector<std::filesystem::path> write_frame(const std::filesystem::path& dir, const FrameResult& frame) {
    prepare_output_directory(dir);
    std::vector<std::filesystem::path> written;
    for (const FramePicture& p : frame_pictures(frame)) {
        if (p.write_data) {
            const auto exr = dir / (p.name + ".exr");
            p.write_data(exr);
            written.push_back(exr);
        }
        const auto png = dir / (p.name + ".png");
        write_png(png, p.picture());
        written.push_back(png);
    }
    write_text_atomically(dir / "frame.json", frame_report_json(frame.report));
    written.push_back(dir / "frame.json");
    return written;
}

}  // namespace tessera::io
