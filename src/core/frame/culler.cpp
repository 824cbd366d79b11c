#include "core/frame/culler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace st::frame {
namespace {
// visible_runs' screen rectangle: a parent whose bound covers more than
// 1/kRefineFraction of the screen adds its spheres instead, if at most kRefineMax.
constexpr long long kRefineFraction = 16;
constexpr uint32_t kRefineMax = 8192;
}  // namespace

Frustum::Frustum(const View& v)
    : origin_{v.origin[0], v.origin[1], v.origin[2]}, near_(v.near_nm), far_(v.far_nm), tan_x_(v.tan_half_x),
      tan_y_(v.tan_half_y), px_per_tan_(v.tan_half_y > 0 ? 0.5 * v.height / v.tan_half_y : 0), width_(v.width),
      height_(v.height) {
    // view is column-major: element (row i, column j) is view[j * 4 + i].
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) rot_[i * 3 + j] = v.view[static_cast<size_t>(j * 4 + i)];
    kx_ = std::sqrt(1 + tan_x_ * tan_x_);
    ky_ = std::sqrt(1 + tan_y_ * tan_y_);
}

bool Frustum::intersects(Vec3 c, double rad) const {
    const double p[3] = {c.x - origin_[0], c.y - origin_[1], c.z - origin_[2]};
    const double vx = rot_[0] * p[0] + rot_[1] * p[1] + rot_[2] * p[2];
    const double vy = rot_[3] * p[0] + rot_[4] * p[1] + rot_[5] * p[2];
    const double z = -(rot_[6] * p[0] + rot_[7] * p[1] + rot_[8] * p[2]);
    if (z + rad < near_ || z - rad > far_) return false;
    // Distance to each side plane: |v| - z tan(half angle), scaled by the plane normal's length.
    if (std::abs(vy) - z * tan_y_ > rad * ky_) return false;
    if (std::abs(vx) - z * tan_x_ > rad * kx_) return false;
    return true;
}

void Frustum::test(const Vec3* centres, const float* radii, float uniform_radius, size_t n, std::vector<uint8_t>& out) const {
    out.resize(n);
    for (size_t i = 0; i < n; ++i) out[i] = intersects(centres[i], radii ? radii[i] : uniform_radius) ? 1 : 0;
}

