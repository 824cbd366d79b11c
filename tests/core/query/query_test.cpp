// Spatial queries (core/query) on hand-built genomes with answers computed by
// hand (a straight chain, a circle, two copies at known offsets), against
// brute force on the generated genome (neighbours, distance maps), and P(s)
// of Hilbert chains (the fractal globule's s^-1).
#include "core/query/query.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
#include <gtest/gtest.h>
#include <numeric>
#include <stdexcept>

#include "core/analysis/genome_stats.hpp"
#include "core/query/index_cache.hpp"
#include "core/synth/generator.hpp"
#include "core/synth/hilbert.hpp"
#include "core/util/rng.hpp"

using namespace st;
using namespace st::query;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kLocusBp = 1000;
constexpr double kSpacingNm = 50;

struct ChromSpec {
    std::string name;
    uint16_t copy = 0;
    std::vector<Vec3> pos;  // one locus of kLocusBp each
};

// Chromosome and locus levels; with `fibers`, two fibers of kLocusBp / 2 per
// locus (at the locus' x -/+ 5 nm), except locus `no_fibers` of each chromosome.
Genome chain_genome(const std::vector<ChromSpec>& cs, bool fibers = false, uint32_t no_fibers = 0xFFFFFFFFu) {
    Genome g;
    g.assembly = "hg38";
    g.level_count = fibers ? 3 : 2;
    for (uint32_t c = 0; c < cs.size(); ++c) {
        const uint32_t n = static_cast<uint32_t>(cs[c].pos.size());
        g.chromosomes.push_back({cs[c].name, cs[c].copy == 0 ? Copy::Maternal : Copy::Paternal, cs[c].copy, n * kLocusBp});
        Vec3 sum{};
        for (const Vec3& p : cs[c].pos) sum = sum + p;
        g.levels[0].pos.push_back(sum * (1.0f / static_cast<float>(n)));
        g.levels[0].start.push_back(0);
        g.levels[0].end.push_back(n * kLocusBp);
        g.levels[0].radius.push_back(1);
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t locus = static_cast<uint32_t>(g.levels[1].pos.size());
            g.levels[1].pos.push_back(cs[c].pos[i]);
            g.levels[1].start.push_back(i * kLocusBp);
            g.levels[1].parent.push_back(c);
            if (!fibers || i == no_fibers) continue;
            for (int h = 0; h < 2; ++h) {
                g.levels[2].pos.push_back(cs[c].pos[i] + Vec3{h ? 5.0f : -5.0f, 0, 0});
                g.levels[2].start.push_back(i * kLocusBp + h * kLocusBp / 2);
                g.levels[2].end.push_back(i * kLocusBp + (h + 1) * kLocusBp / 2);
                g.levels[2].parent.push_back(locus);
            }
        }
    }
    g.levels[1].uniform_radius = 10;
    g.levels[2].uniform_radius = 5;
    const std::string problem = finish_levels(g);
    EXPECT_EQ(problem, "");
    return g;
}

// n loci along +x, kSpacingNm apart, shifted by `offset`.
std::vector<Vec3> straight(uint32_t n, Vec3 offset = {}) {
    std::vector<Vec3> p;
    for (uint32_t i = 0; i < n; ++i) p.push_back(Vec3{static_cast<float>(i * kSpacingNm), 0, 0} + offset);
    return p;
}

const app::GeneTable& test_genes() {
    static const app::GeneTable t = app::GeneTable::parse(
        "chrom\tstart\tend\tsymbol\tid\tdescription\n"
        "chrA\t2001\t4000\tFOO\tx1\tfoo gene\n"
        "chrB\t1\t500\tBAR\tx2\tbar gene\n"
        "chrZ\t1\t500\tNOWHERE\tx3\ton a chromosome the genome lacks\n");
    return t;
}

// chrA in two copies (copy 1 shifted by 100 nm in y), chrB in one, 20 loci each.
const Genome& two_copies() {
    static const Genome g = chain_genome({{"chrA", 0, straight(20)},
                                          {"chrA", 1, straight(20, {0, 100, 0})},
                                          {"chrB", 0, straight(20, {0, 0, 1000})}});
    return g;
}

RegionSet region(const Genome& g, const std::string& text) { return parse_region(text, g, test_genes()); }

double dist(const Point3& a, const Point3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

const Genome& mini() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        EXPECT_TRUE(synth::apply_preset("mini", o));
        return synth::generate(o);
    }();
    return g;
}

}  // namespace

// --- regions -------------------------------------------------------------------

