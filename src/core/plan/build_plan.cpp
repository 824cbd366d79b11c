// The scale model: from a scale value to the layers of one frame, following
// Table 1 (data level, colouring, scope) and the three phases of visual scale
// embedding (flatten S(N), blend in S(N+1) inside its parents, fade out S(N)).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "core/plan/plan.hpp"

namespace st::plan {
namespace {

using scale::DataSource;
using scale::Scope;
using scale::Semantic;
using scale::Transition;

double ramp(double t, double a, double b) {
    if (b <= a) return t >= b ? 1.0 : 0.0;
    return std::clamp((t - a) / (b - a), 0.0, 1.0);
}

// The genome level whose elements a data source is drawn at.
LevelId instance_level(DataSource d) {
    switch (d) {
        case DataSource::Chromosome: return LevelId::Chromosome;
        case DataSource::Locus: return LevelId::Locus;
        case DataSource::Fiber: return LevelId::Fiber;
        default: return LevelId::Nucleosome;  // nucleosomes, and the template on them
    }
}

Vec3d to3d(Vec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

FocusSpec parse_focus(const std::string& text) {
    FocusSpec f;
    std::string s = text;
    const size_t colon = s.find(':');
    if (colon != std::string::npos) {
        std::string pos = s.substr(colon + 1);
        pos.erase(std::remove(pos.begin(), pos.end(), ','), pos.end());
        if (pos.empty() || !std::all_of(pos.begin(), pos.end(), ::isdigit))
            throw std::invalid_argument("focus position '" + s.substr(colon + 1) + "' is not a number of base pairs");
        f.bp = std::stoll(pos);
        s = s.substr(0, colon);
    }
    const size_t hash = s.find('#');
    if (hash != std::string::npos) {
        const std::string c = s.substr(hash + 1);
        if (c.empty() || !std::all_of(c.begin(), c.end(), ::isdigit))
            throw std::invalid_argument("focus copy '" + c + "' is not a number");
        f.copy_index = static_cast<uint16_t>(std::stoi(c));
        s = s.substr(0, hash);
    }
    if (!s.empty() && s.rfind("chr", 0) != 0) s = "chr" + s;
    f.chromosome = s;
    return f;
}

Focus resolve_focus(const Genome& g, const FocusSpec& spec, const scale::ScaleParams& p) {
    Focus f;
    if (g.chromosomes.empty()) throw std::invalid_argument("the genome has no chromosomes");
    if (!spec.chromosome.empty()) {
        const auto c = find_chromosome(g, spec.chromosome, spec.copy_index);
        if (!c) throw std::invalid_argument(fmt::format("no chromosome {} (copy {}) in this genome", spec.chromosome, spec.copy_index));
        f.chromosome = *c;
    }
    // The strand lives at the fiber level, or at the finest level above it.
    f.strand_level = std::min(LevelId::Fiber, g.finest());
    const Range fibers = descendants(g, LevelId::Chromosome, f.chromosome, f.strand_level);
    if (fibers.size() == 0) throw std::invalid_argument("the focus chromosome has no elements");
    if (spec.bp >= 0) {
        const auto e = element_at(g, f.chromosome, static_cast<uint32_t>(std::min<int64_t>(spec.bp, 0xFFFFFFFF)), f.strand_level);
        if (!e) {
            const Range r = genomic_range(g, LevelId::Chromosome, f.chromosome);
            throw std::invalid_argument(fmt::format("{}:{} is not covered by this genome ({} spans {}-{})", g.chromosomes[f.chromosome].name,
                                                    spec.bp, g.chromosomes[f.chromosome].name, r.begin, r.end));
        }
        f.element = *e;
    } else {
        // The paper: the focus point is the median of the chromosome's fiber positions.
        f.element = fibers.begin + fibers.size() / 2;
    }
    const auto n = static_cast<uint32_t>(p.strand_fibers);
    uint32_t b = f.element >= fibers.begin + n / 2 ? f.element - n / 2 : fibers.begin;
    b = std::min(b, fibers.end > n ? std::max(fibers.begin, fibers.end - n) : fibers.begin);
    f.strand = {b, std::min(fibers.end, b + n)};
    f.point = to3d(g.level(f.strand_level).pos[f.element]);
    return f;
}

RenderPlan build_plan(const Genome& g, double s, double offset, const Focus& focus, const scale::ScaleParams& p) {
    RenderPlan plan;
    const double top = scale::kSemanticCount - 1;
    plan.camera_scale = std::clamp(s, 0.0, top);
    plan.offset = offset;
    plan.scale = std::clamp(plan.camera_scale + offset, 0.0, top);
    const int k = std::min(static_cast<int>(std::floor(plan.scale)), scale::kSemanticCount - 1);
    plan.level = static_cast<Semantic>(k);
    plan.t = plan.scale - k;
    plan.transition = plan.t > 0 ? scale::info(plan.level).to_next : Transition::None;
    plan.focus = focus;

    // Camera: looks at the focus (at the nucleus centre when far out) from a
    // distance that the camera scale gives; near/far and speed follow it.
    Camera& cam = plan.camera;
    cam.fov_deg = p.fov_deg;
    cam.distance_nm = scale::distance_for_scale(plan.camera_scale, p.fov_deg);
    const double w = std::clamp(plan.camera_scale / 1.5, 0.0, 1.0);
    const double sw = w * w * (3 - 2 * w);
    cam.target = {focus.point.x * sw, focus.point.y * sw, focus.point.z * sw};
    // The view direction: from the nucleus centre out through the focus (so
    // that the camera stays outside the nucleus while all chromosomes are
    // shown), turned by the user's azimuth and elevation.
    const double az = p.azimuth_deg * M_PI / 180, el = p.elevation_deg * M_PI / 180;
    Vec3d base{0, 0, 1};
    const double fr = std::sqrt(focus.point.x * focus.point.x + focus.point.y * focus.point.y + focus.point.z * focus.point.z);
    if (fr > 1.0) base = {focus.point.x / fr, focus.point.y / fr, focus.point.z / fr};
    // Rotate base by the azimuth about the vertical axis, then tilt it up by the elevation.
    Vec3d d1{base.x * std::cos(az) + base.z * std::sin(az), base.y, -base.x * std::sin(az) + base.z * std::cos(az)};
    const double hl = std::sqrt(d1.x * d1.x + d1.z * d1.z);
    const double cur_el = std::atan2(d1.y, hl);
    const double new_el = std::clamp(cur_el + el, -1.3, 1.3);
    const double hx = hl > 1e-9 ? d1.x / hl : 0, hz = hl > 1e-9 ? d1.z / hl : 1;
    const Vec3d dir{std::cos(new_el) * hx, std::sin(new_el), std::cos(new_el) * hz};
    cam.eye = {cam.target.x + dir.x * cam.distance_nm, cam.target.y + dir.y * cam.distance_nm,
               cam.target.z + dir.z * cam.distance_nm};
    cam.up = {0, 1, 0};
    // Near and far planes cut a section around the focus: the whole nucleus
    // while every chromosome is shown, then a slab whose depth follows the
    // view height (like an optical section), so that the focus is not hidden
    // behind the chromosomes in front of it and distant detail gives way to
    // the white background (the paper's second canvas).
    const double scene = 0.5 * scale::kNucleusDiameterNm * 1.3;
    const double height = 2 * cam.distance_nm * std::tan(p.fov_deg * M_PI / 360);
    // The far side goes first (from the nucleus level on, what lies behind the
    // focus is hidden anyway), the near side from the chromosome level on.
    const double slab = std::min(scene, 0.2 * height);
    auto lerp_log = [](double a, double b, double f) { return std::exp(std::log(a) * (1 - f) + std::log(b) * f); };
    const double behind = lerp_log(scene, slab, std::clamp(plan.camera_scale, 0.0, 1.0));
    const double in_front = lerp_log(scene, slab, std::clamp(plan.camera_scale - 1.0, 0.0, 1.0));
    cam.near_nm = std::max(cam.distance_nm * 0.02, cam.distance_nm - in_front);
    cam.far_nm = cam.distance_nm + behind;
    cam.move_speed_nm_s = 0.5 * cam.distance_nm;

    // One layer for a semantic level, with its scope and colouring.
    auto make_layer = [&](Semantic sem) -> std::optional<Layer> {
        const auto& row = scale::info(sem);
        Layer l{};
        l.semantic = sem;
        l.source = row.data;
        l.instances = instance_level(row.data);
        l.colouring = l.colouring_to = row.colouring;
        l.outline = row.outline;
        l.links = row.links;
        l.needs_template = row.data == DataSource::Nucleotide || row.data == DataSource::Atom;
        if (!g.has(l.instances)) {
            plan.notes.push_back(fmt::format("{}: this genome has no {} level", row.name, level_name(l.instances)));
            return std::nullopt;
        }
        const uint32_t n = static_cast<uint32_t>(g.level(l.instances).size());
        switch (row.scope) {
            case Scope::All: l.ranges = {{0, n}}; break;
            case Scope::FocusChromosome: l.ranges = {descendants(g, LevelId::Chromosome, focus.chromosome, l.instances)}; break;
            case Scope::FocusStrand: {
                const Range a = descendants(g, focus.strand_level, focus.strand.begin, l.instances);
                const Range b = descendants(g, focus.strand_level, focus.strand.end - 1, l.instances);
                l.ranges = {{a.begin, b.end}};
                l.fade_ends = static_cast<uint32_t>(std::lround(p.strand_fade * (b.end - a.begin)));
                break;
            }
        }
        // What will be in focus next: the next narrower scope along the journey.
        Scope next_scope = row.scope;
        for (int k2 = static_cast<int>(sem) + 1; k2 < scale::kSemanticCount && next_scope == row.scope; ++k2)
            next_scope = scale::info(static_cast<Semantic>(k2)).scope;
        if (p.highlight > 0 && next_scope != row.scope) {
            if (next_scope == Scope::FocusChromosome)
                l.highlight = {descendants(g, LevelId::Chromosome, focus.chromosome, l.instances)};
            else if (next_scope == Scope::FocusStrand && l.instances >= focus.strand_level)
                l.highlight = {{descendants(g, focus.strand_level, focus.strand.begin, l.instances).begin,
                                descendants(g, focus.strand_level, focus.strand.end - 1, l.instances).end}};
            l.highlight_amount = static_cast<float>(p.highlight);
        }
        if (row.colouring == scale::Colouring::Single) l.highlight.clear();
        // SSAO radius follows the scale: a few radii of the elements drawn.
        const Level& lv = g.level(l.instances);
        double r = lv.uniform_radius;
        if (!lv.radius.empty()) {
            double sum = 0;
            const size_t step = std::max<size_t>(1, lv.radius.size() / 1024);
            size_t cnt = 0;
            for (size_t i = 0; i < lv.radius.size(); i += step, ++cnt) sum += lv.radius[i];
            r = sum / static_cast<double>(cnt);
        }
        if (l.source == DataSource::Nucleotide) r = 0.5;
        if (l.source == DataSource::Atom) r = 0.15;
        l.ssao_radius_nm = static_cast<float>(p.ssao_radius * r);
        return l;
    };

    auto cur = make_layer(plan.level);
    if (plan.transition == Transition::None || k == scale::kSemanticCount - 1) {
        if (cur) plan.layers.push_back(*cur);
        return plan;
    }
    const Semantic next_sem = static_cast<Semantic>(k + 1);
    if (plan.transition == Transition::ColourChange) {
        // The same elements, their colours blending to the next level's.
        if (cur) {
            cur->colouring_to = scale::info(next_sem).colouring;
            cur->colour_mix = static_cast<float>(ramp(plan.t, p.colour_begin, p.colour_end));
            // Links belong to the nucleosomes level only: they fade with the colour change.
            plan.layers.push_back(*cur);
        }
        return plan;
    }
    // Visual scale embedding.
    auto next = make_layer(next_sem);
    if (cur) {
        cur->flatten = static_cast<float>(ramp(plan.t, p.flatten_begin, p.flatten_end));
        cur->opacity = static_cast<float>(1 - ramp(plan.t, p.fade_out_begin, p.fade_out_end));
        cur->highlight.clear();  // the next scope is now drawn, not hinted
        if (cur->opacity > 0) plan.layers.push_back(*cur);
    }
    if (next) {
        next->opacity = static_cast<float>(ramp(plan.t, p.fade_in_begin, p.fade_in_end));
        // Only inside the screen area of its own parents in S(N), while S(N) is there.
        if (!plan.layers.empty() && plan.layers.back().semantic == plan.level) {
            const Layer& prev = plan.layers.back();
            if (next->instances == prev.instances) {
                next->mask_layer = static_cast<int>(plan.layers.size()) - 1;  // template over its own nucleosome
                next->mask_by_parent = false;
            } else if (static_cast<int>(next->instances) == static_cast<int>(prev.instances) + 1) {
                next->mask_layer = static_cast<int>(plan.layers.size()) - 1;
                next->mask_by_parent = true;
            }
        }
        if (next->opacity > 0) plan.layers.push_back(*next);
    }
    return plan;
}

}  // namespace st::plan
