#include "core/frame/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/frame/culler.hpp"
#include "core/model/parallel.hpp"

namespace st::frame {
namespace {

// One sphere as the grid sees it.
struct Seen {
    float cx = 0, cy = 0;   // projected centre, pixels from the top left
    float inner = 0;        // radius of a disc around (cx, cy) inside the silhouette, pixels (0: no occluder)
    float front = 0, back = 0;  // nearest and farthest view depth of any of its points, nm
    PixelRect rect;         // every pixel its silhouette can touch (empty: off screen)
    bool whole = false;     // reaches the eye's plane: never hidden, never an occluder
    bool no_pixel = false;  // its silhouette's box holds no pixel centre: it draws nothing
};

// Whether no pixel centre of n lies inside [lo, hi] (the projection's
// units): point_sprite's test, in double and with a margin, so that what
// it drops the GPU would not draw either.
bool misses_pixel_centres(double lo, double hi, int n) {
    constexpr double kMarginPx = 0.01;
    const double lo_px = (lo * 0.5 + 0.5) * n - 0.5, hi_px = (hi * 0.5 + 0.5) * n - 0.5;
    return std::floor(hi_px + kMarginPx) < std::ceil(lo_px - kMarginPx);
}

class Projector {
public:
    // grid: the view the grid is laid out in; drawn: the frame's (the same
    // camera, perhaps fewer pixels), whose pixel centres no_pixel is about.
    Projector(const View& grid, const View& drawn)
        : v_(grid), drawn_w_(drawn.width), drawn_h_(drawn.height), frustum_(grid),
          f_(grid.tan_half_y > 0 ? 0.5 * grid.height / grid.tan_half_y : 0) {
        const View& v = grid;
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
        // The box once per axis: the grid's pixels it touches, and whether it
        // holds a pixel centre of the drawn frame.
        double lo[2], hi[2];
        const bool box = silhouette_extent(x, d, r, v_.tan_half_x, lo[0], hi[0]) && silhouette_extent(y, d, r, v_.tan_half_y, lo[1], hi[1]);
        if (!box) {
            out.rect = {0, 0, v_.width, v_.height};
        } else {
            const PixelRect rect = frustum_.box_rect(lo, hi);
            out.rect = rect.empty() ? PixelRect{} : rect;
            out.no_pixel = misses_pixel_centres(lo[0], hi[0], drawn_w_) || misses_pixel_centres(lo[1], hi[1], drawn_h_);
        }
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
    int drawn_w_, drawn_h_;
    Frustum frustum_;
    double f_;  // pixels per unit of tan off the view axis
    double rot_[9];
};

// The occlusion grid as a pyramid: level k has cells of cell << k pixels.
// An occluder writes the coarsest level where its disc still spans a few
// cells (so a large sphere costs as little as a small one); finish() pushes
// every level's depths down to the finest (a coarse cell wholly inside a
// disc has its children inside too) and then builds, level by level, the
// farthest depth of each cell's children, which a test reads at the level
// where the sphere's rectangle spans at most kTestCells cells a side.
class Grid {
public:
    Grid(int width, int height, int cell) : cell_(cell) {
        for (int k = 0; k < kLevels; ++k) {
            const int c = cell << k;
            w_[k] = (width + c - 1) / c;
            h_[k] = (height + c - 1) / c;
            near_[k].assign(static_cast<size_t>(w_[k]) * h_[k], kEmpty);
        }
    }

    // Cells wholly inside the disc take the occluder's back depth; only the
    // rows that start within [y0, y1) pixels (a thread's band: each cell of
    // every level is one band's).
    void occlude(const Seen& s, int y0 = 0, int y1 = std::numeric_limits<int>::max()) {
        int k = 0;
        while (k + 1 < kLevels && s.inner > kWriteCells * static_cast<float>(cell_ << k)) ++k;
        const auto cell = static_cast<float>(cell_ << k);
        const float reach = s.inner - 0.5f * std::sqrt(2.0f) * cell;  // cell centres this near: the whole cell inside
        if (reach <= 0) return;
        const int i0 = std::max(0, static_cast<int>(std::ceil((s.cx - reach) / cell - 0.5f)));
        const int i1 = std::min(w_[k] - 1, static_cast<int>(std::floor((s.cx + reach) / cell - 0.5f)));
        const int c = cell_ << k, band0 = (y0 + c - 1) / c, band1 = y1 / c + (y1 % c != 0 ? 1 : 0) - 1;
        const int j0 = std::max({0, band0, static_cast<int>(std::ceil((s.cy - reach) / cell - 0.5f))});
        const int j1 = std::min({h_[k] - 1, band1, static_cast<int>(std::floor((s.cy + reach) / cell - 0.5f))});
        const float reach2 = reach * reach;
        std::vector<float>& z = near_[k];
        for (int j = j0; j <= j1; ++j) {
            const float dy = (static_cast<float>(j) + 0.5f) * cell - s.cy;
            for (int i = i0; i <= i1; ++i) {
                const float dx = (static_cast<float>(i) + 0.5f) * cell - s.cx;
                if (dx * dx + dy * dy > reach2) continue;
                float& v = z[static_cast<size_t>(j) * w_[k] + i];
                v = std::min(v, s.back);
            }
        }
    }

