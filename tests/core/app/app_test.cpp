// The viewer's logic without a window: the gene table and cytobands, the
// search box, the camera controller (zoom, orbit, pan, click, flights),
// input to actions, the hover text, the script parser and expectations.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

#include "core/app/camera_path.hpp"
#include "core/app/describe.hpp"
#include "core/app/genes.hpp"
#include "core/app/hover.hpp"
#include "core/app/input.hpp"
#include "core/app/motion.hpp"
#include "core/app/navigator.hpp"
#include "core/app/script.hpp"
#include "core/app/search.hpp"
#include "core/synth/generator.hpp"
#include "../mini_genome.hpp"

using namespace st;
using app::Navigator;

namespace {

using test::mini;

// chr17 at its real length, down to fibers: where TP53 is.
const Genome& chr17() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        o.only = {"chr17"};
        o.finest = LevelId::Fiber;
        return synth::generate(o);
    }();
    return g;
}

plan::Focus focus_on(const Genome& g, const std::string& text) {
    return plan::resolve_focus(g, plan::parse_focus(text), {});
}

plan::Vec3d dir_of(const plan::Camera& c) {
    const double dx = c.eye.x - c.target.x, dy = c.eye.y - c.target.y, dz = c.eye.z - c.target.z;
    const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    return {dx / l, dy / l, dz / l};
}
double angle_between(plan::Vec3d a, plan::Vec3d b) {
    return std::acos(std::clamp(a.x * b.x + a.y * b.y + a.z * b.z, -1.0, 1.0));
}
double dist(plan::Vec3d a, plan::Vec3d b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// Runs the navigator for `seconds` at 60 frames per second; the scale of each frame.
std::vector<double> run(Navigator& nav, double seconds) {
    std::vector<double> s;
    for (int i = 0; i < static_cast<int>(seconds * 60); ++i) {
        nav.update(1.0 / 60);
        s.push_back(nav.scale());
    }
    return s;
}

}  // namespace

TEST(Genes, TheBuiltInTableFindsCompletesAndLocates) {
    const auto& t = app::GeneTable::builtin();
    EXPECT_GT(t.size(), 30000u);
    const app::Gene* tp53 = t.find("tp53");
    ASSERT_NE(tp53, nullptr);
    EXPECT_EQ(tp53->chrom, "chr17");
    EXPECT_EQ(tp53->start, 7661778u);  // 1-based 7,661,779 in the table
    EXPECT_EQ(tp53->description, "tumor protein p53");
    const auto c = t.complete("TP5", 5);
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c.front()->symbol, "TP53");  // the exact match first
    for (const auto* g : c) EXPECT_EQ(g->symbol.substr(0, 3), "TP5");
    EXPECT_TRUE(t.complete("", 5).empty());
    EXPECT_EQ(t.find("NOSUCHGENE"), nullptr);
    const auto near = t.nearest("chr17", 7670000, 7670001, 3);
    ASSERT_EQ(near.size(), 3u);
    EXPECT_EQ(near[0].gene->symbol, "TP53");
    EXPECT_EQ(near[0].distance_bp, 0u);
    EXPECT_LE(near[1].distance_bp, near[2].distance_bp);
    const auto egfr = t.find("EGFR");
    ASSERT_NE(egfr, nullptr);
    EXPECT_EQ(egfr->chrom, "chr7");
}

TEST(Genes, MalformedRowsNameTheirLine) {
    EXPECT_EQ(app::GeneTable::parse("# c\nchrom\tstart\tend\tsymbol\nchr1\t10\t20\tA\tid\tdesc\n").size(), 1u);
    try {
        app::GeneTable::parse("chr1\t10\t20\tA\nchr1\tten\t20\tB\n");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
}

TEST(Cytobands, BandsOfTheBuiltInIdeogram) {
    const auto& c = app::Cytobands::builtin();
    const auto& b1 = c.of("chr1");
    ASSERT_GT(b1.size(), 50u);
    EXPECT_EQ(b1.front().name, "p36.33");
    EXPECT_EQ(b1.front().start, 0u);
    for (size_t i = 1; i < b1.size(); ++i) EXPECT_EQ(b1[i].start, b1[i - 1].end);
    EXPECT_EQ(c.band_at("chr17", 7661778), "p13.1");
    EXPECT_TRUE(c.of("chrQ").empty());
    EXPECT_GT(app::Cytobands::shade("gneg"), app::Cytobands::shade("gpos50"));
    EXPECT_GT(app::Cytobands::shade("gpos50"), app::Cytobands::shade("gpos100"));
}

TEST(Search, PositionsAndGenes) {
    const Genome& g = mini();
    const auto& genes = app::GeneTable::builtin();
    auto a = app::search("chr7", g, genes);
    EXPECT_EQ(a.spec.chromosome, "chr7");
    EXPECT_EQ(a.spec.bp, -1);
    a = app::search("chr7#1:100,000", g, genes);
    EXPECT_EQ(a.spec.copy_index, 1);
    EXPECT_EQ(a.spec.bp, 100000);
    EXPECT_EQ(app::search("7:1,000-3,000", g, genes).spec.bp, 2000);
    EXPECT_EQ(app::search("chr7:0.1Mb", g, genes).spec.bp, 100000);
    EXPECT_THROW(app::search("chrZ:1", g, genes), std::invalid_argument);
    EXPECT_THROW(app::search("chr7:900Mb", g, genes), std::invalid_argument);  // past its end
    EXPECT_THROW(app::search("chr7#5", g, genes), std::invalid_argument);      // two copies only
    EXPECT_THROW(app::search("", g, genes), std::invalid_argument);
    try {
        app::search("TP5", g, genes);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean TP53"), std::string::npos) << e.what();
    }
    const Genome& c17 = chr17();
    const auto tp53 = app::search("tp53", c17, genes);
    EXPECT_EQ(tp53.spec.chromosome, "chr17");
    EXPECT_EQ(tp53.spec.bp, 7661778);
    EXPECT_NE(tp53.label.find("tumor protein p53"), std::string::npos);
    EXPECT_THROW(app::search("EGFR", c17, genes), std::invalid_argument);  // chr7 is not in this genome
    Genome hg19 = c17;
    hg19.assembly = "hg19";
    try {
        app::search("TP53", hg19, genes);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("GRCh38"), std::string::npos) << e.what();
    }
    EXPECT_EQ(app::parse_bp("55.2Mb"), 55200000);
    EXPECT_EQ(app::parse_bp("120kb"), 120000);
    EXPECT_EQ(app::parse_bp("1,234"), 1234);
    EXPECT_THROW(app::parse_bp("abc"), std::invalid_argument);
    EXPECT_EQ(app::with_commas(55000000), "55,000,000");
}