TEST(QueryRegion, PointsRangesCopiesAndGenes) {
    const Genome& g = two_copies();
    RegionSet r = region(g, "chrA:5,500");
    EXPECT_TRUE(r.point);
    EXPECT_TRUE(r.every_copy);
    ASSERT_EQ(r.copies.size(), 2u);
    EXPECT_EQ(r.copies[0].chromosome, 0u);
    EXPECT_EQ(r.copies[1].chromosome, 1u);
    EXPECT_EQ(r.copies[1].begin, 5500u);
    EXPECT_EQ(r.copies[1].end, 5501u);

    r = region(g, "chrA:1,000-3,000");
    EXPECT_FALSE(r.point);
    EXPECT_EQ(r.copies.size(), 2u);
    EXPECT_EQ(r.copies[0].begin, 1000u);
    EXPECT_EQ(r.copies[0].end, 3000u);

    // The unit of the end applies to a bare begin; #1 is the second copy.
    r = region(g, "chrA#1:1.5-2.5kb");
    EXPECT_FALSE(r.every_copy);
    ASSERT_EQ(r.copies.size(), 1u);
    EXPECT_EQ(r.copies[0].chromosome, 1u);
    EXPECT_EQ(r.copies[0].begin, 1500u);
    EXPECT_EQ(r.copies[0].end, 2500u);

    r = region(g, "chrB");
    ASSERT_EQ(r.copies.size(), 1u);
    EXPECT_EQ(r.copies[0].chromosome, 2u);
    EXPECT_EQ(r.copies[0].begin, 0u);
    EXPECT_EQ(r.copies[0].end, 20 * kLocusBp);
    r = region(g, "chrA#0");
    ASSERT_EQ(r.copies.size(), 1u);
    EXPECT_EQ(r.copies[0].chromosome, 0u);

    // A gene: its 0-based half-open range on every copy (the table is 1-based).
    r = region(g, "foo");
    EXPECT_EQ(r.gene, "FOO");
    EXPECT_EQ(r.chromosome, "chrA");
    ASSERT_EQ(r.copies.size(), 2u);
    EXPECT_EQ(r.copies[0].begin, 2000u);
    EXPECT_EQ(r.copies[0].end, 4000u);
    EXPECT_EQ(region_label(g, r.copies[1]), "chrA#1:2,000-4,000");
}

