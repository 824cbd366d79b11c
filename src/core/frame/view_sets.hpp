// Per-direction visible sets of a nucleosome template's spheres. Seen from
// outside, most atoms of a nucleosome lie behind its own front atoms (a
// quarter own a pixel from one direction, ~40% from some direction in a
// 10-degree cone), yet every impostor is shaded before its depth test on
// llvmpipe (it writes its depth). For directions spread over the sphere,
// each set holds the spheres that can own a pixel of the template, seen
// alone, along any ray within a cone around that direction; a far
// nucleosome whose every ray from the eye lies in one cone is drawn from
// that set only. No GL (tests/core/frame/view_sets_test.cpp).
//
// Why it is exact up to the sampling: a point p of a sphere is seen along
// the ray from the eye through p exactly when no sphere of the template
// crosses that line between p and the eye, the same question as in an
// orthographic view along the ray's direction (the eye lies outside the
// template's bounding sphere). The directions are sampled; a sphere whose
// front lies within `depth_slack_nm` of the nearest surface at a pixel
// counts as seen, which covers the rays between samples.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/frame/frame.hpp"

namespace st::frame {

struct ViewSetParams {
    int directions = 400;          // cone centres, a Fibonacci sphere
    int samples = 600;             // orthographic views, a finer Fibonacci sphere
    // Half-angles of the cones, narrow to wide: a set of each per centre.
    // The built-in nucleosome (9.3 nm in radius) spans 6 degrees from 90 nm,
    // 25 from 22; its sets hold 48%, 64% and 78% of its atoms. A set at 18
    // degrees (56%) took 7% off level 6's spheres but left one-pixel holes
    // at silhouettes in two goldens: not kept (docs/BENCHMARKS.md).
    std::vector<double> cone_deg = {12, 24, 36};
    double pixel_nm = 0.1;         // of the orthographic views (an atom's radius is 0.12-0.2 nm)
    double depth_slack_nm = 0.1;   // a sphere this near the front at a pixel counts as seen
    double max_share = 0.85;       // a cone size whose sets hold more of the spheres on average is not made
};

struct ViewSets {
    uint64_t key = 0;
    uint32_t spheres = 0;           // the table prefix the sets are of (at most 65,536: the items are 16-bit)
    std::vector<double> cone_rads;  // half-angles of the cone sizes, narrow to wide
    std::vector<Vec3> directions;   // unit, template frame: the direction looked along
    // Set k = size * directions.size() + centre is items[offsets[k], offsets[k + 1]).
    std::vector<uint32_t> offsets;
    std::vector<uint16_t> items;    // sphere indices, ascending within a set
    bool empty() const { return cone_rads.empty(); }
    size_t set_size(int k) const { return offsets[static_cast<size_t>(k) + 1] - offsets[static_cast<size_t>(k)]; }
    // The smallest set whose cone holds every ray toward a bounding sphere
    // seen along `dir` (unit, template frame) under the angular radius
    // `spread` (radians); -1 if none does.
    int find(Vec3 dir, double spread) const;
    size_t bytes() const {
        return directions.size() * sizeof(Vec3) + offsets.size() * sizeof(uint32_t) + items.size() * sizeof(uint16_t) + sizeof(*this);
    }
};

// Points spread evenly over the unit sphere (the Fibonacci lattice).
std::vector<Vec3> fibonacci_directions(int n);

// Which of the first `count` spheres of `table` own a pixel of an
// orthographic view along `dir` (unit), or lie within `depth_slack_nm` of
// the front there: one flag per sphere. owned: if given, the pixels where
// each is the front one.
std::vector<uint8_t> seen_along(const std::vector<TemplateItem>& table, uint32_t count, Vec3 dir, double pixel_nm,
                                double depth_slack_nm, std::vector<uint32_t>* owned = nullptr);

// The sets of the first `count` spheres of `table` (empty when they would not pay, ViewSetParams::max_share).
ViewSets make_view_sets(const std::vector<TemplateItem>& table, uint32_t count, const ViewSetParams& p, uint64_t key);

// The sets as bytes (for a PersistentStore), and back: nullopt for bytes
// that are not whole, consistent sets of that key.
std::string encode(const ViewSets& vs);
std::optional<ViewSets> decode_view_sets(std::string_view bytes, uint64_t key);

// Bump when the making changes (the sampling, the sets' meaning): part of
// every set's key, so stored sets of an older making are not read.
inline constexpr uint64_t kViewSetsVersion = 2;
// The key of the sets of the first `count` spheres of `table` made with
// `p`: a hash of their centres and radii, of p and of kViewSetsVersion, the
// same in every run.
uint64_t view_sets_key(const std::vector<TemplateItem>& table, uint32_t count, const ViewSetParams& p = {});

}  // namespace st::frame
