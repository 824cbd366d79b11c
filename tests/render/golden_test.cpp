// GL tests (ctest label "gl"): headless renders of the built-in genome at
// every level of this renderer and in each phase of the transitions,
// compared with tests/golden/*.png by a maximum and a mean threshold, each
// with its reason. A failing test writes the actual image and the difference
// to $ST_GOLDEN_OUT (default: the build folder's golden-out/); approve with
// scripts/approve-goldens.sh after looking at them.
#include <cmath>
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
    return g;
}
render::Renderer& renderer() { return gl().renderer; }

render::FrameStats draw(const plan::RenderPlan& plan, const scale::ScaleParams& p) {
    gl().last = frame::build_frame(human(), plan, p, gl().assets, {renderer().width(), renderer().height()}, gl().cache);
    return renderer().draw(gl().last);
}
frame::PickResult pick(int x, int y) { return frame::resolve_pick(human(), gl().last, renderer().pixel_ids(x, y)); }

render::Image render_at(double s, double offset = 0, const scale::ScaleParams& p = {}) {
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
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

class GlGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(GlGolden, MatchesWithinThresholds) {
    const Golden& gd = GetParam();
    const render::Image img = render_at(gd.scale);
    const std::string actual = out_dir() + "/" + gd.name + ".png";
    io::write_png(actual, img.width, img.height, img.rgba);
    const std::string golden = std::string(ST_GOLDEN_DIR) + "/" + gd.name + ".png";
    if (!std::filesystem::exists(golden))
        FAIL() << "no golden " << golden << "; look at " << actual << " and run scripts/approve-goldens.sh";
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
    RecordProperty("max_diff", worst);
    RecordProperty("mean_diff", std::to_string(mean));
    if (worst > gd.max_diff || mean > gd.mean_diff) {
        io::write_png(out_dir() + "/" + gd.name + ".diff.png", w, h, diff);
        ADD_FAILURE() << gd.name << ": max " << worst << " (allowed " << gd.max_diff << "), mean " << mean << " (allowed "
                      << gd.mean_diff << ") - " << gd.reason << ". Actual: " << actual;
    } else if (!std::getenv("ST_GOLDEN_KEEP")) {
        std::filesystem::remove(actual);  // keep the output folder for failures (ST_GOLDEN_KEEP=1: keep all)
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, GlGolden, ::testing::ValuesIn(kGoldens),
                         [](const ::testing::TestParamInfo<Golden>& p) { return std::string(p.param.name); });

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
    // At the fibers level only the focus chromosome's visible nucleosomes are drawn.
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto stats = draw(plan::build_plan(human(), 3.0, 0, focus, p), p);
    const uint64_t chr7 = descendants(human(), LevelId::Chromosome, focus.chromosome, LevelId::Nucleosome).size();
    EXPECT_GT(stats.spheres, 0u);
    EXPECT_LT(stats.spheres, chr7 / 4);
    EXPECT_LT(stats.spheres, human().levels[3].size() / 100);
}

TEST(GlRender, AtomsLevelDrawsOnlyTheNucleosomesInView) {
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto& t = molecule::builtin_template();
    const auto stats = draw(plan::build_plan(human(), 7.0, 0, focus, p), p);
    const uint64_t per = t.dna_atoms.size() + t.protein_atoms.size();
    EXPECT_GT(stats.spheres, 0u);
    EXPECT_EQ(stats.spheres % per, 0u);
    EXPECT_LT(stats.spheres / per, 50u);  // of the 500 nucleosomes of the strand
    EXPECT_EQ(stats.layers, 1);
}

TEST(GlErrors, AreReportedByThePassThatCausedThem) {
    renderer();  // a current context
    glEnable(0x7FFF);  // not a capability
    EXPECT_THROW(render::check_gl("test"), render::GlError);
    EXPECT_NO_THROW(render::check_gl("after"));  // the error was consumed
    EXPECT_THROW(render::Renderer(gl().context, {0, 10}), std::invalid_argument);
    EXPECT_THROW(render::shader_source("missing.frag"), render::GlError);
}