TEST(Navigator, AWheelNotchIsAConstantStepInScaleEasedWithoutJumps) {
    const Genome& g = mini();
    Navigator nav(g, focus_on(g, "chr7"), 0);
    for (int i = 0; i < 10; ++i) nav.zoom(1, false);
    const auto s = run(nav, 2);
    EXPECT_NEAR(s.back(), 1.0, 1e-6);  // 10 notches of 0.1
    for (size_t i = 1; i < s.size(); ++i) {
        EXPECT_GE(s[i], s[i - 1]);
        EXPECT_LT(s[i] - s[i - 1], 0.15) << "frame " << i;  // eased: no frame jumps a level
    }
    EXPECT_FALSE(nav.animating());
    nav.zoom(1, true);  // Shift: a fifth
    run(nav, 1);
    EXPECT_NEAR(nav.scale(), 1.02, 1e-6);
    for (int i = 0; i < 200; ++i) nav.zoom(1, false);
    run(nav, 2);
    EXPECT_DOUBLE_EQ(nav.scale(), 7.0);  // clamped at the atoms
    // The distance covered per notch is proportional to the view size.
    const plan::GenomeFrame gf = plan::genome_frame(g);
    const double d0 = scale::distance_for_scale(4.0, 40, 2 * gf.radius_nm), d1 = scale::distance_for_scale(4.1, 40, 2 * gf.radius_nm);
    const double e0 = scale::distance_for_scale(4.5, 40, 2 * gf.radius_nm), e1 = scale::distance_for_scale(4.6, 40, 2 * gf.radius_nm);
    EXPECT_GT((d0 - d1) / d0, 0);
    EXPECT_NEAR((d0 - d1) / d0, (e0 - e1) / e0, 0.05);
}

TEST(Navigator, LevelKeysAndHomeFlyAlongTheScaleSmoothly) {
    const Genome& g = mini();
    Navigator nav(g, focus_on(g, "chr7"), 0);
    nav.go_to_scale(7);
    const auto s = run(nav, 2.5);
    EXPECT_DOUBLE_EQ(s.back(), 7.0);
    double largest = 0;
    for (size_t i = 1; i < s.size(); ++i) {
        EXPECT_GE(s[i], s[i - 1] - 1e-12);
        largest = std::max(largest, s[i] - s[i - 1]);
    }
    EXPECT_LT(largest, 0.1);  // 7 levels in 2 s, eased: at most ~0.09 a frame at 60 fps
    nav.orbit(100, 40);
    nav.home();
    run(nav, 2.5);
    EXPECT_DOUBLE_EQ(nav.scale(), 0.0);
    EXPECT_DOUBLE_EQ(nav.azimuth_deg(), 0.0);
    EXPECT_DOUBLE_EQ(nav.elevation_deg(), 0.0);
}

TEST(Navigator, OrbitTurnsAroundTheFocusAtTheSameDistance) {
    const Genome& g = mini();
    Navigator nav(g, focus_on(g, "chr7"), 2.5);
    const auto a = nav.plan(g, {}).camera;
    // 200 px in steps of 2 px at 0.3 degrees each: the line of sight sweeps
    // 60 degrees whatever its elevation (the azimuth step is divided by the
    // cosine of the elevation; chr7's clear line of sight is steep here).
    double swept = 0;
    plan::Vec3d prev = dir_of(a);
    for (int i = 0; i < 100; ++i) {
        nav.orbit(2, 0);
        const auto c = nav.plan(g, {}).camera;
        swept += angle_between(prev, dir_of(c));
        prev = dir_of(c);
    }
    EXPECT_NEAR(swept * 180 / M_PI, 60, 3);
    const auto b = nav.plan(g, {}).camera;
    EXPECT_NEAR(dist(a.target, b.target), 0, 1e-6);
    EXPECT_NEAR(dist(b.eye, b.target), dist(a.eye, a.target), 1e-6 * dist(a.eye, a.target));
    nav.orbit(0, 10000);
    EXPECT_DOUBLE_EQ(nav.elevation_deg(), 70.0);  // short of the pole
}

