// Renderer: runs the passes over a frame's layers. Everything it draws comes
// from the Frame; what it keeps between frames is GPU copies of the frame's
// shared data (GpuCache) and the render targets of its viewport.
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include "render/gl.hpp"
#include <fmt/format.h>
#include <memory>
#include <optional>

#include "render/gl_util.hpp"
#include "render/depth_pyramid.hpp"
#include "render/gpu_cache.hpp"
#include "render/screen_passes.hpp"
#include "render/scene_uniforms.hpp"
#include "render/sphere_pass.hpp"
#include "render/targets.hpp"
#include "render/template_pass.hpp"
#include "core/frame/mask_cull.hpp"

namespace st::render {
namespace {

constexpr int kMaxViewport = 16384;
// Around a layer's screen rectangle: what is cleared (the composite's
// outline reads one pixel beyond what it shades) and what is composited
// (the outline lies one pixel outside the shape).
constexpr int kClearMarginPx = 2;
constexpr int kCompositeMarginPx = 1;
constexpr long long kWholeClearFraction = 3;  // a rectangle over 1/3 of the viewport: the whole layer is cleared

// The layer's screen rectangle grown by `margin`, in GL's window coordinates.
GlRect layer_rect(const frame::Layer& l, int margin, int w, int h) {
    if (!l.screen) return {0, 0, w, h};
    const frame::PixelRect& r = *l.screen;
    if (r.empty()) return {};
    const int x0 = std::max(0, r.x0 - margin), x1 = std::min(w, r.x1 + margin);
    const int y0 = std::max(0, h - r.y1 - margin), y1 = std::min(h, h - r.y0 + margin);
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}
void scissor(GlRect r) { glScissor(r.x, r.y, r.w, r.h); }

void check_viewport(frame::Viewport v) {
    if (v.width < 1 || v.height < 1 || v.width > kMaxViewport || v.height > kMaxViewport)
        throw std::invalid_argument(fmt::format("render size {}x{} out of range (1 to {})", v.width, v.height, kMaxViewport));
}

}  // namespace

struct Renderer::Impl {
    const GlContext& ctx;
    std::unique_ptr<Targets> targets;
    // The targets of the last other size, the larger kept: a viewer's full-
    // size frames after its smaller motion frames find theirs made (new
    // targets cost their first frame ~15% on llvmpipe, docs/BENCHMARKS.md).
    std::unique_ptr<Targets> spare;
    SpherePass spheres;
    TemplatePass templates;
    DepthPyramid pyramid;
    SsaoPass ssao;
    CompositePass composite;
    ScreenTriangle screen;
    GpuCache gpu;
    size_t last_layers = 0;
    std::vector<GLuint> mask_ids;  // shown_by_mask's read-back
    std::vector<GlRect> drawn;  // per layer of the last frame: where its G-buffer holds this frame's ids
    std::vector<uint8_t> row;  // scratch for flipping the read-back
    bool profile = false;
    std::chrono::steady_clock::time_point t0;
    // The sphere passes' pipeline statistics (FrameStats::fragments), counted while profiling.
    bool counters = false;
    GLuint queries[2] = {0, 0};

    Impl(const GlContext& c, frame::Viewport v)
        : ctx(c), spheres(c.api()), templates(c.api()), pyramid(c.api()), ssao(c.api()), composite(c.api()) {
        check_viewport(v);
        targets = std::make_unique<Targets>(v.width, v.height);
#ifndef __EMSCRIPTEN__
        counters = c.api() == GlApi::Desktop33 && epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query");
        if (counters) glGenQueries(2, queries);
#endif
        check_gl("renderer setup");
    }
    ~Impl() {
        if (counters) glDeleteQueries(2, queries);
    }

