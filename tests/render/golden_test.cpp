// GL tests (ctest label "gl"): headless renders of the built-in genome at
// every level of this renderer and in each phase of the transitions,
// compared with tests/golden/*.png by a maximum and a mean threshold, each
// with its reason. A failing test writes the actual image and the difference
// to $ST_GOLDEN_OUT (default: the build folder's golden-out/); approve with
// scripts/approve-goldens.sh after looking at them.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

#include "core/frame/build_frame.hpp"
#include "core/frame/pick.hpp"
#include "core/io/error.hpp"
#include "core/io/png.hpp"
#include "core/molecule/template.hpp"
#include "core/plan/plan.hpp"
#include "core/synth/generator.hpp"
#include "render/context.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_cache.hpp"
#include "render/renderer.hpp"

using namespace st;

namespace {

constexpr int kW = 320, kH = 180;

const Genome& human() {
    static const Genome g = synth::generate(synth::GeneratorOptions{});
    return g;
}

// One context, renderer and frame cache for every test (LP_NUM_THREADS comes from ctest).
struct Gl {
    render::HeadlessContext context;
    render::Renderer renderer{context, {kW, kH}};
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr};
    frame::Frame last;
};
Gl& gl() {
    static Gl g;
    // Current again after a test that made and dropped its own context
    // (sweep_test.cpp, GlEs): the tests share one process under --gtest_filter.
    g.context.make_current();
    return g;
}
render::Renderer& renderer() { return gl().renderer; }

render::FrameStats draw(const plan::RenderPlan& plan, const scale::ScaleParams& p) {
    gl().last = frame::build_frame(human(), plan, p, gl().assets, {renderer().width(), renderer().height()}, gl().cache);
    return renderer().draw(gl().last);
}
frame::PickResult pick(int x, int y) { return frame::resolve_pick(human(), gl().last, renderer().pixel_ids(x, y)); }

render::Image render_at(double s, double offset = 0, const scale::ScaleParams& p = {}, const char* focus_text = "chr7") {
    const auto focus = plan::resolve_focus(human(), plan::parse_focus(focus_text), p);
    draw(plan::build_plan(human(), s, offset, focus, p), p);
    return renderer().read_image();
}

std::string out_dir() {
    const char* e = std::getenv("ST_GOLDEN_OUT");
    const std::string d = e && *e ? e : ST_GOLDEN_OUT_DEFAULT;
    std::filesystem::create_directories(d);
    return d;
}

struct Golden {
    const char* name;
    double scale;
    int max_diff;      // largest channel difference allowed (0-255)
    double mean_diff;  // mean channel difference allowed
    const char* reason;
};

const Golden kGoldens[] = {
    {"nucleus", 0.0, 48, 0.6, "SSAO sample rotation is hashed per pixel; edges may round differently"},
    {"nucleus_flatten", 0.17, 48, 0.6, "as above, mid-flattening"},
    {"nucleus_to_chromosome", 0.5, 64, 1.0, "loci blending in over the flat nucleus; mask edges are one pixel either way"},
    {"nucleus_fade_out", 0.82, 64, 1.0, "as above, the nucleus fading"},
    {"chromosome", 1.0, 64, 1.0, "many small spheres: SSAO noise and edge pixels"},
    {"chromosome_to_detail", 1.5, 72, 1.2, "fibers inside their loci; mask edges"},
    {"chromosome_detail", 2.0, 72, 1.2, "fiber spheres a few pixels wide: edge rounding"},
    {"detail_to_fibers", 2.5, 80, 1.5, "nucleosomes a pixel wide inside flat fibers"},
    {"fibers", 3.0, 80, 1.5, "nucleosomes of the focus chromosome, a pixel or two wide"},
    {"fibers_to_nucleosomes", 3.5, 96, 2.0, "sub-pixel nucleotides over flat nucleosomes"},
    {"nucleosomes", 4.0, 96, 2.0, "nucleotides and linker DNA a pixel wide"},
    {"nucleosomes_to_nucleotides", 4.55, 96, 2.0, "colour change; pixel-wide nucleotides"},
    {"nucleotides", 5.0, 96, 2.0, "nucleotides in base colours, a few pixels wide"},
    {"nucleotides_to_detail", 5.5, 96, 2.0, "atoms inside flat nucleotides: mask edges"},
    {"nucleotides_detail", 6.0, 96, 2.0, "atoms a few pixels wide"},
    {"detail_to_atoms", 6.55, 96, 2.0, "colour change to element colours"},
    {"atoms", 7.0, 96, 2.0, "atoms with SSAO"},
};

[[maybe_unused]] void PrintTo(const Golden& g, std::ostream* os) { *os << g.name; }

}  // namespace

