// The live window's panels: the buffer on screen, the frame's passes as bars, every render
// option as a control (cli::choice_options and cli::number_options, the command line's own
// list, iterated), the camera, the picked pixel with its trace, the zoomed grid and the keys.
#include <algorithm>
#include <cstdio>
#include <thread>

#include <imgui.h>

#include "live/view_state.hpp"

namespace tessera::live {
namespace {

// The control just drawn: its frame (the part that takes clicks, without the label).
void remember(ViewState& st, const std::string& name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const float frame = std::min(ImGui::CalcItemWidth(), b.x - a.x);
    st.controls[name] = {a.x, a.y, frame, b.y - a.y};
}

void frame_section(ViewState& st) {
    const LiveFrame& f = *st.frame;
    ImGui::Text("%s", f.frame.report.scene.c_str());
    ImGui::Text("%dx%d, camera '%s'", f.settings.width, f.settings.height, f.frame.report.camera.c_str());
    ImGui::Text("frame %.2f ms, %.1f frames/s, %d rendered", f.render_ms, st.fps, st.frames_rendered);
    if (ImGui::BeginCombo("Buffer", st.buffer.c_str())) {
        for (std::size_t i = 0; i < st.pictures.size(); ++i) {
            const std::string label = std::to_string(i + 1) + "  " + st.pictures[i].name;
            if (ImGui::Selectable(label.c_str(), st.pictures[i].name == st.buffer && !st.on_lab)) st.buffer = st.pictures[i].name, st.on_lab = false;
        }
        ImGui::EndCombo();
    }
    remember(st, "buffer");
    double total = 0.0;
    for (const auto& p : f.frame.report.passes) total += p.ms;
    for (const auto& p : f.frame.report.passes) {
        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "%s %.2f ms", p.name.c_str(), p.ms);
        ImGui::ProgressBar(total > 0.0 ? static_cast<float>(p.ms / total) : 0.0f, ImVec2(-1.0f, 0.0f), overlay);
    }
    for (const auto& sk : f.frame.report.skipped) ImGui::TextDisabled("%s: skipped (%s)", sk.name.c_str(), sk.reason.c_str());
}

void options_section(ViewState& st) {
    cli::RenderOptions& o = st.options.render;
    bool ssao = !o.no_ssao;
    if (ImGui::Checkbox("SSAO", &ssao)) o.no_ssao = !ssao, st.changed = true;
    remember(st, "--no-ssao");
    for (const cli::ChoiceOption& c : cli::choice_options()) {
        std::string& value = o.*c.value;
        if (ImGui::BeginCombo(c.label, value.c_str())) {
            for (const auto& choice : c.choices)
                if (ImGui::Selectable(choice.c_str(), choice == value)) value = choice, st.changed = true;
            ImGui::EndCombo();
        }
        remember(st, c.flag);
    }
    for (const cli::NumberOption& n : cli::number_options()) {
        const ImGuiSliderFlags flags = n.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
        const bool moved = n.real ? ImGui::SliderFloat(n.label, &n.real(o.settings), n.lo, n.hi, "%.4g", flags)
                                  : ImGui::SliderInt(n.label, &n.integer(o.settings), static_cast<int>(n.lo), static_cast<int>(n.hi), "%d", flags);
        if (moved) st.changed = true;
        remember(st, n.flag);
    }
    int threads = static_cast<int>(o.settings.threads);
    const int most = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (ImGui::SliderInt("Threads", &threads, 0, most)) o.settings.threads = static_cast<unsigned>(threads), st.changed = true;
    remember(st, "--threads");
    ImGui::Checkbox("Render continuously", &st.options.continuous);
    remember(st, "continuous");
}

void camera_section(ViewState& st, int cameras) {
    ImGui::Text("%s", st.rig ? "viewer camera (moved)" : st.file_camera >= 0 ? "the file's camera" : "the default camera");
    for (int i = 0; i < cameras; ++i) {
        const std::string label = "camera " + std::to_string(i);
        if (ImGui::RadioButton(label.c_str(), !st.rig && st.file_camera == i)) st.file_camera = i, st.rig.reset(), st.changed = true;
    }
    if (ImGui::Button("Reset (Home)")) st.rig.reset(), st.changed = true;
    ImGui::TextDisabled("drag: orbit, wheel: dolly, right drag + WASD/QE: fly");
}

void trace_section(const debug::PixelTrace& t) {
    ImGui::Text("trace of %d,%d: %zu fragment(s)", t.x, t.y, t.fragments.size());
    for (const auto& fr : t.fragments)
        ImGui::BulletText("%s #%u tri %u, depth %.6g: %s", fr.mesh.c_str(), fr.instance, fr.triangle, static_cast<double>(fr.depth),
                          fr.outcome.c_str());
    if (t.ssao) {
        const auto occluded = std::count_if(t.samples.begin(), t.samples.end(), [](const auto& s) { return s.occluded; });
        ImGui::Text("SSAO (%s): %td of %zu samples occluded, AO %.4f", t.ssao_method.c_str(), occluded, t.samples.size(),
                    static_cast<double>(t.ao_shader));
    }
    if (!t.blur.empty()) ImGui::Text("blur %s: %zu taps, AO %.4f", t.blur.c_str(), t.taps.size(), static_cast<double>(t.ao_blurred));
    for (const auto& l : t.lights)
        ImGui::BulletText("%s: N.L %.3f, contribution (%.3f, %.3f, %.3f)", l.name.c_str(), static_cast<double>(l.n_dot_l),
                          static_cast<double>(l.contribution.x), static_cast<double>(l.contribution.y), static_cast<double>(l.contribution.z));
    for (const auto& m : t.mismatches) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "mismatch: %s", m.c_str());
}