TEST(Navigator, PanMovesTheViewThenTheFocusFollowsAndTheViewStays) {
    const Genome& g = mini();
    const scale::ScaleParams p;
    Navigator nav(g, focus_on(g, "chr7"), 2.5);
    const auto a = nav.plan(g, p).camera;
    const double view_h = 2 * a.distance_nm * std::tan(a.fov_deg * M_PI / 360);
    nav.pan(-200, 0, 400);  // half the view height to the left: the camera moves right
    const auto b = nav.plan(g, p).camera;
    EXPECT_NEAR(dist(a.target, b.target), view_h / 2, 1e-6 * view_h);
    EXPECT_NEAR(angle_between(dir_of(a), dir_of(b)), 0, 1e-9);
    const uint32_t before = nav.focus().element;
    nav.end_pan(g, p);
    EXPECT_NE(nav.focus().element, before);  // the fiber nearest the new centre
    // The picture does not jump when the focus changes, and the view keeps its direction.
    const auto c = nav.plan(g, p).camera;
    EXPECT_NEAR(dist(c.eye, b.eye), 0, 1e-6 * view_h);
    run(nav, 1.0);
    const auto d = nav.plan(g, p).camera;
    EXPECT_LT(angle_between(dir_of(b), dir_of(d)), 1e-3);
    const plan::Vec3d fp = nav.focus().point;
    EXPECT_LT(dist(d.target, fp), 0.05 * dist(a.target, fp) + 1);
}

// A pick of locus k of chromosome copy c, as a viewer's pick returns it.
frame::PickResult locus_hit(const Genome& g, uint32_t c, uint32_t k) {
    frame::PickResult hit;
    hit.what = frame::PickResult::What::Element;
    hit.level = LevelId::Locus;
    hit.element = descendants(g, LevelId::Chromosome, c, LevelId::Locus).begin + k;
    hit.chromosome = c;
    return hit;
}

TEST(Navigator, ClickFocusesTheElementOfTheLevelAndTheCameraFliesThere) {
    const Genome& g = mini();
    const scale::ScaleParams p;
    Navigator nav(g, focus_on(g, "chr7"), 1.0);
    frame::PickResult hit = locus_hit(g, 4, 2);
    const auto t = nav.click_target(g, hit);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->level, LevelId::Chromosome);  // at the chromosome level: the copy
    EXPECT_EQ(t->element, 4u);
    const auto before = nav.plan(g, p).camera;
    ASSERT_TRUE(nav.click(g, hit, p));
    EXPECT_EQ(nav.focus().chromosome, 4u);
    const auto start = nav.plan(g, p).camera;  // the flight starts where the camera was
    EXPECT_NEAR(dist(start.eye, before.eye), 0, 1e-6 * before.distance_nm);
    double largest_step = 0;
    plan::Vec3d prev = start.eye;
    for (int i = 0; i < 60; ++i) {
        nav.update(1.0 / 60);
        const auto c = nav.plan(g, p).camera;
        largest_step = std::max(largest_step, dist(c.eye, prev));
        prev = c.eye;
    }
    EXPECT_FALSE(nav.animating());  // under a second
    Navigator fresh(g, nav.focus(), 1.0);
    const auto end = nav.plan(g, p).camera, want = fresh.plan(g, p).camera;
    EXPECT_NEAR(dist(end.eye, want.eye), 0, 1e-6 * want.distance_nm);
    EXPECT_LT(largest_step, 0.1 * dist(before.eye, want.eye) + 1e-9);  // eased, many small steps

    // From the chromosome with detail on: a fiber; from the nucleosomes on: a nucleosome.
    Navigator fib(g, focus_on(g, "chr7"), 2.5);
    hit.level = LevelId::Nucleosome;
    hit.chromosome = 9;
    hit.element = descendants(g, LevelId::Chromosome, 9, LevelId::Nucleosome).begin + 777;
    auto tf = fib.click_target(g, hit);
    ASSERT_TRUE(tf);
    EXPECT_EQ(tf->level, LevelId::Fiber);
    EXPECT_EQ(tf->element, ancestor(g, LevelId::Nucleosome, hit.element, LevelId::Fiber));
    fib.click(g, hit, p);
    EXPECT_EQ(fib.focus().element, tf->element);
    Navigator nuc(g, focus_on(g, "chr7"), 4.5);
    hit.what = frame::PickResult::What::Nucleotide;
    hit.bp = genomic_range(g, LevelId::Nucleosome, hit.element).begin + 5;
    auto tn = nuc.click_target(g, hit);
    ASSERT_TRUE(tn);
    EXPECT_EQ(tn->level, LevelId::Nucleosome);
    nuc.click(g, hit, p);
    ASSERT_TRUE(nuc.focus().nucleosome);
    EXPECT_EQ(*nuc.focus().nucleosome, hit.element);
    EXPECT_FALSE(nuc.click(g, frame::PickResult{}, p));  // a miss changes nothing
}

TEST(Navigator, TheNextFocusUnderTheCursorIsHighlightedInEveryLayerThatDrawsIt) {
    const Genome& g = mini();
    Navigator nav(g, focus_on(g, "chr7"), 1.5);
    plan::RenderPlan rp = nav.plan(g, {});
    app::ClickTarget t{LevelId::Chromosome, 3, 3, -1};
    Navigator::highlight(rp, g, t, 0.3f);
    ASSERT_FALSE(rp.layers.empty());
    for (const auto& l : rp.layers) {
        ASSERT_EQ(l.highlight.size(), 1u);
        const Range want = descendants(g, LevelId::Chromosome, 3, l.instances);
        EXPECT_EQ(l.highlight[0].begin, want.begin);
        EXPECT_EQ(l.highlight[0].end, want.end);
        EXPECT_FLOAT_EQ(l.highlight_amount, 0.3f);
    }
}