namespace {

// Compares an image with tests/golden/NAME.png within the thresholds; on
// failure writes the actual image and the difference to the output folder.
void expect_golden(const render::Image& img, const std::string& name, int max_diff, double mean_diff, const char* reason) {
    const std::string actual = out_dir() + "/" + name + ".png";
    io::write_png(actual, img.width, img.height, img.rgba);
    const std::string golden = std::string(ST_GOLDEN_DIR) + "/" + name + ".png";
    if (!std::filesystem::exists(golden)) {
        ADD_FAILURE() << "no golden " << golden << "; look at " << actual << " and run scripts/approve-goldens.sh";
        return;
    }
    int w = 0, h = 0;
    std::vector<uint8_t> ref;
    io::read_png(golden, w, h, ref);
    ASSERT_EQ(w, img.width);
    ASSERT_EQ(h, img.height);
    int worst = 0;
    double sum = 0;
    std::vector<uint8_t> diff(ref.size(), 255);
    for (size_t i = 0; i < ref.size(); ++i) {
        if (i % 4 == 3) continue;
        const int d = std::abs(int(ref[i]) - int(img.rgba[i]));
        worst = std::max(worst, d);
        sum += d;
        diff[i] = static_cast<uint8_t>(255 - std::min(255, d * 4));
    }
    const double mean = sum / (ref.size() / 4 * 3);
    ::testing::Test::RecordProperty("max_diff", worst);
    ::testing::Test::RecordProperty("mean_diff", std::to_string(mean));
    if (worst > max_diff || mean > mean_diff) {
        io::write_png(out_dir() + "/" + name + ".diff.png", w, h, diff);
        ADD_FAILURE() << name << ": max " << worst << " (allowed " << max_diff << "), mean " << mean << " (allowed " << mean_diff
                      << ") - " << reason << ". Actual: " << actual;
    } else if (!std::getenv("ST_GOLDEN_KEEP")) {
        std::filesystem::remove(actual);  // keep the output folder for failures (ST_GOLDEN_KEEP=1: keep all)
    }
}

}  // namespace

class GlGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(GlGolden, MatchesWithinThresholds) {
    const Golden& gd = GetParam();
    expect_golden(render_at(gd.scale), gd.name, gd.max_diff, gd.mean_diff, gd.reason);
}

INSTANTIATE_TEST_SUITE_P(Levels, GlGolden, ::testing::ValuesIn(kGoldens),
                         [](const ::testing::TestParamInfo<Golden>& p) { return std::string(p.param.name); });

// One golden per feature, each with the parameters that isolate it.
struct Feature {
    const char* name;
    double scale;
    void (*params)(scale::ScaleParams&);
    int max_diff;
    double mean_diff;
    const char* reason;
};

const Feature kFeatures[] = {
    {"feature_mask_by_parent", 1.5,
     [](scale::ScaleParams& p) {
         p.flatten_end = 0.1, p.fade_in_begin = 0.0, p.fade_in_end = 0.2, p.fade_out_begin = 0.99, p.fade_out_end = 1.0;
     },
     72, 1.2, "opaque fibers only over their own flat locus; mask edges are one pixel either way"},
    {"feature_outline", 0.0, [](scale::ScaleParams& p) { p.ssao_strength = 0; }, 32, 0.3,
     "the nucleus without SSAO: the outline and diffuse light only, edge pixels may round"},
    {"feature_strand_end_fade", 4.0, [](scale::ScaleParams& p) { p.strand_fibers = 1, p.strand_fade = 0.45; }, 96, 2.0,
     "a one-fiber strand whose ends fade over 45% of it; pixel-wide nucleotides"},
    {"feature_histones_off", 7.0, [](scale::ScaleParams& p) { p.histones = 0; }, 96, 2.0,
     "atoms of the DNA alone; atoms a few pixels wide with SSAO"},
    {"feature_highlight_mid_transition", 1.5, [](scale::ScaleParams& p) { p.highlight = 0.6; }, 72, 1.2,
     "halfway through an embedding the next focus (chr7) is still lighter than the other chromosomes, fading as the "
     "next level appears (a strong highlight, to see it); mask edges are one pixel either way"},
    {"feature_mask_at_95_percent", 1.95, [](scale::ScaleParams&) {}, 72, 1.2,
     "at 95% of an embedding the mask has faded with the coarse level: fibers outside their loci show; edge pixels"},
};

// At the atoms level near the end of the strand: the end fades by a screen
// door (what lies behind shows through it), focus at chr7's first fiber.
TEST(GlFeatureFocus, StrandEndAtTheAtomsLevel) {
    expect_golden(render_at(7.0, 0, {}, "chr7:1"), "feature_strand_end_atoms", 96, 2.0,
                  "the faded end's screen door over the atoms behind it; atoms a few pixels wide with SSAO");
}

[[maybe_unused]] void PrintTo(const Feature& f, std::ostream* os) { *os << f.name; }

class GlFeature : public ::testing::TestWithParam<Feature> {};

TEST_P(GlFeature, MatchesWithinThresholds) {
    const Feature& f = GetParam();
    scale::ScaleParams p;
    f.params(p);
    expect_golden(render_at(f.scale, 0, p), f.name, f.max_diff, f.mean_diff, f.reason);
}

INSTANTIATE_TEST_SUITE_P(Features, GlFeature, ::testing::ValuesIn(kFeatures),
                         [](const ::testing::TestParamInfo<Feature>& p) { return std::string(p.param.name); });

