// Properties of the built-in genome: structure, physical plausibility, and
// the statistics of real nuclei (Hi-C contact scaling, radial order).
#include "core/synth/generator.hpp"
#include "core/util/fast_sin.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <span>
#include <sstream>

using namespace st;
using synth::GeneratorOptions;

namespace {

Genome make(const std::string& preset, uint64_t seed = 1, LevelId finest = LevelId::Nucleosome) {
    GeneratorOptions o;
    EXPECT_TRUE(synth::apply_preset(preset, o));
    o.seed = seed;
    if (finest != LevelId::Nucleosome) o.finest = finest;
    return synth::generate(o);
}

const Genome& mini() {
    static const Genome g = make("mini");
    return g;
}
const Genome& coarse() {
    static const Genome g = make("coarse");
    return g;
}

double norm(Vec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// Two genomes the same level by level: positions bit for bit, ranges,
// parents, radii and bounds.
void expect_same_levels(const Genome& a, const Genome& b) {
    ASSERT_EQ(a.level_count, b.level_count);
    for (int k = 0; k < a.level_count; ++k) {
        ASSERT_EQ(a.levels[k].pos.size(), b.levels[k].pos.size());
        EXPECT_EQ(0, std::memcmp(a.levels[k].pos.data(), b.levels[k].pos.data(), a.levels[k].pos.size() * sizeof(Vec3)));
        EXPECT_EQ(a.levels[k].start, b.levels[k].start);
        EXPECT_EQ(a.levels[k].parent, b.levels[k].parent);
        EXPECT_EQ(a.levels[k].radius, b.levels[k].radius);
        EXPECT_EQ(a.bounds[k].radius, b.bounds[k].radius);
    }
}

}  // namespace

TEST(Generator, MiniGenomeIsValidAndDiploid) {
    const Genome& g = mini();
    EXPECT_EQ(validate(g), "");
    ASSERT_EQ(g.level_count, 4);
    ASSERT_EQ(g.chromosomes.size(), 46u);
    EXPECT_EQ(g.chromosomes[0].name, "chr1");
    EXPECT_EQ(g.chromosomes[0].copy, Copy::Maternal);
    EXPECT_EQ(g.chromosomes[1].copy, Copy::Paternal);
    EXPECT_EQ(g.chromosomes[1].copy_index, 1);
    EXPECT_FALSE(find_chromosome(g, "chrY").has_value());
    EXPECT_TRUE(find_chromosome(g, "chrX", 1).has_value());
}

TEST(Generator, KaryotypePresets) {
    GeneratorOptions o;
    o.finest = LevelId::Locus;
    o.karyotype = synth::Karyotype::XY;
    Genome g = synth::generate(o);
    EXPECT_EQ(g.chromosomes.size(), 46u);
    EXPECT_TRUE(find_chromosome(g, "chrY").has_value());
    EXPECT_FALSE(find_chromosome(g, "chrX", 1).has_value());
    o.karyotype = synth::Karyotype::Haploid;
    g = synth::generate(o);
    EXPECT_EQ(g.chromosomes.size(), 23u);
    EXPECT_EQ(g.level_count, 2);
}

TEST(Generator, ElementCountsFollowLengths) {
    GeneratorOptions o;
    o.finest = LevelId::Locus;
    const Genome g = synth::generate(o);
    const auto chr1 = *find_chromosome(g, "chr1");
    EXPECT_EQ(g.chromosomes[chr1].length, 248956422u);
    EXPECT_EQ(descendants(g, LevelId::Chromosome, chr1, LevelId::Locus).size(), 249u);  // 1 Mb loci
    const Genome& m = mini();
    const auto c = *find_chromosome(m, "chr21");
    const uint32_t len = m.chromosomes[c].length;
    EXPECT_EQ(descendants(m, LevelId::Chromosome, c, LevelId::Nucleosome).size(), (len + 199) / 200);
}

TEST(Generator, RangesAreContiguousAndCoverEachParent) {
    const Genome& g = mini();
    for (int k = 1; k < g.level_count; ++k) {
        const auto l = static_cast<LevelId>(k), up = static_cast<LevelId>(k - 1);
        for (uint32_t p = 0; p < g.levels[k - 1].size(); ++p) {
            const Range kids = children(g, up, p);
            ASSERT_GT(kids.size(), 0u);
            const Range pr = genomic_range(g, up, p);
            ASSERT_EQ(genomic_range(g, l, kids.begin).begin, pr.begin);
            ASSERT_EQ(genomic_range(g, l, kids.end - 1).end, pr.end);
            for (uint32_t i = kids.begin + 1; i < kids.end; ++i)
                ASSERT_EQ(genomic_range(g, l, i).begin, genomic_range(g, l, i - 1).end);
        }
    }
}

TEST(Generator, ConsecutiveElementsTouchAndChildrenStayNearParents) {
    for (const Genome* gp : {&mini(), &coarse()}) {
        const Genome& g = *gp;
        for (int k = 1; k < g.level_count; ++k) {
            const auto l = static_cast<LevelId>(k);
            const Level& lv = g.levels[k];
            // Steps measured against the pair's touching distance (sum of radii).
            double worst = 0, sum = 0;
            size_t n = 0;
            for (uint32_t i = 0; i + 1 < lv.size(); ++i) {
                if (!next_on_chain(g, l, i)) continue;
                const double d = distance(lv.pos[i], lv.pos[i + 1]) / (lv.radius_of(i) + lv.radius_of(i + 1));
                worst = std::max(worst, d);
                sum += d;
                ++n;
            }
            SCOPED_TRACE(std::string(level_name(l)));
            RecordProperty(std::string(level_name(l)) + "_max_step_per_touching", std::to_string(worst));
            EXPECT_GT(sum / n, 0.5);  // no piling up
            EXPECT_LT(sum / n, 1.5);  // touching on average
            EXPECT_LT(worst, 4.0);    // no jump across the territory
            const Level& up = g.levels[k - 1];
            double far = 0;
            size_t inside = 0;
            for (uint32_t i = 0; i < lv.size(); ++i) {
                const uint32_t p = lv.parent[i];
                const double d = distance(lv.pos[i], up.pos[p]) / up.radius_of(p);
                far = std::max(far, d);
                inside += d <= 1.0;
            }
            RecordProperty(std::string(level_name(l)) + "_farthest_per_parent_radius", std::to_string(far));
            EXPECT_GT(static_cast<double>(inside) / lv.size(), 0.75);  // most children inside their parent's sphere
            EXPECT_LT(far, 2.5);  // and none far from it
        }
    }
}

TEST(Generator, ConsecutiveNucleosomesWithinTheirLinkersReach) {
    // A 200 bp repeat on a 147 bp core leaves 53 bp of linker, 0.34 nm each:
    // consecutive centres at most 18.02 nm apart. Before the bound about one
    // step in five was longer (up to 34 nm); the median step (the density's)
    // stays where it was, about 13 nm.
    const Genome& g = mini();
    const Level& lv = g.level(LevelId::Nucleosome);
    const double reach = (200 - 147) * 0.34;
    std::vector<double> steps;
    for (uint32_t i = 0; i + 1 < lv.size(); ++i)
        if (next_on_chain(g, LevelId::Nucleosome, i)) steps.push_back(distance(lv.pos[i], lv.pos[i + 1]));
    ASSERT_GT(steps.size(), 100000u);
    std::sort(steps.begin(), steps.end());
    EXPECT_LE(steps.back(), reach * 1.001);
    const double median = steps[steps.size() / 2];
    EXPECT_GT(median, 11.0);
    EXPECT_LT(median, 15.0);
}

TEST(Generator, InsideTheNucleusWithSeparateTerritories) {
    const Genome& g = coarse();
    const Level& f = g.levels[g.level_count - 1];
    const Level& c = g.levels[0];
    size_t outside = 0, foreign = 0, sampled = 0;
    for (uint32_t i = 0; i < f.size(); ++i) {
        if (norm(f.pos[i]) + f.uniform_radius > 3000 * 1.02) ++outside;
        if (i % 5) continue;
        ++sampled;
        const uint32_t own = chromosome_of(g, g.finest(), i);
        for (uint32_t t = 0; t < c.size(); ++t)
            if (t != own && distance(f.pos[i], c.pos[t]) < 0.9 * c.radius_of(t)) {
                ++foreign;
                break;
            }
    }
    EXPECT_EQ(outside, 0u);
    // Territories do not interpenetrate: almost no element lies deep in another's sphere.
    EXPECT_LT(static_cast<double>(foreign) / sampled, 0.005);
}

TEST(Generator, DeterministicForASeed) {
    const Genome a = make("mini", 7), b = make("mini", 7), c = make("mini", 8);
    const auto& pa = a.levels[3].pos;
    const auto& pb = b.levels[3].pos;
    const auto& pc = c.levels[3].pos;
    ASSERT_EQ(pa.size(), pb.size());
    EXPECT_EQ(0, std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)));
    EXPECT_NE(0, std::memcmp(pa.data(), pc.data(), pa.size() * sizeof(Vec3)));
}

