#pragma once
// The live viewer's renderer: a thread of its own that renders the newest request while the
// window keeps drawing the last finished frame, so input is never blocked by a render. A
// request that arrives while a frame is being rendered replaces any older waiting request
// (the newest wins: dragging a slider renders its latest value, not every value it passed).
// Frames are made by render_frame on one thread pool kept for the worker's life (recreated
// only when the thread count changes), exactly as `tessera render` makes them.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <glm/vec2.hpp>

#include "debug/pixel_trace.hpp"
#include "pipeline/renderer.hpp"

namespace tessera::live {

struct LiveRequest {
    std::uint64_t serial = 0;         // increases with every request
    RenderSettings settings;          // resolved; settings.camera picks a camera of the scene
    std::optional<Camera> free_camera;  // when set, the frame is seen through it instead
    std::optional<glm::ivec2> trace;  // also trace this pixel (tessera trace's records)
};

struct LiveFrame {
    std::uint64_t serial = 0;
    RenderSettings settings;
    FrameResult frame;
    std::optional<debug::PixelTrace> trace;
    double render_ms = 0.0;  // wall time of render_frame, as the window's frame-time figure
    std::string error;       // set (and frame empty) when the request was refused
};

class RenderWorker {
public:
    // `finished` is called on the worker's thread after each frame (the window wakes its
    // event loop with it); it must be thread-safe.
    explicit RenderWorker(Scene scene, std::function<void()> finished = {});
    ~RenderWorker();
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    void submit(LiveRequest request);
    // The newest finished frame not taken yet, or null.
    std::shared_ptr<const LiveFrame> take();
    // True while a request is waiting or being rendered.
    bool busy() const;
    // True while a request waits for the one being rendered (continuous rendering submits the
    // next frame when this is false, so the worker never idles between frames).
    bool queued() const;
    const Scene& scene() const { return scene_; }

private:
    void run();
    LiveFrame render(const LiveRequest& r);

    std::function<void()> finished_callback_;
    Scene scene_;               // the loaded scene, plus one camera slot for the free camera
    std::size_t free_slot_ = 0;
    std::unique_ptr<ThreadPool> pool_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<LiveRequest> pending_;
    std::shared_ptr<const LiveFrame> finished_;
    bool rendering_ = false, stop_ = false;
    std::thread thread_;
};

}  // namespace tessera::live
