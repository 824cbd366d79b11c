// The scale model against the paper's Table 1: for every semantic level and
// every phase of every transition, the layers a frame draws (data level,
// colouring, scope, masks, opacity, flattening) and the camera.
#include "core/plan/plan.hpp"

#include <algorithm>
#include <cmath>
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
        EXPECT_NEAR(scale::scale_for_distance(p.camera.distance_nm, f.p.fov_deg, 2 * p.genome_frame.radius_nm), s, 1e-6);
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
    EXPECT_TRUE(std::any_of(plan.notes.begin(), plan.notes.end(),
                            [](const std::string& n) { return n.find("no fiber level") != std::string::npos; }));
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

TEST(Plan, FramingFollowsTheGenomesOwnBounds) {
    // The coarse levels frame the genome's bounding sphere the same way,
    // whatever its size and wherever it lies: the mini preset, and the same
    // genome shrunk to a third and moved (an import in other units).
    Genome moved = genome();
    for (int l = 0; l < moved.level_count; ++l) {
        for (auto& p : moved.levels[l].pos) p = {p.x * 0.3f + 5000, p.y * 0.3f, p.z * 0.3f};
        moved.levels[l].uniform_radius *= 0.3f;
        for (auto& r : moved.levels[l].radius) r *= 0.3f;
    }
    compute_bounds(moved);
    scale::ScaleParams p;
    for (const Genome* g : {&genome(), static_cast<const Genome*>(&moved)}) {
        const auto focus = plan::resolve_focus(*g, plan::parse_focus("chr7"), p);
        const auto at0 = plan::build_plan(*g, 0, 0, focus, p);
        const double height = 2 * at0.camera.distance_nm * std::tan(p.fov_deg * M_PI / 360);
        // The table's nucleus level: a 6 um nucleus in an 8 um view.
        EXPECT_NEAR(2 * at0.genome_frame.radius_nm / height, scale::kNucleusDiameterNm / scale::info(Semantic::Nucleus).view_height_nm, 1e-6);
        EXPECT_NEAR(at0.camera.target.x, at0.genome_frame.centre.x, 1e-6);
        // From chromosome-with-detail on, the physical scales of Table 1.
        EXPECT_NEAR(plan::build_plan(*g, 2.5, 0, focus, p).camera.distance_nm, scale::distance_for_scale(2.5, p.fov_deg), 1e-6);
        // Everything lies between the near and far planes at the nucleus level.
        const double to_centre = std::hypot(at0.camera.eye.x - at0.genome_frame.centre.x, at0.camera.eye.y - at0.genome_frame.centre.y,
                                            at0.camera.eye.z - at0.genome_frame.centre.z);
        EXPECT_LE(at0.camera.near_nm, to_centre - at0.genome_frame.radius_nm + 1e-6);
        EXPECT_GE(at0.camera.far_nm, to_centre + at0.genome_frame.radius_nm);
    }
    EXPECT_LT(plan::genome_frame(moved).radius_nm, 0.31 * plan::genome_frame(genome()).radius_nm);
}

TEST(Plan, TheCameraLooksAtTheFocusElementOfTheActiveLevel) {
    Fixture f;
    ASSERT_TRUE(f.focus.nucleosome.has_value());
    const auto& nuc = genome().level(LevelId::Nucleosome);
    // The focus nucleosome belongs to the focus fiber.
    EXPECT_EQ(genome().level(LevelId::Nucleosome).parent[*f.focus.nucleosome], f.focus.element);
    EXPECT_FLOAT_EQ(static_cast<float>(f.focus.nucleosome_point.x), nuc.pos[*f.focus.nucleosome].x);
    auto unit = [](plan::Vec3d v) { return std::abs(v.x * v.x + v.y * v.y + v.z * v.z - 1) < 1e-9; };
    EXPECT_TRUE(unit(f.focus.view_dir));
    EXPECT_TRUE(unit(f.focus.view_dir_fine));
    // Chromosome-with-detail and fibers: the focus fiber; from nucleosomes on: the focus nucleosome.
    for (double s : {2.0, 3.0}) EXPECT_NEAR(f.at(s).camera.target.x, f.focus.point.x, 1e-9);
    for (double s : {4.0, 5.0, 6.0, 7.0}) EXPECT_NEAR(f.at(s).camera.target.x, f.focus.nucleosome_point.x, 1e-9);
    // The frame layer moves onto a nucleotide at the atom levels only.
    EXPECT_EQ(f.at(5.0).camera.onto_nucleotide, 0.f);
    EXPECT_EQ(f.at(6.0).camera.onto_nucleotide, 1.f);
    // A position asked for picks its nucleosome.
    const Range r = genomic_range(genome(), LevelId::Nucleosome, *f.focus.nucleosome + 3);
    const auto at = plan::resolve_focus(genome(), plan::parse_focus("chr7:" + std::to_string(r.begin + 10)), f.p);
    EXPECT_EQ(*at.nucleosome, *f.focus.nucleosome + 3);
}

