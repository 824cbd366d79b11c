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

private:
    double origin_[3];
    double rot_[9];  // world -> view rotation, row-major
    double near_, far_, tan_x_, tan_y_, kx_, ky_;
};

// Runs of elements of level l inside scope r whose parent's bounding sphere
// (g.bounds of the coarser level; the chromosome level tests each element)
// meets the frustum. Consecutive visible parents merge into one run.
std::vector<Range> visible_runs(const Genome& g, LevelId l, Range r, const Frustum& f);

}  // namespace st::frame
