// Occlusion culling (core/frame/occlusion): conservative against ray casting
// at every pixel centre, and it does cull in a dense cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/frame/build_frame.hpp"
#include "core/frame/occlusion.hpp"

using namespace st;
using st::plan::Vec3d;

namespace {

frame::View view_of(int w, int h, double fov, Vec3d eye, Vec3d target) {
    plan::Camera c;
    c.eye = eye;
    c.target = target;
    c.up = {0, 1, 0};
    c.fov_deg = fov;
    c.near_nm = 10;
    c.far_nm = 100000;
    c.distance_nm = 1000;
    return frame::make_view(c, {w, h});
}

// A cloud of n spheres of radius r around `centre` (uniform in a ball of radius extent).
std::shared_ptr<frame::InstanceBlock> cloud(size_t n, float r, double extent, Vec3d centre, uint32_t seed, bool vary) {
    auto b = std::make_shared<frame::InstanceBlock>();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_real_distribution<float> scale(0.5f, 1.5f);
    while (b->items.size() < n) {
        const double x = u(rng), y = u(rng), z = u(rng);
        if (x * x + y * y + z * z > 1) continue;
        const float rad = vary ? r * scale(rng) : r;
        b->items.push_back({static_cast<float>(centre.x + x * extent), static_cast<float>(centre.y + y * extent),
                            static_cast<float>(centre.z + z * extent), rad, 0, 0});
    }
    b->range = {0, static_cast<uint32_t>(n)};
    return b;
}

frame::Layer layer_of(std::shared_ptr<frame::InstanceBlock> b) {
    frame::Layer l;
    frame::SphereDraw d;
    d.runs = {b->range};
    d.run_largest_px = {10};
    d.block = std::move(b);
    l.spheres.push_back(std::move(d));
    return l;
}

// The index of the sphere nearest the eye along each pixel centre's ray (or -1).
std::vector<int> ray_cast(const frame::View& v, const frame::InstanceBlock& b) {
    double rot[9];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) rot[i * 3 + j] = v.view[static_cast<size_t>(j * 4 + i)];
    std::vector<std::array<double, 4>> c;  // view space
    for (const auto& s : b.items) {
        const double p[3] = {s.x - v.origin[0], s.y - v.origin[1], s.z - v.origin[2]};
        c.push_back({rot[0] * p[0] + rot[1] * p[1] + rot[2] * p[2], rot[3] * p[0] + rot[4] * p[1] + rot[5] * p[2],
                     rot[6] * p[0] + rot[7] * p[1] + rot[8] * p[2], s.r});
    }
    std::vector<int> nearest(static_cast<size_t>(v.width) * v.height, -1);
    for (int y = 0; y < v.height; ++y)
        for (int x = 0; x < v.width; ++x) {
            const double nx = ((x + 0.5) / v.width * 2 - 1) * v.tan_half_x, ny = (1 - (y + 0.5) / v.height * 2) * v.tan_half_y;
            const double len = std::sqrt(nx * nx + ny * ny + 1);
            const double u[3] = {nx / len, ny / len, -1 / len};
            double best = 1e300;
            for (size_t k = 0; k < c.size(); ++k) {
                const double bb = u[0] * c[k][0] + u[1] * c[k][1] + u[2] * c[k][2];
                const double h = bb * bb - (c[k][0] * c[k][0] + c[k][1] * c[k][1] + c[k][2] * c[k][2]) + c[k][3] * c[k][3];
                if (h < 0) continue;
                const double t = bb - std::sqrt(h);
                if (t > 0 && t < best) best = t, nearest[static_cast<size_t>(y) * v.width + x] = static_cast<int>(k);
            }
        }
    return nearest;
}

void expect_conservative(const frame::View& v, const frame::Layer& l) {
    const auto& d = l.spheres[0];
    ASSERT_TRUE(d.occlusion_culled);
    const auto nearest = ray_cast(v, *d.block);
    size_t seen = 0;
    for (int k : nearest) {
        if (k < 0) continue;
        ++seen;
        const auto i = static_cast<uint32_t>(k);
        EXPECT_TRUE(std::binary_search(d.visible.begin(), d.visible.end(), i) ||
                    std::binary_search(d.visible_large.begin(), d.visible_large.end(), i))
            << "sphere " << k << " is in front at a pixel but was culled";
    }
    EXPECT_GT(seen, 0u);
}

}  // namespace

TEST(Occlusion, DenseCloudIsCulledAndEveryVisibleSphereKept) {
    // 3,000 spheres of 50 nm in a ball of 600 nm, 2,000 nm ahead: ~6 px across at 160x90.
    const auto v = view_of(160, 90, 40, {0, 0, 0}, {0, 0, -1});
    auto l = layer_of(cloud(3000, 50, 600, {0, 0, -2000}, 7, false));
    const auto stats = frame::cull_occluded(v, l);
    EXPECT_EQ(stats.tested, 3000u);
    EXPECT_GT(stats.hidden, 1000u) << "a dense cloud hides most of its spheres";
    expect_conservative(v, l);
}

