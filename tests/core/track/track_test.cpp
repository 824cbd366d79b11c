// Tracks: the BED, bedGraph and bigWig readers on the fixtures of
// tests/data/tracks (malformed rows named by file:line), the painting of
// overlaps, the means over every level against brute force per base,
// percentiles, the colour bins, the frame of a tracked genome, highlights,
// and user gene tables (GTF, BED, gzip) for search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/app/genes.hpp"
#include "core/app/search.hpp"
#include "core/frame/build_frame.hpp"
#include "core/frame/frame_json.hpp"
#include "core/io/compressed_file.hpp"
#include "core/io/error.hpp"
#include "core/io/files.hpp"
#include "core/io/text.hpp"
#include "core/molecule/template.hpp"
#include "core/plan/plan.hpp"
#include "core/synth/generator.hpp"
#include "core/track/aggregate.hpp"
#include "core/track/track_files.hpp"
#include "core/track/track_reader.hpp"
#include "../mini_genome.hpp"

using namespace st;

namespace {

const std::string kDir = std::string(ST_TEST_DATA) + "/tracks/";

track::Track load(const std::string& file) { return track::load_track(kDir + file); }

// The message of the io::InputError that f throws ("" if none).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "";
}

using test::mini;

// Two copies of chrA (10 kb) and one chrB (5 kb): loci of 1 kb with gaps
// (explicit ends), fibers of 100 bp inside them.
Genome small_genome() {
    Genome g;
    g.level_count = 3;
    g.chromosomes = {{"chrA", Copy::Maternal, 0, 10000}, {"chrA", Copy::Paternal, 1, 10000}, {"chrB", Copy::Unknown, 0, 5000}};
    auto& c = g.levels[0];
    auto& l = g.levels[1];
    auto& f = g.levels[2];
    for (uint32_t k = 0; k < 3; ++k) {
        c.pos.push_back({static_cast<float>(k) * 100, 0, 0});
        c.start.push_back(0);
        c.radius.push_back(50);
        for (uint32_t s = 0; s + 1000 <= g.chromosomes[k].length; s += 1250) {
            const auto li = static_cast<uint32_t>(l.pos.size());
            l.pos.push_back({static_cast<float>(s), 0, 0});
            l.start.push_back(s);
            l.end.push_back(s + 1000);
            l.parent.push_back(k);
            for (uint32_t b = s; b < s + 1000; b += 100) {
                f.pos.push_back({static_cast<float>(b), 1, 0});
                f.start.push_back(b);
                f.end.push_back(b + 100);
                f.parent.push_back(li);
            }
        }
    }
    c.end = {10000, 10000, 5000};
    l.uniform_radius = 10;
    f.uniform_radius = 1;
    EXPECT_EQ(finish_levels(g), "");
    compute_bounds(g);
    return g;
}

// The mean over [a, b) by scanning every interval (no prefix sums, no search).
double brute_mean(const track::ChromIntervals& c, uint32_t a, uint32_t b) {
    double sum = 0, n = 0;
    for (size_t k = 0; k < c.size(); ++k) {
        const double lo = std::max(a, c.start[k]), hi = std::min(b, c.end[k]);
        if (hi > lo) sum += c.value[k] * (hi - lo), n += hi - lo;
    }
    return n > 0 ? sum / n : NAN;
}

}  // namespace

TEST(TrackReader, BedScoresNamesAndTrackLine) {
    const auto t = load("peaks.bed");
    EXPECT_EQ(t.name, "peaks");
    EXPECT_EQ(t.unit, "score");
    EXPECT_EQ(t.description, "hand-made peaks");
    EXPECT_EQ(t.kind, track::TrackKind::Values);
    const auto* c1 = t.find("chr1");
    ASSERT_NE(c1, nullptr);
    ASSERT_EQ(c1->size(), 2u);  // sorted by start
    EXPECT_EQ(c1->start[0], 0u);
    EXPECT_EQ(c1->end[0], 50u);
    EXPECT_FLOAT_EQ(c1->value[0], 100);
    EXPECT_EQ(c1->start[1], 100u);
    EXPECT_FLOAT_EQ(c1->value[1], 500);
    EXPECT_EQ(t.find("2"), t.find("chr2"));  // with or without "chr"
    EXPECT_EQ(t.find("chr3"), nullptr);
    EXPECT_EQ(t.interval_count(), 4u);
}