TEST(GlRender, NucleusIsOneShapeOnWhite) {
    const render::Image img = render_at(0.0);
    auto px = [&](int x, int y) { return &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4]; };
    // Corners are background; the centre is nucleus (one colour, shaded).
    EXPECT_EQ(px(0, 0)[0], 255);
    EXPECT_EQ(px(kW - 1, kH - 1)[2], 255);
    const uint8_t* c = px(kW / 2, kH / 2);
    EXPECT_LT(c[0], 250);
    EXPECT_GT(c[2], c[1]);  // the lilac nucleus colour
    const auto hit = pick(kW / 2, kH / 2);
    ASSERT_TRUE(hit.hit());
    EXPECT_EQ(hit.level, LevelId::Chromosome);
    EXPECT_LT(hit.element, human().chromosomes.size());
    EXPECT_FALSE(pick(0, 0).hit());
}

TEST(GlRender, EmbeddingKeepsDetailInsideItsParents) {
    // Mid-embedding, same camera (the scale offset changes only the
    // representation): loci appear only over the nucleus, never on the background.
    const render::Image flat = render_at(0.0, 0.5);
    const render::Image full = render_at(0.0, 0.0);
    size_t outside = 0;
    for (size_t i = 0; i < flat.rgba.size(); i += 4) {
        const bool bg_before = full.rgba[i] == 255 && full.rgba[i + 1] == 255 && full.rgba[i + 2] == 255;
        const bool bg_now = flat.rgba[i] == 255 && flat.rgba[i + 1] == 255 && flat.rgba[i + 2] == 255;
        if (bg_before && !bg_now) ++outside;
    }
    EXPECT_LT(outside, flat.rgba.size() / 4 / 200);  // at most the outline's antialiasing
}

TEST(GlRender, CostFollowsTheScreenNotTheGenome) {
    // At the fibers level only the focus chromosome's nucleosomes in the
    // view are drawn (seen from outside the territory, most of it is).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto stats = draw(plan::build_plan(human(), 3.0, 0, focus, p), p);
    const uint64_t chr7 = descendants(human(), LevelId::Chromosome, focus.chromosome, LevelId::Nucleosome).size();
    EXPECT_GT(stats.spheres, 0u);
    EXPECT_LT(stats.spheres, chr7 * 3 / 4);
    EXPECT_LT(stats.spheres, human().levels[3].size() / 50);
}

TEST(GlRender, ProfilingCountsTheSpherePassesWork) {
    // The fragments shaded and the primitives left after clipping, counted
    // only while profiling, and only where the GL has pipeline statistics
    // (desktop GL with GL_ARB_pipeline_statistics_query; llvmpipe has them).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto plan = plan::build_plan(human(), 7.0, 0, focus, p);
    EXPECT_EQ(draw(plan, p).fragments, -1);
    renderer().set_profiling(true);
    const auto stats = draw(plan, p);
    renderer().set_profiling(false);
    const render::Image img = renderer().read_image();
    if (!epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query")) {
        EXPECT_EQ(stats.fragments, -1) << renderer().gl_description();
        return;
    }
    long long covered = 0;
    for (size_t i = 3; i < img.rgba.size(); i += 4) covered += img.rgba[i - 3] < 250 || img.rgba[i - 2] < 250 || img.rgba[i - 1] < 250;
    // Every pixel the atoms cover was shaded at least once; the vertex stage
    // leaves out some spheres (occlusion, off screen), never adds any.
    EXPECT_GE(stats.fragments, covered);
    EXPECT_GT(covered, kW * kH / 2);
    EXPECT_GT(stats.primitives, 0);
    EXPECT_LE(static_cast<uint64_t>(stats.primitives), 2 * stats.spheres);
}

TEST(GlRender, AtomsLevelDrawsOnlyTheNucleosomesInView) {
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto& t = molecule::builtin_template();
    const auto stats = draw(plan::build_plan(human(), 7.0, 0, focus, p), p);
    const uint64_t per = t.dna_atoms.size() + t.protein_atoms.size();
    uint64_t nucleosomes = 0;
    for (const auto& l : gl().last.layers)
        for (const auto& d : l.templates)
            if (d.atoms) nucleosomes += d.visible.size();
    EXPECT_GT(stats.spheres, 0u);
    // At most every atom of each (the far ones from their view sets: fewer).
    EXPECT_LE(stats.spheres, nucleosomes * per);
    // No section: more than the 15 that the old slab left, fewer than the
    // strand's 500 (those outside the view are culled).
    EXPECT_GT(nucleosomes, 15u);
    EXPECT_LT(nucleosomes, 400u);
    EXPECT_EQ(stats.layers, 1);
}

TEST(GlRender, TheCentrePixelBelongsToTheFocus) {
    // Levels 2-3: the focus chromosome; from the nucleosomes level on, the
    // focus nucleosome (at the atom levels one of its nucleotides' atoms or
    // its histones).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    ASSERT_TRUE(focus.nucleosome.has_value());
    for (int s = 2; s < 8; ++s) {
        SCOPED_TRACE(s);
        render_at(s);
        const frame::PickResult r = pick(kW / 2, kH / 2);
        ASSERT_TRUE(r.hit());
        EXPECT_EQ(r.chromosome, focus.chromosome);
        if (s >= 4) {
            EXPECT_EQ(r.level, LevelId::Nucleosome);
            EXPECT_EQ(r.element, *focus.nucleosome) << "what " << static_cast<int>(r.what);
        }
        if (s >= 6) {
            EXPECT_EQ(r.what, frame::PickResult::What::Atom);
            EXPECT_FALSE(r.histone) << "the frontmost nucleotide, not the histone core";
        }
    }
}