TEST(Navigator, TheHoverPlanIsThePlanWithTheHoverHighlighted) {
    // What the window and the page draw (and shade again on a still view):
    // the view's plan, the target under the cursor lightened by
    // kHoverHighlight; nothing under it, the plan itself (with whatever
    // highlight the options ask for).
    const Genome& g = mini();
    Navigator nav(g, focus_on(g, "chr7"), 1.5);
    const plan::RenderPlan plain = nav.plan(g, {});
    const plan::RenderPlan none = nav.hover_plan(g, {}, std::nullopt);
    ASSERT_EQ(none.layers.size(), plain.layers.size());
    for (size_t i = 0; i < none.layers.size(); ++i) {
        ASSERT_EQ(none.layers[i].highlight.size(), plain.layers[i].highlight.size());
        for (size_t k = 0; k < none.layers[i].highlight.size(); ++k) EXPECT_EQ(none.layers[i].highlight[k].begin, plain.layers[i].highlight[k].begin);
        EXPECT_FLOAT_EQ(none.layers[i].highlight_amount, plain.layers[i].highlight_amount);
    }
    const app::ClickTarget t{LevelId::Chromosome, 3, 3, -1};
    plan::RenderPlan want = plain;
    Navigator::highlight(want, g, t, app::kHoverHighlight);
    const plan::RenderPlan got = nav.hover_plan(g, {}, t);
    ASSERT_EQ(got.layers.size(), want.layers.size());
    for (size_t i = 0; i < got.layers.size(); ++i) {
        ASSERT_EQ(got.layers[i].highlight.size(), 1u);
        EXPECT_EQ(got.layers[i].highlight[0].begin, want.layers[i].highlight[0].begin);
        EXPECT_EQ(got.layers[i].highlight[0].end, want.layers[i].highlight[0].end);
        EXPECT_FLOAT_EQ(got.layers[i].highlight_amount, app::kHoverHighlight);
    }
}

TEST(Hover, PicksAgainOnlyAfterAMoveAndSaysWhenTheHighlightChanges) {
    // Both viewers' tooltip and highlight: a pick only after the cursor or
    // the picture moved; a change of target is reported once (the viewer
    // shades it in); off the view, nothing described or highlighted.
    const Genome& g = mini();
    Navigator nav(g, focus_on(g, "chr7"), 0.5);
    frame::PickResult hit = locus_hit(g, 4, 2);
    int picks = 0;
    auto pick = [&] { ++picks; return hit; };
    app::Hover h;
    EXPECT_FALSE(h.update(g, nav, pick, nullptr, true));  // nothing moved: no pick
    EXPECT_EQ(picks, 0);
    h.moved();
    EXPECT_TRUE(h.update(g, nav, pick, nullptr, true));
    EXPECT_EQ(picks, 1);
    ASSERT_TRUE(h.target());
    EXPECT_TRUE(app::same_target(h.target(), nav.click_target(g, hit)));
    EXPECT_EQ(h.description().title, app::describe(g, hit, nullptr, true).title);
    EXPECT_FALSE(h.description().title.empty());
    h.moved();
    EXPECT_FALSE(h.update(g, nav, pick, nullptr, true));  // the same element: no new highlight
    EXPECT_EQ(picks, 2);
    hit = locus_hit(g, 5, 0);
    h.moved();
    EXPECT_TRUE(h.update(g, nav, pick, nullptr, true));
    EXPECT_EQ(h.target()->element, nav.click_target(g, hit)->element);
    EXPECT_TRUE(h.clear());  // off the view: the highlight goes
    EXPECT_FALSE(h.target());
    EXPECT_TRUE(h.description().title.empty());
    EXPECT_FALSE(h.clear());  // and once gone, nothing changes
    h.moved();
    hit = {};
    EXPECT_FALSE(h.update(g, nav, pick, nullptr, true));  // a miss: still nothing
    EXPECT_FALSE(app::same_target(std::nullopt, app::ClickTarget{LevelId::Chromosome, 3, 3, -1}));
    EXPECT_TRUE(app::same_target(std::nullopt, std::nullopt));
}

