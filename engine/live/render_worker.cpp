#include "live/render_worker.hpp"

#include <chrono>

#include "core/error.hpp"

namespace tessera::live {

RenderWorker::RenderWorker(Scene scene, std::function<void()> finished)
    : finished_callback_(std::move(finished)), scene_(std::move(scene)) {
    // The free camera renders through the scene's own camera list, in a slot after the
    // file's cameras, so that resolve_camera treats it as any other camera.
    free_slot_ = scene_.cameras.size();
    scene_.cameras.push_back(Camera{});
    thread_ = std::thread([this] { run(); });
}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void RenderWorker::submit(LiveRequest request) {
    {
        std::lock_guard lock(mutex_);
        pending_ = std::move(request);
    }
    wake_.notify_all();
}

std::shared_ptr<const LiveFrame> RenderWorker::take() {
    std::lock_guard lock(mutex_);
    return std::exchange(finished_, nullptr);
}

bool RenderWorker::busy() const {
    std::lock_guard lock(mutex_);
    return rendering_ || pending_.has_value();
}

bool RenderWorker::queued() const {
    std::lock_guard lock(mutex_);
    return pending_.has_value();
}

void RenderWorker::run() {
    for (;;) {
        LiveRequest r;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
            if (stop_) return;
            r = std::move(*pending_);
            pending_.reset();
            rendering_ = true;
        }
        auto frame = std::make_shared<LiveFrame>(render(r));
        {
            std::lock_guard lock(mutex_);
            finished_ = std::move(frame);
            rendering_ = false;
        }
        if (finished_callback_) finished_callback_();
    }
}

LiveFrame RenderWorker::render(const LiveRequest& r) {
    LiveFrame out;
    out.serial = r.serial;
    out.settings = r.settings;
    if (r.free_camera) {
        scene_.cameras[free_slot_] = *r.free_camera;
        out.settings.camera = static_cast<int>(free_slot_);
    } else if (out.settings.camera < 0 && free_slot_ == 0) {
        // A file without cameras: the default camera, as `tessera render` would pick it (the
        // slot would otherwise be taken for the file's first camera).
        scene_.cameras[free_slot_] = default_camera(scene_.world_bounds());
        out.settings.camera = 0;
    }
    try {
        if (!pool_ || pool_->thread_count() != out.settings.threads) {
            pool_.reset();
            pool_ = std::make_unique<ThreadPool>(out.settings.threads);
        }
        const auto start = std::chrono::steady_clock::now();
        out.frame = render_frame(scene_, out.settings, *pool_);
        out.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (r.trace) out.trace = debug::trace_pixel(scene_, out.settings, r.trace->x, r.trace->y);
    } catch (const InputError& e) {
        out.error = e.what();
    } catch (const std::bad_alloc&) {
        out.error = "out of memory";
    }
    return out;
}

}  // namespace tessera::live