TEST(Plan, NoSectionOnlyANearFade) {
    Fixture f;
    for (double s = 0; s <= 7.0; s += 0.05) {
        const auto p = f.at(s);
        // The far plane is behind the whole genome at every scale.
        EXPECT_GT(p.camera.far_nm, p.camera.distance_nm + p.genome_frame.radius_nm * 0.5) << s;
        EXPECT_LE(p.camera.near_fade_nm[0], f.p.near_fade * p.camera.distance_nm + 1e-9);
        // The near plane cuts nothing of the genome but what is within 5% of the focus distance of the eye.
        const auto& e = p.camera.eye;
        const auto& c = p.genome_frame.centre;
        const double to_centre = std::hypot(e.x - c.x, e.y - c.y, e.z - c.z);
        EXPECT_LE(p.camera.near_nm, std::max(0.05 * p.camera.distance_nm, to_centre - p.genome_frame.radius_nm) + 1e-6) << s;
    }
    EXPECT_EQ(f.at(1.0).camera.near_fade_nm[0], 0.0);  // the nucleus seen whole from outside
    EXPECT_NEAR(f.at(4.0).camera.near_fade_nm[0], f.p.near_fade * f.at(4.0).camera.distance_nm, 1e-9);
    EXPECT_NEAR(f.at(4.0).camera.near_fade_nm[1], 1.5 * f.p.near_fade * f.at(4.0).camera.distance_nm, 1e-9);
}

TEST(Plan, TheHighlightAndTheMaskFadeWithTheLevels) {
    Fixture f;
    // The next focus stays lighter into the embedding, fading as the next level appears.
    const auto a = f.at(1.2), b = f.at(1.5), c = f.at(1.75);
    ASSERT_FALSE(a.layers.empty());
    EXPECT_NEAR(a.layers[0].highlight_amount, f.p.highlight, 1e-6);
    EXPECT_GT(b.layers[0].highlight_amount, 0.0f);
    EXPECT_LT(b.layers[0].highlight_amount, a.layers[0].highlight_amount);
    EXPECT_EQ(c.layers[0].highlight_amount, 0.0f);
    // The mask goes with the coarse level's opacity.
    const auto m = f.at(1.95);
    ASSERT_EQ(m.layers.size(), 2u);
    EXPECT_FLOAT_EQ(m.layers[1].mask_strength, m.layers[0].opacity);
    EXPECT_LT(m.layers[1].mask_strength, 0.2f);
    // Linker DNA fades out with the change to nucleotide colours.
    EXPECT_EQ(f.at(4.0).layers[0].links_opacity, 1.0f);
    EXPECT_GT(f.at(4.5).layers[0].links_opacity, 0.0f);
    EXPECT_LT(f.at(4.5).layers[0].links_opacity, 1.0f);
    EXPECT_EQ(f.at(4.9).layers[0].links_opacity, 0.0f);
}

TEST(Params, PresetsRoundTripAndTheShippedOnesAreValid) {
    scale::ScaleParams p;
    p.highlight = 0.4;
    p.strand_fibers = 9;
    const scale::ScaleParams q = scale::params_from_json(scale::params_to_json(p, "mine"), "mine.json");
    for (const auto& s : scale::param_specs()) EXPECT_EQ(p.*(s.field), q.*(s.field)) << s.name;
    for (const auto& name : scale::builtin_preset_names()) {
        const auto b = scale::builtin_preset(name);
        EXPECT_EQ(scale::check(b), "") << name;
    }
    EXPECT_EQ(scale::builtin_preset("expert").loci_colouring, 1);
    EXPECT_NE(scale::builtin_preset("teaching").highlight, scale::ScaleParams{}.highlight);
    // A partial preset leaves the rest at the base; bad ones name the file.
    EXPECT_EQ(scale::params_from_json(R"({"params": {"fov": 30}})", "p").fov_deg, 30);
    EXPECT_EQ(scale::params_from_json(R"({"params": {"fov": 30}})", "p").highlight, scale::ScaleParams{}.highlight);
    for (const char* bad : {"not json", R"({"x": 1})", R"({"params": {"glow": 1}})", R"({"params": {"fov": "wide"}})",
                            R"({"params": {"fov": 500}})", R"({"params": {"fade-in-begin": 0.9}})"}) {
        try {
            scale::params_from_json(bad, "bad.json");
            ADD_FAILURE() << bad;
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()).rfind("bad.json: ", 0), 0u) << e.what();
        }
    }
    EXPECT_THROW(scale::builtin_preset("nope"), std::invalid_argument);
}