TEST(Input, PressAndReleaseIsAClickADragOrbitsOrPans) {
    const Genome& g = mini();
    const scale::ScaleParams p;
    Navigator nav(g, focus_on(g, "chr7"), 2.5);
    nav.plan(g, p);
    app::InputMapper in(nav);
    in.move(100, 100, 400);
    in.press(app::Button::Left, 100, 100);
    in.move(102, 101, 400);  // within the slop
    auto a = in.release(app::Button::Left, 102, 101, g, p);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->kind, app::AppAction::Kind::Click);
    EXPECT_DOUBLE_EQ(a->x, 102);
    in.press(app::Button::Left, 100, 100);
    for (int i = 1; i <= 10; ++i) in.move(100 + 10 * i, 100, 400);
    EXPECT_TRUE(in.dragging());
    EXPECT_FALSE(in.release(app::Button::Left, 200, 100, g, p));
    EXPECT_LT(nav.azimuth_deg(), -29.9);  // 100 px at 0.3 degrees each, more where the line of sight is steep
    EXPECT_GT(nav.azimuth_deg(), -120.1);
    const uint32_t before = nav.focus().element;
    EXPECT_FALSE(in.ends_pan(app::Button::Left));  // an orbit
    in.press(app::Button::Right, 200, 200);
    EXPECT_FALSE(in.ends_pan(app::Button::Right));  // no drag yet
    for (int i = 1; i <= 10; ++i) in.move(200 + 15 * i, 200, 400);
    EXPECT_TRUE(in.ends_pan(app::Button::Right));
    EXPECT_FALSE(in.ends_pan(app::Button::Middle));
    in.release(app::Button::Right, 350, 200, g, p);
    EXPECT_FALSE(in.ends_pan(app::Button::Right));
    EXPECT_NE(nav.focus().element, before);
    in.key({app::Key::Digit, 5});
    run(nav, 2);
    EXPECT_DOUBLE_EQ(nav.scale(), 5.0);
    in.wheel(-3, false);
    run(nav, 1);
    EXPECT_NEAR(nav.scale(), 4.7, 1e-6);
    EXPECT_EQ(in.key({app::Key::Screenshot})->kind, app::AppAction::Kind::Screenshot);
    EXPECT_EQ(app::key_from_name("PageUp")->key, app::Key::PageUp);
    EXPECT_EQ(app::key_from_name("7")->digit, 7);
    EXPECT_FALSE(app::key_from_name("ctrl-q"));
}

TEST(Describe, WhatIsUnderTheCursorInWords) {
    const Genome& g = mini();
    const auto& genes = app::GeneTable::builtin();
    frame::PickResult hit;
    hit.what = frame::PickResult::What::Element;
    hit.level = LevelId::Fiber;
    hit.chromosome = *find_chromosome(g, "chr7", 0);
    hit.element = descendants(g, LevelId::Chromosome, hit.chromosome, LevelId::Fiber).begin + 3;
    const auto d = app::describe(g, hit, &genes);
    EXPECT_EQ(d.title, "chr7 (maternal)");
    ASSERT_GE(d.lines.size(), 2u);
    EXPECT_EQ(d.lines[0].rfind("fiber ", 0), 0u) << d.lines[0];
    EXPECT_NE(d.lines[0].find("chr7:"), std::string::npos);
    EXPECT_EQ(d.lines.back().rfind("nearest genes: ", 0), 0u);
    hit.what = frame::PickResult::What::Atom;
    hit.level = LevelId::Nucleosome;
    hit.element = descendants(g, LevelId::Chromosome, hit.chromosome, LevelId::Nucleosome).begin;
    hit.histone = true;
    hit.histone_chain = 2;
    hit.atomic_number = 6;
    const auto h = app::describe(g, hit, nullptr);
    EXPECT_NE(h.lines[0].find("C atom (carbon) of histone H2A (chain C)"), std::string::npos) << h.lines[0];
    EXPECT_EQ(app::range_label("chr7", {999, 2000}), "chr7:1,000-2,000");
    EXPECT_EQ(app::distance_label(12000), "12 kb");
    EXPECT_EQ(app::distance_label(3400000), "3.4 Mb");
    EXPECT_TRUE(app::describe(g, frame::PickResult{}, &genes).title.empty());
}

TEST(Script, EveryCommandParsesAndErrorsNameTheLine) {
    const auto s = app::parse_script("# a replay\nwheel 3\nwheel -1 fine\nmove 10 20\nclick 640 360\ndrag right 1 2 3 4 5\nkey home\n"
                                     "search TP53\ntype chr7:55,000,000\nopen /tmp/bad file.gss\nwait 0.5\nwait-idle\nscreenshot a.png 320x180\n"
                                     "mark\nexpect focus chr17:7.66Mb~0.2Mb\nexpect level atoms\nexpect scale > 6.9\nexpect scale-rising\n"
                                     "expect error\nexpect no-error\nquit\n",
                                     "s.txt");
    ASSERT_EQ(s.size(), 20u);
    EXPECT_EQ(s[0].op, app::ScriptStep::Op::Wheel);
    EXPECT_DOUBLE_EQ(s[0].x, 3);
    EXPECT_TRUE(s[1].fine);
    EXPECT_EQ(s[4].button, app::Button::Right);
    EXPECT_EQ(s[4].steps, 5);
    EXPECT_EQ(s[5].key.key, app::Key::Home);
    EXPECT_EQ(s[8].text, "/tmp/bad file.gss");
    EXPECT_EQ(s[11].width, 320);
    EXPECT_EQ(s[13].line, 15);
    for (const char* bad : {"fly 3", "wheel", "drag up 1 2 3 4", "key ctrl", "expect level tiny", "expect scale = 3", "screenshot a.png 3x3",
                            "expect banana"}) {
        try {
            app::parse_script(std::string("wait 1\n") + bad + "\n", "s.txt");
            ADD_FAILURE() << bad;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("s.txt line 2"), std::string::npos) << e.what();
        }
    }
}

