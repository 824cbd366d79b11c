// The viewer's measure and neighbours tools (core/query/picks) on a
// hand-built genome: two copies of a straight chain of loci 50 nm and 1 kb
// apart, the second copy 1000 nm away in y, so every answer is arithmetic.
#include "core/query/picks.hpp"

#include <cmath>
#include <gtest/gtest.h>

#include "core/app/describe.hpp"

using namespace st;
using namespace st::query;

namespace {

constexpr uint32_t kBp = 1000;     // per locus
constexpr float kStepNm = 50;      // between loci along x
constexpr float kCopyGapNm = 1000; // second copy's offset in y
constexpr uint32_t kLoci = 10;

Genome two_copies() {
    Genome g;
    g.assembly = "test";
    g.level_count = 2;
    for (uint16_t c = 0; c < 2; ++c) {
        g.chromosomes.push_back({"chrA", c == 0 ? Copy::Maternal : Copy::Paternal, c, kLoci * kBp});
        g.levels[0].pos.push_back(Vec3{kStepNm * (kLoci - 1) / 2, c * kCopyGapNm, 0});
        g.levels[0].start.push_back(0);
        g.levels[0].end.push_back(kLoci * kBp);
        g.levels[0].radius.push_back(1);
        for (uint32_t i = 0; i < kLoci; ++i) {
            g.levels[1].pos.push_back(Vec3{kStepNm * static_cast<float>(i), c * kCopyGapNm, 0});
            g.levels[1].start.push_back(i * kBp);
            g.levels[1].parent.push_back(c);
        }
    }
    g.levels[1].uniform_radius = 10;
    EXPECT_EQ(finish_levels(g), "");
    return g;
}

PickedElement locus(uint32_t copy, uint32_t i) { return {LevelId::Locus, copy * kLoci + i, copy}; }

}  // namespace

TEST(ViewerTools, PickOfAMissIsNothing) {
    EXPECT_FALSE(picked_element(frame::PickResult{}).has_value());
    frame::PickResult hit;
    hit.what = frame::PickResult::What::Nucleotide;
    hit.level = LevelId::Nucleosome;
    hit.element = 7;
    hit.chromosome = 1;
    const auto e = picked_element(hit);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->level, LevelId::Nucleosome);
    EXPECT_EQ(e->element, 7u);
    EXPECT_EQ(e->chromosome, 1u);
}

TEST(ViewerTools, MeasureOnOneCopyIsStepsAndKilobases) {
    const Genome g = two_copies();
    const Measurement m = measure(g, locus(0, 2), locus(0, 7));
    EXPECT_NEAR(m.distance_nm, 5 * kStepNm, 1e-3);  // 250 nm
    EXPECT_TRUE(m.same_copy);
    EXPECT_EQ(m.separation_bp, 5 * static_cast<int64_t>(kBp));
    EXPECT_NEAR(m.pa.x, 2 * kStepNm, 1e-3);
    EXPECT_NEAR(m.pb.x, 7 * kStepNm, 1e-3);
    EXPECT_EQ(measurement_label(g, m), "250 nm; 5 kb apart on " + app::copy_label(g, 0));
    // Order does not matter.
    EXPECT_EQ(measure(g, locus(0, 7), locus(0, 2)).separation_bp, m.separation_bp);
}

TEST(ViewerTools, MeasureAcrossCopiesHasNoSeparation) {
    const Genome g = two_copies();
    const Measurement m = measure(g, locus(0, 0), locus(1, 3));
    // (0,0,0) to (150,1000,0).
    EXPECT_NEAR(m.distance_nm, std::sqrt(150.0 * 150 + 1000.0 * 1000), 1e-2);
    EXPECT_FALSE(m.same_copy);
    EXPECT_EQ(m.separation_bp, 0);
    EXPECT_NE(measurement_label(g, m).find("different chromosomes"), std::string::npos);
}

TEST(ViewerTools, MeasureAcrossLevelsUsesEachCentre) {
    const Genome g = two_copies();
    // The chromosome's centre is at x = 225; locus 0 at 0: 225 nm; midpoints 5000 and 500 bp.
    const Measurement m = measure(g, {LevelId::Chromosome, 0, 0}, locus(0, 0));
    EXPECT_NEAR(m.distance_nm, kStepNm * (kLoci - 1) / 2, 1e-3);
    EXPECT_EQ(m.separation_bp, 4500);
}

