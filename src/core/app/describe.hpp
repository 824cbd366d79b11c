// What is under the cursor, in words: the hover tooltip of the viewer and
// the `pick` output of scripts. GL-free.
#pragma once

#include <string>
#include <vector>

#include "core/app/genes.hpp"
#include "core/frame/pick.hpp"
#include "core/model/genome.hpp"

namespace st::app {

struct Description {
    std::string title;               // "chr7, maternal copy"
    std::vector<std::string> lines;  // the element and its range, the nearest genes, the base or atom
};

// "chr7 (maternal)", "chr7 #1" when the copy is unknown, or just "chr7".
std::string copy_label(const Genome& g, uint32_t chromosome);
// "chr7:55,000,001-55,020,000" (1-based, closed, as genome browsers print).
std::string range_label(const std::string& chrom, Range bp);
// 12 -> "12 bp", 12000 -> "12 kb", 3400000 -> "3.4 Mb".
std::string distance_label(uint64_t bp);

// genes: null, or a table of the genome's assembly (GRCh38); template_is_1aoi
// names the histone chains (1AOI: A-H are H3, H4, H2A, H2B twice).
Description describe(const Genome& g, const frame::PickResult& p, const GeneTable* genes, bool template_is_1aoi = true);

}  // namespace st::app
