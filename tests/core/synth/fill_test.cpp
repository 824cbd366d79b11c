// Generated detail below a file's finest level (issue 11's acceptance): on
// the real GM12878 cell (.3dg, 100 kb) and on a GSS at 500 kb made from it,
// the coarse data stays exactly as read, each element's nucleosomes centre
// on it, no step between consecutive nucleosomes jumps, and P(s) at the
// file's own resolution is unchanged.
#include "core/synth/fill.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <cstring>
#include <map>

#include "core/frame/build_frame.hpp"
#include "core/io/formats.hpp"
#include "core/io/gss.hpp"
#include "core/io/tdg.hpp"
#include "core/molecule/template.hpp"
#include "core/plan/plan.hpp"

using namespace st;

namespace {

Genome read_file(const std::string& path) {
    io::ImportReport rep;
    return io::load_genome(path, std::nullopt, {}, rep);
}

const Genome& cell() {
    static const Genome g = read_file(std::string(ST_DATA_DIR) + "/structures/gm12878_cell1_chr1-9.3dg");
    return g;
}
const Genome& filled_cell() {
    static const Genome g = [] {
        Genome f = cell();
        synth::fill_missing_levels(f);
        return f;
    }();
    return g;
}
const Genome& gss500() {
    static const Genome g = read_file(std::string(ST_TEST_DATA) + "/gss/gm12878_cell1_chr1-9_500kb.gss");
    return g;
}
const Genome& filled_gss500() {
    static const Genome g = [] {
        Genome f = gss500();
        synth::fill_missing_levels(f);
        return f;
    }();
    return g;
}

struct Case {
    const char* name;
    const Genome& (*read)();
    const Genome& (*filled)();
};
const Case kCases[] = {{"dipc_100kb", cell, filled_cell}, {"gss_500kb", gss500, filled_gss500}};

// The centroid of element i's generated nucleosomes.
Vec3 centroid_of(const Genome& g, LevelId l, uint32_t i) {
    const Range r = descendants(g, l, i, LevelId::Nucleosome);
    double x = 0, y = 0, z = 0;
    const auto& p = g.level(LevelId::Nucleosome).pos;
    for (uint32_t j = r.begin; j < r.end; ++j) {
        x += p[j].x;
        y += p[j].y;
        z += p[j].z;
    }
    const double n = r.size();
    return {static_cast<float>(x / n), static_cast<float>(y / n), static_cast<float>(z / n)};
}

// P(s) of a chain of points: for each separation k (in elements) of loci on
// one chromosome copy with no gap between them, the share closer than
// `contact`. Elements whose range does not follow the previous one's break
// the chain.
std::map<uint32_t, double> contact_probability(const Genome& g, std::span<const Vec3> pos, double contact) {
    const LevelId l = LevelId::Locus;
    std::map<uint32_t, std::pair<uint64_t, uint64_t>> counts;
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
        const Range r = descendants(g, LevelId::Chromosome, c, l);
        for (uint32_t i = r.begin; i < r.end; ++i)
            for (uint32_t k = 1; k <= 64 && i + k < r.end; k *= 2) {
                auto& [hits, pairs] = counts[k];
                ++pairs;
                hits += distance(pos[i], pos[i + k]) < contact;
            }
    }
    std::map<uint32_t, double> out;
    for (const auto& [k, hp] : counts) out[k] = static_cast<double>(hp.first) / static_cast<double>(hp.second);
    return out;
}

}  // namespace

class Fill : public ::testing::TestWithParam<Case> {};

TEST_P(Fill, AddsTheMissingLevelsMarkedGenerated) {
    const Genome& read = GetParam().read();
    const Genome& g = GetParam().filled();
    ASSERT_EQ(read.level_count, 2);
    ASSERT_EQ(g.level_count, 4);
    EXPECT_EQ(validate(g), "");
    EXPECT_FALSE(g.generated(LevelId::Chromosome));
    EXPECT_FALSE(g.generated(LevelId::Locus));
    EXPECT_TRUE(g.generated(LevelId::Fiber));
    EXPECT_TRUE(g.generated(LevelId::Nucleosome));
    EXPECT_EQ(g.origin[3].method, synth::kFillMethod);
    EXPECT_EQ(synth::generated_note(g), std::string("fiber and nucleosome levels generated, not measured (") +
                                            synth::kFillMethod + ", seed 1)");
    // Fibers of 20 kb and nucleosomes of 200 bp over each locus's range.
    const Level& loci = g.level(LevelId::Locus);
    for (uint32_t i = 0; i < loci.size(); i += 97) {
        const Range r = genomic_range(g, LevelId::Locus, i);
        EXPECT_EQ(descendants(g, LevelId::Locus, i, LevelId::Fiber).size(), (r.size() + 19999) / 20000);
        const Range nuc = descendants(g, LevelId::Locus, i, LevelId::Nucleosome);
        EXPECT_EQ(nuc.size(), (r.size() + 199) / 200);
        EXPECT_EQ(genomic_range(g, LevelId::Nucleosome, nuc.begin).begin, r.begin);
        EXPECT_EQ(genomic_range(g, LevelId::Nucleosome, nuc.end - 1).end, r.end);
    }
}

