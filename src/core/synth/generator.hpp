// The built-in human genome: a diploid interphase nucleus generated from the
// hg38 chromosome lengths. Chromosome territories are placed by gene density
// (gene-dense toward the centre); each territory is filled by a generalised
// Hilbert curve at the finest level (a fractal globule), and coarser levels
// are the centroids of consecutive runs of their children, as in the data of
// Nowotny et al. that the ScaleTrotter paper used.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/model/genome.hpp"

namespace st::synth {

enum class Karyotype { XX, XY, Haploid };

struct ChromosomeSpec {
    std::string name;
    uint32_t length = 0;       // bp
    double gene_density = 0;   // genes per Mb, orders territories radially
};

struct GeneratorOptions {
    Karyotype karyotype = Karyotype::XX;
    std::vector<std::string> only;   // restrict to these chromosome names (empty: all)
    double length_scale = 1.0;       // multiplies every chromosome length (scaled-down genomes)
    LevelId finest = LevelId::Nucleosome;
    uint32_t bp_per_nucleosome = 200;  // 147 bp core + linker
    uint32_t nucleosomes_per_fiber = 100;
    uint32_t fibers_per_locus = 50;    // 1 Mb loci
    double nucleus_diameter_nm = 6000;
    double territory_fill = 0.45;    // fraction of the nucleus volume in territories
    double nucleosome_radius_nm = 5.5;  // an 11 nm core particle
    uint64_t seed = 1;
    int threads = 0;  // 0: hardware concurrency
};

// Named presets: "human" (diploid XX, the default), "human-xy", "haploid",
// "coarse" (diploid down to fibers only), "mini" (all chromosomes at 1/100
// length in a proportionally smaller nucleus), "chr19" (one pair, all levels).
std::vector<std::string> preset_names();
bool apply_preset(const std::string& name, GeneratorOptions& o);

// hg38 lengths and gene densities, embedded from data/genome.
std::vector<ChromosomeSpec> hg38_chromosomes();

// progress(done, total) is called from the generating threads, often.
using Progress = std::function<void(uint64_t done, uint64_t total)>;
Genome generate(const GeneratorOptions& o, const Progress& progress = {});

// generate() in steps, for a caller with one thread that must stay
// responsive (the browser page): the constructor plans the karyotype and
// places the territories, each step() fills one chromosome (largest first;
// false when none is left), finish() completes the levels. The genome is the
// one generate() makes with the same options, whatever the threads.
class GenerationJob {
public:
    explicit GenerationJob(const GeneratorOptions& o, Progress progress = {});
    ~GenerationJob();
    GenerationJob(const GenerationJob&) = delete;
    GenerationJob& operator=(const GenerationJob&) = delete;
    bool step();
    size_t chromosomes() const;
    double fraction() const;  // of the finest level's elements placed, 0..1
    Genome finish();

private:
    struct State;
    std::unique_ptr<State> s_;
    friend Genome generate(const GeneratorOptions& o, const Progress& progress);
};

// A stable text key for the options (cache file names).
std::string options_key(const GeneratorOptions& o);

}  // namespace st::synth
