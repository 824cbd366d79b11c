// Culling over flat arrays of bounding spheres (after Filament's Culler):
// a view frustum in camera-relative coordinates, and the runs of a level's
// elements whose parents' bounding spheres meet it. No GL.
#pragma once

#include <vector>

#include "core/frame/frame.hpp"

namespace st::frame {

class Frustum {
public:
    explicit Frustum(const View& v);
    // Whether a sphere (world nm) meets the frustum between near and far.
    bool intersects(Vec3 centre, double radius) const;
    // Flags for flat arrays of spheres (centres, radii; radii may be one value).
    void test(const Vec3* centres, const float* radii, float uniform_radius, size_t n, std::vector<uint8_t>& out) const;
    // An upper bound on the on-screen size (pixels) of a sphere of radius
    // `sphere` anywhere inside the bounding sphere (centre, bound): its
    // silhouette's extent at the view's corner, doubled for a sprite grown
    // at the edge (see shaders/impostor.glsl). Infinite when it may reach
    // the eye. The renderer draws spheres under its point-size limit as
    // point sprites and the rest as quads.
    double largest_px(Vec3 centre, double bound, double sphere) const;
    // The size on screen (pixels) of a sphere at `centre` on the view axis.
    double axis_px(Vec3 centre, double sphere) const;
    // Grows `r` by the pixels the silhouette of a sphere (world nm) can
    // cover, with kScreenMarginPx around it: the whole viewport for a sphere
    // that reaches behind the eye's plane. An empty `r` starts a new union.
    void extend(PixelRect& r, Vec3 centre, double radius) const;
    // The same for a sphere already in view space: x, y across the view,
    // d its depth in front of the eye (nm).
    void extend_view(PixelRect& r, double x, double y, double d, double radius) const;
    // The pixels a silhouette's box touches, with kScreenMarginPx around it
    // and clamped to the viewport (empty: off screen); lo, hi per axis in
    // the projection's units (silhouette_extent).
    PixelRect box_rect(const double lo[2], const double hi[2]) const;
    static constexpr int kScreenMarginPx = 2;
    long long screen_area() const { return static_cast<long long>(width_) * height_; }

private:
    double eye_distance(Vec3 centre) const;
    double origin_[3];
    double rot_[9];  // world -> view rotation, row-major
    double near_, far_, tan_x_, tan_y_, kx_, ky_;
    double px_per_tan_;  // pixels per unit of tan(angle) off the view axis
    int width_, height_;
};

// The silhouette's box along one view axis of a sphere a nm off the axis
// at depth d, radius r, in units of the projection (tan off the axis over
// tan_half, the half angle's); false where it reaches the eye's plane.
bool silhouette_extent(double a, double d, double r, double tan_half, double& lo, double& hi);

// Runs of elements of level l inside scope r whose parent's bounding sphere
// (g.bounds of the coarser level; the chromosome level tests each element)
// meets the frustum. Consecutive visible parents merge into one run. With
// `largest_px`, per run a bound on the size on screen of each of its
// spheres (Frustum::largest_px over its parents' bounding spheres), so that
// a renderer can draw a run as point sprites when they all fit. With
// `screen`, the visible bounding spheres' silhouettes are added to it
// (Frustum::extend).
std::vector<Range> visible_runs(const Genome& g, LevelId l, Range r, const Frustum& f, std::vector<float>* largest_px = nullptr,
                                PixelRect* screen = nullptr);

}  // namespace st::frame
