// Regions of a genome that the queries take: "chr7:55,000,000" (a point),
// "chr7:55,000,000-55,200,000", "chr7#1:55.0-55.2Mb", "chr7", "chr7#1", a
// gene symbol ("EGFR"). A region resolves to one genomic range per
// chromosome copy. #N numbers copies from 0, as the search box and --focus
// do (chr7#1 is the second copy); without #N a region is on every copy of
// its chromosome. GL-free, no I/O.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/app/genes.hpp"
#include "core/model/genome.hpp"

namespace st::query {

// One range on one chromosome copy.
struct Region {
    uint32_t chromosome = 0;      // index in g.chromosomes
    uint32_t begin = 0, end = 0;  // bp, 0-based, half-open; a point is [bp, bp + 1)
    uint32_t mid() const { return begin + (end - begin) / 2; }
};

struct RegionSet {
    std::string text;        // as typed
    std::string chromosome;  // the genome's name of its chromosome
    std::string gene;        // the symbol when the region is a gene
    bool point = false;      // a single position
    bool every_copy = true;  // no #N: on every copy of the chromosome
    std::vector<Region> copies;  // one per chromosome copy, by copy index
};

// Throws std::invalid_argument naming what was wrong: an unknown chromosome,
// copy or gene, a position or range outside the chromosome, begin >= end.
RegionSet parse_region(std::string_view text, const Genome& g,
                       const app::GeneTable& genes = app::GeneTable::builtin());

// "chr7#0:55,000,000-55,200,000" (a point: "chr7#0:55,000,000").
std::string region_label(const Genome& g, const Region& r, bool point = false);

// A length in nm: "300nm", "0.3um" (or µm), "300" (nm); > 0. Throws
// std::invalid_argument.
double parse_length_nm(std::string_view text);

// The elements of level l whose genomic ranges overlap r, as an index range
// (empty when the level is absent or has none there).
Range elements_in(const Genome& g, LevelId l, const Region& r);

}  // namespace st::query
