#include "core/frame/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/frame/culler.hpp"

namespace st::frame {
namespace {

// One sphere as the grid sees it.
struct Seen {
    float cx = 0, cy = 0;   // projected centre, pixels from the top left
    float inner = 0;        // radius of a disc around (cx, cy) inside the silhouette, pixels (0: no occluder)
    float front = 0, back = 0;  // nearest and farthest view depth of any of its points, nm
    PixelRect rect;         // every pixel its silhouette can touch (empty: off screen)
    bool whole = false;     // reaches the eye's plane: never hidden, never an occluder
};

class Projector {
public:
    explicit Projector(const View& v) : v_(v), frustum_(v), f_(v.tan_half_y > 0 ? 0.5 * v.height / v.tan_half_y : 0) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) rot_[i * 3 + j] = v.view[static_cast<size_t>(j * 4 + i)];
    }

    Seen see(const SphereInstance& s, bool occluder) const {
        Seen out;
        const double p[3] = {s.x - v_.origin[0], s.y - v_.origin[1], s.z - v_.origin[2]};
        const double x = rot_[0] * p[0] + rot_[1] * p[1] + rot_[2] * p[2];
        const double y = rot_[3] * p[0] + rot_[4] * p[1] + rot_[5] * p[2];
        const double d = -(rot_[6] * p[0] + rot_[7] * p[1] + rot_[8] * p[2]);
        const double r = s.r;
        out.front = static_cast<float>(d - r);
        if (d - r <= v_.near_nm) {
            out.whole = true;  // cut by the section or around the eye
            return out;
        }
        frustum_.extend(out.rect, {s.x, s.y, s.z}, r);
        out.cx = static_cast<float>((x / (d * v_.tan_half_x) * 0.5 + 0.5) * v_.width);
        out.cy = static_cast<float>((0.5 - y / (d * v_.tan_half_y) * 0.5) * v_.height);
        // A full-size sphere (beyond the near fade) occludes: the cone of
        // rays that meet it has half-angle asin(r / D) about its centre, and
        // its image holds the disc of radius 2 tan(half-angle / 2) around the
        // projected centre (tan is convex; 5% spare for rounding).
        const double dist = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (occluder && d - r > v_.near_fade_nm[1] && dist > r) {
            // Half-angle h = asin(r / D); 2 tan(h / 2) = 2 sin h / (1 + cos h).
            const double sin_h = r / dist, cos_h = std::sqrt(1 - sin_h * sin_h);
            out.inner = static_cast<float>(0.95 * 2 * sin_h / (1 + cos_h) * f_);
            // What a ray u meets first lies on the half of the sphere facing
            // along -u, so its depth is at most d + r sin(angle of u off the
            // view axis); those rays are within h of the centre's direction,
            // which is at angle a = acos(d / D) off the axis: sin(min(a + h, 90 degrees)).
            const double cos_a = std::min(1.0, d / dist), sin_a = std::sqrt(std::max(0.0, 1 - cos_a * cos_a));
            const double cos_sum = cos_a * cos_h - sin_a * sin_h;
            const double sin_sum = cos_sum <= 0 ? 1.0 : sin_a * cos_h + cos_a * sin_h;
            out.back = static_cast<float>(d + r * sin_sum);
        }
        return out;
    }

private:
    const View& v_;
    Frustum frustum_;
    double f_;  // pixels per unit of tan off the view axis
    double rot_[9];
};

class Grid {
public:
    Grid(int width, int height, int cell)
        : cell_(cell), w_((width + cell - 1) / cell), h_((height + cell - 1) / cell),
          depth_(static_cast<size_t>(w_) * h_, std::numeric_limits<float>::infinity()) {}

