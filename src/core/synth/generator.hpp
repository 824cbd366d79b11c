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
#include <span>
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
//
// A second thread without shared memory (the page's Web Worker, with its own
// module) can take chromosomes too: the main job claim()s one, a job made
// with Role::Placer and the same options place()s it (the finest level's
// positions, the bulk of the work, without allocating the genome), and the
// main job copies them into slot(t) and calls placed(t), which derives the
// coarser levels. The genome is the same.
class GenerationJob {
public:
    enum class Role { Genome, Placer };
    explicit GenerationJob(const GeneratorOptions& o, Progress progress = {}, Role role = Role::Genome);
    ~GenerationJob();
    GenerationJob(const GenerationJob&) = delete;
    GenerationJob& operator=(const GenerationJob&) = delete;
    bool step();
    size_t chromosomes() const;
    double fraction() const;  // of the finest level's elements placed, 0..1
    Genome finish();          // throws std::logic_error if a chromosome is missing
    bool complete() const;    // every chromosome placed: finish() may be called

    // Taking chromosomes elsewhere (see above). claim() returns the next
    // chromosome no step() has taken, or chromosomes() when none is left.
    size_t claim();
    std::vector<Vec3> place(size_t t) const;  // a Placer's (or any job's) finest positions of chromosome t
    std::span<Vec3> slot(size_t t);           // where chromosome t's finest positions go
    void placed(size_t t);                    // slot(t) holds them: derive the coarser levels

private:
    struct State;
    std::unique_ptr<State> s_;
    friend Genome generate(const GeneratorOptions& o, const Progress& progress);
};

// A stable text key for the options (cache file names).
std::string options_key(const GeneratorOptions& o);

}  // namespace st::synth
