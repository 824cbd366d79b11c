// Occlusion culling of a layer's small spheres on the CPU (the software
// occlusion buffers of game engines, for spheres): a sphere whose whole
// silhouette lies behind spheres in front of it is left out of the draw.
// On llvmpipe the sphere pass is fragment-bound and every sphere writes its
// depth (so nothing is rejected before it is shaded): a dense cell of 33,000
// beads shades each covered pixel ~16 times. No GL.
//
// Conservative by construction (tests/core/frame/occlusion_test.cpp checks
// it against ray casting): an occluder marks only the cells of a coarse
// grid wholly inside its silhouette, at the depth of its back (no point of
// it is farther), and a sphere is hidden only if every cell its silhouette
// can touch holds a depth nearer than its front.
#pragma once

#include <cstddef>

#include "core/frame/frame.hpp"

namespace st::frame {

struct OcclusionParams {
    int cell_px = 2;               // side of a cell of the occlusion grid, pixels
    size_t max_spheres = 4000000;  // a layer with more is drawn whole (a bound on the frame layer's time, about 140 ns a sphere)
    float max_sphere_px = 128;     // spheres larger on screen (or at the viewport's edge) go to SphereDraw::visible_large (quads)
    double min_overdraw = 3;       // silhouettes' area over the layer's screen area under which culling does not pay
    int min_grid_width_px = 640;   // a narrower frame is tested on a grid a whole multiple as fine (its pixels' sizes); 1280 cost the level 3 motion frame 2.5 ms for 5% fewer spheres
    // Threads: fewer spheres are culled on this one (starting a thread would
    // cost more than it saves); more on `threads` (0: the machine's cores,
    // at most kCullThreads). The result does not depend on them.
    size_t parallel_min_spheres = 20000;
    size_t threads = 0;
};
inline constexpr size_t kCullThreads = 4;  // chosen, not tuned: this VM has 2 (level 3 motion frames: 25 -> 16 ms)

struct OcclusionStats {
    size_t tested = 0, hidden = 0;
};

// Fills SphereDraw::visible and visible_large (and occlusion_culled) with
// the layer's spheres not hidden, when the layer is dense enough.
OcclusionStats cull_occluded(const View& v, Layer& l, const OcclusionParams& p = {});

}  // namespace st::frame