TEST(GlErrors, AreReportedByThePassThatCausedThem) {
    renderer();  // a current context
    glEnable(0x7FFF);  // not a capability
    EXPECT_THROW(render::check_gl("test"), render::GlError);
    EXPECT_NO_THROW(render::check_gl("after"));  // the error was consumed
    EXPECT_THROW(render::Renderer(gl().context, {0, 10}), std::invalid_argument);
    EXPECT_THROW(render::shader_source("missing.frag"), render::GlError);
}

namespace {

// Where a world point (nm) lands on screen, in pixels from the top left, and
// how many pixels a length at that depth covers.
struct Projected {
    double x, y, px_per_nm;
};
Projected project(const frame::View& v, double wx, double wy, double wz) {
    const double p[3] = {wx - v.origin[0], wy - v.origin[1], wz - v.origin[2]};
    double c[3];
    for (int i = 0; i < 3; ++i) c[i] = v.view[0 * 4 + i] * p[0] + v.view[1 * 4 + i] * p[1] + v.view[2 * 4 + i] * p[2];
    const double z = -c[2];
    const double sx = c[0] / (z * v.tan_half_x), sy = c[1] / (z * v.tan_half_y);
    return {(sx * 0.5 + 0.5) * v.width, (0.5 - sy * 0.5) * v.height, v.height / (2 * z * v.tan_half_y)};
}

}  // namespace

TEST(GlPick, IdsReadBackResolveToWhatCoversThePixelAtAllEightLevels) {
    const auto& t = molecule::builtin_template();
    const Genome& g = human();
    for (int s = 0; s < 8; ++s) {
        SCOPED_TRACE(s);
        render_at(s);
        const frame::Frame& f = gl().last;
        // The first pixel along the middle row that holds something.
        frame::PickResult r;
        int x = kW / 2;
        for (int dx = 0; dx < kW / 2 && !r.hit(); ++dx)
            for (int sign : {1, -1})
                if (!r.hit()) r = pick(x = kW / 2 + sign * dx, kH / 2);
        ASSERT_TRUE(r.hit());
        // What was picked covers that pixel: its sphere projected there.
        double wx = 0, wy = 0, wz = 0, radius = 0;
        if (r.what == frame::PickResult::What::Element) {
            EXPECT_EQ(r.level, s < 4 ? static_cast<LevelId>(s) : LevelId::Nucleosome);
            const Level& lv = g.level(r.level);
            wx = lv.pos[r.element].x, wy = lv.pos[r.element].y, wz = lv.pos[r.element].z;
            radius = lv.radius_of(r.element);
        } else {
            ASSERT_GE(s, 4);
            if (s < 6) EXPECT_TRUE(r.what == frame::PickResult::What::Nucleotide || r.what == frame::PickResult::What::HistoneCore);
            else EXPECT_EQ(r.what, frame::PickResult::What::Atom);
            const frame::TemplateDraw& d = f.layers[static_cast<size_t>(r.layer)].templates.at(0);
            const auto& rot = d.strand->rotations[r.element - d.strand->nucleosomes.begin];
            const frame::TemplateItem* core =
                r.what == frame::PickResult::What::HistoneCore
                    ? &d.tables->nucleotides[d.tables->nucleotide_count + static_cast<uint32_t>(r.histone_chain)] : nullptr;
            const Vec3 local = core ? Vec3{core->x, core->y, core->z}
                               : r.atom != frame::kNoId ? (r.histone ? t.protein_atoms[r.atom - t.dna_atoms.size()].pos : t.dna_atoms[r.atom].pos)
                                                        : t.nucleotides[r.nucleotide].pos;
            const Vec3 c = g.level(LevelId::Nucleosome).pos[r.element];
            wx = c.x + rot[0] * local.x + rot[1] * local.y + rot[2] * local.z;
            wy = c.y + rot[3] * local.x + rot[4] * local.y + rot[5] * local.z;
            wz = c.z + rot[6] * local.x + rot[7] * local.y + rot[8] * local.z;
            radius = core ? core->r
                     : r.atom != frame::kNoId ? (r.histone ? t.protein_atoms[r.atom - t.dna_atoms.size()].radius : t.dna_atoms[r.atom].radius)
                                              : t.nucleotides[r.nucleotide].radius;
        }
        const Projected p = project(f.view, wx, wy, wz);
        const double d = std::hypot(p.x - (x + 0.5), p.y - (kH / 2 + 0.5));
        EXPECT_LE(d, radius * p.px_per_nm * 1.1 + 1.5) << "picked " << r.element << " at " << p.x << "," << p.y;
    }
}