TEST(QueryRegion, ErrorsSayWhatIsWrong) {
    const Genome& g = two_copies();
    auto message = [&](const std::string& text) {
        try {
            region(g, text);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("chrQ:100").find("no chromosome 'chrQ'"), std::string::npos) << message("chrQ:100");
    EXPECT_NE(message("NOPE").find("no chromosome or gene"), std::string::npos);
    EXPECT_NE(message("NOWHERE").find("does not have"), std::string::npos);
    EXPECT_NE(message("chrA:20,000").find("outside"), std::string::npos);  // one past the last base
    EXPECT_NO_THROW(region(g, "chrA:19,999"));
    EXPECT_NE(message("chrA:19,000-21,000").find("outside"), std::string::npos);
    EXPECT_NE(message("chrA:3,000-2,000").find("start before it ends"), std::string::npos);
    EXPECT_NE(message("chrA:3,000-3,000").find("start before it ends"), std::string::npos);
    EXPECT_NE(message("chrA#2").find("no copy #2"), std::string::npos);
    EXPECT_NE(message("chrA#x").find("copy after #"), std::string::npos);
    EXPECT_NE(message("chrA:abc").find("not a position"), std::string::npos);
    EXPECT_NE(message("").find("empty"), std::string::npos);
}

TEST(QueryRegion, LengthsInNanometres) {
    EXPECT_DOUBLE_EQ(parse_length_nm("300nm"), 300);
    EXPECT_DOUBLE_EQ(parse_length_nm("0.3um"), 300);
    EXPECT_DOUBLE_EQ(parse_length_nm("1.5\xc2\xb5m"), 1500);
    EXPECT_DOUBLE_EQ(parse_length_nm(" 300 "), 300);
    EXPECT_DOUBLE_EQ(parse_length_nm("2.5 NM"), 2.5);
    for (const char* bad : {"", "nm", "abc", "-3nm", "0", "3 parsecs"}) EXPECT_THROW(parse_length_nm(bad), std::invalid_argument) << bad;
}

TEST(QueryRegion, ElementsOverlappingARange) {
    const Genome g = chain_genome({{"chrA", 0, straight(10)}}, true, 3);
    const Region r{0, 1500, 2600};  // loci 1, 2; fibers 3 (1500-2000), 4, 5 (2500-3000)
    const Range loci = elements_in(g, LevelId::Locus, r);
    EXPECT_EQ(loci.begin, 1u);
    EXPECT_EQ(loci.end, 3u);
    const Range fibers = elements_in(g, LevelId::Fiber, r);
    EXPECT_EQ(fibers.begin, 3u);
    EXPECT_EQ(fibers.end, 6u);
    // Locus 3 has no fibers: nothing there at the fiber level.
    EXPECT_EQ(elements_in(g, LevelId::Fiber, Region{0, 3100, 3900}).size(), 0u);
    EXPECT_EQ(elements_in(g, LevelId::Locus, Region{0, 3100, 3900}).size(), 1u);
}

// --- distance ----------------------------------------------------------------------

TEST(QueryDistance, StraightChainIsSpacingTimesIndexDifference) {
    const Genome g = chain_genome({{"chrA", 0, straight(20)}});
    for (auto [i, j] : {std::pair{1, 7}, std::pair{0, 19}, std::pair{4, 5}, std::pair{3, 3}}) {
        const auto d = distance(g, region(g, "chrA:" + std::to_string(i * kLocusBp + 500)),
                                region(g, "chrA:" + std::to_string(j * kLocusBp + 10)));
        ASSERT_EQ(d.size(), 1u);
        EXPECT_EQ(d[0].level, LevelId::Locus);
        EXPECT_NEAR(d[0].distance_nm, kSpacingNm * std::abs(i - j), 1e-3);
        EXPECT_TRUE(d[0].same_chromosome);
        EXPECT_EQ(d[0].separation_bp, std::abs((j * 1000 + 10) - (i * 1000 + 500)));
    }
    // Ranges: the centroid of loci 0-2 (x = 50) against locus 5 (x = 250).
    const auto d = distance(g, region(g, "chrA:0-3000"), region(g, "chrA:5000-6000"));
    EXPECT_EQ(d[0].elements_a, 3u);
    EXPECT_EQ(d[0].elements_b, 1u);
    EXPECT_NEAR(d[0].centroid_a.x, 50, 1e-6);
    EXPECT_NEAR(d[0].distance_nm, 200, 1e-3);
    EXPECT_EQ(d[0].separation_bp, 5500 - 1500);
}

TEST(QueryDistance, CircleIsTheChord) {
    constexpr int n = 36;
    constexpr double radius = 1000;
    std::vector<Vec3> p;
    for (int i = 0; i < n; ++i)
        p.push_back({static_cast<float>(radius * std::cos(2 * kPi * i / n)), static_cast<float>(radius * std::sin(2 * kPi * i / n)), 0});
    const Genome g = chain_genome({{"chrC", 0, p}});
    for (int k : {1, 5, 9, 18, 27}) {
        const auto d = distance(g, region(g, "chrC:100"), region(g, "chrC:" + std::to_string(k * kLocusBp + 100)));
        EXPECT_NEAR(d[0].distance_nm, 2 * radius * std::sin(kPi * k / n), 1e-2) << k;
    }
    // The whole circle's centroid is its centre: a radius from any point.
    const auto d = distance(g, region(g, "chrC"), region(g, "chrC:7,500"));
    EXPECT_NEAR(d[0].distance_nm, radius, 1e-2);
}

TEST(QueryDistance, CopiesPairCopyWithCopyOrEveryPair) {
    const Genome& g = two_copies();
    // Same chromosome, every copy on both sides: copy i with copy i.
    auto d = distance(g, region(g, "chrA:1500"), region(g, "chrA:7500"));
    ASSERT_EQ(d.size(), 2u);
    for (const auto& p : d) {
        EXPECT_EQ(p.a.chromosome, p.b.chromosome);
        EXPECT_NEAR(p.distance_nm, 300, 1e-3);
    }
    // One copy named: against every copy of the other.
    d = distance(g, region(g, "chrA#0:1500"), region(g, "chrA:7500"));
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0].distance_nm, 300, 1e-3);
    EXPECT_NEAR(d[1].distance_nm, std::hypot(300.0, 100.0), 1e-3);
    d = distance(g, region(g, "chrA#0:1500"), region(g, "chrA#1:1500"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0].distance_nm, 100, 1e-3);
    EXPECT_TRUE(d[0].same_chromosome);
    EXPECT_EQ(d[0].separation_bp, 0);
    // Different chromosomes: every pair; no genomic separation.
    d = distance(g, region(g, "chrA:500"), region(g, "chrB:500"));
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0].distance_nm, 1000, 1e-3);
    EXPECT_NEAR(d[1].distance_nm, std::hypot(1000.0, 100.0), 1e-3);
    EXPECT_FALSE(d[1].same_chromosome);
}

TEST(QueryDistance, FinestLevelWithElementsInBoth) {
    // Fibers at locus x -/+ 5 nm, none in locus 3.
    const Genome g = chain_genome({{"chrA", 0, straight(10)}}, true, 3);
    auto d = distance(g, region(g, "chrA:1,100"), region(g, "chrA:5,900"));
    EXPECT_EQ(d[0].level, LevelId::Fiber);
    EXPECT_NEAR(d[0].distance_nm, (250 + 5) - (50 - 5), 1e-3);
    d = distance(g, region(g, "chrA:1,100"), region(g, "chrA:3,200"));
    EXPECT_EQ(d[0].level, LevelId::Locus);
    EXPECT_NEAR(d[0].distance_nm, 100, 1e-3);
}

// --- the spatial index ----------------------------------------------------------------