TEST(Script, ExpectationsSayWhatTheyFound) {
    const auto s = app::parse_script("expect focus chr17:7.66Mb~0.2Mb\nexpect focus chr17\nexpect level fibers\nexpect scale < 0.1\n"
                                     "expect scale-rising\nexpect error bad\n",
                                     "s");
    app::ViewState v;
    v.focus_chromosome = "chr17";
    v.focus_bp = 7661778;
    v.level = "fibers";
    v.scale = 3.2;
    v.scale_history = {0, 0.5, 0.5, 2};
    v.error = "a bad file";
    EXPECT_EQ(app::check(s[0], v), "");
    EXPECT_EQ(app::check(s[1], v), "");
    EXPECT_EQ(app::check(s[2], v), "");
    EXPECT_NE(app::check(s[3], v).find("found 3.2"), std::string::npos);
    EXPECT_EQ(app::check(s[4], v), "");
    EXPECT_EQ(app::check(s[5], v), "");
    v.focus_bp = 9000000;
    EXPECT_NE(app::check(s[0], v), "");
    v.focus_chromosome = "chr7";
    EXPECT_NE(app::check(s[1], v).find("found chr7"), std::string::npos);
    v.scale_history = {0, 0.5, 0.4, 2};
    EXPECT_NE(app::check(s[4], v).find("frame 2"), std::string::npos);
    v.error.clear();
    EXPECT_NE(app::check(s[5], v), "");
    const auto m = app::parse_script("mark-memory\nexpect memory-within 5%\nframe-times out.json\n", "m");
    EXPECT_EQ(m[2].op, app::ScriptStep::Op::FrameTimes);
    EXPECT_EQ(m[2].text, "out.json");
    EXPECT_EQ(m[0].op, app::ScriptStep::Op::MarkMemory);
    v.rss_marked_mb = 100;
    v.rss_mb = 104;
    EXPECT_EQ(app::check(m[1], v), "");
    v.rss_mb = 106;
    EXPECT_NE(app::check(m[1], v).find("+6.0%"), std::string::npos) << app::check(m[1], v);
    v.rss_marked_mb = 0;
    EXPECT_NE(app::check(m[1], v).find("mark-memory"), std::string::npos);
}

TEST(Script, ToolsAndTheirExpectations) {
    const auto s = app::parse_script("tool measure\nradius 250\nexpect measured\nexpect measured < 500\nexpect neighbours > 0\n", "t");
    ASSERT_EQ(s.size(), 5u);
    EXPECT_EQ(s[0].op, app::ScriptStep::Op::Tool);
    EXPECT_EQ(s[0].text, "measure");
    EXPECT_EQ(s[1].op, app::ScriptStep::Op::Radius);
    EXPECT_DOUBLE_EQ(s[1].x, 250);
    app::ViewState v;  // nothing measured, no neighbours asked for
    EXPECT_NE(app::check(s[2], v).find("there is none"), std::string::npos);
    EXPECT_NE(app::check(s[4], v).find("none asked for"), std::string::npos);
    v.measured_nm = 612;
    v.neighbours = 0;
    EXPECT_EQ(app::check(s[2], v), "");
    EXPECT_NE(app::check(s[3], v).find("found 612.0 nm"), std::string::npos);
    EXPECT_NE(app::check(s[4], v).find("found 0"), std::string::npos);
    v.measured_nm = 300;
    v.neighbours = 12;
    EXPECT_EQ(app::check(s[3], v), "");
    EXPECT_EQ(app::check(s[4], v), "");
    const auto t = app::parse_script("track /tmp/a b.bedgraph\ncolour-map magma\ntrack-range 5 95\nexpect track CpG density\nexpect colour-map magma\n", "t");
    EXPECT_EQ(t[0].op, app::ScriptStep::Op::Track);
    EXPECT_EQ(t[0].text, "/tmp/a b.bedgraph");
    EXPECT_EQ(t[1].op, app::ScriptStep::Op::ColourMap);
    EXPECT_EQ(t[1].text, "magma");
    EXPECT_DOUBLE_EQ(t[2].x, 5);
    EXPECT_DOUBLE_EQ(t[2].x1, 95);
    EXPECT_NE(app::check(t[3], v).find("found none"), std::string::npos);
    v.track = "CpG density";
    v.colour_map = "viridis";
    EXPECT_EQ(app::check(t[3], v), "");
    v.track = "CpG";
    EXPECT_NE(app::check(t[3], v).find("found 'CpG'"), std::string::npos);
    EXPECT_NE(app::check(t[4], v).find("found viridis"), std::string::npos);
    v.colour_map = "magma";
    EXPECT_EQ(app::check(t[4], v), "");
    const auto mp = app::parse_script("map\nmap-hover 3 7\nexpect map-row\nexpect highlights > 1\nshow-panels\n", "m");
    EXPECT_EQ(mp[4].op, app::ScriptStep::Op::ShowPanels);
    EXPECT_EQ(mp[0].op, app::ScriptStep::Op::Map);
    EXPECT_EQ(mp[1].op, app::ScriptStep::Op::MapHover);
    EXPECT_DOUBLE_EQ(mp[1].y, 7);
    EXPECT_NE(app::check(mp[2], v), "");
    v.map_row = 0;
    EXPECT_EQ(app::check(mp[2], v), "");
    v.highlights = 1;
    EXPECT_NE(app::check(mp[3], v).find("found 1"), std::string::npos);
    v.highlights = 2;
    EXPECT_EQ(app::check(mp[3], v), "");
    for (const char* bad : {"map-hover 1", "map-hover -1 2", "expect highlights", "tool lasso", "radius 0", "radius", "expect measured = 3", "expect neighbours 3", "track-range 50 10", "colour-map",
                            "expect track"}) {
        try {
            app::parse_script(std::string("wait 1\n") + bad + "\n", "t.txt");
            ADD_FAILURE() << bad;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("t.txt line 2"), std::string::npos) << e.what();
        }
    }
}