    // Cells wholly inside the disc take the occluder's back depth.
    void occlude(const Seen& s) {
        const auto cell = static_cast<float>(cell_);
        const float reach = s.inner - 0.5f * std::sqrt(2.0f) * cell;  // cell centres this near: the whole cell inside
        if (reach <= 0) return;
        const int i0 = std::max(0, static_cast<int>(std::ceil((s.cx - reach) / cell - 0.5f)));
        const int i1 = std::min(w_ - 1, static_cast<int>(std::floor((s.cx + reach) / cell - 0.5f)));
        const int j0 = std::max(0, static_cast<int>(std::ceil((s.cy - reach) / cell - 0.5f)));
        const int j1 = std::min(h_ - 1, static_cast<int>(std::floor((s.cy + reach) / cell - 0.5f)));
        const float reach2 = reach * reach;
        for (int j = j0; j <= j1; ++j) {
            const float dy = (static_cast<float>(j) + 0.5f) * static_cast<float>(cell_) - s.cy;
            for (int i = i0; i <= i1; ++i) {
                const float dx = (static_cast<float>(i) + 0.5f) * static_cast<float>(cell_) - s.cx;
                if (dx * dx + dy * dy > reach2) continue;
                float& z = depth_[static_cast<size_t>(j) * w_ + i];
                z = std::min(z, s.back);
            }
        }
    }

    // Whether every cell the sphere's silhouette can touch is nearer than its front.
    bool hidden(const Seen& s) const {
        if (s.whole || s.rect.empty()) return false;
        const int i0 = s.rect.x0 / cell_, i1 = (s.rect.x1 - 1) / cell_;
        const int j0 = s.rect.y0 / cell_, j1 = (s.rect.y1 - 1) / cell_;
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                if (!(depth_[static_cast<size_t>(j) * w_ + i] < s.front)) return false;
        return true;
    }

private:
    int cell_, w_, h_;
    std::vector<float> depth_;
};

bool small_spheres(const SphereDraw& d, float max_px) {
    if (d.runs.empty() || d.run_largest_px.size() != d.runs.size()) return false;
    return std::all_of(d.run_largest_px.begin(), d.run_largest_px.end(), [&](float px) { return px <= max_px; });
}

}  // namespace

OcclusionStats cull_occluded(const View& v, Layer& l, const OcclusionParams& p) {
    OcclusionStats stats;
    if (v.width <= 0 || v.height <= 0 || p.cell_px < 1) return stats;
    std::vector<SphereDraw*> draws;
    size_t count = 0;
    for (SphereDraw& d : l.spheres) {
        d.visible.clear();
        d.occlusion_culled = false;
        if (!small_spheres(d, p.max_sphere_px)) continue;
        draws.push_back(&d);
        for (const Range& r : d.runs) count += r.size();
    }
    if (draws.empty() || count > p.max_spheres) return stats;

    const Projector proj(v);
    std::vector<std::vector<Seen>> seen(draws.size());
    double area = 0;
    for (size_t k = 0; k < draws.size(); ++k) {
        const SphereDraw& d = *draws[k];
        // Partial coverage (a fading draw or its faded ends) is a screen door: not an occluder.
        const bool occluders = d.alpha >= 1 && d.fade.ends <= 0;
        seen[k].reserve(count);
        for (const Range& r : d.runs)
            for (uint32_t i = r.begin; i < r.end; ++i) {
                seen[k].push_back(proj.see(d.block->items[i - d.block->range.begin], occluders));
                area += static_cast<double>(seen[k].back().rect.area());
            }
    }
    const double screen = l.screen ? static_cast<double>(l.screen->area()) : static_cast<double>(v.width) * v.height;
    if (screen <= 0 || area < p.min_overdraw * screen) return stats;

    Grid grid(v.width, v.height, p.cell_px);
    for (const auto& s : seen)
        for (const Seen& x : s) grid.occlude(x);
    for (size_t k = 0; k < draws.size(); ++k) {
        SphereDraw& d = *draws[k];
        size_t at = 0, hidden = 0;
        std::vector<uint32_t> keep;
        keep.reserve(seen[k].size());
        for (const Range& r : d.runs)
            for (uint32_t i = r.begin; i < r.end; ++i, ++at) {
                if (grid.hidden(seen[k][at])) ++hidden;
                else keep.push_back(i - d.block->range.begin);
            }
        stats.tested += at;
        stats.hidden += hidden;
        if (hidden > 0) d.visible = std::move(keep), d.occlusion_culled = true;
    }
    return stats;
}

}  // namespace st::frame
