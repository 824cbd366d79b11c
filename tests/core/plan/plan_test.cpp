// The scale model against the paper's Table 1: for every semantic level and
// every phase of every transition, the layers a frame draws (data level,
// colouring, scope, masks, opacity, flattening) and the camera.
#include "core/plan/plan.hpp"

#include <gtest/gtest.h>

#include "core/synth/generator.hpp"

using namespace st;
using scale::Colouring;
using scale::DataSource;
using scale::Semantic;

namespace {

const Genome& genome() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        synth::apply_preset("mini", o);
        return synth::generate(o);
    }();
    return g;
}

struct Fixture {
    scale::ScaleParams p;
    plan::Focus focus = plan::resolve_focus(genome(), plan::parse_focus("chr7"), p);
    plan::RenderPlan at(double s, double offset = 0) const { return plan::build_plan(genome(), s, offset, focus, p); }
};

uint64_t count(const plan::Layer& l) {
    uint64_t n = 0;
    for (const Range& r : l.ranges) n += r.size();
    return n;
}

}  // namespace

TEST(Plan, TableOneRows) {
    // data level, colouring, scope: one row per semantic level.
    struct Row {
        Semantic s;
        DataSource data;
        Colouring colour;
        scale::Scope scope;
    };
    const Row rows[] = {
        {Semantic::Nucleus, DataSource::Chromosome, Colouring::Single, scale::Scope::All},
        {Semantic::Chromosome, DataSource::Locus, Colouring::Chromosome, scale::Scope::All},
        {Semantic::ChromosomeDetail, DataSource::Fiber, Colouring::Chromosome, scale::Scope::All},
        {Semantic::Fibers, DataSource::Nucleosome, Colouring::Chromosome, scale::Scope::FocusChromosome},
        {Semantic::Nucleosomes, DataSource::Nucleotide, Colouring::Chromosome, scale::Scope::FocusStrand},
        {Semantic::Nucleotides, DataSource::Nucleotide, Colouring::Nucleotide, scale::Scope::FocusStrand},
        {Semantic::NucleotidesDetail, DataSource::Atom, Colouring::Nucleotide, scale::Scope::FocusStrand},
        {Semantic::Atoms, DataSource::Atom, Colouring::Element, scale::Scope::FocusStrand},
    };
    for (const Row& r : rows) {
        const auto& i = scale::info(r.s);
        EXPECT_EQ(i.data, r.data) << i.name;
        EXPECT_EQ(i.colouring, r.colour) << i.name;
        EXPECT_EQ(i.scope, r.scope) << i.name;
    }
    EXPECT_TRUE(scale::info(Semantic::Nucleus).outline);
    EXPECT_TRUE(scale::info(Semantic::Nucleosomes).links);
    EXPECT_FALSE(scale::info(Semantic::Nucleotides).links);  // beyond nucleosomes the linker DNA is dropped
    EXPECT_EQ(scale::info(Semantic::Nucleosomes).to_next, scale::Transition::ColourChange);
    EXPECT_EQ(scale::info(Semantic::NucleotidesDetail).to_next, scale::Transition::ColourChange);
    EXPECT_EQ(scale::info(Semantic::Nucleotides).to_next, scale::Transition::Embedding);
}

TEST(Plan, EveryLevelDrawsOneLayerWithItsScope) {
    Fixture f;
    const Genome& g = genome();
    const uint32_t chr7 = f.focus.chromosome;
    const uint64_t expected[] = {
        g.levels[0].size(),
        g.levels[1].size(),
        g.levels[2].size(),
        descendants(g, LevelId::Chromosome, chr7, LevelId::Nucleosome).size(),
        500, 500, 500, 500,  // the nucleosomes of the 5-fiber strand
    };
    for (int k = 0; k < scale::kSemanticCount; ++k) {
        const auto p = f.at(k);
        SCOPED_TRACE(std::string(scale::info(static_cast<Semantic>(k)).name));
        EXPECT_EQ(p.level, static_cast<Semantic>(k));
        EXPECT_EQ(p.transition, scale::Transition::None);
        ASSERT_EQ(p.layers.size(), 1u);
        const plan::Layer& l = p.layers[0];
        EXPECT_EQ(l.semantic, static_cast<Semantic>(k));
        EXPECT_EQ(count(l), expected[k]);
        EXPECT_FLOAT_EQ(l.opacity, 1.f);
        EXPECT_FLOAT_EQ(l.flatten, 0.f);  // a level by itself is 3D-shaded
        EXPECT_EQ(l.mask_layer, -1);
        EXPECT_EQ(l.needs_template, k >= 4);
        EXPECT_EQ(l.outline, k == 0);
        EXPECT_EQ(l.links, k == 4);
        EXPECT_EQ(l.fade_ends > 0, k >= 4);  // the ends of the strand fade out
    }
}

