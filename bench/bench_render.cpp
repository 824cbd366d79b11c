// Frame time per semantic level at 1280x720 on the built-in diploid genome,
// SSAO included (llvmpipe with LP_NUM_THREADS=2 here; the GPU driver where
// there is one), and the spheres each frame submits. Results go into
// docs/BENCHMARKS.md. Run: build/release/bench/st_bench_render
#include <benchmark/benchmark.h>

#include "core/io/cache.hpp"
#include "core/molecule/template.hpp"
#include "core/plan/plan.hpp"
#include "core/synth/generator.hpp"
#include "core/frame/build_frame.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

#include <cstdlib>

using namespace st;

namespace {

const Genome& human() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        return io::cached_genome(synth::options_key(o), [&] { return synth::generate(o); }).genome;
    }();
    return g;
}

// One context, renderer and frame cache; llvmpipe with one thread per core
// unless LP_NUM_THREADS says otherwise.
struct Gl {
    render::HeadlessContext context{(::setenv("LP_NUM_THREADS", "2", 0), render::GlApi::Desktop33)};
    render::Renderer renderer{context, {1280, 720}};
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr};
    // A frame is built from the plan and drawn: what `render` and `tour` do.
    render::FrameStats draw(const plan::RenderPlan& p, const scale::ScaleParams& params) {
        return renderer.draw(frame::build_frame(human(), p, params, assets, {1280, 720}, cache));
    }
};
Gl& gl() {
    static Gl g;
    return g;
}

void BM_Frame(benchmark::State& st) {
    const double s = static_cast<double>(st.range(0)) / 100.0;
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto plan = plan::build_plan(human(), s, 0, focus, p);
    auto& r = gl().renderer;
    render::FrameStats stats = gl().draw(plan, p);  // uploads this scope once
    render::Image img;
    r.read_image(img);
    for (auto _ : st) {
        stats = gl().draw(plan, p);
        r.read_image(img);  // the read-back waits for the frame
        benchmark::DoNotOptimize(img.rgba.data());
    }
    st.counters["spheres"] = static_cast<double>(stats.spheres);
    st.counters["layers"] = stats.layers;
    st.SetLabel(std::string(scale::info(plan.level).name) + (plan.t > 0 ? " (transition)" : ""));
}
// Scale x100: every level at its typical distance, and mid-transitions.
BENCHMARK(BM_Frame)->Arg(0)->Arg(100)->Arg(200)->Arg(300)->Arg(400)->Arg(500)->Arg(600)->Arg(700)
    ->Arg(50)->Arg(150)->Arg(250)->Arg(350)->Arg(455)->Arg(550)->Arg(655)
    ->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)->UseRealTime();

// The tour loop: a plan per frame, draw, read back (what `tour` pipes to
// ffmpeg), from the nucleus to fibers (3) or to atoms (7).
void BM_TourFrames(benchmark::State& st) {
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    auto& r = gl().renderer;
    const int frames = 70;
    const double to = static_cast<double>(st.range(0));
    for (int f = 0; f < frames; ++f) gl().draw(plan::build_plan(human(), to * f / (frames - 1), 0, focus, p), p);  // warm uploads
    render::Image img;
    for (auto _ : st) {
        for (int f = 0; f < frames; ++f) {
            gl().draw(plan::build_plan(human(), to * f / (frames - 1), 0, focus, p), p);
            r.read_image(img);
            benchmark::DoNotOptimize(img.rgba.data());
        }
    }
    st.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TourFrames)->Arg(3)->Arg(7)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