TEST(TrackReader, BedGraphSkipsTrackBrowserAndComments) {
    const auto t = load("signal.bedGraph");
    EXPECT_EQ(t.name, "signal");
    const auto* c1 = t.find("chr1");
    ASSERT_NE(c1, nullptr);
    ASSERT_EQ(c1->size(), 2u);
    EXPECT_FLOAT_EQ(c1->value[1], -2);
    EXPECT_FLOAT_EQ(t.find("chr2")->value[0], 100);
}

TEST(TrackReader, ItemRgbColoursWhenOnOrWithoutScores) {
    const auto on = load("states.bed");
    EXPECT_EQ(on.kind, track::TrackKind::Colours);
    EXPECT_EQ(on.find("chr1")->rgb[0], 0xFF0000u);
    EXPECT_EQ(on.find("chr1")->rgb[1], 0x0000FFu);
    const auto noscore = load("states_noscore.bed");
    EXPECT_EQ(noscore.kind, track::TrackKind::Colours);
    EXPECT_EQ(noscore.find("chr1")->rgb[1], 0x008000u);
    const auto scored = load("scored_rgb.bed");  // scores win over itemRgb without itemRgb="On"
    EXPECT_EQ(scored.kind, track::TrackKind::Values);
    EXPECT_FLOAT_EQ(scored.find("chr1")->value[0], 7);
    const auto presence = load("presence.bed");  // BED3: 1 where covered
    EXPECT_EQ(presence.kind, track::TrackKind::Values);
    EXPECT_FLOAT_EQ(presence.find("chr1")->value[1], 1);
}

TEST(TrackReader, MalformedRowsNameFileAndLine) {
    EXPECT_NE(error_of([] { load("bad_end.bedGraph"); }).find("bad_end.bedGraph:2: end '2oo'"), std::string::npos)
        << error_of([] { load("bad_end.bedGraph"); });
    EXPECT_NE(error_of([] { load("end_before_start.bedGraph"); }).find("end_before_start.bedGraph:3: end 100 is before start 200"),
              std::string::npos);
    EXPECT_NE(error_of([] { load("bad_value.bedGraph"); }).find("bad_value.bedGraph:2: value 'lots' is not a number"), std::string::npos);
    EXPECT_NE(error_of([] { load("bad_score.bed"); }).find("bad_score.bed:1: score 'five'"), std::string::npos);
    EXPECT_NE(error_of([] { load("no_such_track.bed"); }).find("no_such_track.bed"), std::string::npos);
    EXPECT_NE(error_of([] { track::read_track(io::as_bytes(std::string("chr1\t0\n")), "short.bed"); }).find("short.bed:1:"), std::string::npos);
}

TEST(TrackReader, FormatByMagicTrackLineExtensionAndContent) {
    using track::TrackFormat;
    const std::string bw = io::read_file(kDir + "tiny.bw");
    EXPECT_EQ(track::detect_track_format(io::as_bytes(bw), "renamed.txt"), TrackFormat::BigWig);
    EXPECT_EQ(track::detect_track_format(io::as_bytes(std::string("track type=bedGraph\nchr1 0 1 2\n")), "x.bed"), TrackFormat::BedGraph);
    EXPECT_EQ(track::detect_track_format(io::as_bytes(std::string("chr1\t0\t1\tname\n")), "x.bedgraph"), TrackFormat::BedGraph);
    EXPECT_EQ(track::detect_track_format(io::as_bytes(std::string("chr1\t0\t1\t0.5\n")), "x.bed"), TrackFormat::Bed);
    EXPECT_EQ(load("noext_bedgraph").find("chr1")->value[0], 0.5f);
    EXPECT_EQ(load("noext_bed").find("chr1")->value[0], 1.0f);
}