// Lab mode: the lab's graded images, which of yours / the reference / the difference is on
// screen, and the grader's figure for it.
void lab_section(ViewState& st) {
    LabView& lab = *st.lab;
    ImGui::Text("%s, graded in %s", lab.lab.c_str(), lab.grade_dir.c_str());
    if (!lab.stale.empty()) ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.2f, 1.0f), "%s", lab.stale.c_str());
    const LabImage& img = lab.images[st.lab_image];
    if (ImGui::BeginCombo("Image (Tab)", img.name.c_str())) {
        for (std::size_t i = 0; i < lab.images.size(); ++i)
            if (ImGui::Selectable(lab.images[i].name.c_str(), i == st.lab_image && st.on_lab))
                st.lab_image = i, st.on_lab = true, st.lab_picked.reset();
        ImGui::EndCombo();
    }
    remember(st, "lab-image");
    int show = st.on_lab ? static_cast<int>(st.lab_show) : -1;
    bool moved = ImGui::RadioButton("yours (R)", &show, static_cast<int>(LabShow::Yours));
    ImGui::SameLine();
    moved |= ImGui::RadioButton("reference (R)", &show, static_cast<int>(LabShow::Reference));
    ImGui::SameLine();
    moved |= ImGui::RadioButton("difference (D)", &show, static_cast<int>(LabShow::Difference));
    if (moved) st.on_lab = true, st.lab_show = static_cast<LabShow>(show);
    if (st.on_lab && st.lab_show == LabShow::Difference) ImGui::Checkbox("normalised (Shift+D)", &st.lab_normalised);
    ImGui::TextWrapped("check %s (%d points): %s", img.check.c_str(), img.points, img.what.c_str());
    ImGui::TextColored(img.passes() ? ImVec4(0.4f, 1.0f, 0.5f, 1.0f) : ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", img.passes() ? "PASS" : "FAIL");
    ImGui::SameLine();
    ImGui::TextWrapped("%zu of %zu pixels (%.1f %%) differ by more than %g; allowed %g %%; worst %.3g at %d,%d", img.difference.over,
                       img.difference.pixels(), 100.0 * img.difference.fraction(), static_cast<double>(img.tolerance),
                       100.0 * static_cast<double>(img.max_fraction), static_cast<double>(img.difference.worst), img.difference.worst_x,
                       img.difference.worst_y);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (st.lab_show != LabShow::Difference)
        ImGui::TextWrapped("shown: %g (black) to %g (white); magenta: NaN", static_cast<double>(img.lo), static_cast<double>(img.hi));
    else if (st.lab_normalised) ImGui::TextWrapped("shown: 0 (black) to the worst difference (white)");
    else ImGui::TextWrapped("shown: dark red within the tolerance; beyond it yellow, to red at 4x the tolerance");
    ImGui::PopStyleColor();
}