TEST(GlRender, ResizeMakesANewViewport) {
    render::Renderer r(gl().context, {64, 48});
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto plan = plan::build_plan(human(), 1.0, 0, focus, p);
    frame::FrameCache cache;
    const frame::Frame first = frame::build_frame(human(), plan, p, gl().assets, {64, 48}, cache);
    r.draw(first);
    const render::Image before = r.read_image();
    EXPECT_EQ(before.width, 64);
    r.resize({90, 160});
    EXPECT_EQ(r.width(), 90);
    // A frame made for another viewport is refused.
    EXPECT_THROW(r.draw(frame::build_frame(human(), plan, p, gl().assets, {64, 48}, cache)), std::invalid_argument);
    r.draw(frame::build_frame(human(), plan, p, gl().assets, {90, 160}, cache));
    const render::Image img = r.read_image();
    EXPECT_EQ(img.width, 90);
    EXPECT_EQ(img.height, 160);
    size_t coloured = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) coloured += img.rgba[i] != 255 || img.rgba[i + 1] != 255;
    EXPECT_GT(coloured, img.rgba.size() / 4 / 10);  // the loci fill the tall view
    // Back to the first size (its targets kept aside, Renderer::resize):
    // the same picture as the first draw, nothing of the frame drawn in
    // between (at another level, into those targets' layers too).
    r.resize({64, 48});
    r.draw(frame::build_frame(human(), plan::build_plan(human(), 5.5, 0, focus, p), p, gl().assets, {64, 48}, cache));
    r.resize({90, 160});
    r.resize({64, 48});
    EXPECT_THROW(r.recomposite(first), std::exception) << "no G-buffers of the last frame at this size";
    r.draw(first);
    EXPECT_TRUE(r.read_image().rgba == before.rgba);
}

TEST(GlRender, GpuCopiesOfUnusedScopesAreFreed) {
    render::Renderer r(gl().context, {64, 36});
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    frame::FrameCache cache;
    auto draw_at = [&](double s) { r.draw(frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {64, 36}, cache)); };
    draw_at(1.0);  // every locus
    const size_t loci = r.gpu_stats().bytes;
    EXPECT_GE(loci, human().levels[1].size() * sizeof(frame::SphereInstance));
    for (uint64_t i = 0; i <= render::kIdleFrames; ++i) draw_at(3.0);  // the nucleosomes of chr7 only
    const Range chr7 = descendants(human(), LevelId::Chromosome, focus.chromosome, LevelId::Nucleosome);
    EXPECT_EQ(r.gpu_stats().entries, 1u);
    EXPECT_EQ(r.gpu_stats().bytes, chr7.size() * sizeof(frame::SphereInstance));
}

TEST(GlEs, Gles30DrawsTheSameFrames) {
    // The same shader files with the #version 300 es prologue, on an ES 3.0
    // context: the nucleus and the atoms match the desktop goldens.
    gl();  // the desktop context first, so that it can be made current again below
    {
    render::HeadlessContext es(render::GlApi::Gles30);
    render::Renderer r(es, {kW, kH});
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr};
    EXPECT_NE(r.gl_description().find("OpenGL ES"), std::string::npos) << r.gl_description();
    for (const Golden& gd : kGoldens) {
        if (std::string(gd.name) != "nucleus" && std::string(gd.name) != "fibers" && std::string(gd.name) != "atoms") continue;
        const frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), gd.scale, 0, focus, p), p, assets, {kW, kH}, cache);
        r.draw(f);
        expect_golden(r.read_image(), gd.name, gd.max_diff, gd.mean_diff, gd.reason);
        const frame::PickResult hit = frame::resolve_pick(human(), f, r.pixel_ids(kW / 2, kH / 2));
        EXPECT_TRUE(hit.hit()) << gd.name;
    }
    }
    gl().context.make_current();  // for the tests after this one in the same process
}

namespace {

// What a frame drew: its pixels and the ids at every `step`-th pixel.
struct Drawn {
    render::Image image;
    std::vector<frame::PixelIds> ids;
    uint64_t spheres = 0;
};

Drawn draw_and_read(const frame::Frame& f, int step) {
    Drawn out;
    out.spheres = renderer().draw(f).spheres;
    out.image = renderer().read_image();
    for (int y = 0; y < kH; y += step)
        for (int x = 0; x < kW; x += step) out.ids.push_back(renderer().pixel_ids(x, y));
    return out;
}

// Two drawings are the same picture with the same picks.
void expect_same_drawing(const Drawn& got, const Drawn& expected, int step) {
    EXPECT_TRUE(got.image.rgba == expected.image.rgba) << "the pixels differ";
    ASSERT_EQ(got.ids.size(), expected.ids.size());
    size_t k = 0;
    for (int y = 0; y < kH; y += step)
        for (int x = 0; x < kW; x += step, ++k) {
            ASSERT_EQ(got.ids[k].size(), expected.ids[k].size());
            for (size_t li = 0; li < got.ids[k].size(); ++li)
                EXPECT_EQ(got.ids[k][li], expected.ids[k][li]) << "layer " << li << " at " << x << "," << y;
        }
}

// Pixels of got off by more than off_by in some channel from expected, and
// sampled picks that differ (a changed front's pixel also shifts the
// ambient occlusion around it, by less).
struct Differing {
    size_t pixels = 0, ids = 0;
};
Differing differing(const Drawn& got, const Drawn& expected, int off_by) {
    Differing d;
    for (size_t k = 0; k + 3 < got.image.rgba.size(); k += 4) {
        int off = 0;
        for (size_t c = 0; c < 4; ++c) off = std::max(off, std::abs(int{got.image.rgba[k + c]} - int{expected.image.rgba[k + c]}));
        d.pixels += off > off_by ? 1 : 0;
    }
    for (size_t k = 0; k < got.ids.size(); ++k) d.ids += got.ids[k] == expected.ids[k] ? 0 : 1;
    return d;
}

}  // namespace