TEST(Plan, FocusIsTheMedianFiberAndAStrandOfFive) {
    Fixture f;
    const Genome& g = genome();
    const Range fibers = descendants(g, LevelId::Chromosome, f.focus.chromosome, LevelId::Fiber);
    EXPECT_EQ(f.focus.element, fibers.begin + fibers.size() / 2);
    EXPECT_EQ(f.focus.strand.size(), 5u);
    EXPECT_EQ(f.focus.strand.begin + 2, f.focus.element);
    // A position picks the fiber that covers it.
    const auto at = plan::resolve_focus(g, plan::parse_focus("chr7:300000"), f.p);
    const Range r = genomic_range(g, LevelId::Fiber, at.element);
    EXPECT_LE(r.begin, 300000u);
    EXPECT_GT(r.end, 300000u);
    EXPECT_THROW(plan::resolve_focus(g, plan::parse_focus("chr7:999999999"), f.p), std::invalid_argument);
    EXPECT_THROW(plan::resolve_focus(g, plan::parse_focus("chrZ"), f.p), std::invalid_argument);
    EXPECT_EQ(plan::parse_focus("7#1:1,000").copy_index, 1);
    EXPECT_EQ(plan::parse_focus("7#1:1,000").bp, 1000);
}

TEST(Plan, EmbeddingPhases) {
    // For every embedding transition: S(N) flattens, then S(N+1) appears inside
    // its parents' screen area, then S(N) fades out.
    Fixture f;
    const auto& p = f.p;
    for (int k : {0, 1, 2, 3, 5}) {
        SCOPED_TRACE(std::string(scale::info(static_cast<Semantic>(k)).name));
        // Phase 1: flattening, the next level not yet visible.
        auto a = f.at(k + 0.5 * (p.flatten_begin + p.flatten_end));
        ASSERT_EQ(a.transition, scale::Transition::Embedding);
        ASSERT_EQ(a.layers.size(), 1u);
        EXPECT_GT(a.layers[0].flatten, 0.3f);
        EXPECT_LT(a.layers[0].flatten, 0.7f);
        EXPECT_FLOAT_EQ(a.layers[0].opacity, 1.f);
        // Phase 2: S(N) flat, S(N+1) rising over it, masked by it.
        auto b = f.at(k + 0.5 * (p.fade_in_begin + p.fade_in_end));
        ASSERT_EQ(b.layers.size(), 2u);
        EXPECT_EQ(b.layers[0].semantic, static_cast<Semantic>(k));
        EXPECT_EQ(b.layers[1].semantic, static_cast<Semantic>(k + 1));
        EXPECT_FLOAT_EQ(b.layers[0].flatten, 1.f);
        EXPECT_FLOAT_EQ(b.layers[0].opacity, 1.f);
        EXPECT_NEAR(b.layers[1].opacity, 0.5f, 1e-5);
        EXPECT_FLOAT_EQ(b.layers[1].flatten, 0.f);
        EXPECT_EQ(b.layers[1].mask_layer, 0);
        // Phase 3: S(N) fading out.
        auto c = f.at(k + 0.5 * (p.fade_out_begin + p.fade_out_end));
        ASSERT_EQ(c.layers.size(), 2u);
        EXPECT_NEAR(c.layers[0].opacity, 0.5f, 1e-5);
        EXPECT_FLOAT_EQ(c.layers[1].opacity, 1.f);
        // The end: only S(N+1).
        auto d = f.at(k + 0.999);
        EXPECT_EQ(d.layers.back().semantic, static_cast<Semantic>(k + 1));
    }
}

TEST(Plan, MasksFollowTheDataHierarchy) {
    Fixture f;
    const double mid = 0.5 * (f.p.fade_in_begin + f.p.fade_in_end);
    // Loci over chromosomes, fibers over loci, nucleosomes over fibers: by parent.
    for (int k : {0, 1, 2}) {
        const auto p = f.at(k + mid);
        EXPECT_TRUE(p.layers[1].mask_by_parent);
        EXPECT_EQ(static_cast<int>(p.layers[1].instances), static_cast<int>(p.layers[0].instances) + 1);
    }
    // Nucleotides over their own nucleosome (the template is placed on it).
    const auto p = f.at(3 + mid);
    EXPECT_EQ(p.layers[1].instances, LevelId::Nucleosome);
    EXPECT_FALSE(p.layers[1].mask_by_parent);
    // Scope narrows at the transition into fibers: all chromosomes, then the focus one.
    const auto q = f.at(2 + mid);
    EXPECT_EQ(count(q.layers[0]), genome().levels[2].size());
    EXPECT_EQ(count(q.layers[1]), descendants(genome(), LevelId::Chromosome, f.focus.chromosome, LevelId::Nucleosome).size());
}

