// The live window: SDL2 for the window and input, OpenGL 3 to put the image on screen, Dear
// ImGui for the panels. The event loop never waits for a render (live/render_worker.hpp): it
// draws the newest finished frame, and submits a request whenever a control, the camera or the
// picked pixel changes. The image is drawn at one window pixel per image pixel, with nearest
// filtering, so the screen shows the buffer's PNG exactly (tests/live/check_live_view.sh
// compares a screenshot with `tessera render`'s file).
#include <SDL.h>
#include <SDL_opengl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include "core/error.hpp"
#include "io/frame_writer.hpp"
#include "io/image_io.hpp"
#include "live/view_state.hpp"
#include "scene/scene_source.hpp"

namespace tessera::live {
namespace {

constexpr int kPanelWidth = 380;
constexpr int kMinHeight = 760;
constexpr int kTraceHeight = 320;  // room below the image for the picked pixel's trace
constexpr int kLabRoomWidth = 768, kLabRoomHeight = 576;  // the image's room at least, in lab mode

// The one GL object the viewer owns: the texture of the buffer on screen.
class ImageTexture {
public:
    ImageTexture() {
        glGenTextures(1, &id_);
        glBindTexture(GL_TEXTURE_2D, id_);
        // Nearest: at one window pixel per image pixel the screen is the buffer, bit for bit;
        // zoomed out, a pixel's value is never blended with its neighbour's.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    ~ImageTexture() { glDeleteTextures(1, &id_); }
    // Opaque, as the PNG is written (write_png drops alpha): albedo's uncovered pixels have
    // alpha 0, and would otherwise show the window's background through them.
    void upload(ImageRGBA8 img) {  // a copy: the caller's picture keeps its alpha
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) img.at(x, y).a = 255;
        glBindTexture(GL_TEXTURE_2D, id_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width(), img.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE, &img.at(0, 0));
    }
    ImTextureID id() const { return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(id_)); }

private:
    GLuint id_ = 0;
};

// The window's pixels inside `rect` (x, y from the top left), read back from the frame just
// drawn: what the user sees.
ImageRGBA8 read_window(int x, int y, int w, int h, int window_height) {
    ImageRGBA8 img(w, h);
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(x, window_height - y - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    for (int r = 0; r < h; ++r)  // GL's row 0 is the bottom one
        for (int c = 0; c < w; ++c) {
            const std::uint8_t* p = &rows[(static_cast<std::size_t>(h - 1 - r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)) * 4];
            img.at(c, r) = {p[0], p[1], p[2], p[3]};
        }
    return img;
}

LiveRequest make_request(ViewState& st, const std::vector<Camera>& file_cameras) {
    LiveRequest r;
    r.serial = ++st.serial;
    r.settings = cli::resolve_render_settings(st.options.render);
    if (st.rig) r.free_camera = st.rig->camera();
    else r.settings.camera = file_cameras.empty() ? -1 : st.file_camera;
    if (st.trace_wanted && st.picked) r.trace = st.picked;
    st.trace_wanted = false;
    return r;
}

void echo_frame(const ViewState& st) {
    const LiveFrame& f = *st.frame;
    {
        const RenderSettings& s = f.settings;
        std::printf("frame %d: %dx%d samples %d radius %g blur %s threads %u camera '%s' %.2f ms\n", st.frames_rendered, s.width,
                    s.height, s.ssao.samples, static_cast<double>(s.ssao.radius), st.options.render.blur.c_str(), s.threads,
                    f.frame.report.camera.c_str(), f.render_ms);
    }
    std::fflush(stdout);
}

void echo_pick(const ViewState& st) {
    if (!st.picked || !st.frame) return;
    std::printf("pixel %d,%d:", st.picked->x, st.picked->y);
    for (const auto& p : st.pictures) std::printf(" %s=%s", p.name.c_str(), p.value(st.picked->x, st.picked->y).c_str());
    std::printf("\n");
    std::fflush(stdout);
}

void echo_lab(const ViewState& st) {
    const LabImage& img = st.lab->images[st.lab_image];
    std::printf("lab %s %s%s: %s\n", img.name.c_str(), lab_show_name(st.lab_show),
                st.lab_show == LabShow::Difference && st.lab_normalised ? " (normalised)" : "", img.summary().c_str());
    std::fflush(stdout);
}

void echo_lab_pick(const ViewState& st) {
    const LabImage& img = st.lab->images[st.lab_image];
    const glm::ivec2 p = *st.lab_picked;
    std::printf("lab pixel %d,%d %s:", p.x, p.y, img.name.c_str());
    for (LabShow show : {LabShow::Yours, LabShow::Reference, LabShow::Difference})
        std::printf(" %s=%s", lab_show_name(show), img.value(show, p.x, p.y).c_str());
    std::printf("\n");
    std::fflush(stdout);
}

// The scale an image of w x h is drawn at in the room left of the panels: scaled down where
// it does not fit the window; else the largest whole number of window pixels per image pixel
// that leaves the pixel panel its room below (a 96x72 lab image is seen, not squinted at), so
// every image pixel is a square of equal size and nearest filtering shows it exactly.
float fit_scale(int w, int h, int room_w, int room_h, int room_h_with_panel) {
    const float fit = std::min(static_cast<float>(room_w) / static_cast<float>(w), static_cast<float>(room_h) / static_cast<float>(h));
    if (fit < 1.0f) return fit;
    return std::max(1.0f, std::floor(std::min(static_cast<float>(room_w) / static_cast<float>(w),
                                              static_cast<float>(room_h_with_panel) / static_cast<float>(h))));
}

struct Window {
    SDL_Window* window = nullptr;
    SDL_GLContext gl = nullptr;
    Window(int w, int h) {
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
        SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
        // No larger than the screen: a 4K render is shown scaled down (the image keeps 1:1
        // only where it fits; S still saves the full-resolution buffers).
        SDL_Rect usable;
        if (SDL_GetDisplayUsableBounds(0, &usable) == 0) w = std::min(w, usable.w), h = std::min(h, usable.h);
        window = SDL_CreateWindow("Tessera", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, w, h, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
        if (!window) {
            const std::string why = SDL_GetError();
            throw InputError("tessera view: cannot open a window: " + why);
        }
        gl = SDL_GL_CreateContext(window);
        if (!gl) {
            const std::string why = SDL_GetError();
            SDL_DestroyWindow(window);
            throw InputError("tessera view: no OpenGL 3 context: " + why);
        }
        SDL_GL_MakeCurrent(window, gl);
        SDL_GL_SetSwapInterval(1);
    }
    ~Window() {
        SDL_GL_DeleteContext(gl);
        SDL_DestroyWindow(window);
    }
};

// Mouse and keys that act on the image (when the panels do not want them).
struct Pointer {
    bool left_down = false, dragged = false;
    int press_x = 0, press_y = 0;
};

class LiveApp {
public:
    LiveApp(LiveViewOptions options, Scene scene, std::optional<LabView> lab, Uint32 frame_event)
        : file_cameras_(scene.cameras), bounds_(scene.world_bounds()), worker_(std::move(scene), [frame_event] {
              // Wakes the event loop the moment a frame is ready (SDL_PushEvent is thread-safe).
              SDL_Event e{};
              e.type = frame_event;
              SDL_PushEvent(&e);
          }) {
        st_.options = std::move(options);
        const int requested = st_.options.render.settings.camera;
        st_.file_camera = file_cameras_.empty() ? -1 : std::max(requested, 0);
        st_.camera_count = static_cast<int>(file_cameras_.size());
        st_.lab = std::move(lab);
        st_.on_lab = st_.lab.has_value();  // lab mode opens on the lab's first image, yours
    }

    int run();

private:
    void handle(const SDL_Event& e);
    void key(SDL_Keycode k, Uint16 mod);
    void fly(double seconds);
    void take_frame();
    void save();
    void show_lab(LabShow show, bool normalised);
    void update_shown();
    CameraRig& rig();
    bool image_pixel(int wx, int wy, glm::ivec2& out) const;
    bool on_image(int wx, int wy) const;
    void echo_controls();

    ViewState st_;
    std::vector<Camera> file_cameras_;
    Bounds bounds_;
    RenderWorker worker_;
    std::optional<ImageTexture> texture_;
    const LiveFrame* shown_frame_ = nullptr;  // the frame whose buffer the texture holds (st_.shown_name names it)
    Pointer pointer_;
    bool quit_ = false, save_requested_ = false;
    std::map<std::string, glm::vec4> echoed_;  // control positions already printed
    float scale_ = 1.0f;
    int window_w_ = 0, window_h_ = 0;
    std::chrono::steady_clock::time_point fps_start_ = std::chrono::steady_clock::now();
    int fps_frames_ = 0;
    std::chrono::steady_clock::time_point first_frame_at_, last_frame_at_;
};

CameraRig& LiveApp::rig() {
    if (!st_.rig) {
        const Camera start = st_.file_camera >= 0 ? file_cameras_[static_cast<std::size_t>(st_.file_camera)] : default_camera(bounds_);
        st_.rig.emplace(start, bounds_);
    }
    return *st_.rig;
}

bool LiveApp::image_pixel(int wx, int wy, glm::ivec2& out) const {
    if (st_.shown.width() == 0) return false;
    const int x = static_cast<int>(static_cast<float>(wx) / scale_), y = static_cast<int>(static_cast<float>(wy) / scale_);
    if (wx < 0 || wy < 0 || x >= st_.shown.width() || y >= st_.shown.height()) return false;
    out = {x, y};
    return true;
}

// `mod` is the modifiers as they were when the key went down (the event's): SDL_GetModState()
// is their state after every event pumped so far, and a quick Ctrl+Q has let go of Ctrl by the
// time a busy loop reads its Q.
void LiveApp::key(SDL_Keycode k, Uint16 mod) {
    if (k >= SDLK_1 && k <= SDLK_9) {
        const auto i = static_cast<std::size_t>(k - SDLK_1);
        if (i < st_.pictures.size()) st_.buffer = st_.pictures[i].name, st_.on_lab = false;
        return;
    }
    const bool shift = mod & KMOD_SHIFT;
    switch (k) {
        case SDLK_r:  // yours <-> the reference (from a frame buffer or the difference: yours)
            if (st_.lab) show_lab(st_.on_lab && st_.lab_show == LabShow::Yours ? LabShow::Reference : LabShow::Yours, false);
            break;
        case SDLK_d:  // the difference, graded (D) or normalised (Shift+D); again: back to yours
            if (st_.lab)
                show_lab(st_.on_lab && st_.lab_show == LabShow::Difference && st_.lab_normalised == shift ? LabShow::Yours : LabShow::Difference, shift);
            break;
        case SDLK_TAB:  // the lab's next image
            if (st_.lab) {
                st_.lab_image = st_.on_lab ? (st_.lab_image + 1) % st_.lab->images.size() : st_.lab_image;
                st_.lab_picked.reset();
                show_lab(st_.lab_show, st_.lab_normalised);
            }
            break;
        case SDLK_z: st_.zoom = !st_.zoom; break;
        case SDLK_F1: st_.help = !st_.help; break;
        case SDLK_ESCAPE:  // closes the key list, else lets go of the picked pixel and its marks
            if (st_.help) st_.help = false;
            else if (st_.on_lab) st_.lab_picked.reset();
            else st_.picked.reset();
            break;
        case SDLK_s: save_requested_ = true; break;
        case SDLK_q:
            if (mod & KMOD_CTRL) quit_ = true;
            break;
        case SDLK_c:
            if (!file_cameras_.empty()) {
                st_.file_camera = (st_.file_camera + 1) % static_cast<int>(file_cameras_.size());
                st_.rig.reset();
                st_.changed = true;
            }
            break;
        case SDLK_HOME:
        case SDLK_BACKSPACE:
            st_.rig.reset();
            st_.changed = true;
            break;
        default: break;
    }
}

// Whether a window position is on the image (the panels sit to its right). Decided per event,
// not from ImGui's WantCaptureMouse, which describes the previous frame: a move and a click
// that arrive together (a script's, or a fast hand's) would be judged by where the mouse was.
bool LiveApp::on_image(int wx, int wy) const {
    glm::ivec2 p;
    return !st_.help && image_pixel(wx, wy, p);
}

void LiveApp::handle(const SDL_Event& e) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    const ImGuiIO& io = ImGui::GetIO();
    switch (e.type) {
        case SDL_QUIT: quit_ = true; break;
        case SDL_KEYDOWN:
            if (!io.WantCaptureKeyboard && !(SDL_GetMouseState(nullptr, nullptr) & SDL_BUTTON_RMASK)) key(e.key.keysym.sym, e.key.keysym.mod);
            break;
        case SDL_MOUSEBUTTONDOWN:
            if (on_image(e.button.x, e.button.y) && e.button.button == SDL_BUTTON_LEFT)
                pointer_ = {true, false, e.button.x, e.button.y};
            break;
        case SDL_MOUSEMOTION:
            if (!pointer_.left_down && !on_image(e.motion.x, e.motion.y)) break;
            if (pointer_.left_down && (std::abs(e.motion.x - pointer_.press_x) + std::abs(e.motion.y - pointer_.press_y) > 3))
                pointer_.dragged = true;
            if (pointer_.left_down && pointer_.dragged && !st_.on_lab) {
                rig().orbit(e.motion.xrel, e.motion.yrel);
                st_.changed = true;
            } else if (e.motion.state & SDL_BUTTON_RMASK) {
                rig().look(e.motion.xrel, e.motion.yrel);
                st_.changed = true;
            }
            break;
        case SDL_MOUSEBUTTONUP:
            if (e.button.button == SDL_BUTTON_LEFT && pointer_.left_down && !pointer_.dragged) {
                glm::ivec2 p;
                if (st_.on_lab && image_pixel(e.button.x, e.button.y, p)) {
                    st_.lab_picked = p;
                    if (st_.options.echo) echo_lab_pick(st_);
                } else if (image_pixel(e.button.x, e.button.y, p)) {
                    st_.picked = p;
                    st_.trace_wanted = true;
                    st_.changed = true;
                    if (st_.options.echo) echo_pick(st_);
                }
            }
            if (e.button.button == SDL_BUTTON_LEFT) pointer_.left_down = false;
            break;
        case SDL_MOUSEWHEEL: {
            int mx = 0, my = 0;
            SDL_GetMouseState(&mx, &my);
            if (on_image(mx, my)) {
                rig().dolly(e.wheel.y);
                st_.changed = true;
            }
            break;
        }
        default: break;
    }
}

void LiveApp::fly(double seconds) {
    if (!(SDL_GetMouseState(nullptr, nullptr) & SDL_BUTTON_RMASK)) return;
    const Uint8* keys = SDL_GetKeyboardState(nullptr);
    const glm::dvec3 move(keys[SDL_SCANCODE_D] - keys[SDL_SCANCODE_A], keys[SDL_SCANCODE_E] - keys[SDL_SCANCODE_Q],
                          keys[SDL_SCANCODE_S] - keys[SDL_SCANCODE_W]);
    if (move == glm::dvec3(0.0)) return;
    rig().move(move, seconds);
    st_.changed = true;
}

void LiveApp::take_frame() {
    auto f = worker_.take();
    if (!f) return;
    if (!f->error.empty()) {
        st_.status = "refused: " + f->error;
        if (!st_.frame) st_.frame = f;  // nothing to show yet: show why
        if (st_.options.echo) {
            std::printf("refused %llu: %s\n", static_cast<unsigned long long>(f->serial), f->error.c_str());
            std::fflush(stdout);
        }
        return;
    }
    st_.frame = f;
    st_.pictures = io::frame_pictures(f->frame);
    if (f->trace) st_.traced = f;
    ++st_.frames_rendered;
    ++fps_frames_;
    last_frame_at_ = std::chrono::steady_clock::now();
    if (st_.frames_rendered == 1) first_frame_at_ = last_frame_at_;
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - fps_start_).count();
    if (since >= 1.0) {
        st_.fps = fps_frames_ / since;
        fps_frames_ = 0;
        fps_start_ = std::chrono::steady_clock::now();
    }
    if (st_.options.echo) echo_frame(st_);
    if (st_.options.frames > 0 && st_.frames_rendered >= st_.options.frames) quit_ = true;
}

void LiveApp::show_lab(LabShow show, bool normalised) {
    st_.on_lab = true;
    st_.lab_show = show;
    st_.lab_normalised = show == LabShow::Difference && normalised;
    if (st_.options.echo) echo_lab(st_);
}

// Makes the picture of what is to be on screen (a frame's buffer or the lab image) when that
// changed, and puts it in the texture.
void LiveApp::update_shown() {
    std::string key;
    if (st_.on_lab) {
        const LabImage& img = st_.lab->images[st_.lab_image];
        const LabShow show = st_.lab_show;
        key = "lab_" + img.name + "_" + lab_show_name(show) + (show == LabShow::Difference && st_.lab_normalised ? "_normalised" : "");
        if (key == st_.shown_name) return;
        st_.shown = img.picture(show, st_.lab_normalised);
        st_.shown_value = [&img, show](int x, int y) { return img.value(show, x, y); };
        st_.shown_channels = show == LabShow::Difference ? 1 : img.yours.channels;
    } else {
        if (!st_.frame || !st_.frame->error.empty()) return;
        const io::FramePicture* pic = st_.picture(st_.buffer);
        if (!pic) pic = &st_.pictures.back(), st_.buffer = pic->name;
        key = st_.buffer;
        if (shown_frame_ == st_.frame.get() && key == st_.shown_name) return;
        st_.shown = pic->picture();
        st_.shown_value = pic->value;
        st_.shown_channels = pic->channels;
        shown_frame_ = st_.frame.get();
    }
    st_.shown_name = key;
    texture_->upload(st_.shown);
}

void LiveApp::save() {
    save_requested_ = false;
    const bool frame = st_.frame && st_.frame->error.empty();
    if (!frame && !st_.on_lab) return;
    try {
        const std::filesystem::path dir(st_.options.out);
        std::filesystem::create_directories(dir);
        std::size_t written = frame ? io::write_frame(st_.options.out, st_.frame->frame).size() : 0;
        if (st_.on_lab) io::write_png(dir / (st_.shown_name + ".png"), st_.shown), ++written;  // e.g. lab_ao_reference.png
        // The window's own pixels of the image, one per image pixel: what was on screen when S
        // was pressed (where the image is drawn at a whole number of window pixels per pixel).
        const int w = st_.shown.width(), h = st_.shown.height();
        if (w > 0 && scale_ >= 1.0f && scale_ == std::floor(scale_)) {
            const int s = static_cast<int>(scale_);
            const ImageRGBA8 area = read_window(0, 0, w * s, h * s, window_h_);
            ImageRGBA8 shot(w, h);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) shot.at(x, y) = area.at(x * s + s / 2, y * s + s / 2);
            io::write_png(dir / "screenshot.png", shot);
        }
        io::write_png(dir / "window.png", read_window(0, 0, window_w_, window_h_, window_h_));  // panels included
        st_.status = "saved " + std::to_string(written) + " files to " + st_.options.out + "/";
    } catch (const InputError& e) {
        st_.status = std::string("not saved: ") + e.what();
    } catch (const std::filesystem::filesystem_error& e) {
        st_.status = std::string("not saved: ") + e.what();
    }
    if (st_.options.echo) {
        std::printf("%s\n", st_.status.c_str());
        std::fflush(stdout);
    }
}