    void begin_counting() {
#ifndef __EMSCRIPTEN__
        if (!profile || !counters) return;
        glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, queries[0]);
        glBeginQuery(GL_CLIPPING_OUTPUT_PRIMITIVES_ARB, queries[1]);
#endif
    }
    void end_counting(FrameStats& s) {
#ifndef __EMSCRIPTEN__
        if (!profile || !counters) return;
        glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
        glEndQuery(GL_CLIPPING_OUTPUT_PRIMITIVES_ARB);
        GLuint64 fragments = 0, primitives = 0;
        glGetQueryObjectui64v(queries[0], GL_QUERY_RESULT, &fragments);
        glGetQueryObjectui64v(queries[1], GL_QUERY_RESULT, &primitives);
        s.fragments = std::max<int64_t>(s.fragments, 0) + static_cast<int64_t>(fragments);
        s.primitives = std::max<int64_t>(s.primitives, 0) + static_cast<int64_t>(primitives);
#else
        (void)s;
#endif
    }

    void mark(FrameStats& s, Pass pass) {
        if (!profile) return;
        glFinish();
        const auto t = std::chrono::steady_clock::now();
        s.pass_ms[pass] += std::chrono::duration<double, std::milli>(t - t0).count();
        t0 = t;
    }

    // The frame's colour target cleared to the background, the timer started.
    void begin_frame(const frame::Frame& f) {
        t0 = std::chrono::steady_clock::now();
        glViewport(0, 0, targets->width(), targets->height());
        glBindFramebuffer(GL_FRAMEBUFFER, targets->frame_fbo());
        glClearColor(f.theme.background.r, f.theme.background.g, f.theme.background.b, 1);
        glDisable(GL_SCISSOR_TEST);
        glClear(GL_COLOR_BUFFER_BIT);
    }

    void clear_layer(const LayerTarget& g) {
        glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
        const float zero[4] = {0, 0, 0, 0};
        const GLuint none[4] = {frame::kNoId, frame::kNoId, 0, 0};
        const float far_depth = 1.0f;
        glClearBufferfv(GL_COLOR, 0, zero);
        glClearBufferfv(GL_COLOR, 1, zero);
        glClearBufferuiv(GL_COLOR, 2, none);
        glClearBufferfv(GL_DEPTH, 0, &far_depth);
    }

    void draw_layer(const frame::Frame& f, size_t li, FrameStats& stats) {
        const frame::Layer& l = f.layers[li];
        const LayerTarget& g = targets->layer(li);
        GlRect cleared = layer_rect(l, kClearMarginPx, targets->width(), targets->height());
        // A scissored clear is drawn (a quad per target) where a whole one is
        // a fast clear: clear everything when the rectangle is most of it.
        const long long all = static_cast<long long>(targets->width()) * targets->height();
        if (static_cast<long long>(cleared.w) * cleared.h * kWholeClearFraction > all) cleared = {0, 0, targets->width(), targets->height()};
        drawn[li] = cleared;
        scissor(cleared);
        clear_layer(g);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDisable(GL_BLEND);
        // No scissor while the spheres draw: they lie inside the rectangle by
        // construction, and llvmpipe clips every triangle against a scissor
        // (the chromosome level was 15% slower with it).
        glDisable(GL_SCISSOR_TEST);
        // A layer inside a whole mask: only the spheres whose nucleotide the
        // mask layer shows (frame::keep_shown_by_mask).
        std::optional<frame::Layer> inside_mask;
        if (l.mask_cull && l.masked_by >= 0 && static_cast<size_t>(l.masked_by) < li) {
            inside_mask = l;
            uint32_t ids = 0;  // one read-back for every draw of the layer: the widest id space of them
            for (const frame::TemplateDraw& d : l.templates)
                if (d.mask == frame::MaskId::Nucleotide) ids = std::max(ids, frame::mask_id_count(d));
            const std::vector<uint8_t> shown = shown_by_mask(static_cast<size_t>(l.masked_by), ids);
            for (frame::TemplateDraw& d : inside_mask->templates)
                if (d.mask == frame::MaskId::Nucleotide) frame::keep_shown_by_mask(d, shown);
            glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
        }
        const frame::Layer& drawn_layer = inside_mask ? *inside_mask : l;
        begin_counting();
        stats.spheres += spheres.draw(f.view, drawn_layer, f.theme, gpu, stats.draws);
        // The template pass's occlusion phases: the pyramid of this layer's
        // depth so far, then its own framebuffer and viewport again.
        TemplatePass::Occlusion occlusion;
        occlusion.pyramid = &pyramid;
        occlusion.build = [&] {
            screen.bind();
            pyramid.build(g, targets->width(), targets->height(), cleared);
            glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
            glViewport(0, 0, targets->width(), targets->height());
        };
        stats.spheres += templates.draw(f.view, drawn_layer, f.theme, gpu, stats.draws, &occlusion);
        end_counting(stats);
        mark(stats, kPassSpheres);
        shade_layer(f, li, stats);
    }

