#include "core/app/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace st::app {
namespace {

using plan::Vec3d;
constexpr double kTop = scale::kSemanticCount - 1;
constexpr double kSettle = 1e-4;             // scale: close enough to the goal
constexpr double kMinLevelFlight_s = 0.4, kMaxLevelFlight_s = 2.0;
constexpr double kFiberFromScale = 2.0;      // chromosome with detail: a click focuses a fiber
constexpr double kNucleosomeFromScale = 4.0; // nucleosomes: a click focuses a nucleosome
constexpr uint32_t kNearbyFibers = 2;
constexpr double kMinOrbitCos = 0.25;         // orbit: the azimuth step grows at most 4x near the poles        // pan: nucleosomes searched on the nearest fiber and this many each side

Vec3d add(Vec3d a, Vec3d b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3d sub(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d mul(Vec3d a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d cross(Vec3d a, Vec3d b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(Vec3d a) { return std::sqrt(dot(a, a)); }
Vec3d normalise(Vec3d a) {
    const double l = length(a);
    return l > 0 ? mul(a, 1 / l) : Vec3d{0, 0, 1};
}
Vec3d lerp(Vec3d a, Vec3d b, double t) { return add(a, mul(sub(b, a), t)); }
double smoothstep01(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}
Vec3d slerp(Vec3d a, Vec3d b, double t) {
    const double c = std::clamp(dot(a, b), -1.0, 1.0);
    const double w = std::acos(c);
    if (w < 1e-6) return normalise(lerp(a, b, t));
    if (w > M_PI - 1e-3) return normalise(lerp(a, b, t));  // opposite: no unique arc, go straight
    const double s = std::sin(w);
    return add(mul(a, std::sin((1 - t) * w) / s), mul(b, std::sin(t * w) / s));
}
Vec3d to3d(Vec3 v) { return {v.x, v.y, v.z}; }

// The finest level of g at or above `want` (a .3dg structure has no fibers).
LevelId available(const Genome& g, LevelId want) {
    int l = std::min(static_cast<int>(want), g.level_count - 1);
    return static_cast<LevelId>(l);
}

// The element of level l in [r.begin, r.end) nearest p.
uint32_t nearest_in(const Level& lv, Range r, Vec3d p) {
    uint32_t best = r.begin;
    double bd = std::numeric_limits<double>::max();
    for (uint32_t i = r.begin; i < r.end; ++i) {
        const Vec3d d = sub(to3d(lv.pos[i]), p);
        const double d2 = dot(d, d);
        if (d2 < bd) bd = d2, best = i;
    }
    return best;
}

}  // namespace

plan::Camera blend_cameras(const plan::Camera& a, const plan::Camera& b, double e, const plan::GenomeFrame& gf) {
    plan::Camera c = b;
    c.target = lerp(a.target, b.target, e);
    const Vec3d dir = slerp(normalise(sub(a.eye, a.target)), normalise(sub(b.eye, b.target)), e);
    c.distance_nm = std::exp(std::log(std::max(a.distance_nm, 1e-6)) * (1 - e) + std::log(std::max(b.distance_nm, 1e-6)) * e);
    c.eye = add(c.target, mul(dir, c.distance_nm));
    for (int k = 0; k < 2; ++k) c.near_fade_nm[k] = a.near_fade_nm[k] + (b.near_fade_nm[k] - a.near_fade_nm[k]) * e;
    c.onto_nucleotide = static_cast<float>(a.onto_nucleotide + (b.onto_nucleotide - a.onto_nucleotide) * e);
    plan::fit_clip_planes(c, gf);
    return c;
}

Navigator::Navigator(const Genome&, const plan::Focus& focus, double s, NavTuning tuning)
    : tuning_(tuning), focus_(focus), scale_(std::clamp(s, 0.0, kTop)), goal_(scale_) {}

void Navigator::zoom(double notches, bool fine) {
    if (anim_) {
        goal_ = scale_;
        anim_.reset();
    }
    goal_ = std::clamp(goal_ + notches * tuning_.wheel_step * (fine ? tuning_.fine_factor : 1.0), 0.0, kTop);
}

void Navigator::orbit(double dx_px, double dy_px) {
    // The azimuth turns about the vertical: seen from a steep line of sight
    // that moves the view by the azimuth times the cosine of the elevation,
    // so the azimuth step is divided by it (up to 4x) and a pixel turns the
    // picture by the same angle at any elevation.
    const double steep = std::max(std::cos(view_elevation_), kMinOrbitCos);
    azimuth_ -= dx_px * tuning_.orbit_deg_per_px / steep;
    azimuth_ = std::remainder(azimuth_, 360.0);
    elevation_ = std::clamp(elevation_ + dy_px * tuning_.orbit_deg_per_px, -tuning_.max_elevation_deg, tuning_.max_elevation_deg);
}

void Navigator::pan(double dx_px, double dy_px, int height_px) {
    if (height_px <= 0 || view_height_nm_ <= 0) return;
    const double nm_per_px = view_height_nm_ / height_px;
    pan_nm_ = add(pan_nm_, add(mul(right_, -dx_px * nm_per_px), mul(up_, dy_px * nm_per_px)));
}

void Navigator::end_pan(const Genome& g, const scale::ScaleParams& p) {
    if (length(pan_nm_) <= 0) return;
    const plan::Camera now = camera_now(g, p);
    const Vec3d centre = now.target;
    const double s = std::clamp(scale_ + offset_, 0.0, kTop);
    const LevelId want = s < kFiberFromScale ? LevelId::Chromosome : s < kNucleosomeFromScale ? LevelId::Fiber : LevelId::Nucleosome;
    const LevelId at = available(g, want);
    // The nearest element of the active level: a fiber among all fibers,
    // a nucleosome on the nearest fiber and its neighbours.
    const LevelId coarse = at == LevelId::Nucleosome ? LevelId::Fiber : at;
    const Level& cl = g.level(coarse);
    uint32_t e = nearest_in(cl, {0, static_cast<uint32_t>(cl.size())}, centre);
    if (at == LevelId::Nucleosome) {
        const uint32_t c = chromosome_of(g, coarse, e);
        const Range fibers = descendants(g, LevelId::Chromosome, c, LevelId::Fiber);
        const uint32_t f0 = std::max(fibers.begin, e > kNearbyFibers ? e - kNearbyFibers : 0);
        const uint32_t f1 = std::min(fibers.end, e + kNearbyFibers + 1);
        const Range nucs{descendants(g, LevelId::Fiber, f0, LevelId::Nucleosome).begin,
                         descendants(g, LevelId::Fiber, f1 - 1, LevelId::Nucleosome).end};
        e = nearest_in(g.level(LevelId::Nucleosome), nucs, centre);
    }
    const uint32_t c = chromosome_of(g, at, e);
    plan::FocusSpec spec{g.chromosomes[c].name, g.chromosomes[c].copy_index,
                         at == LevelId::Chromosome ? -1 : static_cast<int64_t>(genomic_range(g, at, e).begin)};
    const plan::Focus next = plan::resolve_focus(g, spec, p);
    // Keep the direction the camera looks in, and its distance to the new focus.
    const Vec3d dir = normalise(sub(now.eye, now.target));
    const Vec3d point = next.nucleosome && s >= kNucleosomeFromScale ? next.nucleosome_point : next.point;
    const plan::GenomeFrame gf = plan::genome_frame(g);
    const double d = std::max(1e-3, length(sub(now.eye, point)));
    const double new_scale = scale::scale_for_distance(d, p.fov_deg, 2 * gf.radius_nm);
    double az = 0, el = 0;
    plan::orbit_for_direction(plan::base_view_dir(next, new_scale), dir, az, el);
    flight_ = Flight{now, 0};
    focus_ = next;
    pan_nm_ = {};
    azimuth_ = az - p.azimuth_deg;
    elevation_ = std::clamp(el - p.elevation_deg, -tuning_.max_elevation_deg, tuning_.max_elevation_deg);
    anim_.reset();
    scale_ = goal_ = new_scale;
}

std::optional<ClickTarget> Navigator::click_target(const Genome& g, const frame::PickResult& hit) const {
    if (!hit.hit() || hit.chromosome >= g.chromosomes.size()) return std::nullopt;
    const double s = std::clamp(scale_ + offset_, 0.0, kTop);
    ClickTarget t;
    t.chromosome = hit.chromosome;
    if (s < kFiberFromScale) {
        t.level = LevelId::Chromosome;
        t.element = hit.chromosome;
        return t;
    }
    const LevelId want = s < kNucleosomeFromScale ? LevelId::Fiber : LevelId::Nucleosome;
    t.level = static_cast<LevelId>(std::min(static_cast<int>(available(g, want)), static_cast<int>(hit.level)));
    t.element = ancestor(g, hit.level, hit.element, t.level);
    const bool base = hit.what == frame::PickResult::What::Nucleotide || hit.what == frame::PickResult::What::Atom;
    t.bp = t.level == LevelId::Nucleosome && base ? hit.bp : genomic_range(g, t.level, t.element).begin;
    if (t.level == LevelId::Chromosome) t.bp = -1;
    return t;
}

void Navigator::highlight(plan::RenderPlan& rp, const Genome& g, const ClickTarget& t, float amount) {
    for (auto& l : rp.layers) {
        if (static_cast<int>(l.instances) < static_cast<int>(t.level)) continue;
        l.highlight = {descendants(g, t.level, t.element, l.instances)};
        l.highlight_amount = amount;
    }
}

bool Navigator::click(const Genome& g, const frame::PickResult& hit, const scale::ScaleParams& p) {
    const auto t = click_target(g, hit);
    if (!t) return false;
    const Chromosome& c = g.chromosomes[t->chromosome];
    focus_on(g, plan::FocusSpec{c.name, c.copy_index, t->bp}, p);
    return true;
}

void Navigator::focus_on(const Genome& g, const plan::FocusSpec& spec, const scale::ScaleParams& p, double min_scale) {
    plan::Focus next = plan::resolve_focus(g, spec, p);  // throws before anything changes
    start_flight(g, p);
    focus_ = std::move(next);
    if (scale_goal() < min_scale) go_to_scale(min_scale);
}

void Navigator::home() {
    azimuth_ = elevation_ = 0;
    go_to_scale(0);
}

void Navigator::go_to_scale(double s) {
    s = std::clamp(s, 0.0, kTop);
    const double duration = std::clamp(std::abs(s - scale_) * tuning_.level_s_per_level, kMinLevelFlight_s, kMaxLevelFlight_s);
    anim_ = ScaleAnim{scale_, s, 0, duration};
}

void Navigator::set_scale(double s) {
    anim_.reset();
    scale_ = goal_ = std::clamp(s, 0.0, kTop);
}

void Navigator::start_flight(const Genome& g, const scale::ScaleParams& p) {
    flight_ = Flight{camera_now(g, p), 0};
    pan_nm_ = {};
}

bool Navigator::update(double dt) {
    dt = std::max(0.0, dt);
    bool moving = false;
    if (anim_) {
        anim_->t += dt;
        const double u = anim_->duration > 0 ? std::min(1.0, anim_->t / anim_->duration) : 1.0;
        scale_ = goal_ = anim_->from + (anim_->to - anim_->from) * smoothstep01(u);
        if (u >= 1) anim_.reset();
        moving = true;
    } else if (std::abs(goal_ - scale_) > kSettle) {
        const double k = 1 - std::exp(-dt / tuning_.zoom_time_s);
        scale_ += (goal_ - scale_) * k;
        if (std::abs(goal_ - scale_) <= kSettle) scale_ = goal_;
        moving = true;
    }
    if (flight_) {
        flight_->t += dt;
        if (flight_->t >= tuning_.fly_s) flight_.reset();
        moving = true;
    }
    return moving;
}

bool Navigator::animating() const { return anim_ || flight_ || std::abs(goal_ - scale_) > kSettle; }

plan::Camera Navigator::camera_now(const Genome& g, const scale::ScaleParams& p) const { return plan(g, p).camera; }

plan::RenderPlan Navigator::hover_plan(const Genome& g, const scale::ScaleParams& p, const std::optional<ClickTarget>& hover) const {
    plan::RenderPlan rp = plan(g, p);
    if (hover) highlight(rp, g, *hover, kHoverHighlight);
    return rp;
}

plan::RenderPlan Navigator::plan(const Genome& g, const scale::ScaleParams& p) const {
    scale::ScaleParams q = p;
    q.azimuth_deg += azimuth_;
    q.elevation_deg += elevation_;
    plan::RenderPlan rp = plan::build_plan(g, scale_, offset_, focus_, q);
    plan::Camera& c = rp.camera;
    c.eye = add(c.eye, pan_nm_);
    c.target = add(c.target, pan_nm_);
    if (flight_) c = blend_cameras(flight_->from, c, smoothstep01(flight_->t / tuning_.fly_s), rp.genome_frame);
    else plan::fit_clip_planes(c, rp.genome_frame);
    const Vec3d fwd = normalise(sub(c.target, c.eye));
    right_ = normalise(cross(fwd, c.up));
    up_ = cross(right_, fwd);
    view_height_nm_ = 2 * c.distance_nm * std::tan(c.fov_deg * M_PI / 360);
    view_elevation_ = std::asin(std::clamp(-fwd.y, -1.0, 1.0));
    return rp;
}

plan::FocusSpec Navigator::focus_spec(const Genome& g) const {
    const Chromosome& c = g.chromosomes[focus_.chromosome];
    int64_t bp = genomic_range(g, focus_.strand_level, focus_.element).begin;
    if (focus_.nucleosome) bp = genomic_range(g, LevelId::Nucleosome, *focus_.nucleosome).begin;
    return {c.name, c.copy_index, bp};
}

}  // namespace st::app
