#pragma once
// The entry point: one frame of the deferred pipeline for a scene and settings.
#include "pipeline/frame.hpp"

namespace tessera {

struct FrameResult {
    FrameBuffers buffers;
    FrameReport report;
};

// Resolves the camera (settings.camera, else the scene's first, else default_camera),
// plans the passes the requested outputs need, runs them, and reports what ran.
FrameResult render_frame(const Scene& scene, const RenderSettings& settings);

// The same on a thread pool the caller keeps for many frames (bench, sweep): workers are
// started once per process, not once per frame. The pool's thread count must be
// settings.threads (std::invalid_argument otherwise).
FrameResult render_frame(const Scene& scene, const RenderSettings& settings, ThreadPool& pool);

// The camera a frame would use, with its matrices for the render's aspect ratio.
FrameCamera resolve_camera(const Scene& scene, const RenderSettings& settings);

// Name, format and size of every buffer the frame allocated.
std::vector<BufferInfo> allocated_buffers(const FrameBuffers& b);

}  // namespace tessera