// Prints the window's layout and each control's frame when it first appears or moves, so a
// script clicks where the control is now.
void LiveApp::echo_controls() {
    if (!st_.frame || st_.controls == echoed_) return;
    if (echoed_.empty()) std::printf("window %dx%d, image at 0,0 scale %g\n", window_w_, window_h_, static_cast<double>(scale_));
    for (const auto& [name, r] : st_.controls) {
        const auto old = echoed_.find(name);
        if (old != echoed_.end() && old->second == r) continue;
        std::printf("control %s %d %d %d %d\n", name.c_str(), static_cast<int>(r.x), static_cast<int>(r.y), static_cast<int>(r.z),
                    static_cast<int>(r.w));
    }
    std::fflush(stdout);
    echoed_ = st_.controls;
}

int LiveApp::run() {
    const RenderSettings first = cli::resolve_render_settings(st_.options.render);
    // Lab mode's images are small (96x72, a 64x64 coverage): room to see them 6 to 8 times over.
    const int room_w = std::max(first.width, st_.lab ? kLabRoomWidth : 0), room_h = std::max(first.height, st_.lab ? kLabRoomHeight : 0);
    Window win(room_w + kPanelWidth, std::max(room_h + kTraceHeight, kMinHeight));
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; write no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplSDL2_InitForOpenGL(win.window, win.gl);
    ImGui_ImplOpenGL3_Init("#version 130");
    texture_.emplace();
    if (st_.lab && st_.options.echo) {
        std::printf("lab %s: %zu image(s) graded in %s\n", st_.lab->lab.c_str(), st_.lab->images.size(), st_.lab->grade_dir.c_str());
        echo_lab(st_);
    }
    auto last = std::chrono::steady_clock::now();
    while (!quit_) {
        SDL_Event e;
        // Idle, the loop sleeps in the event queue (up to one 60 Hz frame), leaving the cores
        // to the renderer; a finished frame wakes it (the worker pushes an event).
        if (SDL_WaitEventTimeout(&e, 16)) {
            handle(e);
            while (SDL_PollEvent(&e)) handle(e);
        }
        const auto now = std::chrono::steady_clock::now();
        fly(std::chrono::duration<double>(now - last).count());
        last = now;
        if (st_.changed || (st_.options.continuous && !worker_.queued())) {
            try {
                worker_.submit(make_request(st_, file_cameras_));
            } catch (const InputError& err) {
                st_.status = std::string("refused: ") + err.what();
            }
            st_.changed = false;
        }
        take_frame();
        SDL_GetWindowSize(win.window, &window_w_, &window_h_);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplSDL2_NewFrame();
        // Dear ImGui 1.86's SDL back-end reads the mouse only while the window has keyboard
        // focus; a window under the pointer gets its hover and clicks whatever has the focus
        // (a second monitor's window, a bare X server without a window manager).
        if (SDL_GetMouseFocus() == win.window) {
            int mx = 0, my = 0;
            SDL_GetMouseState(&mx, &my);
            ImGui::GetIO().MousePos = ImVec2(static_cast<float>(mx), static_cast<float>(my));
        }
        ImGui::NewFrame();
        glm::vec2 image_size(0.0f);
        update_shown();
        if ((st_.on_lab || (st_.frame && st_.frame->error.empty())) && st_.shown.width() > 0) {
            image_size = {st_.shown.width(), st_.shown.height()};
            scale_ = fit_scale(st_.shown.width(), st_.shown.height(), window_w_ - kPanelWidth, window_h_, window_h_ - kTraceHeight);
            ImGui::GetBackgroundDrawList()->AddImage(texture_->id(), ImVec2(0, 0), ImVec2(image_size.x * scale_, image_size.y * scale_));
            draw_pixel_overlay(st_, glm::vec2(0.0f), scale_);
        }
        draw_panels(st_, static_cast<float>(window_w_ - kPanelWidth), kPanelWidth, static_cast<float>(window_h_), image_size.y * scale_);
        draw_help(st_);
        ImGui::Render();
        glViewport(0, 0, window_w_, window_h_);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (save_requested_) save();
        if (st_.options.echo) echo_controls();
        SDL_GL_SwapWindow(win.window);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    if (st_.options.echo && st_.frames_rendered > 1) {
        // Frames shown per second between the first and the last: what the window delivered,
        // every render and every upload and draw included.
        const double seconds = std::chrono::duration<double>(last_frame_at_ - first_frame_at_).count();
        std::printf("frames %d in %.3f s: %.2f frames/s\n", st_.frames_rendered, seconds, (st_.frames_rendered - 1) / seconds);
    }
    return 0;
}

}  // namespace

