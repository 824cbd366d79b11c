#include "core/frame/culler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace st::frame {

Frustum::Frustum(const View& v)
    : origin_{v.origin[0], v.origin[1], v.origin[2]}, near_(v.near_nm), far_(v.far_nm), tan_x_(v.tan_half_x),
      tan_y_(v.tan_half_y), px_per_tan_(v.tan_half_y > 0 ? 0.5 * v.height / v.tan_half_y : 0) {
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

std::vector<Range> visible_runs(const Genome& g, LevelId l, Range r, const Frustum& f, std::vector<float>* largest_px) {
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
            if (f.intersects(lv.pos[i], lv.radius_of(i)))
                add(i, i + 1, largest_px ? f.largest_px(lv.pos[i], lv.radius_of(i), lv.radius_of(i)) : 0);
        return runs;
    }
    const auto up = static_cast<LevelId>(static_cast<int>(l) - 1);
    const Level& lv = g.level(l);
    const auto& bounds = g.bounds[static_cast<int>(up)];
    const Level& ul = g.level(up);
    for (uint32_t p = lv.parent[r.begin]; p <= lv.parent[r.end - 1]; ++p) {
        const Range kids = children(g, up, p);
        const uint32_t a = std::max(kids.begin, r.begin), b = std::min(kids.end, r.end);
        const Vec3 c = bounds.centre.empty() ? ul.pos[p] : bounds.centre[p];
        const double rad = bounds.radius.empty() ? ul.radius_of(p) : bounds.radius[p];
        if (!f.intersects(c, rad)) continue;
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