TEST(Generator, SameGenomeForAnyThreadCount) {
    GeneratorOptions o;
    ASSERT_TRUE(synth::apply_preset("mini", o));
    o.threads = 1;
    const Genome a = synth::generate(o);
    o.threads = 3;
    const Genome b = synth::generate(o);
    for (int k = 0; k < a.level_count; ++k) {
        ASSERT_EQ(a.levels[k].pos.size(), b.levels[k].pos.size());
        EXPECT_EQ(0, std::memcmp(a.levels[k].pos.data(), b.levels[k].pos.data(), a.levels[k].pos.size() * sizeof(Vec3)));
    }
}

TEST(Generator, InStepsTheSameGenomeAsGenerate) {
    // The browser page makes the genome one chromosome per step.
    GeneratorOptions o;
    ASSERT_TRUE(synth::apply_preset("mini", o));
    o.threads = 2;
    const Genome a = synth::generate(o);
    synth::GenerationJob job(o);
    EXPECT_EQ(job.chromosomes(), a.chromosomes.size());
    EXPECT_EQ(job.fraction(), 0.0);
    size_t steps = 0;
    double last = 0;
    while (job.step()) {
        ++steps;
        EXPECT_GT(job.fraction(), last);  // progress after every chromosome
        last = job.fraction();
    }
    EXPECT_EQ(steps, a.chromosomes.size());
    EXPECT_DOUBLE_EQ(job.fraction(), 1.0);
    expect_same_levels(a, job.finish());
}