TEST_P(Fill, TheDataIsNeverAltered) {
    const Genome& read = GetParam().read();
    const Genome& g = GetParam().filled();
    ASSERT_EQ(g.chromosomes.size(), read.chromosomes.size());
    for (int k = 0; k < 2; ++k) {
        const Level& a = read.levels[k];
        const Level& b = g.levels[k];
        ASSERT_EQ(a.size(), b.size());
        for (uint32_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(a.pos[i].x, b.pos[i].x);
            ASSERT_EQ(a.pos[i].y, b.pos[i].y);
            ASSERT_EQ(a.pos[i].z, b.pos[i].z);
            ASSERT_EQ(a.radius_of(i), b.radius_of(i));
            const Range ra = genomic_range(read, static_cast<LevelId>(k), i);
            const Range rb = genomic_range(g, static_cast<LevelId>(k), i);
            ASSERT_EQ(ra.begin, rb.begin);
            ASSERT_EQ(ra.end, rb.end);
        }
    }
}

TEST_P(Fill, EachElementsNucleosomesCentreOnIt) {
    const Genome& g = GetParam().filled();
    const Level& loci = g.level(LevelId::Locus);
    double worst = 0;
    for (uint32_t i = 0; i < loci.size(); ++i) {
        const double d = distance(centroid_of(g, LevelId::Locus, i), loci.pos[i]) / loci.radius_of(i);
        worst = std::max(worst, d);
    }
    RecordProperty("worst_centroid_offset_in_radii", std::to_string(worst));
    EXPECT_LE(worst, 0.25);
}

TEST_P(Fill, NoStepBetweenConsecutiveNucleosomesJumps) {
    const Genome& g = GetParam().filled();
    const LevelId l = LevelId::Nucleosome;
    const Level& nuc = g.level(l);
    std::vector<float> steps;
    steps.reserve(nuc.size());
    for (uint32_t j = 0; j + 1 < nuc.size(); ++j) {
        // Consecutive on one chromosome copy, with no gap in the data between.
        if (chromosome_of(g, l, j) != chromosome_of(g, l, j + 1)) continue;
        if (genomic_range(g, l, j).end != genomic_range(g, l, j + 1).begin) continue;
        steps.push_back(distance(nuc.pos[j], nuc.pos[j + 1]));
    }
    ASSERT_GT(steps.size(), nuc.size() * 9 / 10);
    const float longest = *std::max_element(steps.begin(), steps.end());
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
    const float median = steps[steps.size() / 2];
    RecordProperty("longest_step_in_medians", std::to_string(longest / median));
    EXPECT_LE(longest, 3 * median);
}

TEST_P(Fill, ContactProbabilityAtTheFilesResolutionIsUnchanged) {
    const Genome& read = GetParam().read();
    const Genome& g = GetParam().filled();
    const Level& loci = read.level(LevelId::Locus);
    // The file's own P(s) with a contact radius of twice the median step,
    // against that of the generated detail binned back to the file's bins.
    std::vector<float> steps;
    for (uint32_t i = 0; i + 1 < loci.size(); ++i)
        if (next_on_chain(read, LevelId::Locus, i)) steps.push_back(distance(loci.pos[i], loci.pos[i + 1]));
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
    const double contact = 2.0 * steps[steps.size() / 2];
    std::vector<Vec3> binned(loci.size());
    for (uint32_t i = 0; i < loci.size(); ++i) binned[i] = centroid_of(g, LevelId::Locus, i);
    const auto before = contact_probability(read, loci.pos, contact);
    const auto after = contact_probability(g, binned, contact);
    ASSERT_EQ(before.size(), after.size());
    for (const auto& [k, p] : before) {
        ASSERT_GT(p, 0) << "separation " << k;
        EXPECT_NEAR(after.at(k) / p, 1.0, 1e-3) << "separation " << k << " bins";
    }
}