TEST(QuerySpatialIndex, RadiusAndNearestAgreeWithBruteForce) {
    Rng rng(7);
    std::vector<Vec3> p(20000);
    for (auto& v : p)  // a dense ball and a sparse shell: uneven density
        v = rng.uniform() < 0.8 ? Vec3{float(rng.uniform() * 200), float(rng.uniform() * 200), float(rng.uniform() * 200)}
                                : Vec3{float(rng.uniform() * 2000 - 900), float(rng.uniform() * 2000 - 900), float(rng.uniform() * 50)};
    for (double cell : {0.0, 7.0, 300.0}) {
        const SpatialIndex index(p, cell);
        EXPECT_EQ(index.size(), p.size());
        for (int q = 0; q < 200; ++q) {
            const Vec3 c{float(rng.uniform() * 2400 - 1100), float(rng.uniform() * 2400 - 1100), float(rng.uniform() * 300 - 50)};
            const double r = rng.uniform() * 150;
            std::vector<uint32_t> want;
            uint32_t nearest = SpatialIndex::kNone;
            double best = 1e30;
            for (uint32_t i = 0; i < p.size(); ++i) {
                const double d = std::hypot(double{p[i].x} - c.x, double{p[i].y} - c.y, double{p[i].z} - c.z);
                if (d <= r) want.push_back(i);
                if (d < best) best = d, nearest = i;
            }
            ASSERT_EQ(index.within(c, r), want) << "cell " << cell << " query " << q;
            const auto hit = index.nearest(c, r);
            if (best <= r) {
                EXPECT_EQ(hit.index, nearest);
                EXPECT_NEAR(hit.distance, best, 1e-6);
            } else {
                EXPECT_EQ(hit.index, SpatialIndex::kNone);
            }
            EXPECT_EQ(index.nearest(c, 1e9).index, nearest);
        }
    }
    EXPECT_EQ(SpatialIndex(std::vector<Vec3>{}).within({0, 0, 0}, 10).size(), 0u);
    EXPECT_EQ(SpatialIndex(std::vector<Vec3>{}).nearest({0, 0, 0}, 10).index, SpatialIndex::kNone);
}

// --- neighbours ------------------------------------------------------------------

TEST(QueryNeighbours, ChainRunsAroundTheRegionAndTheOtherCopy) {
    const Genome& g = two_copies();
    const SpatialIndex index = SpatialIndex::of_level(g, LevelId::Locus);
    NeighbourOptions o;
    o.radius_nm = 120;
    // Locus 5 of copy 0 (x = 250): loci 3, 4, 6, 7 of its copy (100, 50, 50, 100 nm)
    // and locus 5 of copy 1 (100 nm); chrB is 1000 nm away.
    const auto n = neighbours(g, index, LevelId::Locus, region(g, "chrA#0:5000-6000"), o, &test_genes());
    ASSERT_EQ(n.copies.size(), 1u);
    const auto& c = n.copies[0];
    EXPECT_FALSE(c.from_centroid);
    EXPECT_EQ(c.elements, 7u);
    ASSERT_EQ(c.runs.size(), 3u);
    EXPECT_EQ(c.runs[0].chromosome, 0u);
    EXPECT_EQ(c.runs[0].elements.begin, 3u);
    EXPECT_EQ(c.runs[0].elements.end, 5u);
    EXPECT_EQ(c.runs[0].bp.begin, 3000u);
    EXPECT_EQ(c.runs[0].bp.end, 5000u);
    EXPECT_NEAR(c.runs[0].min_distance_nm, 50, 1e-3);
    EXPECT_EQ(c.runs[0].nearest, 4u);
    EXPECT_EQ(c.runs[1].elements.begin, 6u);
    EXPECT_EQ(c.runs[1].elements.end, 8u);
    EXPECT_EQ(c.runs[2].chromosome, 1u);
    // Copy 1's loci 4-6: 112, 100 and 112 nm away.
    EXPECT_EQ(c.runs[2].elements.begin, 24u);
    EXPECT_EQ(c.runs[2].elements.size(), 3u);
    EXPECT_NEAR(c.runs[2].min_distance_nm, 100, 1e-3);
    EXPECT_EQ(c.runs[2].nearest, 25u);
    // The gene FOO (2,000-4,000) overlaps the first run.
    ASSERT_FALSE(c.runs[0].genes.empty());
    EXPECT_EQ(c.runs[0].genes[0].gene->symbol, "FOO");
    EXPECT_EQ(c.runs[0].genes[0].distance_bp, 0u);

    // A range: within the radius of any of its loci (4-6: x 200..300).
    const auto m = neighbours(g, index, LevelId::Locus, region(g, "chrA#0:4000-7000"), o, nullptr);
    ASSERT_GE(m.copies[0].runs.size(), 2u);
    EXPECT_EQ(m.copies[0].runs[0].elements.begin, 2u);
    EXPECT_EQ(m.copies[0].runs[1].elements.end, 9u);
    EXPECT_TRUE(m.copies[0].runs[0].genes.empty());
    // A point on every copy: from the covering locus' centre, one answer per copy.
    const auto p = neighbours(g, index, LevelId::Locus, region(g, "chrA:5500"), o, nullptr);
    ASSERT_EQ(p.copies.size(), 2u);
    EXPECT_TRUE(p.copies[1].from_centroid);
    EXPECT_EQ(p.copies[1].elements, 7u);
    EXPECT_EQ(p.copies[1].runs[0].chromosome, 0u);  // copy 0's loci 4-6, 100 nm below locus 5
    EXPECT_EQ(p.copies[1].runs[0].elements.begin, 4u);
    EXPECT_EQ(p.copies[1].runs[0].elements.end, 7u);
    EXPECT_EQ(p.copies[1].runs[0].nearest, 5u);
}