TEST(TrackReader, BigWigThroughLibBigWig) {
    if (!track::have_bigwig()) {
        EXPECT_NE(error_of([] { load("tiny.bw"); }).find("libBigWig"), std::string::npos);
        return;
    }
    const auto t = load("tiny.bw");  // written by make_tiny_bw.c: chr1 [0,100) 1, [100,200) 3; chr2 [10,20) 5
    EXPECT_EQ(t.name, "tiny");
    const auto* c1 = t.find("chr1");
    ASSERT_NE(c1, nullptr);
    ASSERT_EQ(c1->size(), 2u);
    EXPECT_EQ(c1->end[0], 100u);
    EXPECT_FLOAT_EQ(c1->value[1], 3);
    ASSERT_NE(t.find("chr2"), nullptr);
    EXPECT_EQ(t.find("chr2")->start[0], 10u);
    EXPECT_FLOAT_EQ(t.find("chr2")->value[0], 5);
}

TEST(TrackReader, OverlapsArePaintedInOrder) {
    // Random overlapping intervals against painting each base in the order of the rows sorted by start.
    std::mt19937 rng(7);
    constexpr uint32_t kLen = 2000;
    for (int round = 0; round < 20; ++round) {
        std::string text;
        struct Row {
            uint32_t s, e;
            float v;
            size_t order;
        };
        std::vector<Row> rows;
        for (size_t k = 0; k < 40; ++k) {
            const uint32_t s = rng() % kLen, e = std::min(kLen, s + 1 + static_cast<uint32_t>(rng() % 300));
            rows.push_back({s, e, static_cast<float>(rng() % 1000) / 10, k});
            text += "chr1\t" + std::to_string(s) + "\t" + std::to_string(e) + "\t" + std::to_string(rows.back().v) + "\n";
        }
        const auto t = track::read_bedgraph(text, "random.bedGraph");
        std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.s < b.s; });
        std::vector<float> base(kLen, NAN);
        for (const Row& r : rows)
            for (uint32_t b = r.s; b < r.e; ++b) base[b] = std::stof(std::to_string(r.v));
        std::vector<float> got(kLen, NAN);
        const auto& c = *t.find("chr1");
        for (size_t k = 0; k < c.size(); ++k) {
            if (k > 0) {
                ASSERT_LE(c.end[k - 1], c.start[k]);
            }
            for (uint32_t b = c.start[k]; b < c.end[k]; ++b) got[b] = c.value[k];
        }
        for (uint32_t b = 0; b < kLen; ++b) {
            if (std::isnan(base[b])) {
                EXPECT_TRUE(std::isnan(got[b])) << b;
            } else {
                EXPECT_EQ(got[b], base[b]) << "round " << round << " base " << b;
            }
        }
    }
}

TEST(TrackAggregate, MeansOverEveryLevelMatchBruteForce) {
    const Genome g = small_genome();
    std::mt19937 rng(11);
    std::string text = "track type=bedGraph name=random\n";
    for (const char* c : {"chrA", "chrB", "chrZ"})
        for (int k = 0; k < 60; ++k) {
            const uint32_t s = rng() % 9000, e = s + 1 + rng() % 700;
            text += std::string(c) + "\t" + std::to_string(s) + "\t" + std::to_string(e) + "\t" + std::to_string((rng() % 2000) / 7.0) + "\n";
        }
    const auto t = track::read_bedgraph(text, "random.bedGraph");
    for (int l = 0; l < g.level_count; ++l) {
        const auto level = static_cast<LevelId>(l);
        const auto means = track::level_means(g, level, t);
        ASSERT_EQ(means.size(), g.level(level).size());
        size_t nan = 0;
        for (uint32_t i = 0; i < means.size(); ++i) {
            const Range r = genomic_range(g, level, i);
            const double want = brute_mean(*t.find(g.chromosomes[chromosome_of(g, level, i)].name), r.begin, r.end);
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(means[i])) << l << " " << i;
                ++nan;
            } else {
                EXPECT_NEAR(means[i], want, 1e-4 * std::max(1.0, std::abs(want))) << l << " " << i;
            }
        }
        if (level == LevelId::Fiber) {
            EXPECT_GT(nan, 0u);  // some fibers lie where no interval is
        }
    }
    // chrZ's 60 rows, as many pieces as their overlaps leave.
    const std::string want = std::to_string(t.find("chrZ")->size()) + " intervals on 1 chromosome this genome lacks (chrZ)";
    EXPECT_NE(track::unmatched_note(g, t).find(want), std::string::npos)
        << track::unmatched_note(g, t);
}