int run_live_view(LiveViewOptions options) {
    cli::resolve_render_settings(options.render);  // a bad option, a missing grade: refused before a window opens
    std::optional<LabView> lab;
    if (!options.lab.empty()) {
        const std::string name = resolve_lab(options.labs_dir, options.lab);
        lab = load_lab_view(options.labs_dir, name, options.grade_dir);
    }
    Scene scene = load_scene(options.render.scene);
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER | SDL_INIT_EVENTS) != 0)
        throw InputError(std::string("tessera view needs a display: ") + SDL_GetError());
    // SDL goes last, after the app (and its render thread, which posts SDL events) is gone.
    struct SdlSession {
        ~SdlSession() { SDL_Quit(); }
    } sdl;
    // SDL 2.26 falls back to its "offscreen" driver when there is no X or Wayland display: the
    // window would exist nowhere and the command would never end. Only asked for by name
    // (SDL_VIDEODRIVER=offscreen) is that a choice.
    const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
    if ((driver == "offscreen" || driver == "dummy") && !SDL_getenv("SDL_VIDEODRIVER"))
        throw InputError("tessera view needs a display: DISPLAY and WAYLAND_DISPLAY are not set (under no display, run it "
                         "inside xvfb-run, or use tessera render)");
    const Uint32 frame_event = SDL_RegisterEvents(1);
    LiveApp app(std::move(options), std::move(scene), std::move(lab), frame_event);
    return app.run();
}

}  // namespace tessera::live
