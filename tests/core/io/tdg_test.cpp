// .3dg reader: the real GM12878 cell, an excerpt of it, and hickit variants.
#include "core/io/tdg.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <map>

#include "core/io/error.hpp"
#include "test_util.hpp"

using namespace st;

namespace {
const std::string kData = ST_TEST_DATA;
}

TEST(Tdg, DipcExcerpt) {
    io::ImportReport rep;
    const Genome g = io::read_3dg(kData + "/3dg/dipc_excerpt.3dg", {}, {}, rep);
    EXPECT_EQ(validate(g), "");
    ASSERT_EQ(g.level_count, 2);
    ASSERT_EQ(g.chromosomes.size(), 2u);
    EXPECT_EQ(g.chromosomes[0].name, "chr1");
    EXPECT_EQ(g.chromosomes[0].copy, Copy::Maternal);
    EXPECT_EQ(g.chromosomes[1].copy, Copy::Paternal);
    EXPECT_EQ(g.chromosomes[1].copy_index, 1);
    EXPECT_EQ(g.levels[1].size(), 32u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 0).end - genomic_range(g, LevelId::Locus, 0).begin, 100000u);
}

TEST(Tdg, HickitNamesUnsortedRowsAndGaps) {
    io::ImportReport rep;
    const Genome g = io::read_3dg(kData + "/3dg/hickit_unsorted_gap.3dg", {}, {}, rep);
    EXPECT_EQ(validate(g), "");
    ASSERT_EQ(g.chromosomes.size(), 3u);
    // Sorted chr2 (maternal = b first, then paternal = a), then chrX.
    EXPECT_EQ(g.chromosomes[0].name, "chr2");
    EXPECT_EQ(g.chromosomes[0].copy, Copy::Maternal);
    EXPECT_EQ(g.chromosomes[1].copy, Copy::Paternal);
    EXPECT_EQ(g.chromosomes[2].name, "chrX");
    // chr2b sorted by position: 0, 20000, 40000.
    EXPECT_EQ(g.levels[1].start[1], 20000u);
    EXPECT_NEAR(g.levels[1].pos[1].x - g.levels[1].pos[0].x, g.levels[1].pos[2].x - g.levels[1].pos[1].x, 1e-2);
    // chr2a has a gap at 40-80 kb: no particle is invented.
    const Range a = children(g, LevelId::Chromosome, 1);
    EXPECT_EQ(a.size(), 3u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, a.begin + 1).end, 40000u);
    EXPECT_FALSE(element_at(g, 1, 50000, LevelId::Locus).has_value());
    EXPECT_EQ(*element_at(g, 1, 85000, LevelId::Locus), a.begin + 2);
}

TEST(Tdg, RealCellHasEveryRowAndChromosome) {
    const std::string path = ST_DATA_DIR "/structures/gm12878_cell1_chr1-9.3dg";
    std::ifstream in(path);
    ASSERT_TRUE(in) << "needs " << path;
    std::map<std::string, size_t> rows;
    std::string line;
    size_t total = 0;
    while (std::getline(in, line)) {
        rows[line.substr(0, line.find('\t'))]++;
        ++total;
    }
    io::ImportReport rep;
    io::ImportOptions o;
    o.assembly = "hg19";
    const Genome g = io::read_3dg(path, o, {}, rep);
    EXPECT_EQ(validate(g), "");
    EXPECT_EQ(g.assembly, "hg19");
    EXPECT_EQ(g.chromosomes.size(), rows.size());  // 18: chr1-9, two haplotypes
    EXPECT_EQ(g.levels[1].size(), total);
    const auto c = *find_chromosome(g, "chr1", 0);
    EXPECT_EQ(children(g, LevelId::Chromosome, c).size(), rows["1(mat)"]);
    // Fitted to a 6 um nucleus.
    const Box b = bounding_box(g);
    EXPECT_LT(b.hi.x - b.lo.x, 6300.f);
    EXPECT_GT(b.hi.x - b.lo.x, 2000.f);
}

TEST(Tdg, WriterRoundTrip) {
    io::ImportReport rep;
    io::ImportOptions o;
    o.nm_per_unit = 1;
    const Genome g = io::read_3dg(kData + "/3dg/hickit_unsorted_gap.3dg", o, {}, rep);
    const std::string p = test::temp_path("rt.3dg");
    io::write_3dg(g, p);
    io::TdgOptions t;
    t.bin_size = 20000;
    const Genome h = io::read_3dg(p, o, t, rep);
    ASSERT_EQ(h.levels[1].size(), g.levels[1].size());
    for (uint32_t i = 0; i < g.levels[1].size(); ++i) {
        EXPECT_NEAR(h.levels[1].pos[i].x, g.levels[1].pos[i].x, 1e-3);
        EXPECT_EQ(h.levels[1].start[i], g.levels[1].start[i]);
    }
}