TEST(TrackAggregate, MeansOnTheMiniGenomeMatchBruteForce) {
    const Genome& g = mini();
    std::string text;
    std::mt19937 rng(3);
    const uint32_t len = g.chromosomes[*find_chromosome(g, "chr21")].length;
    for (uint32_t s = 0; s < len; s += 5000 + rng() % 20000) text += "chr21\t" + std::to_string(s) + "\t" + std::to_string(s + 3000 + rng() % 4000) + "\t" + std::to_string(rng() % 100) + "\n";
    const auto t = track::read_bedgraph(text, "chr21.bedGraph");
    const auto& c = *t.find("chr21");
    const uint32_t chrom = *find_chromosome(g, "chr21");
    for (LevelId l : {LevelId::Locus, LevelId::Fiber, LevelId::Nucleosome}) {
        const auto means = track::level_means(g, l, t);
        const Range r = descendants(g, LevelId::Chromosome, chrom, l);
        for (uint32_t i = r.begin; i < r.end; i += l == LevelId::Nucleosome ? 7 : 1) {
            const Range gr = genomic_range(g, l, i);
            const double want = brute_mean(c, gr.begin, gr.end);
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(means[i]));
            } else {
                EXPECT_NEAR(means[i], want, 1e-3);
            }
        }
        // Other chromosomes have no data.
        EXPECT_TRUE(std::isnan(means[descendants(g, LevelId::Chromosome, 0, l).begin]));
    }
}

TEST(TrackAggregate, ColourTracksTakeTheColourCoveringMost) {
    const Genome g = small_genome();
    const auto t = track::read_bed("track itemRgb=On\nchrA\t0\t400\ta\t0\t.\t0\t0\t255,0,0\nchrA\t400\t1000\tb\t0\t.\t0\t0\t0,0,255\n"
                                   "chrA\t1250\t1300\tc\t0\t.\t0\t0\t255,0,0\n",
                                   "states.bed");
    const auto loci = track::level_colours(g, LevelId::Locus, t);
    EXPECT_EQ(loci[0], 0x0000FFu);  // 600 bp blue over 400 bp red
    EXPECT_EQ(loci[1], 0xFF0000u);  // only red covers [1250, 2250)
    EXPECT_EQ(loci[2], track::kNoColour);
    const auto bins = track::bin_level(g, LevelId::Locus, t, {}, 126);
    ASSERT_EQ(bins.colours.size(), 2u);
    EXPECT_EQ(bins.colours[bins.bin[0]], 0x0000FFu);
    EXPECT_EQ(bins.colours[bins.bin[1]], 0xFF0000u);
    EXPECT_EQ(bins.bin[2], track::kMissingBin);
}