TEST(ViewerTools, NeighboursOfALocusLightUpTheRunAroundIt) {
    const Genome g = two_copies();
    const SpatialIndex index = SpatialIndex::of_level(g, LevelId::Locus);
    const RegionSet r = element_region(g, locus(0, 5));
    ASSERT_EQ(r.copies.size(), 1u);
    EXPECT_EQ(r.copies[0].begin, 5 * kBp);
    EXPECT_EQ(r.copies[0].end, 6 * kBp);
    NeighbourOptions o;
    o.radius_nm = 120;  // two steps either side: loci 3, 4 and 6, 7; the other copy is 1000 nm away
    const Neighbours n = neighbours(g, index, LevelId::Locus, r, o, nullptr);
    const auto rows = neighbour_rows(g, n);
    const auto hl = neighbour_highlights(g, n);
    ASSERT_EQ(rows.size(), 2u);  // [3, 5) and [6, 8): the picked locus excluded
    ASSERT_EQ(hl.size(), 2u);
    EXPECT_EQ(hl[0].chromosome, "chrA");
    EXPECT_EQ(hl[0].copy, 0);
    EXPECT_EQ(hl[0].begin, 3 * kBp);
    EXPECT_EQ(hl[0].end, 5 * kBp);
    EXPECT_EQ(hl[1].begin, 6 * kBp);
    EXPECT_EQ(hl[1].end, 8 * kBp);
    EXPECT_NEAR(rows[0].distance_nm, kStepNm, 1e-3);
    EXPECT_EQ(rows[0].range, app::range_label("chrA", {3 * kBp, 5 * kBp}));
    // A row flies to its nearest element's midpoint: locus 4 (4500) and locus 6 (6500).
    EXPECT_EQ(rows[0].focus.bp, 4500);
    EXPECT_EQ(rows[1].focus.bp, 6500);
    EXPECT_EQ(rows[1].focus.copy_index, 0);
    // A radius that reaches the other copy adds its run.
    o.radius_nm = 1010;
    EXPECT_EQ(neighbour_rows(g, neighbours(g, index, LevelId::Locus, r, o, nullptr)).back().copy, "paternal");
}

TEST(ViewerTools, ProjectionToTheWindow) {
    frame::View v;
    v.origin[0] = 10;
    // Identity view; a projection with w = -z (a point 1 in front of the eye at z = -1).
    for (int i = 0; i < 4; ++i) v.view[5 * i] = 1;
    v.proj[0] = 1, v.proj[5] = 1, v.proj[10] = 1, v.proj[11] = -1;  // column 2, row 3: w = -z
    // (10.5, 0.5, -1) - origin = (0.5, 0.5, -1): ndc (0.5, 0.5), so 3/4 across and 1/4 down of 200 x 100.
    const auto s = project(v, {10.5, 0.5, -1}, 200, 100);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->x, 150, 1e-9);
    EXPECT_NEAR(s->y, 25, 1e-9);
    EXPECT_FALSE(project(v, {10, 0, 1}, 200, 100).has_value());  // behind the eye
}

TEST(ViewerTools, DistanceMapBinsAndTheirRegions) {
    EXPECT_EQ(coarse_resolution(10000, 4), 3000u);      // 2500 rounded up to whole kb
    EXPECT_EQ(coarse_resolution(100, 64), 1000u);       // at least 1 kb
    EXPECT_EQ(coarse_resolution(64000000, 64), 1000000u);
    const Genome g = two_copies();
    // 2 kb bins of copy 1: 5 bins, each two loci 50 nm apart in x; bin centres 100 nm apart.
    const CopyMap m = distance_map(g, Region{1, 0, kLoci * kBp}, 2 * kBp);
    ASSERT_EQ(m.n, 5);
    EXPECT_NEAR(m.distance_nm[0 * 5 + 3], 3 * 2 * kStepNm, 1e-3);
    EXPECT_EQ(map_bin_of(m, 0), 0);
    EXPECT_EQ(map_bin_of(m, 3999), 1);
    EXPECT_EQ(map_bin_of(m, 9999), 4);
    EXPECT_EQ(map_bin_of(m, 10000), -1);
    const auto h = map_bin_highlight(g, m, 4);
    EXPECT_EQ(h.chromosome, "chrA");
    EXPECT_EQ(h.copy, 1);
    EXPECT_EQ(h.begin, 8000u);
    EXPECT_EQ(h.end, 10000u);
}
