// Queries and invariants of the genome model on a small hand-built genome.
#include "core/model/genome.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace st;

namespace {

// Two chromosomes; chr1 has 2 loci of 2 fibers each, chr2 one locus with one fiber
// whose range leaves a gap (explicit ends).
Genome small_genome() {
    Genome g;
    g.assembly = "hg38";
    g.level_count = 3;
    g.chromosomes = {{"chr1", Copy::Maternal, 0, 400}, {"chr2", Copy::Paternal, 0, 300}};
    Level& c = g.levels[0];
    c.pos = {{0, 0, 0}, {100, 0, 0}};
    c.radius = {50, 40};
    c.start = {0, 0};
    c.end = {400, 300};
    Level& l = g.levels[1];
    l.pos = {{-10, 0, 0}, {10, 0, 0}, {100, 0, 0}};
    l.uniform_radius = 10;
    l.start = {0, 200, 0};
    l.end = {200, 400, 300};
    l.parent = {0, 0, 1};
    Level& f = g.levels[2];
    f.pos = {{-15, 0, 0}, {-5, 0, 0}, {5, 0, 0}, {15, 0, 0}, {100, 0, 0}};
    f.uniform_radius = 5;
    f.start = {0, 100, 200, 300, 50};
    f.end = {100, 200, 300, 400, 250};
    f.parent = {0, 0, 1, 1, 2};
    EXPECT_EQ(finish_levels(g), "");
    compute_bounds(g);
    return g;
}

}  // namespace

TEST(Genome, FinishLevelsDerivesChildRangesAndDropsRedundantArrays) {
    const Genome g = small_genome();
    EXPECT_EQ(validate(g), "");
    EXPECT_EQ(g.levels[0].child_begin, (std::vector<uint32_t>{0, 2, 3}));
    EXPECT_EQ(g.levels[1].child_begin, (std::vector<uint32_t>{0, 2, 4, 5}));
    // Loci tile their chromosomes: ends are derived; fibers of chr2 leave a gap: kept.
    EXPECT_TRUE(g.levels[1].end.empty());
    EXPECT_FALSE(g.levels[2].end.empty());
    EXPECT_TRUE(g.levels[2].child_begin.empty());
}

TEST(Genome, RangesAncestorsChildren) {
    const Genome g = small_genome();
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 1).begin, 200u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 1).end, 400u);  // last child: the parent's end
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 0).end, 200u);  // next sibling's start
    EXPECT_EQ(genomic_range(g, LevelId::Fiber, 4).end, 250u);
    EXPECT_EQ(ancestor(g, LevelId::Fiber, 3, LevelId::Locus), 1u);
    EXPECT_EQ(chromosome_of(g, LevelId::Fiber, 3), 0u);
    EXPECT_EQ(chromosome_of(g, LevelId::Fiber, 4), 1u);
    EXPECT_EQ(children(g, LevelId::Locus, 1).begin, 2u);
    EXPECT_EQ(children(g, LevelId::Locus, 1).end, 4u);
    const Range d = descendants(g, LevelId::Chromosome, 0, LevelId::Fiber);
    EXPECT_EQ(d.begin, 0u);
    EXPECT_EQ(d.end, 4u);
    EXPECT_EQ(children(g, LevelId::Fiber, 0).size(), 0u);  // finest level has no children
}

TEST(Genome, NeighboursStopAtChromosomeEnds) {
    const Genome g = small_genome();
    EXPECT_EQ(next_on_chain(g, LevelId::Fiber, 1), 2u);  // across a locus boundary
    EXPECT_FALSE(next_on_chain(g, LevelId::Fiber, 3).has_value());  // end of chr1
    EXPECT_FALSE(prev_on_chain(g, LevelId::Fiber, 4).has_value());
    EXPECT_FALSE(prev_on_chain(g, LevelId::Fiber, 0).has_value());
    EXPECT_EQ(prev_on_chain(g, LevelId::Locus, 1), 0u);
}

TEST(Genome, ElementAtEveryLevel) {
    const Genome g = small_genome();
    const auto c2 = find_chromosome(g, "chr2");
    ASSERT_TRUE(c2.has_value());
    EXPECT_EQ(*c2, 1u);
    EXPECT_FALSE(find_chromosome(g, "chr2", 1).has_value());
    EXPECT_EQ(element_at(g, 0, 0, LevelId::Chromosome), 0u);
    EXPECT_EQ(element_at(g, 0, 250, LevelId::Locus), 1u);
    EXPECT_EQ(element_at(g, 0, 399, LevelId::Fiber), 3u);
    EXPECT_EQ(element_at(g, 0, 199, LevelId::Fiber), 1u);
    EXPECT_FALSE(element_at(g, 0, 400, LevelId::Fiber).has_value());  // past the end
    EXPECT_FALSE(element_at(g, 1, 10, LevelId::Fiber).has_value());   // in a gap
    EXPECT_EQ(element_at(g, 1, 100, LevelId::Fiber), 4u);
    EXPECT_FALSE(element_at(g, 1, 100, LevelId::Nucleosome).has_value());  // level absent
}

TEST(Genome, BoundsEncloseDescendants) {
    const Genome g = small_genome();
    // chr1: centre (0,0,0); farthest fiber at 15 with radius 5; its own radius 50 dominates.
    EXPECT_FLOAT_EQ(g.bounds[0].radius[0], 50.f);
    // locus 0 at -10 radius 10; fibers at -15 and -5 radius 5: 10 from centre -> 10.
    EXPECT_FLOAT_EQ(g.bounds[1].radius[0], 10.f);
    EXPECT_TRUE(g.bounds[2].centre.empty());  // finest: the element's own sphere
    const Box b = bounding_box(g);
    EXPECT_FLOAT_EQ(b.lo.x, -20.f);
    EXPECT_FLOAT_EQ(b.hi.x, 105.f);
}

TEST(Genome, ValidateFindsBrokenInvariants) {
    Genome g = small_genome();
    g.levels[2].end[1] = 250;  // overlaps its next sibling
    EXPECT_NE(validate(g).find("not ordered inside parent"), std::string::npos);
    g = small_genome();
    g.levels[1].pos[0].x = NAN;
    EXPECT_NE(validate(g).find("not finite"), std::string::npos);
    g = small_genome();
    g.levels[2].parent[1] = 1;
    EXPECT_NE(validate(g).find("parent mismatch"), std::string::npos);
}

TEST(Genome, FinishLevelsRejectsUnorderedParents) {
    Genome g = small_genome();
    g.levels[2].parent = {0, 1, 0, 1, 2};
    EXPECT_NE(finish_levels(g).find("out of order"), std::string::npos);
}
