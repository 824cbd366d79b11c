// The camera controller of the interactive viewer (the paper, section 4):
// zoom toward the focus in constant steps of scale, orbit around it, pan
// in the view plane (the focus re-resolved to the element nearest the view
// centre afterwards), a click makes an element the focus and the camera
// flies there, Home and the level keys fly along the scale. Time-based
// (update(dt)), GL-free and window-free: the viewer feeds it input, a test
// feeds it numbers. Its output is a render plan.
#pragma once

#include <optional>

#include "core/frame/pick.hpp"
#include "core/model/genome.hpp"
#include "core/plan/plan.hpp"
#include "core/scale/params.hpp"

namespace st::app {

struct NavTuning {
    double wheel_step = 0.1;        // scale per wheel notch (scale is log distance: a constant zoom factor)
    double fine_factor = 0.2;       // Shift: a fifth of the step
    double zoom_time_s = 0.12;      // time constant of the eased zoom toward its goal
    double orbit_deg_per_px = 0.3;  // left drag
    double max_elevation_deg = 70;  // orbit stops short of the poles
    double fly_s = 0.8;             // a click's flight to the new focus (under a second)
    double level_s_per_level = 0.3; // Home and the level keys: this long per level, 0.4 s to 2 s
};

// What a click on a picked element would make the focus, and which
// elements show it (the next-focus highlight under the cursor).
struct ClickTarget {
    LevelId level = LevelId::Chromosome;  // the chromosome copy, a fiber, or a nucleosome
    uint32_t element = 0;
    uint32_t chromosome = 0;
    int64_t bp = -1;  // the focus position (-1: the chromosome's median fiber)
};

// The camera e (0..1) of the way from `from` to `to`: the point looked at
// on a straight line, the direction on an arc, the distance log-linearly (a
// constant zoom speed), the near fade and the move onto the nucleotide
// linearly; near and far fitted to the genome again. The Navigator's
// flights and a camera path's change of focus both use it.
plan::Camera blend_cameras(const plan::Camera& from, const plan::Camera& to, double e, const plan::GenomeFrame& gf);

// The lightening of what a click would focus, drawn under the cursor (the
// paper's next-focus highlight), in the window and the page alike.
inline constexpr float kHoverHighlight = 0.3f;

class Navigator {
public:
    Navigator(const Genome& g, const plan::Focus& focus, double scale, NavTuning tuning = {});

    // Input. A wheel notch (positive: in, toward the atoms); `fine` with Shift.
    void zoom(double notches, bool fine);
    // Left drag by pixels: turn around the focus.
    void orbit(double dx_px, double dy_px);
    // Right or middle drag by pixels in a viewport `height_px` tall: the
    // picture follows the cursor.
    void pan(double dx_px, double dy_px, int height_px);
    // Drag released: the focus becomes the element of the active level
    // nearest the view centre, the view direction kept.
    void end_pan(const Genome& g, const scale::ScaleParams& p);
    // A click: the picked element's target (see click_target) becomes the focus.
    bool click(const Genome& g, const frame::PickResult& hit, const scale::ScaleParams& p);
    // A focus from the search box; the scale goes to at least `min_scale`.
    void focus_on(const Genome& g, const plan::FocusSpec& spec, const scale::ScaleParams& p, double min_scale = 0);
    void home();                  // back to the whole nucleus
    void go_to_scale(double s);   // fly along the scale (level keys, the slider's release)
    void set_scale(double s);     // the slider while dragged: at once
    void set_offset(double offset) { offset_ = offset; }

    // Advances the animations by dt seconds; true while anything moves.
    bool update(double dt_s);
    bool animating() const;

    // The plan of the current view (build_plan with the user's orbit, the
    // pan and the flight applied to the camera).
    plan::RenderPlan plan(const Genome& g, const scale::ScaleParams& p) const;
    // What a click on `hit` would focus at the current scale; nullopt for a miss.
    std::optional<ClickTarget> click_target(const Genome& g, const frame::PickResult& hit) const;
    // Marks a target's elements lighter in every layer that draws them.
    static void highlight(plan::RenderPlan& plan, const Genome& g, const ClickTarget& t, float amount);
    // The plan of the current view with what a click would focus (under the
    // cursor; nullopt: nothing) lightened by kHoverHighlight: what the
    // window and the page draw, and shade again when only the hover changes.
    plan::RenderPlan hover_plan(const Genome& g, const scale::ScaleParams& p, const std::optional<ClickTarget>& hover) const;

    double scale() const { return scale_; }
    double scale_goal() const { return anim_ ? anim_->to : goal_; }
    double offset() const { return offset_; }
    double azimuth_deg() const { return azimuth_; }
    double elevation_deg() const { return elevation_; }
    const plan::Focus& focus() const { return focus_; }
    // The focus as a position a search box would take ("chr7#0:55000000").
    plan::FocusSpec focus_spec(const Genome& g) const;

private:
    struct Flight {
        plan::Camera from;  // the camera when the flight began
        double t = 0;       // seconds since
    };
    struct ScaleAnim {
        double from = 0, to = 0, t = 0, duration = 0;
    };
    void start_flight(const Genome& g, const scale::ScaleParams& p);
    plan::Camera camera_now(const Genome& g, const scale::ScaleParams& p) const;

    NavTuning tuning_;
    plan::Focus focus_;
    double scale_ = 0, goal_ = 0, offset_ = 0;
    double azimuth_ = 0, elevation_ = 0;  // added to the parameters' orbit
    plan::Vec3d pan_nm_;                  // camera shift in the view plane
    std::optional<Flight> flight_;
    std::optional<ScaleAnim> anim_;
    // Of the last plan's camera, for pan (which has no genome at hand).
    mutable double view_height_nm_ = 0;   // view height at the focus
    mutable plan::Vec3d right_{1, 0, 0}, up_{0, 1, 0};
    mutable double view_elevation_ = 0;  // of the line of sight (radians), for orbit
};

}  // namespace st::app