namespace {

// Brute force: every element of level l within r of c but `self`, by index, with distances.
std::vector<std::pair<uint32_t, double>> brute_within(const Genome& g, LevelId l, Vec3 c, double r, uint32_t self) {
    std::vector<std::pair<uint32_t, double>> out;
    const auto& pos = g.level(l).pos;
    for (uint32_t i = 0; i < pos.size(); ++i) {
        const double dx = double{pos[i].x} - c.x, dy = double{pos[i].y} - c.y, dz = double{pos[i].z} - c.z;
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= r * r && i != self) out.push_back({i, std::sqrt(d2)});
    }
    return out;
}

std::string fmt_region(const std::string& name, uint16_t copy, uint32_t bp) {
    return name + "#" + std::to_string(copy) + ":" + std::to_string(bp);
}

void check_neighbours_against_brute_force(const Genome& g, int centres, double radius, uint64_t seed,
                                         LevelId l = LevelId::Nucleosome) {
    const SpatialIndex index = SpatialIndex::of_level(g, l);
    const Level& lv = g.level(l);
    Rng rng(seed);
    NeighbourOptions o;
    o.radius_nm = radius;
    for (int q = 0; q < centres; ++q) {
        const auto e = static_cast<uint32_t>(rng.uniform() * static_cast<double>(lv.size() - 1));
        const uint32_t chrom = chromosome_of(g, l, e);
        const Chromosome& c = g.chromosomes[chrom];
        const RegionSet rs = parse_region(fmt_region(c.name, c.copy_index, lv.start[e]), g, test_genes());
        ASSERT_EQ(rs.copies.size(), 1u);
        const auto n = neighbours(g, index, l, rs, o, nullptr);
        const auto& got = n.copies[0];
        ASSERT_EQ(got.query_elements.begin, e);
        const auto want = brute_within(g, l, lv.pos[e], radius, e);
        ASSERT_EQ(got.elements, want.size()) << "centre " << q;
        // The runs cover exactly the brute-force elements, with their minimum distance.
        size_t k = 0;
        for (const auto& run : got.runs) {
            double best = 1e30;
            for (uint32_t i = run.elements.begin; i < run.elements.end; ++i, ++k) {
                ASSERT_LT(k, want.size());
                ASSERT_EQ(want[k].first, i);
                best = std::min(best, want[k].second);
            }
            EXPECT_NEAR(run.min_distance_nm, best, 1e-3);
            EXPECT_EQ(run.chromosome, chromosome_of(g, l, run.elements.begin));
            EXPECT_EQ(run.chromosome, chromosome_of(g, l, run.elements.end - 1));
        }
        EXPECT_EQ(k, want.size());
    }
}

}  // namespace

TEST(QueryNeighbours, AgreeWithBruteForceOnTheMiniGenome) {
    check_neighbours_against_brute_force(mini(), 1000, 300, 11);
}