    // Which of the first `count` ids own a pixel of layer `mask_layer`
    // (drawn this frame): its ids read back where it drew.
    std::vector<uint8_t> shown_by_mask(size_t mask_layer, uint32_t count) {
        std::vector<uint8_t> shown(count, 0);
        const GlRect r = drawn[mask_layer];
        if (r.w <= 0 || r.h <= 0) return shown;
        mask_ids.resize(static_cast<size_t>(r.w) * static_cast<size_t>(r.h) * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, targets->layer(mask_layer).fbo);
        glReadBuffer(GL_COLOR_ATTACHMENT2);
        // GLES 3.0 guarantees RGBA_INTEGER / UNSIGNED_INT read-back of integer targets.
        glReadPixels(r.x, r.y, r.w, r.h, GL_RGBA_INTEGER, GL_UNSIGNED_INT, mask_ids.data());
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        for (size_t p = 0; p < mask_ids.size(); p += 4)
            if (mask_ids[p] < count) shown[mask_ids[p]] = 1;
        return shown;
    }

    // SSAO and the composite of layer li from its G-buffer (drawn by
    // draw_layer, this frame or, for Renderer::recomposite, the last).
    void shade_layer(const frame::Frame& f, size_t li, FrameStats& stats) {
        const frame::Layer& l = f.layers[li];
        const LayerTarget& g = targets->layer(li);
        const GlRect cleared = drawn[li];
        glEnable(GL_SCISSOR_TEST);
        glDisable(GL_DEPTH_TEST);
        screen.bind();
        if (l.ao.enabled) {
            ssao.draw(f.view, l.ao, g, *targets, cleared);
            mark(stats, kPassSsao);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, targets->frame_fbo());
        // Blending only where the layer is see-through: a fade, or a mask
        // that fades with its layer (partial coverage within a layer is a
        // screen door, written opaque).
        const bool see_through = l.opacity < 1.0f || (l.masked_by >= 0 && l.mask_strength < 1.0f);
        if (see_through) glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        const LayerTarget* mask = nullptr;
        GlRect mask_valid;
        if (l.masked_by >= 0) {
            if (static_cast<size_t>(l.masked_by) >= li) throw std::logic_error("a layer is masked by a later layer");
            mask = &targets->layer(static_cast<size_t>(l.masked_by));
            mask_valid = drawn[static_cast<size_t>(l.masked_by)];
        }
        scissor(layer_rect(l, kCompositeMarginPx, targets->width(), targets->height()));
        composite.draw(l, f.theme, g, targets->ao_texture(l.ao.divisor), mask, mask_valid);
        mark(stats, kPassComposite);
        glDisable(GL_BLEND);
        ++stats.layers;
    }
};

Renderer::Renderer(const GlContext& context, frame::Viewport viewport) : impl_(std::make_unique<Impl>(context, viewport)) {}
Renderer::~Renderer() = default;
int Renderer::width() const { return impl_->targets->width(); }
int Renderer::height() const { return impl_->targets->height(); }
std::string Renderer::gl_description() const { return impl_->ctx.description(); }
void Renderer::set_profiling(bool on) { impl_->profile = on; }
GpuStats Renderer::gpu_stats() const { return {impl_->gpu.bytes(), impl_->gpu.entries()}; }

