// What the desktop viewer and the page do alike with what lies under the
// cursor, on their renderer: pick the pixel of the last frame, follow the
// cursor, and shade a new highlight into the last frame. Header-only: each
// app compiles it with its own GL (epoxy, or WebGL 2 in the browser).
#pragma once

#include <chrono>
#include <optional>

#include "core/app/genes.hpp"
#include "core/app/hover.hpp"
#include "core/app/navigator.hpp"
#include "core/frame/build_frame.hpp"
#include "core/frame/pick.hpp"
#include "render/gl.hpp"
#include "render/renderer.hpp"

namespace st::apps {

// What the last frame shows under a cursor at (x, y) in a view of view_w x
// view_h pixels (a motion frame is drawn smaller and stretched to the view).
inline frame::PickResult pick_at(render::Renderer& r, const Genome& g, const frame::Frame& last, double x, double y, int view_w,
                                 int view_h) {
    if (view_w <= 0 || view_h <= 0) return {};
    const double sx = static_cast<double>(r.width()) / view_w, sy = static_cast<double>(r.height()) / view_h;
    return frame::resolve_pick(g, last, r.pixel_ids(static_cast<int>(x * sx), static_cast<int>(y * sy)));
}

// The hover where the cursor is: off the view (outside it, over a panel,
// while dragging) nothing is described or highlighted, and the frame is
// due again if the highlight went; on it, `pick` runs when the cursor or
// the picture moved. Whether the highlight's target changed (to be shaded in).
inline bool follow_cursor(app::Hover& hover, bool on_view, bool& frame_due, const Genome& g, const app::Navigator& nav,
                          const std::function<frame::PickResult()>& pick, const app::GeneTable* genes, bool template_is_1aoi) {
    if (!on_view) {
        if (hover.clear()) frame_due = true;
        return false;
    }
    return hover.update(g, nav, pick, genes, template_is_1aoi);
}

// A new highlight: where a frame is due (the view moved, or the last frame
// was a coarser motion frame) that frame has it; else the last frame is
// shaded again with it (no new geometry: SSAO and the composite, tens of ms
// at any level), also between full-quality motion frames. Returns the
// milliseconds the shading took, or nothing where the next frame has it
// (and where there is no renderer yet).
inline std::optional<double> shade_highlight(render::Renderer* r, frame::Frame& last, bool& frame_due, bool have_frame,
                                             bool frame_full, const Genome& g, const app::Navigator& nav,
                                             const scale::ScaleParams& params, const app::Hover& hover) {
    if (!r || frame_due || !have_frame || !frame_full) {
        frame_due = true;
        return std::nullopt;
    }
    frame::set_highlight(last, nav.hover_plan(g, params, hover.target()));
    const auto t0 = std::chrono::steady_clock::now();
    r->recomposite(last);
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace st::apps