double Frustum::eye_distance(Vec3 c) const {
    const double p[3] = {c.x - origin_[0], c.y - origin_[1], c.z - origin_[2]};
    return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

double Frustum::largest_px(Vec3 c, double bound, double sphere) const {
    const double nearest = eye_distance(c) - bound + sphere;  // eye to a sphere's centre
    if (nearest <= sphere * 1.001) return std::numeric_limits<double>::infinity();
    const double half = std::asin(sphere / nearest);
    const double corner = std::atan(std::sqrt(tan_x_ * tan_x_ + tan_y_ * tan_y_)) + half;
    if (corner + half >= 0.5 * M_PI) return std::numeric_limits<double>::infinity();
    return 2 * (std::tan(corner + half) - std::tan(corner - half)) * px_per_tan_ + 2;
}

double Frustum::axis_px(Vec3 c, double sphere) const {
    const double d = eye_distance(c);
    return d > sphere ? 2 * std::tan(std::asin(sphere / d)) * px_per_tan_ : std::numeric_limits<double>::infinity();
}

void Frustum::extend(PixelRect& out, Vec3 c, double rad) const {
    const double p[3] = {c.x - origin_[0], c.y - origin_[1], c.z - origin_[2]};
    extend_view(out, rot_[0] * p[0] + rot_[1] * p[1] + rot_[2] * p[2], rot_[3] * p[0] + rot_[4] * p[1] + rot_[5] * p[2],
                -(rot_[6] * p[0] + rot_[7] * p[1] + rot_[8] * p[2]), rad);
}

bool silhouette_extent(double a, double d, double r, double tan_half, double& lo, double& hi) {
    const double t2 = a * a + d * d - r * r;
    const double t = t2 > 0 ? std::sqrt(t2) : 0;
    const double den0 = d * t + r * a, den1 = d * t - r * a;
    if (d <= 0 || t <= 0 || den0 <= 0 || den1 <= 0) return false;
    lo = (a * t - r * d) / den0 / tan_half, hi = (a * t + r * d) / den1 / tan_half;
    return true;
}

PixelRect Frustum::box_rect(const double lo[2], const double hi[2]) const {
    auto px = [](double ndc, int size) { return (ndc * 0.5 + 0.5) * size; };
    const double m = kScreenMarginPx;
    PixelRect s;
    s.x0 = static_cast<int>(std::max(0.0, std::floor(px(lo[0], width_) - m)));
    s.x1 = static_cast<int>(std::min<double>(width_, std::ceil(px(hi[0], width_) + m)));
    s.y0 = static_cast<int>(std::max(0.0, std::floor(height_ - px(hi[1], height_) - m)));
    s.y1 = static_cast<int>(std::min<double>(height_, std::ceil(height_ - px(lo[1], height_) + m)));
    return s;
}

void Frustum::extend_view(PixelRect& out, double x, double y, double d, double rad) const {
    // Per axis, the tangents from the eye to the sphere in the plane of
    // that axis and the view axis (as shaders/impostor.glsl's point_sprite).
    double lo[2], hi[2];
    const bool box = silhouette_extent(x, d, rad, tan_x_, lo[0], hi[0]) && silhouette_extent(y, d, rad, tan_y_, lo[1], hi[1]);
    const PixelRect s = box ? box_rect(lo, hi) : PixelRect{0, 0, width_, height_};
    if (s.empty()) return;  // off screen
    if (out.empty()) {
        out = s;
        return;
    }
    out.x0 = std::min(out.x0, s.x0), out.y0 = std::min(out.y0, s.y0);
    out.x1 = std::max(out.x1, s.x1), out.y1 = std::max(out.y1, s.y1);
}

std::vector<Range> visible_runs(const Genome& g, LevelId l, Range r, const Frustum& f, std::vector<float>* largest_px,
                                PixelRect* screen) {
    std::vector<Range> runs;
    if (largest_px) largest_px->clear();
    if (r.size() == 0) return runs;
    auto add = [&](uint32_t a, uint32_t b, double px) {
        if (a >= b) return;
        const auto bound = static_cast<float>(std::min(px, 1e30));
        if (!runs.empty() && runs.back().end == a) {
            runs.back().end = b;
            if (largest_px) largest_px->back() = std::max(largest_px->back(), bound);
        } else {
            runs.push_back({a, b});
            if (largest_px) largest_px->push_back(bound);
        }
    };
    if (l == LevelId::Chromosome) {
        const Level& lv = g.levels[0];
        for (uint32_t i = r.begin; i < r.end; ++i)
            if (f.intersects(lv.pos[i], lv.radius_of(i))) {
                add(i, i + 1, largest_px ? f.largest_px(lv.pos[i], lv.radius_of(i), lv.radius_of(i)) : 0);
                if (screen) f.extend(*screen, lv.pos[i], lv.radius_of(i));
            }
        return runs;
    }
    const auto up = static_cast<LevelId>(static_cast<int>(l) - 1);
    const Level& lv = g.level(l);
    const auto& bounds = g.bounds[static_cast<int>(up)];
    const Level& ul = g.level(up);
    for (uint32_t p = lv.parent[r.begin]; p <= lv.parent[r.end - 1]; ++p) {
        const Range kids = children(g, up, p);
        const uint32_t a = std::max(kids.begin, r.begin), b = std::min(kids.end, r.end);
        const bool bounded = !bounds.centre.empty() && !bounds.radius.empty();
        const Vec3 c = bounded ? bounds.centre[p] : ul.pos[p];
        const double rad = bounded ? bounds.radius[p] : ul.radius_of(p);
        if (!f.intersects(c, rad)) continue;
        if (screen) {
            // The parent's bound, or its spheres themselves where that bound
            // covers much of the screen and they are few (a chromosome's loci).
            PixelRect own;
            if (bounded) f.extend(own, c, rad);
            if (!bounded || (own.area() > f.screen_area() / kRefineFraction && b - a <= kRefineMax))
                for (uint32_t k = a; k < b; ++k) f.extend(*screen, lv.pos[k], lv.radius_of(k));
            else
                f.extend(*screen, c, rad);
        }
        double px = 0;
        if (largest_px) {
            float biggest = lv.uniform_radius;
            if (!lv.radius.empty())
                for (uint32_t k = a; k < b; ++k) biggest = std::max(biggest, lv.radius[k]);
            px = f.largest_px(c, rad, biggest);
        }
        add(a, b, px);
    }
    return runs;
}

}  // namespace st::frame