    void finish() {
        for (int k = kLevels - 1; k > 0; --k)  // down: a child is as near as its parent says
            for (int j = 0; j < h_[k - 1]; ++j)
                for (int i = 0; i < w_[k - 1]; ++i) {
                    float& v = near_[k - 1][static_cast<size_t>(j) * w_[k - 1] + i];
                    v = std::min(v, near_[k][static_cast<size_t>(j / 2) * w_[k] + i / 2]);
                }
        far_[0] = near_[0];
        for (int k = 1; k < kLevels; ++k) {  // up: the farthest of the children
            far_[k].assign(static_cast<size_t>(w_[k]) * h_[k], -kEmpty);
            for (int j = 0; j < h_[k - 1]; ++j)
                for (int i = 0; i < w_[k - 1]; ++i) {
                    float& v = far_[k][static_cast<size_t>(j / 2) * w_[k] + i / 2];
                    v = std::max(v, far_[k - 1][static_cast<size_t>(j) * w_[k - 1] + i]);
                }
        }
    }

    // Whether every cell the sphere's silhouette can touch is nearer than its front.
    bool hidden(const Seen& s) const {
        if (s.whole || s.rect.empty()) return false;
        int k = 0;
        while (k + 1 < kLevels && ((s.rect.x1 - 1) / (cell_ << k) - s.rect.x0 / (cell_ << k) >= kTestCells ||
                                   (s.rect.y1 - 1) / (cell_ << k) - s.rect.y0 / (cell_ << k) >= kTestCells))
            ++k;
        const int c = cell_ << k;
        const std::vector<float>& z = far_[k];
        for (int j = s.rect.y0 / c; j <= (s.rect.y1 - 1) / c; ++j)
            for (int i = s.rect.x0 / c; i <= (s.rect.x1 - 1) / c; ++i)
                if (!(z[static_cast<size_t>(j) * w_[k] + i] < s.front)) return false;
        return true;
    }

private:
    static constexpr int kLevels = 8;
    static constexpr float kWriteCells = 4;  // an occluder's disc radius in cells of the level it writes
    static constexpr int kTestCells = 8;     // a test's rectangle spans at most this many cells a side (+1)
    static constexpr float kEmpty = std::numeric_limits<float>::infinity();
    int cell_;
    int w_[kLevels], h_[kLevels];
    std::vector<float> near_[kLevels], far_[kLevels];
};

// Whether a sphere is certainly drawn as a point sprite no larger than
// max_px: its rectangle (its silhouette with the 2 px margin, which covers
// the sprite's 2% and quarter pixel) fits, away from the viewport's edge
// (where a sprite is recentred and grown).
bool sprite_sized(const Seen& s, const View& v, float max_px) {
    if (s.whole || s.rect.empty()) return false;
    if (s.rect.x0 <= 0 || s.rect.y0 <= 0 || s.rect.x1 >= v.width || s.rect.y1 >= v.height) return false;
    return static_cast<float>(std::max(s.rect.x1 - s.rect.x0, s.rect.y1 - s.rect.y0)) <= max_px;
}

}  // namespace

OcclusionStats cull_occluded(const View& v, Layer& l, const OcclusionParams& p) {
    OcclusionStats stats;
    if (v.width <= 0 || v.height <= 0 || p.cell_px < 1) return stats;
    std::vector<SphereDraw*> draws;
    size_t count = 0;
    for (SphereDraw& d : l.spheres) {
        d.visible.clear();
        d.visible_large.clear();
        d.occlusion_culled = false;
        d.occlusion_max_px = p.max_sphere_px;
        if (d.runs.empty()) continue;
        draws.push_back(&d);
        for (const Range& r : d.runs) count += r.size();
    }
    if (draws.empty() || count > p.max_spheres) return stats;

    // A small frame (a motion frame) is tested on a finer grid of the same
    // camera: what hides behind occluders does not depend on the pixels, and
    // spheres of a pixel or two occlude nothing on a grid of their own size.
    const int fine = std::max(1, (p.min_grid_width_px + v.width - 1) / v.width);
    View gv = v;
    gv.width = v.width * fine, gv.height = v.height * fine;
    const Projector proj(gv, v);
    // Every sphere of the runs in one flat list (draw by draw, run by run),
    // projected on the threads, each its own slice.
    struct Item {
        const SphereInstance* s;
        bool occluder;
        bool sprite_run;  // its run's bound fits a sprite: every sphere of it is one, at the edge too
    };
    std::vector<Item> items;
    items.reserve(count);
    std::vector<size_t> first_of(draws.size() + 1, 0);  // draw k: items [first_of[k], first_of[k + 1])
    for (size_t k = 0; k < draws.size(); ++k) {
        const SphereDraw& d = *draws[k];
        // Partial coverage (a fading draw or its faded ends) is a screen door: not an occluder.
        const bool occluders = d.alpha >= 1 && d.fade.ends <= 0;
        for (size_t run = 0; run < d.runs.size(); ++run) {
            const bool sprites = run < d.run_largest_px.size() && d.run_largest_px[run] <= p.max_sphere_px;
            for (uint32_t i = d.runs[run].begin; i < d.runs[run].end; ++i)
                items.push_back({&d.block->items[i - d.block->range.begin], occluders, sprites});
        }
        first_of[k + 1] = items.size();
    }
    const size_t threads = items.size() < p.parallel_min_spheres ? 1 : p.threads > 0 ? p.threads : worker_count(kCullThreads);
    std::vector<Seen> seen(items.size());
    std::vector<double> areas(threads, 0.0);
    for_chunks(items.size(), threads, [&](size_t t, size_t a, size_t b) {
        double area = 0;
        for (size_t j = a; j < b; ++j) {
            seen[j] = proj.see(*items[j].s, items[j].occluder);
            area += static_cast<double>(seen[j].rect.area());
        }
        areas[t] = area;
    });
    double area = 0;
    for (double x : areas) area += x;
    const double screen = (l.screen ? static_cast<double>(l.screen->area()) : static_cast<double>(v.width) * v.height) * fine * fine;
    if (screen <= 0 || area < p.min_overdraw * screen) return stats;

    // Each thread writes the grid's rows of its band of the picture.
    Grid grid(gv.width, gv.height, p.cell_px);
    const int band = (gv.height + static_cast<int>(threads) - 1) / static_cast<int>(threads);
    run_chunks(threads, [&](size_t t) {
        const int y0 = static_cast<int>(t) * band, y1 = t + 1 == threads ? std::numeric_limits<int>::max() : y0 + band;
        for (const Seen& x : seen) grid.occlude(x, y0, y1);
    });
    grid.finish();
    // Every sphere is tested; those too large for a sprite are kept apart
    // (drawn as quads). Large ones hidden are many where spheres are large
    // and dense (at the chromosome-with-detail level a third of the spheres
    // are left), and each costs thousands of fragments.
    enum Verdict : uint8_t { kHidden, kKeep, kLarge };
    std::vector<uint8_t> verdict(items.size());
    for_chunks(items.size(), threads, [&](size_t, size_t a, size_t b) {
        for (size_t j = a; j < b; ++j) {
            const Seen& x = seen[j];
            if (x.rect.empty() && !x.whole) verdict[j] = kHidden;  // off screen
            else if (x.no_pixel) verdict[j] = kHidden;             // between pixel centres
            else if (grid.hidden(x)) verdict[j] = kHidden;
            else if (!items[j].sprite_run && !sprite_sized(x, gv, p.max_sphere_px * static_cast<float>(fine))) verdict[j] = kLarge;
            else verdict[j] = kKeep;
        }
    });
    for (size_t k = 0; k < draws.size(); ++k) {
        SphereDraw& d = *draws[k];
        size_t hidden = 0;
        std::vector<uint32_t> keep, large;
        keep.reserve(first_of[k + 1] - first_of[k]);
        for (size_t j = first_of[k]; j < first_of[k + 1]; ++j) {
            const auto index = static_cast<uint32_t>(items[j].s - d.block->items.data());
            if (verdict[j] == kHidden) ++hidden;
            else if (verdict[j] == kLarge) large.push_back(index);
            else keep.push_back(index);
        }
        stats.tested += first_of[k + 1] - first_of[k];
        stats.hidden += hidden;
        if (hidden > 0) d.visible = std::move(keep), d.visible_large = std::move(large), d.occlusion_culled = true;
    }
    return stats;
}

}  // namespace st::frame