TEST(TrackAggregate, PercentilesAndBins) {
    std::vector<float> v;
    for (int k = 100; k >= 0; --k) v.push_back(static_cast<float>(k));  // 0..100 in reverse
    v.push_back(NAN);
    EXPECT_DOUBLE_EQ(track::percentile(v, 2), 2);
    EXPECT_DOUBLE_EQ(track::percentile(v, 98), 98);
    EXPECT_DOUBLE_EQ(track::percentile(v, 50), 50);
    const std::vector<float> four{1, 2, 3, 4};
    EXPECT_DOUBLE_EQ(track::percentile(four, 50), 2.5);  // between the order statistics
    EXPECT_TRUE(std::isnan(track::percentile(std::vector<float>{NAN}, 50)));

    // One fiber per value 0..99 (a chromosome of 100 fibers of 100 bp): bins at the 2nd and 98th percentiles.
    Genome g;
    g.level_count = 2;
    g.chromosomes = {{"chr1", Copy::Unknown, 0, 10000}};
    g.levels[0] = {{{0, 0, 0}}, {}, 100, {0}, {}, {}, {}};
    std::string text;
    for (uint32_t k = 0; k < 100; ++k) {
        g.levels[1].pos.push_back({static_cast<float>(k), 0, 0});
        g.levels[1].start.push_back(100 * k);
        g.levels[1].parent.push_back(0);
        text += "chr1\t" + std::to_string(100 * k) + "\t" + std::to_string(100 * k + 100) + "\t" + std::to_string(k) + "\n";
    }
    g.levels[1].uniform_radius = 1;
    ASSERT_EQ(finish_levels(g), "");
    const auto t = track::read_bedgraph(text, "ramp.bedGraph");
    const auto b = track::bin_level(g, LevelId::Locus, t, {}, 126);
    const double lo = 0.02 * 99, hi = 0.98 * 99;  // by hand: percentiles of 0..99
    EXPECT_NEAR(b.lo, lo, 1e-9);
    EXPECT_NEAR(b.hi, hi, 1e-9);
    EXPECT_EQ(b.bin[0], 0);    // below the low percentile: clipped to the first bin
    EXPECT_EQ(b.bin[1], 0);
    EXPECT_EQ(b.bin[99], 125);  // above the high one: the last
    EXPECT_EQ(b.bin[50], static_cast<uint8_t>(std::floor((50 - lo) / (hi - lo) * 126)));
    const auto abs = track::bin_level(g, LevelId::Locus, t, {true, 10, 20}, 126);
    EXPECT_EQ(abs.lo, 10);
    EXPECT_EQ(abs.bin[15], 63);  // halfway
    EXPECT_EQ(abs.bin[5], 0);
    EXPECT_EQ(abs.bin[25], 125);
}

namespace {

// A track over the mini genome: chr7 high (100) in [200 kb, 400 kb), low (1) elsewhere on chr7 and chr1.
track::Track high_region_track() {
    const Genome& g = mini();
    std::string text = "track type=bedGraph name=test unit=au\n";
    for (const char* c : {"chr1", "chr7"}) {
        const uint32_t len = g.chromosomes[*find_chromosome(g, c)].length;
        for (uint32_t s = 0; s < len; s += 10000) {
            const bool high = std::string(c) == "chr7" && s >= 200000 && s < 400000;
            text += std::string(c) + "\t" + std::to_string(s) + "\t" + std::to_string(std::min(len, s + 10000)) + "\t" + (high ? "100" : "1") + "\n";
        }
    }
    return track::read_bedgraph(text, "test.bedGraph");
}

frame::Overlay overlay_for(const track::Track* t) {
    frame::Overlay o;
    o.track = t;
    o.colour_map = "test";
    for (uint32_t k = 0; k < frame::kTrackBins; ++k) o.map.push_back({k / 125.f, 0, 1 - k / 125.f});
    return o;
}

}  // namespace

