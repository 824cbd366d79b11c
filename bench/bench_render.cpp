// Frame time per semantic level at 1280x720 on the built-in diploid genome,
// SSAO included (llvmpipe with LP_NUM_THREADS=2 here; the GPU driver where
// there is one), and the spheres each frame submits. Results go into
// docs/BENCHMARKS.md. Run: build/release/bench/st_bench_render
#include <benchmark/benchmark.h>

#include "core/io/cache.hpp"
#include "core/plan/plan.hpp"
#include "core/synth/generator.hpp"
#include "render/renderer.hpp"

using namespace st;

namespace {

const Genome& human() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        return io::cached_genome(synth::options_key(o), [&] { return synth::generate(o); }).genome;
    }();
    return g;
}

render::Renderer& renderer() {
    static render::Renderer r(1280, 720);
    static const bool init = [] {
        r.set_genome(&human());
        return true;
    }();
    (void)init;
    return r;
}

void BM_Frame(benchmark::State& st) {
    const double s = static_cast<double>(st.range(0)) / 100.0;
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    const auto plan = plan::build_plan(human(), s, 0, focus, p);
    auto& r = renderer();
    render::FrameStats stats = r.draw(plan, p);  // uploads this scope once
    r.read_image();
    for (auto _ : st) {
        stats = r.draw(plan, p);
        benchmark::DoNotOptimize(r.read_image().rgba.data());  // read-back waits for the frame
    }
    st.counters["spheres"] = static_cast<double>(stats.spheres);
    st.counters["layers"] = stats.layers;
    st.SetLabel(std::string(scale::info(plan.level).name) + (plan.t > 0 ? " (transition)" : ""));
}
// Scale x100: the four levels of the renderer so far, and mid-transitions.
BENCHMARK(BM_Frame)->Arg(0)->Arg(100)->Arg(200)->Arg(300)->Arg(50)->Arg(150)->Arg(250)
    ->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)->UseRealTime();

// The tour loop: a plan per frame, draw, read back (what `tour` pipes to ffmpeg).
void BM_TourFrames(benchmark::State& st) {
    scale::ScaleParams p;
    const auto focus = plan::resolve_focus(human(), plan::parse_focus("chr7"), p);
    auto& r = renderer();
    const int frames = 60;
    for (int f = 0; f < frames; ++f) r.draw(plan::build_plan(human(), 3.0 * f / (frames - 1), 0, focus, p), p);  // warm uploads
    for (auto _ : st) {
        for (int f = 0; f < frames; ++f) {
            r.draw(plan::build_plan(human(), 3.0 * f / (frames - 1), 0, focus, p), p);
            benchmark::DoNotOptimize(r.read_image().rgba.data());
        }
    }
    st.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TourFrames)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