TEST(GlRender, ScissorAndOcclusionCullingChangeNothingDrawnOrPicked) {
    // Each layer drawn only in its screen rectangle, and the spheres hidden
    // behind others left out, give the same pixels and the same picks as the
    // whole viewport and every sphere; a frame drawn after one that covered
    // more of the screen reports no stale ids outside its rectangles.
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    size_t culled = 0, bounded = 0, hidden = 0;
    for (double s : {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 7.0}) {
        SCOPED_TRACE(s);
        const frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {kW, kH}, gl().cache);
        // The same draws with every sphere back, on the whole viewport: the
        // kept sprites as they were (a sprite and a quad may round an edge
        // pixel apart), every other sphere as a quad (the large ones kept,
        // and every hidden one, which then must show nowhere).
        frame::Frame whole = f;
        for (auto& l : whole.layers) {
            if (l.screen && l.screen->area() < static_cast<long long>(kW) * kH) ++bounded;
            l.screen.reset();
            for (auto& d : l.spheres) {
                if (!d.occlusion_culled) continue;
                ++culled;
                std::vector<uint32_t> rest;
                for (const Range& r : d.runs)
                    for (uint32_t i = r.begin; i < r.end; ++i)
                        if (!std::binary_search(d.visible.begin(), d.visible.end(), i - d.block->range.begin))
                            rest.push_back(i - d.block->range.begin);
                hidden += rest.size() - d.visible_large.size();
                d.visible_large = std::move(rest);
            }
        }
        const Drawn expected = draw_and_read(whole, 6);
        expect_same_drawing(draw_and_read(f, 6), expected, 6);
    }
    EXPECT_GT(bounded, 0u) << "some layer covers less than the viewport";
    EXPECT_GT(culled, 0u) << "some draw of the journey is occlusion-culled at 320x180";
    EXPECT_GT(hidden, 0u) << "some sphere is left out as hidden (drawn back here as a quad)";
}

TEST(GlRender, OcclusionPhasesChangeNothingDrawnOrPicked) {
    // The atom levels' template draws tested in phases against the depth
    // pyramid of what was drawn before (frame::TemplateDraw::
    // occlusion_phases) give the pixels and picks of the same draws whole,
    // with fewer spheres submitted (whole nucleosomes left out).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    size_t phased = 0;
    uint64_t submitted_whole = 0, submitted_phased = 0;
    for (double s : {5.5, 6.0, 6.55, 7.0}) {
        SCOPED_TRACE(s);
        const frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {kW, kH}, gl().cache);
        frame::Frame whole = f;
        for (auto& l : whole.layers)
            for (auto& d : l.templates)
                if (!d.occlusion_phases.empty()) ++phased, d.occlusion_phases.clear();
        const Drawn expected = draw_and_read(whole, 3);
        const Drawn got = draw_and_read(f, 3);
        expect_same_drawing(got, expected, 3);
        submitted_whole += expected.spheres;
        submitted_phased += got.spheres;
    }
    EXPECT_GT(phased, 0u) << "some template draw of the journey is drawn in phases at 320x180";
    EXPECT_LT(submitted_phased, submitted_whole);
}

TEST(GlRender, ViewSetsLeaveTheTemplateLevelsPictureAsItWas) {
    // Far nucleosomes drawn from their view sets (frame::TemplateDraw::
    // view_sets, only the spheres their own front does not hide) give the
    // picture and picks of every item drawn, with fewer spheres submitted.
    // Not pixel for pixel: the sets sample the directions, and a sphere
    // that owns a sliver of a pixel between samples may be left out (at
    // most 0.1% of the pixels may be off by more than 32 of 255 and as many
    // ids may differ; 4-17 pixels and 9-38 ids of 57,600 when written).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    size_t with_sets = 0;
    uint64_t submitted_whole = 0, submitted_sets = 0;
    for (double s : {4.0, 5.5, 6.0, 6.55, 7.0}) {
        SCOPED_TRACE(s);
        frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {kW, kH}, gl().cache);
        // The view sets alone: no mask cull (its own test), which draws what the mask layer's ids say.
        for (auto& l : f.layers) l.mask_cull = false;
        frame::Frame whole = f;
        for (auto& l : whole.layers)
            for (auto& d : l.templates)
                if (d.view_sets) ++with_sets, d.view_sets.reset(), d.view_set.clear();
        const Drawn expected = draw_and_read(whole, 1);
        const Drawn got = draw_and_read(f, 1);
        constexpr int kOffBy = 32;
        const auto [pixels, ids] = differing(got, expected, kOffBy);
        constexpr size_t kMostDiffering = kW * kH / 1000;
        std::printf("view sets at %.2f: %zu pixels off by more than %d, %zu ids differ, of %d\n", s, pixels, kOffBy, ids, kW * kH);
        EXPECT_LE(pixels, kMostDiffering) << "pixels differ";
        EXPECT_LE(ids, kMostDiffering) << "picks differ";
        submitted_whole += expected.spheres;
        submitted_sets += got.spheres;
    }
    EXPECT_GT(with_sets, 0u) << "some template draw of the journey uses view sets at 320x180";
    EXPECT_LT(static_cast<double>(submitted_sets), 0.8 * static_cast<double>(submitted_whole));
}