TEST(CameraPath, KeyframesRoundTripAndTheTourPassesThroughThem) {
    const Genome& g = mini();
    std::vector<app::PathKey> keys(3);
    keys[0] = {0, 0, 0, 0, {"chr7", 0, -1}, -1};
    keys[1] = {3, 0, 30, 10, {"chr7", 0, -1}, 2};
    keys[2] = {5, 0.5, 30, 10, {"chr9", 1, 200000}, 6};
    const auto back = app::parse_path(app::path_to_json(keys), "p.json");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_DOUBLE_EQ(back[1].azimuth_deg, 30);
    EXPECT_EQ(back[2].focus.chromosome, "chr9");
    EXPECT_EQ(back[2].focus.copy_index, 1);
    EXPECT_EQ(back[2].focus.bp, 200000);
    EXPECT_DOUBLE_EQ(back[2].seconds, 6);
    const scale::ScaleParams p;
    const app::CameraPath path(g, back, p);
    auto same_camera = [](const plan::Camera& a, const plan::Camera& b) { return dist(a.eye, b.eye) < 1e-6 * (1 + b.distance_nm); };
    scale::ScaleParams q0 = p;
    EXPECT_TRUE(same_camera(path.plan_at(0).camera, plan::build_plan(g, 0, 0, focus_on(g, "chr7"), q0).camera));
    scale::ScaleParams q2 = p;
    q2.azimuth_deg = 30;
    q2.elevation_deg = 10;
    EXPECT_TRUE(same_camera(path.plan_at(1).camera, plan::build_plan(g, 5, 0.5, focus_on(g, "chr9#1:200000"), q2).camera));
    // Seconds weigh the segments: the first takes 2 of 8, so u = 0.25 is key 1.
    EXPECT_NEAR(path.plan_at(0.25).camera_scale, 3, 1e-9);
    EXPECT_NEAR(path.plan_at(0.125).camera_scale, 1.5, 1e-9);
    double prev = -1;
    plan::Vec3d eye = path.plan_at(0.25).camera.eye;
    double largest = 0;
    for (int i = 0; i <= 100; ++i) {
        const auto pl = path.plan_at(i / 100.0);
        EXPECT_GE(pl.camera_scale, prev - 1e-12);
        prev = pl.camera_scale;
        if (i > 25) {
            largest = std::max(largest, dist(pl.camera.eye, eye) / pl.camera.distance_nm);
            eye = pl.camera.eye;
        }
    }
    EXPECT_LT(largest, 1.0);  // the flight to the new focus has no jump (a step under one view distance)
    for (const char* bad : {"[]", R"({"keyframes": []})", R"({"keyframes": [{"scale": 9}]})", R"({"keyframes": [{"focus": 7}]})",
                            R"({"keyframes": [{"scale": "x"}]})", R"({"keyframes": [{"seconds": -1}]})"})
        EXPECT_THROW(app::parse_path(bad, "p.json"), std::invalid_argument) << bad;
    EXPECT_THROW(app::CameraPath(g, app::parse_path(R"({"keyframes": [{"focus": "chrZ"}]})", "p"), p), std::invalid_argument);
}