TEST(Generator, ChromosomesPlacedByASecondJobGiveTheSameGenome) {
    // The page's Web Worker has its own module and memory: a Placer job with
    // the same options places the chromosomes that the main job claims for
    // it, and the main job copies them in. Every other chromosome here.
    GeneratorOptions o;
    ASSERT_TRUE(synth::apply_preset("mini", o));
    o.threads = 2;
    const Genome a = synth::generate(o);
    synth::GenerationJob job(o);
    const synth::GenerationJob placer(o, {}, synth::GenerationJob::Role::Placer);
    ASSERT_EQ(placer.chromosomes(), job.chromosomes());
    EXPECT_THROW((void)job.finish(), std::logic_error);  // nothing placed yet
    size_t by_placer = 0;
    for (bool more = true; more;) {
        const size_t t = job.claim();
        if (t < job.chromosomes()) {
            const std::vector<Vec3> pos = placer.place(t);
            const std::span<Vec3> slot = job.slot(t);
            ASSERT_EQ(pos.size(), slot.size());
            std::copy(pos.begin(), pos.end(), slot.begin());
            const double before = job.fraction();
            job.placed(t);
            EXPECT_GT(job.fraction(), before);
            EXPECT_THROW(job.placed(t), std::logic_error);  // twice
            ++by_placer;
        }
        more = job.step();
    }
    EXPECT_EQ(by_placer, (a.chromosomes.size() + 1) / 2);
    EXPECT_DOUBLE_EQ(job.fraction(), 1.0);
    EXPECT_EQ(job.claim(), job.chromosomes());  // none left
    expect_same_levels(a, job.finish());
    // A placer holds no genome.
    synth::GenerationJob lone(o, {}, synth::GenerationJob::Role::Placer);
    EXPECT_THROW((void)lone.step(), std::logic_error);
}

TEST(Generator, ContactProbabilityFallsAsInverseGenomicDistance) {
    // Hi-C of real nuclei (and the fractal globule): P(s) ~ s^-1 for 0.5-7 Mb.
    const Genome& g = coarse();
    const LevelId l = LevelId::Fiber;
    const Level& f = g.level(l);
    double step = 0;
    size_t n = 0;
    for (uint32_t i = 0; i + 1 < f.size(); i += 3)
        if (next_on_chain(g, l, i)) {
            step += distance(f.pos[i], f.pos[i + 1]);
            ++n;
        }
    const double contact = 2.0 * step / n;
    const double bp = f.start[1] - f.start[0];
    std::vector<double> xs, ys;
    for (double s = 0.5e6; s <= 7.01e6; s *= 1.3) {
        const auto k = static_cast<uint32_t>(std::lround(s / bp));
        size_t hits = 0, pairs = 0;
        for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
            const Range r = descendants(g, LevelId::Chromosome, c, l);
            for (uint32_t i = r.begin; i + k < r.end; ++i) {
                ++pairs;
                hits += distance(f.pos[i], f.pos[i + k]) < contact;
            }
        }
        ASSERT_GT(hits, 0u);
        xs.push_back(std::log(k * bp));
        ys.push_back(std::log(static_cast<double>(hits) / pairs));
    }
    double mx = 0, my = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
        mx += xs[i];
        my += ys[i];
    }
    mx /= xs.size();
    my /= xs.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
        sxy += (xs[i] - mx) * (ys[i] - my);
        sxx += (xs[i] - mx) * (xs[i] - mx);
    }
    const double slope = sxy / sxx;
    RecordProperty("contact_slope", std::to_string(slope));
    EXPECT_GT(slope, -1.4);
    EXPECT_LT(slope, -0.8);
}