void Renderer::resize(frame::Viewport v) {
    check_viewport(v);
    if (v.width == width() && v.height == height()) return;
    Impl& m = *impl_;
    auto area = [](const Targets& t) { return static_cast<long long>(t.width()) * t.height(); };
    if (m.spare && m.spare->width() == v.width && m.spare->height() == v.height) {
        std::swap(m.targets, m.spare);
    } else {
        if (!m.spare || area(*m.targets) >= area(*m.spare)) m.spare = std::move(m.targets);
        m.targets.reset();
        m.targets = std::make_unique<Targets>(v.width, v.height);
    }
    m.last_layers = 0;
    impl_->drawn.clear();
}

FrameStats Renderer::draw(const frame::Frame& f) {
    Impl& m = *impl_;
    if (f.view.width != width() || f.view.height != height())
        throw std::invalid_argument(fmt::format("frame of {}x{} drawn by a renderer of {}x{} (resize first)", f.view.width,
                                                f.view.height, width(), height()));
    FrameStats stats;
    m.begin_frame(f);
    m.drawn.assign(f.layers.size(), GlRect{});
    glEnable(GL_SCISSOR_TEST);
    for (size_t li = 0; li < f.layers.size(); ++li) m.draw_layer(f, li, stats);
    glDisable(GL_SCISSOR_TEST);
    m.last_layers = f.layers.size();
    m.gpu.end_frame();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_gl("frame");
    m.mark(stats, kPassOther);
    return stats;
}

FrameStats Renderer::recomposite(const frame::Frame& f) {
    Impl& m = *impl_;
    if (f.view.width != width() || f.view.height != height() || f.layers.size() != m.last_layers)
        throw std::logic_error("recomposite: not the geometry of the last frame drawn");
    FrameStats stats;
    m.begin_frame(f);
    for (size_t li = 0; li < f.layers.size(); ++li) m.shade_layer(f, li, stats);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_gl("recomposite");
    m.mark(stats, kPassOther);
    return stats;
}

Image Renderer::read_image() {
    Image img;
    read_image(img);
    return img;
}

void Renderer::read_image(Image& img) {
    img.width = width();
    img.height = height();
    const size_t row = static_cast<size_t>(width()) * 4;
    img.rgba.resize(row * static_cast<size_t>(height()));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->targets->frame_fbo());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width(), height(), GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    check_gl("read image");
    // GL's rows run bottom up: swap them in place.
    std::vector<uint8_t>& tmp = impl_->row;
    tmp.resize(row);
    for (int y = 0; y < height() / 2; ++y) {
        uint8_t* a = img.rgba.data() + static_cast<size_t>(y) * row;
        uint8_t* b = img.rgba.data() + static_cast<size_t>(height() - 1 - y) * row;
        std::copy_n(a, row, tmp.data());
        std::copy_n(b, row, a);
        std::copy_n(tmp.data(), row, b);
    }
}

void Renderer::present(int width_px, int height_px, unsigned framebuffer) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->targets->frame_fbo());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    const bool same = width_px == width() && height_px == height();
    glBlitFramebuffer(0, 0, width(), height(), 0, 0, width_px, height_px, GL_COLOR_BUFFER_BIT, same ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    check_gl("present");
}

frame::PixelIds Renderer::pixel_ids(int x, int y) {
    Impl& m = *impl_;
    frame::PixelIds ids;
    if (x < 0 || y < 0 || x >= width() || y >= height()) return ids;
    const int gy = height() - 1 - y;
    for (size_t li = 0; li < m.last_layers; ++li) {
        const GlRect& r = m.drawn[li];
        if (x < r.x || gy < r.y || x >= r.x + r.w || gy >= r.y + r.h) {
            ids.push_back({frame::kNoId, frame::kNoId});  // the layer drew nothing there this frame
            continue;
        }
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m.targets->layer(li).fbo);
        glReadBuffer(GL_COLOR_ATTACHMENT2);
        // GLES 3.0 guarantees RGBA_INTEGER / UNSIGNED_INT read-back of integer targets.
        GLuint px[4] = {frame::kNoId, frame::kNoId, 0, 0};
        glReadPixels(x, gy, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT, px);
        ids.push_back({px[0], px[1]});
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    check_gl("pixel ids");
    return ids;
}

}  // namespace st::render