TEST(GlRender, PerFrameListsLeaveTheNearestNucleosomesPictureAsItWas) {
    // The nearest nucleosomes drawn from their per-frame lists (frame::
    // TemplateDraw::seen_instance: the atoms the rays found at or near the
    // front) give the picture and picks of every atom drawn, with fewer
    // spheres submitted. At 1280x720, where their atoms span enough rays
    // (at 320x180 none is judged). Not pixel for pixel: an atom seen only
    // between the rays may be left out (at most 0.1% of the pixels off by
    // more than 32 of 255 and of the picks sampled; 124-598 pixels of
    // 921,600 on the built-in genome when written).
    constexpr int kBigW = 1280, kBigH = 720, kStep = 4;
    render::Renderer big(gl().context, {kBigW, kBigH});
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    size_t listed = 0;
    uint64_t submitted_at_7[2] = {0, 0};  // with lists, without
    auto draw = [&](const frame::Frame& f, Drawn& out) {
        out.spheres = big.draw(f).spheres;
        out.image = big.read_image();
        for (int y = 0; y < kBigH; y += kStep)
            for (int x = 0; x < kBigW; x += kStep) out.ids.push_back(big.pixel_ids(x, y));
    };
    for (double s : {6.0, 6.55, 7.0}) {
        SCOPED_TRACE(s);
        const frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {kBigW, kBigH}, gl().cache);
        frame::Frame whole = f;
        for (auto& l : whole.layers)
            for (auto& d : l.templates)
                if (!d.seen_instance.empty()) ++listed, d.seen_instance.clear(), d.seen_offsets.clear(), d.seen_items.clear();
        Drawn expected, got;
        draw(whole, expected);
        draw(f, got);
        constexpr int kOffBy = 32;
        const auto [pixels, ids] = differing(got, expected, kOffBy);
        std::printf("per-frame lists at %.2f: %zu pixels off by more than %d of %d, %zu of %zu picks differ; %llu spheres, %llu without\n", s,
                    pixels, kOffBy, kBigW * kBigH, ids, got.ids.size(), static_cast<unsigned long long>(got.spheres),
                    static_cast<unsigned long long>(expected.spheres));
        EXPECT_LE(pixels, static_cast<size_t>(kBigW * kBigH / 1000)) << "pixels differ";
        EXPECT_LE(ids, got.ids.size() / 1000) << "picks differ";
        if (s == 7.0) submitted_at_7[0] = got.spheres, submitted_at_7[1] = expected.spheres;
    }
    EXPECT_GT(listed, 0u) << "some template draw of the atom levels has per-frame lists at 1280x720";
    // Fewer spheres at the atom level. Not at every point: a pixel that a
    // left-out atom owned shows a farther one, and the occlusion phases'
    // max-depth pyramid then hides fewer whole nucleosomes behind it (6.55:
    // 1.13 M spheres against 0.95 M when written, yet 10-16% faster).
    EXPECT_LT(submitted_at_7[0], submitted_at_7[1]);
    gl().context.make_current();
}

TEST(GlRender, AtomsInsideAWholeMaskAreDrawnOnlyForTheNucleotidesShown) {
    // While the atoms fade in inside the nucleotides (the mask whole), the
    // renderer reads back which nucleotides the mask layer shows and draws
    // only their atoms (frame::Layer::mask_cull): far fewer spheres, the
    // same picture but where a left-out atom stood in front of a shown
    // nucleotide's own, whose pixel now shows (at most 1% of the pixels off
    // by more than 32 of 255, and of the sampled pixels' shown ids; 0.1-0.5%
    // at 1280x720 on the built-in genome when written).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    constexpr int kStep = 2;
    // Per sampled pixel and layer: the id that shows (a masked layer's only where its mask id matches).
    auto shown_ids = [](const frame::Frame& f, const Drawn& d) {
        std::vector<uint32_t> out;
        for (const frame::PixelIds& px : d.ids)
            for (size_t li = 0; li < px.size(); ++li) {
                const int m = f.layers[li].masked_by;
                const bool shows = m < 0 || (static_cast<size_t>(m) < px.size() && px[static_cast<size_t>(m)][0] == px[li][1]);
                out.push_back(shows ? px[li][0] : frame::kNoId);
            }
        return out;
    };
    for (double s : {5.4, 5.5, 5.6}) {
        SCOPED_TRACE(s);
        const frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {kW, kH}, gl().cache);
        ASSERT_EQ(f.layers.size(), 2u);
        ASSERT_TRUE(f.layers[1].mask_cull);
        frame::Frame whole = f;
        whole.layers[1].mask_cull = false;
        const Drawn expected = draw_and_read(whole, kStep), got = draw_and_read(f, kStep);
        constexpr int kOffBy = 32;
        const auto [pixels, ids] = differing(got, expected, kOffBy);
        const std::vector<uint32_t> a = shown_ids(f, got), b = shown_ids(whole, expected);
        ASSERT_EQ(a.size(), b.size());
        size_t shown_differ = 0;
        for (size_t k = 0; k < a.size(); ++k) shown_differ += a[k] != b[k] ? 1 : 0;
        std::printf("mask cull at %.2f: %zu pixels off by more than %d of %d, %zu of %zu shown ids differ; %llu spheres, %llu without\n", s,
                    pixels, kOffBy, kW * kH, shown_differ, a.size(), static_cast<unsigned long long>(got.spheres),
                    static_cast<unsigned long long>(expected.spheres));
        EXPECT_LE(pixels, static_cast<size_t>(kW * kH / 100)) << "pixels differ";
        EXPECT_LE(shown_differ, a.size() / 100) << "shown ids differ";
        EXPECT_LT(static_cast<double>(got.spheres), 0.5 * static_cast<double>(expected.spheres));
    }
}