TEST_P(Fill, DeterministicForASeedAndAnyThreadCount) {
    const Genome& g = GetParam().filled();
    Genome one = GetParam().read();
    synth::FillOptions o;
    o.threads = 1;
    synth::fill_missing_levels(one, o);
    ASSERT_EQ(one.level(LevelId::Nucleosome).size(), g.level(LevelId::Nucleosome).size());
    const auto& a = one.level(LevelId::Nucleosome).pos;
    const auto& b = g.level(LevelId::Nucleosome).pos;
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)));
    Genome other = GetParam().read();
    o.seed = 2;
    synth::fill_missing_levels(other, o);
    EXPECT_NE(0, std::memcmp(other.level(LevelId::Nucleosome).pos.data(), b.data(), 1000 * sizeof(Vec3)));
    EXPECT_EQ(other.origin[3].seed, 2u);
}

TEST_P(Fill, EveryLevelOfTheJourneyHasContentAtItsFocus) {
    // GL-free: what the frame layer hands the renderer, at each of the eight
    // levels and half-way between them, at the default focus.
    const Genome& g = GetParam().filled();
    scale::ScaleParams p;
    const plan::Focus focus = plan::resolve_focus(g, {}, p);
    frame::FrameCache cache;
    const frame::Assets assets{&molecule::builtin_template(), nullptr};
    for (double s = 0; s <= 7.001; s += 0.5) {
        const plan::RenderPlan pl = plan::build_plan(g, s, 0, focus, p);
        EXPECT_FALSE(pl.blank()) << "scale " << s;
        EXPECT_TRUE(pl.missing.empty()) << "scale " << s;
        const frame::Frame f = frame::build_frame(g, pl, p, assets, {320, 180}, cache);
        EXPECT_GT(f.instances(), 0u) << "scale " << s;
        // From chromosome-detail on (and as it fades in), the picture shows
        // generated detail and says so; up to the chromosome level it does not.
        if (s >= 2) {
            EXPECT_FALSE(f.generated.empty()) << "scale " << s;
        } else if (s <= 1) {
            EXPECT_TRUE(f.generated.empty()) << "scale " << s;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(RealData, Fill, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Fill, GapsInTheDataStayGaps) {
    // hickit_unsorted_gap.3dg lacks one bin of chr2: no nucleosome covers it.
    Genome g = read_file(std::string(ST_TEST_DATA) + "/3dg/hickit_unsorted_gap.3dg");
    synth::fill_missing_levels(g);
    const Level& loci = g.level(LevelId::Locus);
    bool found = false;
    for (uint32_t i = 0; i + 1 < loci.size(); ++i) {
        const Range a = genomic_range(g, LevelId::Locus, i), b = genomic_range(g, LevelId::Locus, i + 1);
        if (chromosome_of(g, LevelId::Locus, i) != chromosome_of(g, LevelId::Locus, i + 1) || a.end == b.begin) continue;
        found = true;
        const uint32_t c = chromosome_of(g, LevelId::Locus, i);
        EXPECT_FALSE(element_at(g, c, a.end, LevelId::Nucleosome)) << "bp " << a.end;
        EXPECT_TRUE(element_at(g, c, a.end - 1, LevelId::Nucleosome));
        EXPECT_TRUE(element_at(g, c, b.begin, LevelId::Nucleosome));
    }
    EXPECT_TRUE(found) << "the fixture has a gap";
}

TEST(Fill, WithoutGeneratedDetailALevelWithoutDataIsBlank) {
    scale::ScaleParams p;
    const Genome& g = cell();
    const plan::Focus focus = plan::resolve_focus(g, {}, p);
    EXPECT_FALSE(plan::build_plan(g, 1, 0, focus, p).blank());
    const plan::RenderPlan pl = plan::build_plan(g, 3, 0, focus, p);
    EXPECT_TRUE(pl.blank());
    EXPECT_TRUE(pl.generated.empty());
}

TEST(Fill, CompleteGenomesAreLeftAlone) {
    Genome g = gss500();
    synth::fill_missing_levels(g);
    const size_t n = g.level(LevelId::Nucleosome).size();
    synth::fill_missing_levels(g);
    EXPECT_EQ(g.level(LevelId::Nucleosome).size(), n);
    EXPECT_FALSE(synth::can_fill(g));
}
