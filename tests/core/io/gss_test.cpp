// GSS reader and writer on hand-written fixtures and the generated genome.
#include "core/io/gss.hpp"

#include <gtest/gtest.h>

#include "core/io/error.hpp"
#include "core/synth/generator.hpp"
#include "test_util.hpp"

using namespace st;

namespace {
const std::string kData = ST_TEST_DATA;

bool has_note(const io::ImportReport& r, const std::string& s) {
    for (const auto& n : r.notes)
        if (n.find(s) != std::string::npos) return true;
    return false;
}
}  // namespace

TEST(Gss, SingleLevelZeroBased) {
    io::ImportReport rep;
    const Genome g = io::read_gss(kData + "/gss/single_level_0based.gss", {}, rep);
    EXPECT_EQ(validate(g), "");
    EXPECT_EQ(g.assembly, "hg19");
    ASSERT_EQ(g.level_count, 2);
    ASSERT_EQ(g.chromosomes.size(), 2u);
    EXPECT_EQ(g.chromosomes[0].name, "chr1");
    EXPECT_EQ(g.chromosomes[1].name, "chrX");  // GMOL numbers X as 23
    EXPECT_EQ(g.levels[1].size(), 7u);
    EXPECT_EQ(g.chromosomes[0].length, 2000000u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 1).begin, 500000u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 1).end, 1000000u);
    EXPECT_TRUE(has_note(rep, "0-based half-open"));
    EXPECT_TRUE(has_note(rep, "fitted the structure to a 6000 nm nucleus"));
    // Fitted: the farthest locus sits on the 3000 nm sphere around the centroid.
    float rmax = 0;
    for (const Vec3& p : g.levels[1].pos) rmax = std::max(rmax, std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z));
    EXPECT_NEAR(rmax, 3000.f, 1.f);
    // The placeholder radius 1.0 carries no information: half the median step instead.
    EXPECT_TRUE(g.levels[1].radius.empty());
    EXPECT_TRUE(has_note(rep, "half the median step"));
}

TEST(Gss, OneBasedInclusiveCrlfAndGivenScale) {
    io::ImportReport rep;
    io::ImportOptions o;
    o.nm_per_unit = 100;
    const Genome g = io::read_gss(kData + "/gss/single_level_1based_crlf.gss", o, rep);
    ASSERT_EQ(g.levels[1].size(), 3u);
    EXPECT_EQ(g.chromosomes[0].name, "chr7");
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 0).begin, 59999999u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 0).end, 60009999u);
    EXPECT_EQ(genomic_range(g, LevelId::Locus, 1).begin, 60009999u);
    EXPECT_TRUE(has_note(rep, "1-based inclusive"));
    EXPECT_TRUE(has_note(rep, "100 nm per unit, as given"));
    EXPECT_FLOAT_EQ(g.levels[1].pos[1].x, 150.f);  // 1.5 units, origin kept
}

TEST(Gss, NestedMultiLevel) {
    io::ImportReport rep;
    io::ImportOptions o;
    o.nm_per_unit = 1;
    const Genome g = io::read_gss(kData + "/gss/multi_level.gss", o, rep);
    EXPECT_EQ(validate(g), "");
    ASSERT_EQ(g.level_count, 4);
    EXPECT_EQ(g.levels[0].size(), 2u);
    EXPECT_EQ(g.levels[1].size(), 3u);
    EXPECT_EQ(g.levels[2].size(), 4u);
    EXPECT_EQ(g.levels[3].size(), 7u);
    EXPECT_EQ(g.chromosomes[0].name, "chr21");
    EXPECT_EQ(g.chromosomes[1].name, "chr22");
    // The second <ls> block belongs to the second locus of chr21.
    EXPECT_EQ(g.levels[2].parent[2], 1u);
    EXPECT_EQ(ancestor(g, LevelId::Nucleosome, 3, LevelId::Fiber), 2u);
    EXPECT_EQ(ancestor(g, LevelId::Nucleosome, 5, LevelId::Fiber), 3u);
    EXPECT_EQ(chromosome_of(g, LevelId::Nucleosome, 6), 1u);
    // Chromosome spheres come from the <gs> block.
    EXPECT_FLOAT_EQ(g.levels[0].radius_of(0), 30.f);
    EXPECT_FLOAT_EQ(g.levels[0].pos[1].x, 60.f);
    EXPECT_EQ(*element_at(g, 0, 250, LevelId::Nucleosome), 3u);
}

TEST(Gss, RoundTripOfTheGeneratedGenome) {
    synth::GeneratorOptions o;
    synth::apply_preset("mini", o);
    o.only = {"chr19", "chr21"};
    const Genome g = synth::generate(o);
    const std::string p = test::temp_path("mini.gss");
    io::write_gss(g, p);
    io::ImportReport rep;
    io::ImportOptions io_opt;
    io_opt.nm_per_unit = 1;  // ScaleTrotter writes nanometres
    const Genome h = io::read_gss(p, io_opt, rep);
    test::expect_same_genome(g, h, 2e-3f);
    EXPECT_EQ(h.assembly, "hg38");
    EXPECT_EQ(h.chromosomes[1].copy_index, 1);
}

TEST(Gss, NoRangesGetNominalOnes) {
    io::ImportReport rep;
    const std::string text =
        "<ens-chr>3</ens-chr>\n<cs>1\n<lt>2</lt>\n<un 1>0 0 0 1</un>\n<un 2>1 0 0 1</un>\n<ls>1\n<lt>2</lt>\n"
        "<un 3>0 0 0 0.5</un>\n<un 4>0.2 0 0 0.4</un>\n</ls>\n</cs>\n";
    const Genome g = io::parse_gss(text, "inline.gss", {}, rep);
    EXPECT_EQ(validate(g), "");
    EXPECT_TRUE(has_note(rep, "nominal"));
    EXPECT_EQ(g.levels[2].size(), 2u);
    EXPECT_EQ(children(g, LevelId::Locus, 1).size(), 0u);  // a locus without fibers is fine
    EXPECT_FALSE(g.levels[2].radius.empty());              // distinct radii are kept, scaled
}