TEST(TrackFrame, HighSignalTakesTheHighEndOfTheMapAtEveryLevel) {
    const Genome& g = mini();
    const auto t = high_region_track();
    frame::Overlay o = overlay_for(&t);
    o.scale = {true, 1, 100};  // absolute: the high region is at the top, the rest at the bottom
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(g, plan::parse_focus("chr7:300000"), p);
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr, &o};
    const uint32_t chr7 = *find_chromosome(g, "chr7");
    for (double s : {1.0, 2.0, 3.0, 4.0}) {
        const auto f = frame::build_frame(g, plan::build_plan(g, s, 0, focus, p), p, assets, {320, 180}, cache);
        ASSERT_EQ(f.theme.palette.size(), frame::kPaletteSize);
        EXPECT_FLOAT_EQ(f.theme.palette[frame::kTrackBins - 1].r, 1.0f);
        ASSERT_TRUE(f.track) << s;
        EXPECT_EQ(f.track->name, "test");
        size_t high = 0, low = 0;
        for (const auto& layer : f.layers) {
            if (layer.colouring != frame::Colouring::Track) continue;
            for (const auto& d : layer.spheres)
                for (uint32_t i = d.block->range.begin; i < d.block->range.end; ++i) {
                    if (chromosome_of(g, d.block->level, i) != chr7 || d.block->level == LevelId::Chromosome) continue;
                    const Range r = genomic_range(g, d.block->level, i);
                    const uint32_t c = d.block->items[i - d.block->range.begin].colour & frame::kColourIndexMask;
                    if (r.begin >= 200000 && r.end <= 400000) {
                        EXPECT_EQ(c, frame::kTrackBins - 1);
                        ++high;
                    }
                    if (r.end <= 190000 || r.begin >= 410000) {
                        EXPECT_EQ(c, 0u);
                        ++low;
                    }
                }
        }
        // From the nucleosomes level on: the strand's nucleosomes, in the high region, at the top.
        for (const auto& layer : f.layers)
            for (const auto& d : layer.templates)
                for (const auto& n : d.visible) {
                    EXPECT_EQ(n.colour, frame::kTrackBins - 1);
                    ++high;
                }
        EXPECT_GT(high, 0u) << s;
        if (s < 4.0) {
            EXPECT_GT(low, 0u) << s;
        }
        // Chromosomes the track lacks are in the missing colour.
        const auto& first = f.layers.back().spheres;
        if (!first.empty() && f.layers.back().level == LevelId::Locus) {
            const uint32_t chr2 = *find_chromosome(g, "chr2");
            const Range r2 = descendants(g, LevelId::Chromosome, chr2, LevelId::Locus);
            const auto& b = *first[0].block;
            if (r2.begin >= b.range.begin && r2.begin < b.range.end) {
                EXPECT_EQ(b.items[r2.begin - b.range.begin].colour, frame::kMissingIndex);
            }
        }
    }
    const auto json = frame::to_json(frame::build_frame(g, plan::build_plan(g, 2, 0, focus, p), p, assets, {320, 180}, cache), g);
    EXPECT_NE(json.find("\"track\": {"), std::string::npos);
    EXPECT_NE(json.find("\"colour_map\": \"test\""), std::string::npos);
    EXPECT_NE(json.find("\"colouring\": \"track\""), std::string::npos);
    EXPECT_NE(json.find("\"track_range\""), std::string::npos);
}

TEST(TrackFrame, PercentileRangeAndADifferentTrackRemakeTheBlocks) {
    const Genome& g = mini();
    const auto t = high_region_track();
    frame::Overlay o = overlay_for(&t);
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(g, plan::parse_focus("chr7"), p);
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr, &o};
    const auto plan = plan::build_plan(g, 1.0, 0, focus, p);
    const auto a = frame::build_frame(g, plan, p, assets, {320, 180}, cache);
    ASSERT_TRUE(a.track);
    // Percentiles of the loci's means: most loci are 1, so both ends are 1 or the top is at most 100.
    EXPECT_GE(a.track->lo, 1.0);
    EXPECT_LE(a.track->hi, 100.0);
    o.scale = {true, 0, 1000};
    const auto b = frame::build_frame(g, plan, p, assets, {320, 180}, cache);
    EXPECT_NE(a.layers[0].spheres[0].block.get(), b.layers[0].spheres[0].block.get());
    EXPECT_EQ(b.track->hi, 1000);
    frame::Assets plain{&molecule::builtin_template(), nullptr, nullptr};
    const auto c = frame::build_frame(g, plan, p, plain, {320, 180}, cache);
    EXPECT_FALSE(c.track);
    EXPECT_EQ(c.layers[0].colouring, frame::Colouring::Chromosome);
    EXPECT_EQ(c.theme.palette.size(), 2 * g.chromosomes.size());  // nothing changes without an overlay
}

