// The renderer draws frames, nothing else (src/core/frame decides what a
// frame shows). Per layer: the sphere and template passes into the layer's
// G-buffer, SSAO, the composite over the frame, the outline. The context
// is passed in: a headless EGL context or a window's. This header includes
// no GL, so apps can use it without GL headers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/frame/frame.hpp"
#include "core/frame/pick.hpp"
#include "render/gl_context.hpp"

namespace st::render {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // top row first
};

// The timed parts of a frame (the outline is drawn by the composite pass).
enum Pass { kPassSpheres, kPassSsao, kPassComposite, kPassOther, kPassCount };
inline constexpr const char* kPassNames[kPassCount] = {"spheres", "ssao", "composite", "other"};

struct FrameStats {
    uint64_t spheres = 0;  // instances submitted
    int layers = 0;
    int draws = 0;         // instanced draw calls
    double pass_ms[kPassCount] = {};  // per Pass, ms (only with profiling on)
    // With profiling on, where the GL counts them (GL_ARB_pipeline_statistics_query,
    // desktop GL): the sphere passes' fragment shader invocations (every pixel
    // of every sprite or quad, and the occlusion pyramid's few) and primitives
    // left after clipping (the spheres not left out by the vertex stage); -1 otherwise.
    int64_t fragments = -1;
    int64_t primitives = -1;
};

struct GpuStats {
    size_t bytes = 0;   // instance buffers and tables held on the GPU
    size_t entries = 0;
};

class Renderer {
public:
    // Draws with `context` (current on this thread, outliving the renderer).
    Renderer(const GlContext& context, frame::Viewport viewport);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // A new viewport size: the render targets are made anew.
    void resize(frame::Viewport viewport);
    // Draws one frame (whose viewport must be the renderer's); throws GlError on any GL error.
    FrameStats draw(const frame::Frame& f);
    // Shades and composites the last frame's layers again (SSAO, lighting,
    // the highlight) from their G-buffers, with f's shading parameters: for
    // a frame whose geometry is the last one's and whose highlight changed
    // (frame::set_highlight). Throws std::logic_error for another geometry.
    FrameStats recomposite(const frame::Frame& f);
    Image read_image();
    // The same into `out`, reusing its memory (a tour or a viewer reads every
    // frame: fresh 4 MB buffers each time cost this VM a page fault per 4 KB).
    void read_image(Image& out);
    // Copies the last frame into `framebuffer` (0: the window's), scaled to
    // width x height pixels (a frame drawn at lower resolution while the
    // camera moves is stretched, linearly filtered).
    void present(int width_px, int height_px, unsigned framebuffer = 0);
    // The ids each layer of the last frame wrote at a pixel (top row first),
    // for frame::resolve_pick.
    frame::PixelIds pixel_ids(int x, int y);
    // Times each pass with glFinish (for tuning, not for benchmarks).
    void set_profiling(bool on);
    GpuStats gpu_stats() const;
    std::string gl_description() const;
    int width() const;
    int height() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace st::render
