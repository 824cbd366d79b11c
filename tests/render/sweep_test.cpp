// GL test (label "gl"): the journey has no pops. The whole journey is
// rendered small in steps of 0.01 in scale, and the change between
// consecutive frames (mean absolute RGB difference) is compared with the
// median change: zooming changes every frame a little, a pop changes one
// frame a lot. Run for the tour to the atoms and for one with a scale offset.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <vector>

#include "core/frame/build_frame.hpp"
#include "core/molecule/template.hpp"
#include "core/plan/plan.hpp"
#include "core/synth/generator.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

using namespace st;

namespace {

constexpr int kW = 160, kH = 90;
constexpr double kStep = 0.01;
// Steps either side whose median a step is compared with.
constexpr int kWindow = 10;
// A step may change the picture at most this many times the median of the
// steps around it. Not the journey's median: zooming by 0.01 changes the
// fine levels (nucleotides and atoms a few pixels wide at this size) three
// to four times as much as the coarse ones, so a pop at the coarse levels
// would hide under a global median. Without pops the largest step is
// about 2 times its neighbours' median (measured after the fixes of issue
// 8); each pop this test was written against (a highlight or a mask
// switching off, linker DNA or histones appearing at once, blending
// switched off a step too early) was 2.7 to 20 times. The paper's intent:
// every change is continuous in the scale.
constexpr double kMaxOverLocalMedian = 2.5;

struct Sweep {
    std::vector<double> scale, change;
    double local_median(size_t i) const {
        const size_t a = i >= kWindow ? i - kWindow : 0, b = std::min(change.size(), i + kWindow + 1);
        std::vector<double> v;
        for (size_t k = a; k < b; ++k)
            if (k != i) v.push_back(change[k]);
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return v[v.size() / 2];
    }
};

double mean_abs_diff(const render::Image& a, const render::Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) sum += std::abs(int{a.rgba[i + c]} - int{b.rgba[i + c]});
    return sum / (3.0 * kW * kH);
}

Sweep sweep(double offset, double to) {
    static const Genome g = synth::generate(synth::GeneratorOptions{});
    render::HeadlessContext ctx;
    render::Renderer r(ctx, {kW, kH});
    frame::FrameCache cache;
    const frame::Assets assets{&molecule::builtin_template(), nullptr};
    // One fiber in the strand instead of five: a fifth of the molecular
    // levels' spheres, the same transitions.
    scale::ScaleParams p;
    p.strand_fibers = 1;
    const auto focus = plan::resolve_focus(g, plan::parse_focus("chr7"), p);
    Sweep s;
    render::Image prev, cur;
    const int steps = static_cast<int>(std::lround(to / kStep));
    for (int i = 0; i <= steps; ++i) {
        const double at = i * kStep;
        r.draw(frame::build_frame(g, plan::build_plan(g, at, offset, focus, p), p, assets, {kW, kH}, cache));
        r.read_image(cur);
        if (i > 0) {
            s.scale.push_back(at);
            s.change.push_back(mean_abs_diff(prev, cur));
        }
        std::swap(prev, cur);
    }
    if (const char* out = std::getenv("ST_SWEEP_OUT")) {
        if (FILE* f = std::fopen(out, offset == 0 ? "w" : "a")) {
            for (size_t i = 0; i < s.change.size(); ++i) std::fprintf(f, "%g %.3f %.4f\n", offset, s.scale[i], s.change[i]);
            std::fclose(f);
        }
    }
    return s;
}

void expect_no_pops(const Sweep& s) {
    ASSERT_GT(s.change.size(), 2u * kWindow);
    double worst = 0, worst_at = 0;
    for (size_t i = 0; i < s.change.size(); ++i) {
        const double m = std::max(s.local_median(i), 1e-3);
        if (s.change[i] / m > worst) worst = s.change[i] / m, worst_at = s.scale[i];
        EXPECT_LE(s.change[i], kMaxOverLocalMedian * m)
            << "a pop at scale " << s.scale[i] << ": the picture changed " << s.change[i] / m << " times the steps around it";
    }
    std::printf("largest step: %.2f times its neighbours' median, at scale %.2f\n", worst, worst_at);
}

}  // namespace

TEST(Sweep, TheTourToTheAtomsHasNoPops) { expect_no_pops(sweep(0, 7.0)); }

// Offset 0.5: the representation runs half a level ahead of the camera, up to the atoms.
TEST(Sweep, ATourWithAScaleOffsetHasNoPops) { expect_no_pops(sweep(0.5, 6.5)); }