TEST(QueryNeighbours, RangesAgreeWithBruteForceOnTheMiniGenome) {
    // A range: the distance of an element is its minimum over the range's elements.
    const Genome& g = mini();
    const LevelId l = LevelId::Nucleosome;
    const Level& lv = g.level(l);
    const SpatialIndex index = SpatialIndex::of_level(g, l);
    Rng rng(21);
    NeighbourOptions o;
    o.radius_nm = 200;
    for (int q = 0; q < 100; ++q) {
        const auto e = static_cast<uint32_t>(rng.uniform() * static_cast<double>(lv.size() - 200));
        const uint32_t chrom = chromosome_of(g, l, e);
        const Chromosome& c = g.chromosomes[chrom];
        const uint32_t begin = lv.start[e], end = std::min(c.length, begin + 10'000);
        const RegionSet rs = parse_region(fmt_region(c.name, c.copy_index, begin) + "-" + std::to_string(end), g, test_genes());
        const auto got = neighbours(g, index, l, rs, o, nullptr).copies[0];
        const Range self = got.query_elements;
        ASSERT_EQ(self.begin, e);
        // Brute force, with a box around the range to skip most elements quickly.
        Vec3 blo = lv.pos[self.begin], bhi = blo;
        for (uint32_t i = self.begin; i < self.end; ++i) {
            blo = {std::min(blo.x, lv.pos[i].x), std::min(blo.y, lv.pos[i].y), std::min(blo.z, lv.pos[i].z)};
            bhi = {std::max(bhi.x, lv.pos[i].x), std::max(bhi.y, lv.pos[i].y), std::max(bhi.z, lv.pos[i].z)};
        }
        const auto r = static_cast<float>(o.radius_nm);
        std::vector<std::pair<uint32_t, double>> want;
        for (uint32_t i = 0; i < lv.size(); ++i) {
            const Vec3 p = lv.pos[i];
            if ((i >= self.begin && i < self.end) || p.x < blo.x - r || p.y < blo.y - r || p.z < blo.z - r || p.x > bhi.x + r ||
                p.y > bhi.y + r || p.z > bhi.z + r)
                continue;
            double best = 1e30;
            for (uint32_t j = self.begin; j < self.end; ++j) {
                const double dx = double{p.x} - lv.pos[j].x, dy = double{p.y} - lv.pos[j].y, dz = double{p.z} - lv.pos[j].z;
                best = std::min(best, dx * dx + dy * dy + dz * dz);
            }
            if (best <= o.radius_nm * o.radius_nm) want.push_back({i, std::sqrt(best)});
        }
        ASSERT_EQ(got.elements, want.size()) << "range " << q;
        size_t k = 0;
        for (const auto& run : got.runs) {
            double best = 1e30;
            for (uint32_t i = run.elements.begin; i < run.elements.end; ++i, ++k) {
                ASSERT_EQ(want[k].first, i);
                best = std::min(best, want[k].second);
            }
            EXPECT_NEAR(run.min_distance_nm, best, 1e-3);
            const Vec3 np = lv.pos[run.nearest];
            double nd = 1e30;
            for (uint32_t j = self.begin; j < self.end; ++j) nd = std::min<double>(nd, st::distance(np, lv.pos[j]));
            EXPECT_NEAR(nd, best, 1e-3);  // the run's nearest element is at that distance
        }
    }
}

TEST(QueryNeighbours, AgreeWithBruteForceOnTheBuiltInGenome) {
    // The whole built-in genome: 1,000 random centres at the fiber level
    // (1.5 million fibers; a 300 nm ball holds a few of them, so the radius
    // is 1,000 nm there), and 25 at the nucleosome level (30 million, where
    // each brute-force pass scans them all).
    const Genome g = synth::generate(synth::GeneratorOptions{});
    check_neighbours_against_brute_force(g, 1000, 1000, 13, LevelId::Fiber);
    check_neighbours_against_brute_force(g, 25, 300, 12);
}

// --- maps -----------------------------------------------------------------------

TEST(QueryMaps, ChainMapIsHandComputed) {
    // Loci of 1 kb, bins of 2 kb: bin k's centroid is at x = (2k + 0.5) * 50.
    const Genome g = chain_genome({{"chrA", 0, straight(20)}});
    const auto maps = distance_maps(g, region(g, "chrA:2,000-12,000"), 2000);
    ASSERT_EQ(maps.size(), 1u);
    const CopyMap& m = maps[0];
    EXPECT_EQ(m.level, LevelId::Locus);
    EXPECT_EQ(m.first_bin, 1u);
    ASSERT_EQ(m.n, 5);
    EXPECT_DOUBLE_EQ(m.axis_begin_bp(), 2000);
    EXPECT_DOUBLE_EQ(m.axis_end_bp(), 12000);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(m.elements[i], 2u);
        for (int j = 0; j < 5; ++j) EXPECT_NEAR(m.distance_nm[i * 5 + j], 100.0 * std::abs(i - j), 1e-3);
    }
    const auto contact = contact_map(m, 150);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) EXPECT_EQ(contact[i * 5 + j], std::abs(i - j) <= 1 ? 1.0f : 0.0f);
    // Bins not aligned with the region: the first and last are partial.
    const auto part = distance_map(g, Region{0, 1500, 4500}, 2000);
    EXPECT_EQ(part.n, 3);  // bins 0, 1, 2 (0-2 kb, 2-4 kb, 4-6 kb)
    EXPECT_EQ(part.elements[0], 1u);
    EXPECT_EQ(part.elements[2], 1u);
    // Too many bins, no fine enough level.
    EXPECT_THROW(distance_map(g, Region{0, 0, 20000}, 1), std::invalid_argument);
    EXPECT_THROW(distance_map(g, Region{0, 0, 20000}, 500), std::invalid_argument);
}

TEST(QueryMaps, EmptyBinsAreNaNAndCopiesHaveAMapEach) {
    // Fibers of 500 bp, none in locus 3: at 500 bp the map uses fibers and bins 6, 7 are empty.
    const Genome g = chain_genome({{"chrA", 0, straight(10)}, {"chrA", 1, straight(10, {0, 100, 0})}}, true, 3);
    const auto maps = distance_maps(g, region(g, "chrA:0-5000"), 500);
    ASSERT_EQ(maps.size(), 2u);
    for (const CopyMap& m : maps) {
        EXPECT_EQ(m.level, LevelId::Fiber);
        ASSERT_EQ(m.n, 10);
        for (int i = 0; i < 10; ++i)
            for (int j = 0; j < 10; ++j) {
                const float d = m.distance_nm[i * 10 + j];
                if (i == 6 || i == 7 || j == 6 || j == 7) {
                    EXPECT_TRUE(std::isnan(d)) << i << "," << j;
                    EXPECT_TRUE(std::isnan(contact_map(m, 100)[i * 10 + j]));
                } else {
                    // Fiber k at x = (k / 2) * 50 -/+ 5.
                    auto x = [](int k) { return (k / 2) * 50.0 + (k % 2 ? 5 : -5); };
                    EXPECT_NEAR(d, std::abs(x(i) - x(j)), 1e-3);
                }
            }
    }
    EXPECT_EQ(maps[1].region.chromosome, 1u);
}

