// Per-frame visible items of the template instances nearest the eye. A
// nucleosome a few nanometres away covers much of the screen many atoms
// deep, and llvmpipe shades every impostor before its depth test (it writes
// its depth), so the few nearest instances cost most of an atom level's
// fragments. No view set serves them (their rays from the eye spread too
// wide, the near fade shrinks their atoms), so each frame casts rays on a
// coarse grid of the viewport through their spheres, as the shaders would
// draw them (near fade, the section's cut faces), and keeps the spheres
// that are the front one, or within a slack of it, at some ray. A sphere
// that no ray meets is kept. No GL (tests/core/frame/seen_now_test.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/frame/frame.hpp"

namespace st::frame {

struct SeenNowParams {
    // Chosen on the built-in genome at 1280x720 (docs/BENCHMARKS.md): rays
    // every 4 px left out twice the pixels, every 2 px cost 30-80 ms.
    int sample_px = 3;                 // one ray per sample_px x sample_px pixels
    double min_samples_across = 5;     // an instance is judged when its median sphere spans this many rays
    double depth_slack_nm = 0.08;      // a sphere this near the front at a ray (plus a ray spacing) counts as seen
};

// What seen_now decided: instance[j] (an index into the instances given,
// ascending) is drawn from items [offsets[j], offsets[j + 1]).
struct SeenNow {
    std::vector<uint32_t> instance;
    std::vector<uint32_t> offsets{0};
    std::vector<uint16_t> items;  // ascending within a list
    bool empty() const { return instance.empty(); }
};

// Judges the instances of `candidates` (indices into `instances`, opaque:
// no end fade, no half-faded histones) whose median sphere is large enough
// on screen for the grid, over the first `count` spheres of `table` (at
// most 65,536), or over the view set each is drawn from (sets, view_set:
// as TemplateDraw's; may be null / empty). Occluders are the judged
// instances' own spheres.
SeenNow seen_now(const View& v, const std::vector<TemplateItem>& table, uint32_t count, double median_radius_nm,
                 const std::vector<NucleosomeInstance>& instances, const std::vector<uint32_t>& candidates,
                 const ViewSets* sets, const std::vector<int32_t>& view_set, const SeenNowParams& p = {});

}  // namespace st::frame