TEST(Plan, ColourChanges) {
    Fixture f;
    for (int k : {4, 6}) {
        const auto mid = f.at(k + 0.5 * (f.p.colour_begin + f.p.colour_end));
        ASSERT_EQ(mid.transition, scale::Transition::ColourChange);
        ASSERT_EQ(mid.layers.size(), 1u);
        EXPECT_EQ(mid.layers[0].colouring, scale::info(static_cast<Semantic>(k)).colouring);
        EXPECT_EQ(mid.layers[0].colouring_to, scale::info(static_cast<Semantic>(k + 1)).colouring);
        EXPECT_NEAR(mid.layers[0].colour_mix, 0.5f, 1e-5);
        EXPECT_FLOAT_EQ(f.at(k + 0.05).layers[0].colour_mix, 0.f);
        EXPECT_FLOAT_EQ(f.at(k + 0.95).layers[0].colour_mix, 1.f);
    }
}

TEST(Plan, NextFocusIsLighter) {
    Fixture f;
    // Chromosome levels hint the focus chromosome, the fibers level the strand.
    const auto c = f.at(1);
    ASSERT_EQ(c.layers[0].highlight.size(), 1u);
    EXPECT_EQ(c.layers[0].highlight[0].size(),
              descendants(genome(), LevelId::Chromosome, f.focus.chromosome, LevelId::Locus).size());
    EXPECT_GT(c.layers[0].highlight_amount, 0.f);
    const auto fib = f.at(3);
    ASSERT_EQ(fib.layers[0].highlight.size(), 1u);
    EXPECT_EQ(fib.layers[0].highlight[0].size(), 500u);
    EXPECT_TRUE(f.at(0).layers[0].highlight.empty());  // one colour at the nucleus level
}

TEST(Plan, CameraFollowsTheScale) {
    Fixture f;
    double last = 1e30;
    for (double s = 0; s <= 7.0; s += 0.25) {
        const auto p = f.at(s);
        EXPECT_LT(p.camera.distance_nm, last);  // closer at every step
        last = p.camera.distance_nm;
        EXPECT_GT(p.camera.near_nm, 0);
        EXPECT_LT(p.camera.near_nm, p.camera.distance_nm);
        EXPECT_GT(p.camera.far_nm, p.camera.distance_nm);
        EXPECT_NEAR(scale::scale_for_distance(p.camera.distance_nm, f.p.fov_deg), s, 1e-6);
        EXPECT_NEAR(p.camera.move_speed_nm_s / p.camera.distance_nm, 0.5, 1e-9);
    }
    // Physical sizes: the nucleus fills the view at level 0; atoms are a few nm across at level 7.
    EXPECT_GT(scale::info(Semantic::Nucleus).view_height_nm, scale::kNucleusDiameterNm);
    EXPECT_LT(scale::info(Semantic::Atoms).view_height_nm, 100 * scale::kAtomNm);
    // SSAO radius follows the elements drawn.
    EXPECT_GT(f.at(1).layers[0].ssao_radius_nm, 10 * f.at(3).layers[0].ssao_radius_nm);
}

TEST(Plan, OffsetChangesTheRepresentationNotTheCamera) {
    Fixture f;
    const auto a = f.at(2.0), b = f.at(2.0, 0.5);
    EXPECT_DOUBLE_EQ(a.camera.distance_nm, b.camera.distance_nm);
    EXPECT_DOUBLE_EQ(b.scale, 2.5);
    EXPECT_EQ(b.layers.size(), 2u);
    EXPECT_DOUBLE_EQ(f.at(6.8, 1.0).scale, 7.0);  // clamped
}

TEST(Plan, GenomesWithFewerLevelsSayWhatIsMissing) {
    synth::GeneratorOptions o;
    o.finest = LevelId::Locus;
    o.only = {"chr21"};
    const Genome g = synth::generate(o);
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(g, {}, p);
    EXPECT_EQ(focus.strand_level, LevelId::Locus);
    const auto plan = plan::build_plan(g, 2.0, 0, focus, p);
    EXPECT_TRUE(plan.layers.empty());
    ASSERT_FALSE(plan.notes.empty());
    EXPECT_NE(plan.notes[0].find("no fiber level"), std::string::npos);
    EXPECT_EQ(plan::build_plan(g, 1.0, 0, focus, p).layers.size(), 1u);
}

TEST(Params, RangesAndOrder) {
    scale::ScaleParams p;
    EXPECT_EQ(scale::check(p), "");
    p.fade_in_begin = 0.9;
    EXPECT_NE(scale::check(p), "");
    p = {};
    p.fov_deg = 500;
    EXPECT_NE(scale::check(p).find("fov"), std::string::npos);
    EXPECT_GE(scale::param_specs().size(), 10u);
}
