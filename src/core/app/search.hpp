// The focus panel's search box: "chr7:55,000,000", "chr7#1:55.2Mb",
// "chr7:55,000,000-55,020,000" (its middle), "chr7", or a gene symbol
// ("TP53", any case). GL-free.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/app/genes.hpp"
#include "core/model/genome.hpp"
#include "core/plan/plan.hpp"

namespace st::app {

struct SearchHit {
    plan::FocusSpec spec;  // a chromosome copy that g has, and a position inside it (or -1)
    std::string label;     // what was found, e.g. "TP53 (tumor protein p53), chr17:7,661,779"
    uint32_t begin = 0, end = 0;  // the region: the range typed, the gene, one base, or the whole chromosome
    bool copy_given = false;      // "chr7#1": only that copy (a gene or a bare chromosome name: every copy)
    bool gene = false;            // found by symbol
};

// Throws std::invalid_argument with a message a user can act on: an
// unknown gene or chromosome, a position past the chromosome's end, a gene
// table of another assembly than the genome's.
SearchHit search(std::string_view text, const Genome& g, const GeneTable& genes);

// A region to highlight (--highlight): search's hit as the chromosome, the
// copy typed (-1: every copy, as for a gene or a bare chromosome name) and
// its range. Throws std::invalid_argument as search does.
struct Region {
    std::string chromosome;
    int copy = -1;
    uint32_t begin = 0, end = 0;
    std::string label;
};
Region find_region(std::string_view text, const Genome& g, const GeneTable& genes);

// The genome's name for a chromosome the user typed ("chr7", "7", "Chr7");
// "" when the genome has none of that name.
std::string chromosome_name(std::string_view typed, const Genome& g);

// "55,000,000" / "55000000" / "55.2Mb" / "120kb" -> bp; throws std::invalid_argument.
int64_t parse_bp(std::string_view text);
// 55000000 -> "55,000,000".
std::string with_commas(uint64_t v);

}  // namespace st::app