TEST(AppGenes, NearestAgreesWithAFullScan) {
    // nearest() scans only the genes that can be among the nearest; a full
    // scan of the chromosome, sorted by (distance, rank), must give the same.
    const auto& t = app::GeneTable::builtin();
    uint64_t state = 12345;
    auto next = [&state](uint64_t n) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return (state >> 33) % n;
    };
    for (const char* chrom : {"chr1", "chr7", "chr17", "chrY", "chrM", "chrNone"}) {
        for (int q = 0; q < 300; ++q) {
            const auto begin = static_cast<uint32_t>(next(260'000'000));
            const auto end = begin + static_cast<uint32_t>(q % 3 == 0 ? 1 : next(q % 3 == 1 ? 50'000 : 5'000'000));
            const size_t limit = 1 + next(10);
            std::vector<app::NearGene> want;
            for (const auto& g : t.genes())
                if (g.chrom == chrom)
                    want.push_back({&g, end <= g.start ? g.start - end + 1 : begin >= g.end ? begin - g.end + 1 : 0});
            std::sort(want.begin(), want.end(), [](const app::NearGene& a, const app::NearGene& b) {
                return a.distance_bp != b.distance_bp ? a.distance_bp < b.distance_bp : a.gene->rank < b.gene->rank;
            });
            if (want.size() > limit) want.resize(limit);
            const auto got = t.nearest(chrom, begin, end, limit);
            ASSERT_EQ(got.size(), want.size()) << chrom << ":" << begin << "-" << end;
            for (size_t i = 0; i < got.size(); ++i) {
                EXPECT_EQ(got[i].gene, want[i].gene) << chrom << ":" << begin << "-" << end << " #" << i;
                EXPECT_EQ(got[i].distance_bp, want[i].distance_bp);
            }
        }
    }
}

TEST(MotionQuality, MotionFramesAreSmallerAndLighterAndFollowTheBudget) {
    // Both viewers' policy: a full frame is the view's size and parameters;
    // a motion frame divides the size, draws far atoms as nucleotides and
    // far nucleotides coarse, and steps coarser over the budget, finer well
    // under it, within the divisors, and at the finest to full quality.
    app::MotionQuality m(100);
    EXPECT_EQ(m.step(), app::kMotionStartStep);
    const frame::Viewport full = m.size(1280, 720, true);
    EXPECT_EQ(full.width, 1280);
    EXPECT_EQ(full.height, 720);
    const frame::Viewport moving = m.size(1280, 720, false);
    EXPECT_EQ(moving.width, 640);  // divisor 2 at the start
    EXPECT_EQ(moving.height, 360);
    scale::ScaleParams p;
    p.atom_lod_px = 0.5;
    EXPECT_EQ(m.params(p, true).atom_lod_px, 0.5);
    EXPECT_EQ(m.params(p, true).nucleotide_lod_px, 0);
    EXPECT_EQ(m.params(p, false).atom_lod_px, app::kMotionAtomLodPx);
    EXPECT_EQ(m.params(p, false).nucleotide_lod_px, app::kMotionNucleotideLodPx);
    p.atom_lod_px = 8;  // a user's coarser choice stays
    EXPECT_EQ(m.params(p, false).atom_lod_px, 8);
    m.adapt(100);  // within the band: unchanged
    EXPECT_EQ(m.step(), app::kMotionStartStep);
    // Over the budget: the divisors first, one step a frame, the smallest
    // size with the motion LODs as they are ...
    const int last_divisor = static_cast<int>(std::size(app::kMotionDivisors)) - 1;
    p.atom_lod_px = 0.5;
    while (m.step() < last_divisor) {
        const int before = m.step();
        m.adapt(500);
        EXPECT_EQ(m.step(), before + 1);
    }
    EXPECT_EQ(m.size(1280, 720, false).width, 213);
    EXPECT_EQ(m.size(40, 30, false).height, 16);  // never under 16 px
    EXPECT_EQ(m.params(p, false).atom_lod_px, app::kMotionAtomLodPx);
    // ... then at that size, ever more atoms and nucleotides stand in, up
    // to the last scale, where it stays.
    for (int i = 0; i < 20; ++i) m.adapt(500);
    EXPECT_EQ(m.step(), app::MotionQuality::kLastStep);
    EXPECT_EQ(m.size(1280, 720, false).width, 213);
    const double most = app::kMotionLodScales[std::size(app::kMotionLodScales) - 1];
    EXPECT_GT(most, 1);
    EXPECT_EQ(m.params(p, false).atom_lod_px, app::kMotionAtomLodPx * most);
    EXPECT_EQ(m.params(p, false).nucleotide_lod_px, app::kMotionNucleotideLodPx * most);
    // Even the coarsest motion frame's parameters lie in their declared ranges (the CLI's and the panel's).
    const scale::ScaleParams coarsest = m.params(p, false);
    for (const auto& spec : scale::param_specs()) {
        EXPECT_GE(coarsest.*spec.field, spec.min) << spec.name;
        EXPECT_LE(coarsest.*spec.field, spec.max) << spec.name;
    }
    EXPECT_EQ(m.params(p, true).atom_lod_px, 0.5);  // full frames never
    // Well under it: back the same way, the LODs first.
    m.adapt(10);
    EXPECT_EQ(m.params(p, false).atom_lod_px, app::kMotionAtomLodPx * app::kMotionLodScales[std::size(app::kMotionLodScales) - 2]);
    while (m.step() > 0) m.adapt(10);
    EXPECT_FALSE(m.full_quality());
    EXPECT_EQ(m.params(p, false).atom_lod_px, app::kMotionAtomLodPx);
    EXPECT_EQ(m.size(1280, 720, false).width, 1280);
    // Still well under it at the view's size (a GPU): the motion frames are
    // full frames, every sphere and SSAO ...
    EXPECT_FALSE(m.draws_full(false));
    EXPECT_TRUE(m.draws_full(true));
    m.adapt(10);
    EXPECT_TRUE(m.full_quality());
    EXPECT_EQ(m.step(), app::kFullQualityStep);
    EXPECT_TRUE(m.draws_full(false)) << "a full-quality motion frame is the full frame: none is drawn again at rest";
    EXPECT_EQ(m.params(p, false).atom_lod_px, 0.5);
    EXPECT_EQ(m.params(p, false).nucleotide_lod_px, 0);
    EXPECT_EQ(m.size(1280, 720, false).width, 1280);
    m.adapt(100);  // within the band: stays
    EXPECT_TRUE(m.full_quality());
    // ... until one goes over the budget; then full quality is tried again
    // only after a run of frames under it, not the next frame (no blinking SSAO).
    m.adapt(500);
    EXPECT_FALSE(m.full_quality());
    EXPECT_EQ(m.step(), 0);
    for (int i = 0; i < app::kFullQualityRetryFrames; ++i) {
        m.adapt(10);
        EXPECT_FALSE(m.full_quality()) << "frame " << i;
    }
    m.adapt(10);
    EXPECT_TRUE(m.full_quality());
    frame::Frame f;
    f.layers.resize(2);
    for (auto& l : f.layers) l.ao.enabled = true;
    app::MotionQuality::drop_ssao(f);
    for (const auto& l : f.layers) EXPECT_FALSE(l.ao.enabled);
}

TEST(MotionQuality, AFullFrameWaitsAfterAWheelOrAMoveButNotAfterADragIsLetGo) {
    // More may follow a wheel notch, a key or a move: the full frame waits
    // kSettleSeconds. A drag let go ends the motion: no wait.
    EXPECT_TRUE(app::settling(0, false));
    EXPECT_TRUE(app::settling(app::kSettleSeconds * 0.9, false));
    EXPECT_FALSE(app::settling(app::kSettleSeconds * 1.1, false));
    EXPECT_FALSE(app::settling(0, true));
    EXPECT_FALSE(app::settling(app::kSettleSeconds * 0.5, true));
}