TEST(Occlusion, ThreadsCullTheSameSpheresAsOne) {
    // Two draws (the second fading: tested, never an occluder) over bands of
    // threads that split the grid's rows unevenly (3 threads, 90 rows).
    const auto v = view_of(160, 90, 40, {0, 0, 0}, {0, 0, -1});
    auto make = [&] {
        auto l = layer_of(cloud(3000, 50, 600, {0, 0, -2000}, 7, true));
        auto second = layer_of(cloud(2000, 40, 500, {150, -100, -2100}, 8, false));
        second.spheres[0].fade.ends = 1;
        l.spheres.push_back(std::move(second.spheres[0]));
        return l;
    };
    auto one = make(), three = make();
    frame::OcclusionParams p;
    p.threads = 1;
    const auto s1 = frame::cull_occluded(v, one, p);
    p.threads = 3;
    p.parallel_min_spheres = 0;
    const auto s3 = frame::cull_occluded(v, three, p);
    EXPECT_GT(s1.hidden, 1000u);
    EXPECT_EQ(s1.tested, 5000u);
    EXPECT_EQ(s3.tested, s1.tested);
    EXPECT_EQ(s3.hidden, s1.hidden);
    for (size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(three.spheres[k].visible, one.spheres[k].visible) << "draw " << k;
        EXPECT_EQ(three.spheres[k].visible_large, one.spheres[k].visible_large) << "draw " << k;
        EXPECT_EQ(three.spheres[k].occlusion_culled, one.spheres[k].occlusion_culled) << "draw " << k;
    }
    EXPECT_TRUE(one.spheres[1].occlusion_culled) << "the fading draw is tested against the first";
}

TEST(Occlusion, OffAxisAndMixedRadiiStayConservative) {
    // Off the view axis near the frustum's corner, radii 0.5-1.5x, a wide field of view.
    const auto v = view_of(160, 90, 70, {0, 0, 0}, {0, 0, -1});
    for (uint32_t seed = 1; seed <= 3; ++seed) {
        auto l = layer_of(cloud(2000, 80, 350, {1000, 500, -1500}, seed, true));
        const auto stats = frame::cull_occluded(v, l);
        EXPECT_GT(stats.hidden, 0u);
        expect_conservative(v, l);
    }
}

TEST(Occlusion, SparseOrFadingDrawsAreLeftWholeAndLargeSpheresKeptApart) {
    const auto v = view_of(160, 90, 40, {0, 0, 0}, {0, 0, -1});
    auto sparse = layer_of(cloud(20, 5, 600, {0, 0, -2000}, 3, false));
    EXPECT_EQ(frame::cull_occluded(v, sparse).hidden, 0u);
    EXPECT_FALSE(sparse.spheres[0].occlusion_culled);
    // Spheres too large for the sprites the culled draw is made of are
    // tested too and kept apart (drawn as quads): none in `visible`, those
    // not hidden in `visible_large`, among them every sphere a ray meets first.
    auto large = layer_of(cloud(3000, 50, 600, {0, 0, -2000}, 7, false));
    large.spheres[0].run_largest_px = {500};
    frame::OcclusionParams quads;
    quads.max_sphere_px = 4;
    const auto stats = frame::cull_occluded(v, large, quads);
    EXPECT_GT(stats.hidden, 1000u);
    EXPECT_TRUE(large.spheres[0].visible.empty());
    EXPECT_EQ(large.spheres[0].visible_large.size() + stats.hidden, 3000u);
    expect_conservative(v, large);
    auto fading = layer_of(cloud(3000, 50, 600, {0, 0, -2000}, 7, false));
    fading.spheres[0].alpha = 0.5f;  // a screen door hides nothing
    EXPECT_EQ(frame::cull_occluded(v, fading).hidden, 0u);
}

TEST(Occlusion, SpheresOfAPixelAreCulledOnAFinerGridOfTheSameCamera) {
    // A motion frame: 12,000 spheres of about 1.5 px at 160x90, 20 deep. On a grid of
    // its own pixels none would occlude a cell; on the finer grid of the
    // same camera (OcclusionParams::min_grid_width_px) most are hidden, and
    // the nearest sphere at every pixel centre is kept.
    const auto v = view_of(160, 90, 40, {0, 0, 0}, {0, 0, -1});
    auto l = layer_of(cloud(12000, 12, 300, {0, 0, -2000}, 11, false));
    frame::OcclusionParams own;
    own.min_grid_width_px = 0;
    EXPECT_LT(frame::cull_occluded(v, l, own).hidden, 1200u) << "its own grid: little hidden (only what falls between pixel centres)";
    // The default (a grid at least 640 px wide, 4x as fine here) hides a
    // good share; a grid 8x as fine hides most.
    EXPECT_GT(frame::cull_occluded(v, l).hidden, 3000u);
    expect_conservative(v, l);
    frame::OcclusionParams finer;
    finer.min_grid_width_px = 1280;
    EXPECT_GT(frame::cull_occluded(v, l, finer).hidden, 6000u);
    expect_conservative(v, l);
}

TEST(Occlusion, SpheresBetweenPixelCentresAreDropped) {
    // Spheres of a tenth of a pixel: most cover no pixel centre (they draw
    // nothing) and are dropped; any that does and is in front is kept.
    const auto v = view_of(160, 90, 40, {0, 0, 0}, {0, 0, -1});
    auto l = layer_of(cloud(3000, 0.8f, 600, {0, 0, -2000}, 5, false));
    l.spheres[0].run_largest_px = {1};
    frame::OcclusionParams p;
    p.min_overdraw = 0;  // sparse: culled only for the pixel centres
    const auto stats = frame::cull_occluded(v, l, p);
    EXPECT_GT(stats.hidden, 2500u);
    EXPECT_LT(stats.hidden, 3000u);
    expect_conservative(v, l);
}
