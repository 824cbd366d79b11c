#include "core/app/describe.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/app/search.hpp"

namespace st::app {
namespace {

constexpr size_t kNearestGenes = 3;
constexpr const char* kHistone1aoi[4] = {"H3", "H4", "H2A", "H2B"};

const char* element_name(uint8_t z) {
    switch (z) {
        case 1: return "hydrogen";
        case 6: return "carbon";
        case 7: return "nitrogen";
        case 8: return "oxygen";
        case 15: return "phosphorus";
        case 16: return "sulfur";
        default: return "atom";
    }
}

const char* element_symbol(uint8_t z) {
    switch (z) {
        case 1: return "H";
        case 6: return "C";
        case 7: return "N";
        case 8: return "O";
        case 15: return "P";
        case 16: return "S";
        default: return "?";
    }
}

std::string histone_label(int chain, bool is_1aoi) {
    if (chain < 0) return "histone";
    if (is_1aoi) return fmt::format("histone {} (chain {})", kHistone1aoi[chain % 4], static_cast<char>('A' + chain));
    return fmt::format("histone protein chain {}", chain + 1);
}

}  // namespace

std::string copy_label(const Genome& g, uint32_t c) {
    const Chromosome& ch = g.chromosomes[c];
    if (ch.copy != Copy::Unknown) return fmt::format("{} ({})", ch.name, copy_name(ch.copy));
    const bool several = find_chromosome(g, ch.name, 1).has_value();
    return several ? fmt::format("{} #{}", ch.name, ch.copy_index) : ch.name;
}

std::string range_label(const std::string& chrom, Range bp) {
    if (bp.end <= bp.begin + 1) return fmt::format("{}:{}", chrom, with_commas(bp.begin + 1ull));
    return fmt::format("{}:{}-{}", chrom, with_commas(bp.begin + 1ull), with_commas(bp.end));
}

std::string distance_label(uint64_t bp) {
    if (bp < 1000) return fmt::format("{} bp", bp);
    if (bp < 1000000) return fmt::format("{:.3g} kb", static_cast<double>(bp) / 1e3);
    return fmt::format("{:.3g} Mb", static_cast<double>(bp) / 1e6);
}

Description describe(const Genome& g, const frame::PickResult& p, const GeneTable* genes, bool is_1aoi) {
    Description d;
    if (!p.hit()) return d;
    const Chromosome& ch = g.chromosomes[p.chromosome];
    d.title = copy_label(g, p.chromosome);
    const Range r = genomic_range(g, p.level, p.element);
    using W = frame::PickResult::What;
    Range focus_bp = r;
    switch (p.what) {
        case W::Element:
            if (p.level == LevelId::Chromosome)
                d.lines.push_back(fmt::format("chromosome, {} bp", with_commas(ch.length)));
            else
                d.lines.push_back(fmt::format("{} {}: {}", level_name(p.level), with_commas(p.element), range_label(ch.name, r)));
            break;
        case W::Linker:
            d.lines.push_back(fmt::format("linker DNA after nucleosome {} ({}){}", with_commas(p.element), range_label(ch.name, r),
                                          p.base ? fmt::format(", base {}", p.base) : ""));
            focus_bp = {r.end, r.end + 1};
            break;
        case W::HistoneCore:
            d.lines.push_back(fmt::format("{} of nucleosome {}: {}", histone_label(p.histone_chain, is_1aoi), with_commas(p.element),
                                          range_label(ch.name, r)));
            break;
        case W::Nucleotide:
        case W::Atom: {
            const std::string base = fmt::format("{} at {}, strand {} ({})", p.base ? std::string(1, p.base) : "nucleotide",
                                                 range_label(ch.name, {p.bp, p.bp + 1}), p.strand + 1, p.strand == 0 ? "+" : "-");
            if (p.what == W::Nucleotide) {
                d.lines.push_back("base " + base);
            } else if (p.histone) {
                d.lines.push_back(fmt::format("{} atom ({}) of {}", element_symbol(p.atomic_number), element_name(p.atomic_number),
                                              histone_label(p.histone_chain, is_1aoi)));
            } else {
                d.lines.push_back(fmt::format("{} atom ({}) of base {}", element_symbol(p.atomic_number), element_name(p.atomic_number), base));
            }
            d.lines.push_back(fmt::format("nucleosome {}: {}", with_commas(p.element), range_label(ch.name, r)));
            if (!p.histone) focus_bp = {p.bp, p.bp + 1};
            break;
        }
        case W::None: break;
    }
    if (genes && genes->size() > 0) {
        const auto near = genes->nearest(ch.name, focus_bp.begin, focus_bp.end, kNearestGenes);
        std::string s;
        for (const auto& n : near)
            s += fmt::format("{}{} ({})", s.empty() ? "" : ", ", n.gene->symbol, n.distance_bp == 0 ? "overlaps" : distance_label(n.distance_bp));
        if (!s.empty()) d.lines.push_back("nearest genes: " + s);
    }
    return d;
}

}  // namespace st::app