TEST(GlRender, ANewHighlightShadedIntoTheLastFrameIsTheFrameDrawnWithIt) {
    // Renderer::recomposite with frame::set_highlight (the viewers' hover on
    // a still view) gives the pixels of the whole frame drawn with that
    // highlight, at a sphere level, a template level and a transition; it
    // refuses a frame after a resize (no G-buffers of it).
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    for (double s : {1.0, 4.0, 6.55}) {
        SCOPED_TRACE(s);
        plan::RenderPlan rp = plan::build_plan(human(), s, 0, focus, p);
        for (auto& pl : rp.layers) pl.highlight.clear(), pl.highlight_amount = 0;
        frame::Frame f = frame::build_frame(human(), rp, p, gl().assets, {kW, kH}, gl().cache);
        for (auto& pl : rp.layers) {
            if (pl.ranges.empty() || pl.ranges[0].size() < 2) continue;
            pl.highlight = {{pl.ranges[0].begin, pl.ranges[0].begin + pl.ranges[0].size() / 2}};
            pl.highlight_amount = 0.4f;
        }
        const frame::Frame lit = frame::build_frame(human(), rp, p, gl().assets, {kW, kH}, gl().cache);
        renderer().draw(lit);
        const render::Image expected = renderer().read_image();
        renderer().draw(f);
        const render::Image plain = renderer().read_image();
        EXPECT_FALSE(plain.rgba == expected.rgba) << "the highlight shows";
        frame::set_highlight(f, rp);
        renderer().recomposite(f);
        EXPECT_TRUE(renderer().read_image().rgba == expected.rgba) << "recomposited pixels differ from the frame drawn with the highlight";
    }
    render::Renderer other(gl().context, {kW / 2, kH / 2});
    const frame::Frame small = frame::build_frame(human(), plan::build_plan(human(), 1.0, 0, focus, p), p, gl().assets, {kW / 2, kH / 2}, gl().cache);
    other.draw(small);
    EXPECT_NO_THROW(other.recomposite(small));
    other.resize({kW, kH});
    EXPECT_THROW(other.recomposite(small), std::exception);
    gl().context.make_current();
}

TEST(GlRender, AWhollyFlattenedLayerDrawsWithoutDepthWritesAsTheMixedDepthDrewIt) {
    // A layer whose depth is wholly flattened (frame::Layer::depth_flatten
    // 1: each sphere a disc at its centre's depth, the flattened parent of
    // every transition) is drawn by the FLAT_DEPTH variants, which write no
    // depth per fragment. Just under 1 the exact variants mix the depths;
    // the two must draw the same picture and ids (nothing jumps where the
    // variant changes), and it must not be the picture of exact depths
    // (depth_flatten 0), or the flattening would do nothing.
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    constexpr int kStep = 2, kOffBy = 32;
    size_t changed_by_flattening = 0;
    for (double s : {0.5, 1.5, 2.5, 3.5, 5.5, 5.8}) {
        SCOPED_TRACE(s);
        const frame::Frame f = frame::build_frame(human(), plan::build_plan(human(), s, 0, focus, p), p, gl().assets, {kW, kH}, gl().cache);
        ASSERT_GE(f.layers.size(), 2u);
        ASSERT_FLOAT_EQ(f.layers[0].flatten, 1.f);
        ASSERT_FLOAT_EQ(f.layers[0].depth_flatten, 1.f);
        frame::Frame mixed = f, exact = f;
        mixed.layers[0].depth_flatten = 0.99999f;
        exact.layers[0].depth_flatten = 0.f;
        const Drawn flat = draw_and_read(f, kStep), near_flat = draw_and_read(mixed, kStep), sphere = draw_and_read(exact, kStep);
        const auto [pixels, ids] = differing(flat, near_flat, kOffBy);
        const auto [by_flattening, ids_by_flattening] = differing(flat, sphere, kOffBy);
        std::printf("flat depth at %.2f: %zu pixels, %zu sampled ids differ from the mixed depth at 0.99999; %zu pixels, %zu ids from exact depth\n", s,
                    pixels, ids, by_flattening, ids_by_flattening);
        EXPECT_LE(pixels, static_cast<size_t>(kW * kH / 1000)) << "pixels differ";
        EXPECT_LE(ids, flat.ids.size() / 1000) << "ids differ";
        changed_by_flattening += by_flattening;
    }
    EXPECT_GT(changed_by_flattening, 0u) << "flattened depth draws what exact depth draws";
}
