// Benchmarks of the genome core: whole-genome generation, native save and
// load, GSS and .3dg parse throughput (MB/s), peak memory, and the spatial
// queries (the nucleosome index, neighbours, a distance map, P(s)). Numbers go
// into docs/BENCHMARKS.md (run: build/release/bench/st_bench).
#include <utility>
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>

#include "core/analysis/genome_stats.hpp"
#include "core/io/gss.hpp"
#include "core/io/native.hpp"
#include "core/io/tdg.hpp"
#include "core/io/text.hpp"
#include "core/synth/fill.hpp"
#include "core/query/query.hpp"
#include "core/synth/generator.hpp"

using namespace st;

namespace {

double peak_rss_mib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

std::string bench_dir() {
    const auto d = std::filesystem::temp_directory_path() / "st_bench";
    std::filesystem::create_directories(d);
    return d.string();
}

const Genome& human() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        return synth::generate(o);
    }();
    return g;
}

void BM_GenerateHuman(benchmark::State& st) {
    synth::GeneratorOptions o;
    o.threads = static_cast<int>(st.range(0));
    size_t n = 0;
    for (auto _ : st) {
        Genome g = synth::generate(o);
        n = g.levels[3].size();
        benchmark::DoNotOptimize(std::as_const(g).levels[3].pos.data());
    }
    st.counters["nucleosomes"] = static_cast<double>(n);
    st.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_GenerateHuman)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

void BM_NativeSave(benchmark::State& st) {
    const Genome& g = human();
    const std::string p = bench_dir() + "/human.stg";
    for (auto _ : st) io::write_native(g, p);
    st.counters["MB"] = static_cast<double>(std::filesystem::file_size(p)) / 1e6;
    st.counters["bytes_per_nucleosome"] = static_cast<double>(g.resident_bytes()) / static_cast<double>(g.levels[3].size());
}
BENCHMARK(BM_NativeSave)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