void lab_pixel_section(ViewState& st) {
    if (!st.lab_picked) {
        ImGui::TextDisabled("click the image to compare a pixel (Z: zoomed grid)");
        return;
    }
    const LabImage& img = st.lab->images[st.lab_image];
    const glm::ivec2 p = *st.lab_picked;
    ImGui::Text("%s, pixel %d,%d", img.name.c_str(), p.x, p.y);
    for (LabShow show : {LabShow::Yours, LabShow::Reference, LabShow::Difference})
        ImGui::BulletText("%s %s", lab_show_name(show), img.value(show, p.x, p.y).c_str());
}

void pixel_section(ViewState& st) {
    if (st.on_lab) {
        lab_pixel_section(st);
        return;
    }
    if (!st.picked) {
        ImGui::TextDisabled("click the image to inspect a pixel (Z: zoomed grid)");
        return;
    }
    const glm::ivec2 p = *st.picked;
    ImGui::Text("pixel %d,%d", p.x, p.y);
    for (const auto& pic : st.pictures) ImGui::BulletText("%s %s", pic.name.c_str(), pic.value(p.x, p.y).c_str());
    if (st.traced && st.traced->trace && st.traced->trace->x == p.x && st.traced->trace->y == p.y) trace_section(*st.traced->trace);
    else ImGui::TextDisabled("tracing...");
}

}  // namespace

