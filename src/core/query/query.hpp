// Spatial queries on a genome structure: the distance between two regions,
// the elements near a region (through a SpatialIndex), distance and contact
// maps of a region. P(s) and the radial order are analysis::contact_probability
// (with per_chromosome) and analysis::radial_order (core/analysis). Plain
// functions of a Genome, GL-free, no I/O: `scaletrotter query` prints them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/app/genes.hpp"
#include "core/model/genome.hpp"
#include "core/query/region.hpp"
#include "core/query/spatial_index.hpp"

namespace st::query {

// --- distance ----------------------------------------------------------------

struct Point3 {
    double x = 0, y = 0, z = 0;
};

// The distance between one copy of region A and one copy of region B.
struct CopyDistance {
    Region a, b;
    LevelId level = LevelId::Chromosome;  // the finest level with elements in both
    uint32_t elements_a = 0, elements_b = 0;
    Point3 centroid_a, centroid_b;  // nm: mean centre of the elements overlapping the region
    double distance_nm = 0;
    bool same_chromosome = false;   // same chromosome name (either copy)
    int64_t separation_bp = 0;      // |midpoint B - midpoint A| when same_chromosome
};

// Copies are paired copy i with copy i when A and B are on the same
// chromosome and both on every copy; otherwise every copy of A with every
// copy of B. A point region is the element covering it. Throws
// std::invalid_argument when a pair has no level with elements in both.
std::vector<CopyDistance> distance(const Genome& g, const RegionSet& a, const RegionSet& b);

// Mean centre (nm) of elements [r.begin, r.end) of level l.
Point3 centroid(const Genome& g, LevelId l, Range r);

// --- neighbours ----------------------------------------------------------------

struct NeighbourOptions {
    double radius_nm = 300;
    size_t genes_per_run = 3;  // nearest genes of each run (GRCh38 genomes only)
};

// Consecutive elements of one chromosome copy near the query.
struct NeighbourRun {
    uint32_t chromosome = 0;  // index in g.chromosomes
    Range elements;           // index range of the level
    Range bp;                 // genomic [start of the first, end of the last)
    double min_distance_nm = 0;
    uint32_t nearest = 0;     // the element at min_distance_nm
    std::vector<app::NearGene> genes;
};

struct CopyNeighbours {
    Region region;                // the query copy
    Range query_elements;         // its elements at the level (excluded from the answer)
    bool from_centroid = false;   // a point: distances from the centre of the element covering it
    uint64_t elements = 0;        // neighbours found, all runs
    std::vector<NeighbourRun> runs;  // by element index (chromosome, then position)
};

struct Neighbours {
    LevelId level = LevelId::Chromosome;
    double radius_nm = 0;
    std::vector<CopyNeighbours> copies;  // one per copy of the region
};

// Every element of `index`'s level within radius_nm of an element of the
// region (of the covering element's centre for a point region), the
// region's own elements on that copy excluded. `index` must be
// SpatialIndex::of_level(g, level). genes: null for none.
Neighbours neighbours(const Genome& g, const SpatialIndex& index, LevelId level, const RegionSet& a,
                      const NeighbourOptions& o = {}, const app::GeneTable* genes = &app::GeneTable::builtin());

// --- distance and contact maps ------------------------------------------------

inline constexpr int kMaxMapBins = 10000;  // n x n floats: 400 MB at most

struct CopyMap {
    Region region;
    LevelId level = LevelId::Chromosome;  // finest level with elements of at most resolution_bp
    uint32_t resolution_bp = 0;
    uint32_t first_bin = 0;   // bin k of the map covers [(first_bin + k) * resolution, + resolution)
    int n = 0;
    std::vector<uint32_t> elements;  // per bin
    std::vector<float> distance_nm;  // n x n row-major: distance between bin centroids; NaN: an empty bin
    double axis_begin_bp() const { return static_cast<double>(first_bin) * resolution_bp; }
    double axis_end_bp() const { return (static_cast<double>(first_bin) + n) * resolution_bp; }
};

// One map per copy of the region. Throws std::invalid_argument when no
// level has elements of at most resolution_bp in the region, or the map
// would have more than kMaxMapBins bins.
std::vector<CopyMap> distance_maps(const Genome& g, const RegionSet& r, uint32_t resolution_bp);
CopyMap distance_map(const Genome& g, const Region& r, uint32_t resolution_bp);
// 1 where the distance is below radius_nm, else 0; NaN where the distance is NaN.
std::vector<float> contact_map(const CopyMap& m, double radius_nm);

// --- radial order --------------------------------------------------------------

// Genes per chromosome name of a gene table, for analysis::genes_per_mb.
std::map<std::string, double> gene_counts(const app::GeneTable& genes);

}  // namespace st::query