TEST(TrackFrame, HighlightedElementsCarryTheHighlightAtEveryLevel) {
    const Genome& g = mini();
    frame::Overlay o;
    o.highlights.push_back({"chr7", -1, 300000, 320000, "chr7:300,000-320,000"});
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(g, plan::parse_focus("chr7:310000"), p);
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr, &o};
    for (double s : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}) {
        const auto f = frame::build_frame(g, plan::build_plan(g, s, 0, focus, p), p, assets, {320, 180}, cache);
        ASSERT_EQ(f.theme.palette.size(), frame::kPaletteSize);
        EXPECT_FLOAT_EQ(f.theme.palette[frame::kHighlightIndex].g, 0.0f);  // magenta
        EXPECT_EQ(f.highlights.size(), 1u);
        size_t lit = 0;
        for (const auto& layer : f.layers) {
            for (const auto& d : layer.spheres) {
                if (d.by_base) continue;
                for (uint32_t i = d.block->range.begin; i < d.block->range.end; ++i) {
                    const uint32_t c = d.block->items[i - d.block->range.begin].colour;
                    const Range r = genomic_range(g, d.block->level, i);
                    const bool want = g.chromosomes[chromosome_of(g, d.block->level, i)].name == "chr7" && r.begin < 320000 && r.end > 300000;
                    EXPECT_EQ((c & frame::kColourHighlight) != 0, want) << s << " " << i;
                    if (want) {
                        EXPECT_EQ(c & frame::kColourIndexMask, frame::kHighlightIndex);
                        ++lit;
                    }
                }
            }
            for (const auto& d : layer.templates)
                for (const auto& n : d.visible) {
                    const Range r = genomic_range(g, LevelId::Nucleosome, n.nucleosome);
                    EXPECT_EQ((n.colour & frame::kColourHighlight) != 0, r.begin < 320000 && r.end > 300000);
                    lit += (n.colour & frame::kColourHighlight) != 0;
                }
        }
        EXPECT_GT(lit, 0u) << s;
    }
}

TEST(TrackBuiltin, CpgDensityIsBuiltIn) {
    const auto t = track::load_track("cpg");
    EXPECT_EQ(t.name, "CpG density");
    EXPECT_EQ(t.unit, "CpG/bp");
    const auto* c1 = t.find("chr1");
    ASSERT_NE(c1, nullptr);
    EXPECT_EQ(c1->start[0], 500000u);  // the window centred on 1 Mb
    EXPECT_EQ(c1->end[0], 1500000u);
    EXPECT_EQ(t.chroms.size(), 24u);
}

TEST(Genes, UserTablesFromGtfBedAndGzip) {
    const auto gtf = app::GeneTable::parse_user(io::read_maybe_compressed(kDir + "genes.gtf"), "genes.gtf");
    ASSERT_EQ(gtf.size(), 2u);
    const app::Gene* m = gtf.find("mygene");
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->start, 90000u);  // the exon before the gene row's start widens it
    EXPECT_EQ(m->end, 200000u);
    EXPECT_EQ(m->description, "protein_coding");
    EXPECT_NE(gtf.find("G0002"), nullptr);  // no gene_name: its gene_id
    EXPECT_TRUE(gtf.assembly().empty());
    const auto gz = app::GeneTable::parse_user(io::read_maybe_compressed(kDir + "genes.gtf.gz"), "genes.gtf.gz");
    EXPECT_EQ(gz.size(), 2u);
    EXPECT_EQ(gz.find("MYGENE")->end, 200000u);
    const auto bed = app::GeneTable::parse_user(io::read_maybe_compressed(kDir + "genes.bed"), "genes.bed");
    ASSERT_EQ(bed.size(), 2u);
    EXPECT_EQ(bed.find("MYGENE")->start, 100000u);
    EXPECT_NE(error_of([] { app::GeneTable::parse_user(io::read_file(kDir + "bad_genes.gtf"), "bad_genes.gtf"); }).find("bad_genes.gtf:1: end 'x'"),
              std::string::npos);
    // Search and highlight regions through the user's table, on any assembly.
    Genome g = mini();
    g.assembly = "hg19";
    const auto hit = app::search("MYGENE", g, gtf);
    EXPECT_EQ(hit.spec.chromosome, "chr7");
    const auto r = app::find_region("MYGENE", g, gtf);
    EXPECT_EQ(r.begin, 90000u);
    EXPECT_EQ(r.end, 200000u);
    EXPECT_EQ(r.copy, -1);
    const auto typed = app::find_region("chr7#1:1,000-2,000", g, gtf);
    EXPECT_EQ(typed.copy, 1);
    EXPECT_EQ(typed.begin, 1000u);
    EXPECT_EQ(typed.end, 2000u);
    EXPECT_THROW(app::search("TP53", g, app::GeneTable::builtin()), std::invalid_argument);  // GRCh38 table on hg19
}
