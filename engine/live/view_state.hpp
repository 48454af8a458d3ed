#pragma once
// What the live window shows and what its controls edit, shared by the event loop
// (live/window.cpp) and the panels (live/panels.cpp). One struct, no globals: a breakpoint in
// a panel sees everything the next frame will be rendered with.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "io/frame_pictures.hpp"
#include "live/camera_rig.hpp"
#include "live/lab_view.hpp"
#include "live/live_view.hpp"
#include "live/render_worker.hpp"

namespace tessera::live {

struct ViewState {
    LiveViewOptions options;             // options.render is what the controls edit
    int file_camera = -1;                // the file's camera looked through (-1: none, or moved)
    std::optional<CameraRig> rig;        // the viewer's own camera, once the user moves it
    std::string buffer = "final";        // the buffer on screen
    std::optional<glm::ivec2> picked;    // the clicked pixel
    bool zoom = false, help = false;
    bool changed = true;                 // something the frame depends on changed: render again
    bool trace_wanted = false;           // the next request also traces `picked`
    std::uint64_t serial = 0;

    std::shared_ptr<const LiveFrame> frame;      // the frame on screen
    std::vector<io::FramePicture> pictures;      // of `frame`
    // What is on screen: the picture of `buffer` (or of the lab image), made once per frame or
    // change, its name, and its stored values (for the zoomed grid).
    ImageRGBA8 shown;
    std::string shown_name;
    std::function<std::string(int, int)> shown_value;
    int shown_channels = 1;

    // Lab mode: the lab's graded images; when on_lab, lab_image is on screen instead of a
    // frame buffer, as yours, the reference or their difference.
    std::optional<LabView> lab;
    bool on_lab = false, lab_normalised = false;
    std::size_t lab_image = 0;
    LabShow lab_show = LabShow::Yours;
    std::optional<glm::ivec2> lab_picked;  // the clicked pixel of the lab image
    std::shared_ptr<const LiveFrame> traced;     // the last frame that carries a trace
    int camera_count = 0;                // the file's cameras
    int frames_rendered = 0;
    double fps = 0.0;                    // rendered frames per second, over the last second
    std::string status;                  // the last message: saved, refused, ...

    // Where each named control was drawn (window pixels: x, y, width, height), so a script
    // can click it; printed once with --echo.
    std::map<std::string, glm::vec4> controls;

    const io::FramePicture* picture(const std::string& name) const {
        for (const auto& p : pictures)
            if (p.name == name) return &p;
        return nullptr;
    }
};

// The panels (live/panels.cpp). Each edits `state` and sets state.changed when the frame
// must be rendered again.
// The side panel at x (width wide); the pixel's panel below the image when image_bottom
// leaves room for it.
void draw_panels(ViewState& state, float x, float width, float height, float image_bottom);
void draw_pixel_overlay(ViewState& state, glm::vec2 image_origin, float scale);
void draw_help(ViewState& state);

}  // namespace tessera::live