TEST(Generator, RadialPositionFollowsGeneDensity) {
    // Gene density from the real gene table, independent of the embedded counts.
    std::ifstream in(ST_DATA_DIR "/genome/genes_GRCh38.tsv");
    ASSERT_TRUE(in) << "needs data/genome/genes_GRCh38.tsv";
    std::map<std::string, double> genes;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("chrom", 0) == 0) continue;
        genes[line.substr(0, line.find('\t'))] += 1;
    }
    const Genome& g = coarse();
    std::map<std::string, std::pair<double, int>> dist;  // mean distance of the finest elements
    const Level& f = g.levels[g.level_count - 1];
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
        const Range r = descendants(g, LevelId::Chromosome, c, g.finest());
        double s = 0;
        for (uint32_t i = r.begin; i < r.end; ++i) s += norm(f.pos[i]);
        auto& d = dist[g.chromosomes[c].name];
        d.first += s / r.size();
        d.second += 1;
    }
    std::vector<std::pair<double, double>> pts;  // density, distance
    for (const auto& [name, d] : dist) {
        const uint32_t c = *find_chromosome(g, name);
        pts.push_back({genes[name] / (g.chromosomes[c].length / 1e6), d.first / d.second});
    }
    auto ranks = [&](int which) {
        std::vector<size_t> idx(pts.size());
        for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
        std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) {
            return which == 0 ? pts[a].first < pts[b].first : pts[a].second < pts[b].second;
        });
        std::vector<double> r(pts.size());
        for (size_t i = 0; i < idx.size(); ++i) r[idx[i]] = static_cast<double>(i);
        return r;
    };
    const auto ra = ranks(0), rb = ranks(1);
    double d2 = 0;
    for (size_t i = 0; i < pts.size(); ++i) d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
    const double n = static_cast<double>(pts.size());
    const double spearman = 1 - 6 * d2 / (n * (n * n - 1));
    RecordProperty("radial_spearman", std::to_string(spearman));
    EXPECT_LT(spearman, -0.6);
    EXPECT_LT(dist["chr19"].first, dist["chr18"].first);
    EXPECT_LT(dist["chr17"].first, dist["chr4"].first);
}

TEST(Generator, AtMost24BytesPerNucleosome) {
    const Genome g = make("chr19");
    const double per = static_cast<double>(g.resident_bytes()) / g.levels[3].size();
    RecordProperty("bytes_per_nucleosome", std::to_string(per));
    EXPECT_LE(per, 24.0);
}

// The warp's sine: within 1e-15 of libm's over the warp's arguments and
// out to 1e4, odd, and exact at the zeros and peaks that a reduction gets wrong
// first (the boundaries between multiples of pi).
TEST(Generator, FastSinMatchesLibm) {
    double worst = 0;
    for (double x = -1e4; x <= 1e4; x += 0.0137) worst = std::max(worst, std::abs(fast_sin(x) - std::sin(x)));
    EXPECT_LT(worst, 1e-15);
    for (double x = -100; x <= 100; x += 1e-4) {
        ASSERT_NEAR(fast_sin(x), std::sin(x), 1e-15) << x;
        ASSERT_EQ(fast_sin(-x), -fast_sin(x)) << x;
    }
    for (int k = -20; k <= 20; ++k) {
        EXPECT_NEAR(fast_sin(k * M_PI), 0.0, 1e-14) << k;
        EXPECT_NEAR(fast_sin((k + 0.5) * M_PI), (k % 2 == 0) ? 1.0 : -1.0, 1e-14) << k;
        EXPECT_NEAR(fast_sin(k * M_PI + 1e-9), std::sin(k * M_PI + 1e-9), 1e-14) << k;
    }
}