TEST(QueryMaps, MiniGenomeMapIsSymmetricWithBruteForceCentroids) {
    const Genome& g = mini();
    const RegionSet rs = parse_region("chr1", g, test_genes());
    constexpr uint32_t res = 100'000;
    const auto maps = distance_maps(g, rs, res);
    ASSERT_EQ(maps.size(), 2u);
    for (const CopyMap& m : maps) {
        EXPECT_EQ(m.level, LevelId::Nucleosome);
        const auto n = static_cast<size_t>(m.n);
        EXPECT_EQ(n, (g.chromosomes[m.region.chromosome].length + res - 1) / res);
        // Brute force: every nucleosome of the copy, binned by start.
        std::vector<Point3> c(n);
        std::vector<double> count(n, 0);
        const Level& lv = g.level(LevelId::Nucleosome);
        for (uint32_t i = 0; i < lv.size(); ++i) {
            if (chromosome_of(g, LevelId::Nucleosome, i) != m.region.chromosome) continue;
            const size_t k = lv.start[i] / res;
            c[k].x += lv.pos[i].x, c[k].y += lv.pos[i].y, c[k].z += lv.pos[i].z;
            ++count[k];
        }
        for (size_t i = 0; i < n; ++i) {
            ASSERT_GT(count[i], 0);
            EXPECT_EQ(m.elements[i], count[i]);
            c[i] = {c[i].x / count[i], c[i].y / count[i], c[i].z / count[i]};
        }
        for (size_t i = 0; i < n; ++i) {
            EXPECT_EQ(m.distance_nm[i * n + i], 0.0f);
            for (size_t j = 0; j < n; ++j) {
                ASSERT_EQ(m.distance_nm[i * n + j], m.distance_nm[j * n + i]);
                EXPECT_NEAR(m.distance_nm[i * n + j], dist(c[i], c[j]), 1e-3 * (1 + dist(c[i], c[j])));
            }
        }
    }
}

// --- P(s) and radial order ------------------------------------------------------------

namespace {

// Chromosomes that are Hilbert chains: n loci of 10 kb each filling a cube of side 2000 nm.
Genome hilbert_genome(const std::vector<uint64_t>& counts) {
    std::vector<ChromSpec> cs;
    for (size_t c = 0; c < counts.size(); ++c) {
        std::vector<synth::Point3d> p(counts[c]);
        synth::hilbert_fill(counts[c], p.data());
        ChromSpec s{"chr" + std::to_string(c + 1), 0, {}};
        for (const auto& q : p)
            s.pos.push_back({static_cast<float>(q.x * 2000 + 5000.0 * c), static_cast<float>(q.y * 2000), static_cast<float>(q.z * 2000)});
        cs.push_back(std::move(s));
    }
    Genome g = chain_genome(cs);
    // 10 kb loci.
    for (auto& s : g.levels[1].start) s *= 10;
    for (auto& c : g.chromosomes) c.length *= 10;
    g.levels[0].end = {};
    for (const auto& c : g.chromosomes) g.levels[0].end.push_back(c.length);
    return g;
}

// Least-squares slope of log y on log x.
double fit_slope(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i) mx += std::log(x[i]), my += std::log(y[i]);
    mx /= x.size(), my /= y.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
        sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
    }
    return sxy / sxx;
}

}  // namespace

