// Statistics of a genome's 3D structure that are measured on real nuclei:
// the contact probability P(s) against genomic separation (the Hi-C decay)
// and the radial order of chromosome territories by gene density. Plain
// functions of a Genome (any source: the generator, a .3dg structure, a
// native file), no GL, no I/O, so that tests, benchmarks and a
// `scaletrotter query` command measure the same way.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/genome.hpp"

namespace st::analysis {

// --- P(s) ----------------------------------------------------------------

struct ContactOptions {
    // Beads: the elements of the coarsest level whose elements are at most
    // bead_bp long, averaged (centroid) in runs that share a bead_bp bin
    // (start / bead_bp): five 20 kb fibers of the built-in genome make one
    // bead, a 100 kb locus of a .3dg structure is one bead as it is.
    uint32_t bead_bp = 100'000;
    // Contact radius: contact_radius_nm if > 0, else contact_radius_factor
    // times the median distance between beads of consecutive bins.
    double contact_radius_nm = 0;
    double contact_radius_factor = 2.0;
    // Anchors drawn at random (without replacement) per chromosome copy;
    // every bead of the same copy is counted against each anchor.
    uint32_t anchors_per_copy = 300;
    uint64_t seed = 1;
    // Log-spaced separation bins, starting at one bead.
    int bins_per_decade = 8;
    // The slope is the least-squares fit of log P against log s over the
    // bins whose (geometric mean) separation lies in [fit_min_bp, fit_max_bp].
    double fit_min_bp = 0.5e6;
    double fit_max_bp = 7e6;
    // Also measure each chromosome on its own (its copies pooled):
    // ContactProbability::chromosomes.
    bool per_chromosome = false;
};

struct ContactBin {
    double s_min_bp = 0, s_max_bp = 0;  // separations [s_min, s_max)
    double s_bp = 0;                    // geometric mean separation of the bin's pairs
    uint64_t pairs = 0;                 // anchor-bead pairs in the bin
    uint64_t contacts = 0;              // of which within the contact radius
    double p() const { return pairs ? static_cast<double>(contacts) / static_cast<double>(pairs) : 0.0; }
};

// P(s) of one chromosome (every copy of that name), same beads and radius.
struct ChromosomeContacts {
    std::string name;
    uint64_t anchors = 0;
    std::vector<ContactBin> bins;
    double slope = 0;  // NaN if < 2 bins in the fit range
    double intercept = 0;  // of the fit: ln P = intercept + slope ln s (s in bp)
    int fit_bins = 0;
};

struct ContactProbability {
    LevelId level = LevelId::Fiber;     // the level the beads were made of
    uint32_t elements_per_bead = 1;     // typical number of its elements per bead
    uint64_t beads = 0;
    uint64_t anchors = 0;
    double median_step_nm = 0;          // between beads of consecutive bins
    double contact_radius_nm = 0;
    std::vector<ContactBin> bins;       // non-empty bins, by separation
    double slope = 0;                   // d log P / d log s over the fit range (NaN if < 2 bins)
    double intercept = 0;               // of the fit: ln P = intercept + slope ln s (s in bp)
    int fit_bins = 0;
    std::vector<ChromosomeContacts> chromosomes;  // with per_chromosome: by first appearance in g
};

// Throws std::invalid_argument when no level has elements of at most
// bead_bp or no chromosome has two beads.
ContactProbability contact_probability(const Genome& g, const ContactOptions& o = {});

// Median genomic length of a level's elements in bp (a sample of up to 4096
// elements); 0 for an empty level.
double typical_length(const Genome& g, LevelId l);

// --- radial order ----------------------------------------------------------

struct RadialOptions {
    // The level averaged per copy; the finest level if absent or coarser
    // than it is (a .3dg structure has loci only).
    LevelId level = LevelId::Fiber;
    double percentile = 0.99;  // distances are divided by this quantile over all elements
};

struct CopyRadius {
    uint32_t chromosome = 0;       // index in g.chromosomes
    double mean_radius = 0;        // mean distance from the centre / the percentile distance
    double gene_density = 0;       // genes per Mb
};

struct RadialOrder {
    LevelId level = LevelId::Fiber;
    double scale_nm = 0;           // the percentile distance
    std::vector<CopyRadius> copies;  // copies with a known gene density
    // Spearman rho (average ranks for ties) between gene density and minus
    // the mean radius: 1 when gene-dense copies are the most central.
    double rho = 0;
};

// Distances from the nucleus centre, the origin of the genome's frame (the
// generator's nucleus centre; the centroid of an imported structure).
// The radial position of a signal's strongest elements: the mean distance
// from the centre (relative to scale_nm, as RadialOrder's) of the elements
// of `level` whose value (one per element, NaN: no value) is at or above
// the (1 - top_fraction) quantile of the finite values, and of every element
// with a value, for comparison. Elements tied at the threshold are all
// counted among the top (a track of 1 Mb windows gives many equal values).
struct RadialOfValues {
    double threshold = 0;        // the value at the quantile
    double top_mean = 0;         // mean relative radius of the top elements
    double all_mean = 0;         // of every element with a value
    uint64_t top = 0, with_value = 0;
};
// Throws std::invalid_argument when values.size() differs from the level's
// or no element has a value.
RadialOfValues radial_of_top(const Genome& g, LevelId level, std::span<const float> values, double scale_nm,
                             double top_fraction = 0.1);

// Copies whose name is not in genes_per_mb are left out.
RadialOrder radial_order(const Genome& g, const std::map<std::string, double>& genes_per_mb,
                         const RadialOptions& o = {});

// Genes per chromosome name from a gene table whose first column is the
// chromosome (data/genome/genes_GRCh38.tsv: '#' comments and a "chrom"
// header line are skipped).
std::map<std::string, double> count_genes(std::string_view table);
// Genes per Mb of each chromosome of g (length from g.chromosomes; the
// first copy of a name gives the length).
std::map<std::string, double> genes_per_mb(const Genome& g, const std::map<std::string, double>& gene_counts);

// Spearman rank correlation with average ranks for ties.
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace st::analysis
