// The statistics of issue 8, measured on the built-in genome (the targets the
// generator is tuned to) and on the real GM12878 cell (a check of the measure
// itself: the independent measurement gave -1.12 on its chr1-9).
#include "core/analysis/genome_stats.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "core/io/tdg.hpp"
#include "core/synth/generator.hpp"

using namespace st;

namespace {

// The full default genome (diploid XX, all levels), generated once.
const Genome& builtin() {
    static const Genome g = synth::generate(synth::GeneratorOptions{});
    return g;
}

const Genome& real_cell() {
    static const Genome g = [] {
        io::ImportReport rep;
        io::ImportOptions o;
        o.assembly = "hg19";
        return io::read_3dg(ST_DATA_DIR "/structures/gm12878_cell1_chr1-9.3dg", o, {}, rep);
    }();
    return g;
}

std::map<std::string, double> gene_counts() {
    std::ifstream in(ST_DATA_DIR "/genome/genes_GRCh38.tsv");
    EXPECT_TRUE(in) << "needs data/genome/genes_GRCh38.tsv";
    std::stringstream ss;
    ss << in.rdbuf();
    return analysis::count_genes(ss.str());
}

void record(const analysis::ContactProbability& ps) {
    for (const auto& b : ps.bins)
        std::printf("  s %9.0f bp  P %.5f  (%llu pairs)\n", b.s_bp, b.p(), static_cast<unsigned long long>(b.pairs));
    std::printf("  level %s, %u per bead, %llu beads, step %.1f nm, radius %.1f nm, slope %.3f over %d bins\n",
                std::string(level_name(ps.level)).c_str(), ps.elements_per_bead,
                static_cast<unsigned long long>(ps.beads), ps.median_step_nm, ps.contact_radius_nm, ps.slope,
                ps.fit_bins);
    ::testing::Test::RecordProperty("contact_slope", std::to_string(ps.slope));
}

}  // namespace

TEST(GenomeStats, SpearmanUsesAverageRanks) {
    EXPECT_DOUBLE_EQ(analysis::spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
    EXPECT_DOUBLE_EQ(analysis::spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
    // Ties: ranks (0.5, 0.5, 2) against (0, 1, 2).
    EXPECT_NEAR(analysis::spearman({5, 5, 7}, {1, 2, 3}), 0.8660254, 1e-6);
}

TEST(GenomeStats, CountsGenesPerChromosome) {
    const auto c = analysis::count_genes("# comment\nchrom\tstart\nchr1\t5\nchr2\t7\nchr1\t9\n");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c.at("chr1"), 2);
    EXPECT_EQ(c.at("chr2"), 1);
    EXPECT_EQ(gene_counts().at("chr19"), 1815);
}

TEST(GenomeStats, RealCellContactSlope) {
    // Beads are the structure's own 100 kb loci.
    const auto ps = analysis::contact_probability(real_cell());
    record(ps);
    EXPECT_EQ(ps.level, LevelId::Locus);
    EXPECT_EQ(ps.elements_per_bead, 1u);
    EXPECT_EQ(ps.anchors, 18u * 300u);
    EXPECT_GE(ps.slope, -1.25);
    EXPECT_LE(ps.slope, -1.0);
}

TEST(GenomeStats, BuiltInContactSlope) {
    // Fibers (20 kb) averaged in fives: 100 kb beads, the real cell's resolution.
    const auto ps = analysis::contact_probability(builtin());
    record(ps);
    EXPECT_EQ(ps.level, LevelId::Fiber);
    EXPECT_EQ(ps.elements_per_bead, 5u);
    EXPECT_GE(ps.slope, -1.2);
    EXPECT_LE(ps.slope, -1.0);
    // The measure is deterministic for a seed and does not depend much on it.
    analysis::ContactOptions o;
    o.seed = 2;
    const double other = analysis::contact_probability(builtin(), o).slope;
    EXPECT_NEAR(other, ps.slope, 0.05);
    EXPECT_EQ(analysis::contact_probability(builtin()).slope, ps.slope);
}

TEST(GenomeStats, BuiltInRadialOrder) {
    const Genome& g = builtin();
    const auto ro = analysis::radial_order(g, analysis::genes_per_mb(g, gene_counts()));
    for (const auto& c : ro.copies)
        std::printf("  %-6s %u  %5.1f genes/Mb  r %.3f\n", g.chromosomes[c.chromosome].name.c_str(),
                    g.chromosomes[c.chromosome].copy_index, c.gene_density, c.mean_radius);
    std::printf("  rho %.3f (99th percentile %.0f nm)\n", ro.rho, ro.scale_nm);
    RecordProperty("radial_rho", std::to_string(ro.rho));
    EXPECT_EQ(ro.copies.size(), 46u);
    EXPECT_EQ(ro.level, LevelId::Fiber);
    EXPECT_GE(ro.rho, 0.6);
}

// A track's top decile, by hand: ten loci on the x axis at 1..10 nm with
// values 10..1 (the innermost strongest) and one without a value; scale
// 10 nm. The top decile is the locus with value 10 (radius 0.1); all ten
// with a value average 0.55.
TEST(GenomeStats, RadialOfATracksTopDecile) {
    Genome g;
    g.level_count = 2;
    g.chromosomes.push_back({"chr1", Copy::Maternal, 0, 1100});
    Level& c = g.levels[0];
    c.pos = {{0, 0, 0}};
    c.start = {0};
    c.end = {1100};
    c.uniform_radius = 10;
    Level& l = g.levels[1];
    l.uniform_radius = 0.5f;
    std::vector<float> values;
    for (int i = 0; i < 11; ++i) {
        l.pos.push_back({static_cast<float>(i + 1), 0, 0});
        l.start.push_back(static_cast<uint32_t>(100 * i));
        l.parent.push_back(0);
        values.push_back(i < 10 ? static_cast<float>(10 - i) : NAN);
    }
    ASSERT_EQ(finish_levels(g), "");
    const auto r = analysis::radial_of_top(g, LevelId::Locus, values, 10.0, 0.1);
    EXPECT_EQ(r.threshold, 10.f);
    EXPECT_EQ(r.top, 1u);
    EXPECT_EQ(r.with_value, 10u);
    EXPECT_DOUBLE_EQ(r.top_mean, 0.1);
    EXPECT_DOUBLE_EQ(r.all_mean, 0.55);
    const auto third = analysis::radial_of_top(g, LevelId::Locus, values, 10.0, 0.3);  // values 10, 9, 8
    EXPECT_EQ(third.top, 3u);
    EXPECT_DOUBLE_EQ(third.top_mean, 0.2);
    EXPECT_THROW(analysis::radial_of_top(g, LevelId::Locus, std::vector<float>(3, 1.f), 10.0), std::invalid_argument);
    EXPECT_THROW(analysis::radial_of_top(g, LevelId::Locus, std::vector<float>(11, NAN), 10.0), std::invalid_argument);
}