TEST(QueryContactProbability, HilbertChainFallsAsTheFractalGlobule) {
    // 2^15 loci of 10 kb (328 Mb) and a chain of 20000: 100 kb beads of ten loci.
    const Genome g = hilbert_genome({32768, 20000});
    ASSERT_EQ(validate(g), "");
    analysis::ContactOptions o;
    o.per_chromosome = true;
    o.anchors_per_copy = 5000;  // every bead an anchor: the brute force below sees the same pairs
    const auto ps = analysis::contact_probability(g, o);
    EXPECT_EQ(ps.level, LevelId::Locus);
    EXPECT_EQ(ps.elements_per_bead, 10u);
    // The fractal globule: P(s) ~ s^-1 (hilbert.hpp), within the generator's bound.
    EXPECT_GT(ps.slope, -1.3);
    EXPECT_LT(ps.slope, -0.8);
    // Independently: every pair of beads, pooled in wide bins of separation
    // over 0.5-7 Mb (the Hilbert curve's P at one separation jumps with its
    // octree), against the same radius.
    const std::vector<uint32_t> edges = {5, 7, 10, 14, 20, 28, 40, 56, 71};  // beads of 100 kb
    std::vector<double> pairs_in(edges.size() - 1, 0), hits_in(pairs_in.size(), 0), log_sum(pairs_in.size(), 0);
    const Level& lv = g.level(LevelId::Locus);
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
        const Range r = descendants(g, LevelId::Chromosome, c, LevelId::Locus);
        std::vector<Vec3> bead(r.size() / 10);
        for (uint32_t b = 0; b < bead.size(); ++b) {
            Point3 m;
            for (uint32_t i = 0; i < 10; ++i) m.x += lv.pos[r.begin + 10 * b + i].x, m.y += lv.pos[r.begin + 10 * b + i].y, m.z += lv.pos[r.begin + 10 * b + i].z;
            bead[b] = {float(m.x / 10), float(m.y / 10), float(m.z / 10)};
        }
        for (size_t k = 0; k + 1 < edges.size(); ++k)
            for (uint32_t d = edges[k]; d < edges[k + 1]; ++d)
                for (uint32_t b = 0; b + d < bead.size(); ++b) {
                    pairs_in[k] += 2;  // both beads anchor
                    hits_in[k] += 2 * (st::distance(bead[b], bead[b + d]) < ps.contact_radius_nm);
                    log_sum[k] += 2 * std::log(d * 100e3);
                }
    }
    std::vector<double> xs, ys;
    for (size_t k = 0; k < pairs_in.size(); ++k) {
        ASSERT_GT(hits_in[k], 0);
        xs.push_back(std::exp(log_sum[k] / pairs_in[k]));
        ys.push_back(hits_in[k] / pairs_in[k]);
    }
    EXPECT_NEAR(ps.slope, fit_slope(xs, ys), 0.1);
    // The fitted line passes through the mean of the fitted bins (in log-log).
    double mx = 0, my = 0;
    int m = 0;
    for (const auto& b : ps.bins)
        if (b.s_bp >= o.fit_min_bp && b.s_bp <= o.fit_max_bp && b.contacts > 0) mx += std::log(b.s_bp), my += std::log(b.p()), ++m;
    ASSERT_EQ(m, ps.fit_bins);
    EXPECT_NEAR(ps.intercept + ps.slope * mx / m, my / m, 1e-9);
    // Per chromosome: the same pairs split by chromosome, each a fractal globule too.
    ASSERT_EQ(ps.chromosomes.size(), 2u);
    EXPECT_EQ(ps.chromosomes[0].name, "chr1");
    uint64_t pairs = 0, anchors = 0;
    for (const auto& c : ps.chromosomes) {
        anchors += c.anchors;
        for (const auto& b : c.bins) pairs += b.pairs;
        EXPECT_GT(c.slope, -1.4) << c.name;
        EXPECT_LT(c.slope, -0.7) << c.name;
    }
    uint64_t all_pairs = 0;
    for (const auto& b : ps.bins) all_pairs += b.pairs;
    EXPECT_EQ(pairs, all_pairs);
    EXPECT_EQ(anchors, ps.anchors);
    // Without per_chromosome: the same genome-wide answer and no per-chromosome part.
    o.per_chromosome = false;
    const auto plain = analysis::contact_probability(g, o);
    EXPECT_EQ(plain.slope, ps.slope);
    EXPECT_TRUE(plain.chromosomes.empty());
}

TEST(QueryRadial, GeneCountsOfATable) {
    const auto c = gene_counts(test_genes());
    EXPECT_EQ(c.at("chrA"), 1);
    EXPECT_EQ(c.at("chrZ"), 1);
    const auto& builtin = app::GeneTable::builtin();
    double total = 0;
    for (const auto& [name, n] : gene_counts(builtin)) total += n;
    EXPECT_EQ(total, static_cast<double>(builtin.size()));
}

// --- the index cache (built off the caller's thread) -----------------------------

TEST(QueryIndexCache, BuildsInTheBackgroundAndGivesTheSameIndex) {
    const Genome& g = mini();
    query::IndexCache cache;
    EXPECT_THROW(cache.get(LevelId::Fiber), std::logic_error);  // no genome yet
    cache.reset(&g);
    const query::SpatialIndex* ix = cache.get(LevelId::Nucleosome);
    // The first call starts the build on its own thread and returns at once.
    EXPECT_EQ(ix, nullptr);
    const auto t0 = std::chrono::steady_clock::now();
    unsigned finished = 0;
    while (!(finished & (1u << static_cast<int>(LevelId::Nucleosome)))) {
        finished |= cache.take_finished();
        ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(120));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    EXPECT_FALSE(cache.busy());
    ix = cache.get(LevelId::Nucleosome);
    ASSERT_NE(ix, nullptr);
    EXPECT_EQ(cache.get(LevelId::Nucleosome), ix);  // kept
    EXPECT_EQ(cache.take_finished(), 0u);           // reported once
    // The same index as one built here.
    const query::SpatialIndex direct = query::SpatialIndex::of_level(g, LevelId::Nucleosome);
    ASSERT_EQ(ix->size(), direct.size());
    EXPECT_EQ(ix->cell_nm(), direct.cell_nm());
    const Vec3 p = g.level(LevelId::Nucleosome).pos[g.level(LevelId::Nucleosome).size() / 3];
    EXPECT_EQ(ix->within(p, 60), direct.within(p, 60));
    EXPECT_FALSE(ix->within(p, 60).empty());
    // A level the genome lacks is an error, not a build.
    Genome coarse = chain_genome({{"chrA", 0, straight(10)}});
    cache.reset(&coarse);
    EXPECT_THROW(cache.get(LevelId::Nucleosome), std::invalid_argument);
    EXPECT_EQ(cache.get(LevelId::Chromosome), nullptr);
    cache.reset(&g);  // waits for the chromosome level's build of `coarse`
    EXPECT_FALSE(cache.busy());
    EXPECT_EQ(cache.take_finished(), 0u);
}