void BM_NativeLoadWarm(benchmark::State& st) {
    const std::string p = bench_dir() + "/human.stg";
    if (!std::filesystem::exists(p)) io::write_native(human(), p);
    { Genome warm = io::read_native(p); }  // page cache warm
    for (auto _ : st) {
        Genome g = io::read_native(p);
        benchmark::DoNotOptimize(std::as_const(g).levels[3].pos.data());
    }
    st.counters["MB/s"] = benchmark::Counter(static_cast<double>(std::filesystem::file_size(p)) / 1e6,
                                             benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_NativeLoadWarm)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->UseRealTime();

// A GSS file of the scaled-down genome at every level (about 30 MB).
const std::string& gss_text() {
    static const std::string t = [] {
        synth::GeneratorOptions o;
        synth::apply_preset("mini", o);
        const std::string p = bench_dir() + "/mini.gss";
        io::write_gss(synth::generate(o), p);
        return io::read_file(p);
    }();
    return t;
}

void BM_GssParse(benchmark::State& st) {
    const std::string& text = gss_text();
    for (auto _ : st) {
        io::ImportReport r;
        Genome g = io::parse_gss(text, "mini.gss", {}, r);
        benchmark::DoNotOptimize(std::as_const(g).levels[3].pos.data());
    }
    st.SetBytesProcessed(static_cast<int64_t>(st.iterations() * text.size()));
    st.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_GssParse)->Unit(benchmark::kMillisecond)->Repetitions(5)->UseRealTime();

void BM_TdgParse(benchmark::State& st) {
    const std::string text = io::read_file(ST_DATA_DIR "/structures/gm12878_cell1_chr1-9.3dg");
    for (auto _ : st) {
        io::ImportReport r;
        Genome g = io::parse_3dg(text, "cell.3dg", {}, {}, r);
        benchmark::DoNotOptimize(std::as_const(g).levels[1].pos.data());
    }
    st.SetBytesProcessed(static_cast<int64_t>(st.iterations() * text.size()));
    st.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_TdgParse)->Unit(benchmark::kMillisecond)->Repetitions(5)->UseRealTime();

// Generated detail (issue 11): a whole diploid cell as a 100 kb .3dg, like a
// Dip-C structure of all chromosomes (the built-in genome down to 100 kb
// loci, written as .3dg text and read back, so the fill sees what a reader
// makes: about 62,000 particles, 31 million nucleosomes filled in), against
// BM_GenerateHuman in the same run; and the real GM12878 cell (chr1-9).
const Genome& whole_cell_3dg() {
    static const Genome g = [] {
        synth::GeneratorOptions o;
        o.finest = LevelId::Locus;
        o.fibers_per_locus = 5;  // 5 x 20 kb = 100 kb loci
        const std::string text = io::tdg_text(synth::generate(o));
        io::ImportReport r;
        return io::parse_3dg(text, "whole_cell_100kb.3dg", {}, {}, r);
    }();
    return g;
}

void fill_benchmark(benchmark::State& st, const Genome& coarse) {
    synth::FillOptions o;
    o.threads = static_cast<int>(st.range(0));
    size_t n = 0;
    for (auto _ : st) {
        st.PauseTiming();
        Genome g = coarse;
        st.ResumeTiming();
        synth::fill_missing_levels(g, o);
        n = g.levels[3].size();
        benchmark::DoNotOptimize(std::as_const(g).levels[3].pos.data());
    }
    st.counters["particles"] = static_cast<double>(coarse.levels[1].size());
    st.counters["nucleosomes"] = static_cast<double>(n);
    st.counters["peak_rss_MiB"] = peak_rss_mib();
}
void BM_FillWholeCell100kb(benchmark::State& st) { fill_benchmark(st, whole_cell_3dg()); }
BENCHMARK(BM_FillWholeCell100kb)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

void BM_FillRealCell(benchmark::State& st) {
    static const Genome cell = [] {
        io::ImportReport r;
        return io::read_3dg(std::string(ST_DATA_DIR "/structures/gm12878_cell1_chr1-9.3dg"), {}, {}, r);
    }();
    fill_benchmark(st, cell);
}
BENCHMARK(BM_FillRealCell)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->UseRealTime();

// The filled whole cell saved as native .stg and read back (warm page cache).
void BM_FilledCellNativeReload(benchmark::State& st) {
    const std::string p = bench_dir() + "/whole_cell_filled.stg";
    if (!std::filesystem::exists(p)) {
        Genome g = whole_cell_3dg();
        synth::fill_missing_levels(g);
        io::write_native(g, p);
    }
    { Genome warm = io::read_native(p); }
    for (auto _ : st) {
        Genome g = io::read_native(p);
        benchmark::DoNotOptimize(std::as_const(g).levels[3].pos.data());
    }
    st.counters["MB"] = static_cast<double>(std::filesystem::file_size(p)) / 1e6;
}
BENCHMARK(BM_FilledCellNativeReload)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->UseRealTime();

// --- queries on the built-in genome (30 million nucleosomes) ---------------------

// The grid over every nucleosome centre, built once per (genome, level).
void BM_QueryIndexNucleosomes(benchmark::State& st) {
    const Genome& g = human();
    for (auto _ : st) {
        const auto index = query::SpatialIndex::of_level(g, LevelId::Nucleosome);
        benchmark::DoNotOptimize(index.order());
        st.counters["cell_nm"] = index.cell_nm();
    }
    st.counters["nucleosomes"] = static_cast<double>(g.level(LevelId::Nucleosome).size());
}
BENCHMARK(BM_QueryIndexNucleosomes)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// neighbours of a gene (EGFR, 193 kb: about 1,000 nucleosomes per copy, both
// copies) within 300 nm at the nucleosome level, with the nearest genes per run.
void BM_QueryNeighboursEgfr300nm(benchmark::State& st) {
    const Genome& g = human();
    static const auto index = query::SpatialIndex::of_level(g, LevelId::Nucleosome);
    const auto region = query::parse_region("EGFR", g);
    query::NeighbourOptions o;
    o.radius_nm = 300;
    uint64_t found = 0, runs = 0;
    for (auto _ : st) {
        const auto n = query::neighbours(g, index, LevelId::Nucleosome, region, o);
        found = runs = 0;
        for (const auto& c : n.copies) found += c.elements, runs += c.runs.size();
    }
    st.counters["neighbours"] = static_cast<double>(found);
    st.counters["runs"] = static_cast<double>(runs);
}
BENCHMARK(BM_QueryNeighboursEgfr300nm)->Unit(benchmark::kMillisecond)->UseRealTime();

// A point (the covering nucleosome's centre) within 300 nm.
void BM_QueryNeighboursPoint300nm(benchmark::State& st) {
    const Genome& g = human();
    static const auto index = query::SpatialIndex::of_level(g, LevelId::Nucleosome);
    const auto region = query::parse_region("chr7#0:55,000,000", g);
    query::NeighbourOptions o;
    o.radius_nm = 300;
    uint64_t found = 0;
    for (auto _ : st) found = query::neighbours(g, index, LevelId::Nucleosome, region, o).copies[0].elements;
    st.counters["neighbours"] = static_cast<double>(found);
}
BENCHMARK(BM_QueryNeighboursPoint300nm)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 100 kb distance map of chr1 (2,490 x 2,490 per copy, both copies).
void BM_QueryDistanceMapChr1(benchmark::State& st) {
    const Genome& g = human();
    const auto region = query::parse_region("chr1", g);
    int n = 0;
    for (auto _ : st) {
        const auto maps = query::distance_maps(g, region, 100'000);
        n = maps[0].n;
        benchmark::DoNotOptimize(maps[1].distance_nm.data());
    }
    st.counters["bins"] = n;
}
BENCHMARK(BM_QueryDistanceMapChr1)->Unit(benchmark::kMillisecond)->UseRealTime();

// P(s) genome-wide and per chromosome (100 kb beads, 300 anchors per copy).
void BM_QueryContactProbability(benchmark::State& st) {
    const Genome& g = human();
    analysis::ContactOptions o;
    o.per_chromosome = true;
    double slope = 0;
    for (auto _ : st) slope = analysis::contact_probability(g, o).slope;
    st.counters["slope"] = slope;
}
BENCHMARK(BM_QueryContactProbability)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