void draw_panels(ViewState& st, float x, float width, float height, float image_bottom) {
    // The pixel's values and trace go below the image where there is room for them, so the
    // trace and the image are seen together; else into the side panel.
    constexpr float kTraceRoom = 180.0f;
    const bool trace_below = height - image_bottom >= kTraceRoom;
    ImGui::SetNextWindowPos(ImVec2(x, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin("Tessera", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::PushItemWidth(width * 0.55f);
    if (st.lab && ImGui::CollapsingHeader("Lab", ImGuiTreeNodeFlags_DefaultOpen)) lab_section(st);
    if (st.frame && st.frame->error.empty()) frame_section(st);
    if (ImGui::CollapsingHeader("Render options", ImGuiTreeNodeFlags_DefaultOpen)) options_section(st);
    if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) camera_section(st, st.camera_count);
    const bool pixels = st.on_lab || (st.frame && st.frame->error.empty());
    if (!trace_below && ImGui::CollapsingHeader("Pixel", ImGuiTreeNodeFlags_DefaultOpen) && pixels) pixel_section(st);
    // Last, so that a message never moves the controls above it.
    if (!st.status.empty()) ImGui::TextWrapped("%s", st.status.c_str());
    ImGui::TextDisabled("F1: keys");
    ImGui::PopItemWidth();
    ImGui::End();
    if (!trace_below || !pixels) return;
    ImGui::SetNextWindowPos(ImVec2(0.0f, image_bottom));
    ImGui::SetNextWindowSize(ImVec2(x, height - image_bottom));
    ImGui::Begin("Pixel", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    pixel_section(st);
    ImGui::End();
}

void draw_pixel_overlay(ViewState& st, glm::vec2 origin, float scale) {
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    auto at = [&](float px, float py) { return ImVec2(origin.x + px * scale, origin.y + py * scale); };
    const std::optional<glm::ivec2>& picked = st.on_lab ? st.lab_picked : st.picked;
    if (picked) {
        const glm::ivec2 p = *picked;
        dl->AddRect(at(p.x - 1.0f, p.y - 1.0f), at(p.x + 2.0f, p.y + 2.0f), IM_COL32(255, 255, 0, 255));
        if (!st.on_lab && st.traced && st.traced->trace && st.traced->trace->x == p.x && st.traced->trace->y == p.y) {
            const debug::PixelTrace& t = *st.traced->trace;
            for (const auto& tap : t.taps) dl->AddRect(at(tap.x + 0.0f, tap.y + 0.0f), at(tap.x + 1.0f, tap.y + 1.0f), IM_COL32(80, 160, 255, 200));
            for (const auto& s : t.samples)
                if (s.pixel_x >= 0)
                    dl->AddCircleFilled(at(s.pixel_x + 0.5f, s.pixel_y + 0.5f), 2.5f, s.occluded ? IM_COL32(255, 60, 60, 255) : IM_COL32(60, 255, 90, 255));
        }
    }
    if (!st.zoom || !st.shown_value || ImGui::GetIO().WantCaptureMouse) return;
    const ImVec2 m = ImGui::GetIO().MousePos;
    const int cx = static_cast<int>((m.x - origin.x) / scale), cy = static_cast<int>((m.y - origin.y) / scale);
    const ImageRGBA8& img = st.shown;
    const int w = img.width(), h = img.height();
    if (cx < 0 || cy < 0 || cx >= w || cy >= h) return;
    // The zoomed grid: 7x7 pixels around the mouse, each with the picture's colour and, for a
    // one-channel image, its stored value.
    constexpr int kHalf = 3;
    constexpr float kCell = 46.0f;
    const bool scalar = st.shown_channels == 1;
    const ImVec2 o(m.x + 20.0f, m.y + 20.0f);
    dl->AddRectFilled(ImVec2(o.x - 4, o.y - 4), ImVec2(o.x + kCell * 7 + 4, o.y + kCell * 7 + 22), IM_COL32(20, 20, 20, 240));
    for (int dy = -kHalf; dy <= kHalf; ++dy)
        for (int dx = -kHalf; dx <= kHalf; ++dx) {
            const int x = std::clamp(cx + dx, 0, w - 1), y = std::clamp(cy + dy, 0, h - 1);
            const glm::u8vec4 c = img.at(x, y);
            const ImVec2 a(o.x + (dx + kHalf) * kCell, o.y + (dy + kHalf) * kCell), b(a.x + kCell - 1, a.y + kCell - 1);
            dl->AddRectFilled(a, b, IM_COL32(c.r, c.g, c.b, 255));
            if (scalar) {
                const std::string v = st.shown_value(x, y).substr(0, 6);
                const ImU32 ink = c.r + c.g + c.b > 384 ? IM_COL32(0, 0, 0, 255) : IM_COL32(255, 255, 255, 255);
                dl->AddText(ImVec2(a.x + 3, a.y + 16), ink, v.c_str());
            }
            if (dx == 0 && dy == 0) dl->AddRect(a, b, IM_COL32(255, 255, 0, 255));
        }
    const std::string centre = std::to_string(cx) + "," + std::to_string(cy) + " " + st.shown_name + " " + st.shown_value(cx, cy);
    dl->AddText(ImVec2(o.x, o.y + kCell * 7 + 4), IM_COL32(255, 255, 255, 255), centre.c_str());
}

void draw_help(ViewState& st) {
    if (!st.help) return;
    ImGui::SetNextWindowPos(ImVec2(40, 40), ImGuiCond_Always);
    ImGui::Begin("Keys (F1)", &st.help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    static const char* const keys[][2] = {
        {"1-9", "show a buffer (final, lighting, albedo, normal, position, depth, AO, ...)"},
        {"click", "inspect a pixel: its values and its trace (SSAO samples: red occluded, green open; blue: blur taps)"},
        {"Z", "zoomed pixel grid with values under the mouse"},
        {"R (--lab)", "the lab's image: yours <-> the reference"},
        {"D / Shift+D (--lab)", "their difference, as graded / normalised to the worst pixel"},
        {"Tab (--lab)", "the lab's next graded image"},
        {"left drag / wheel", "orbit / dolly"},
        {"right drag + W A S D Q E", "fly"},
        {"C", "next camera of the file"},
        {"Home", "back to the file's camera"},
        {"S", "save the buffers as tessera render writes them (and screenshot.png, window.png)"},
        {"F1 / Esc", "this list / close it, else let go of the picked pixel"},
        {"Ctrl+Q", "quit (as closing the window does)"},
    };
    for (const auto& k : keys) ImGui::Text("%-26s %s", k[0], k[1]);
    ImGui::End();
}

}  // namespace tessera::live
