#include "core/app/search.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "core/io/text.hpp"

namespace st::app {
namespace {

std::string lower(std::string_view s) {
    std::string l(s);
    for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return l;
}

}  // namespace

std::string chromosome_name(std::string_view typed, const Genome& g) {
    const std::string t = lower(typed);
    for (const auto& c : g.chromosomes) {
        const std::string n = lower(c.name);
        if (n == t || (n.starts_with("chr") && n.substr(3) == t) || ("chr" + t) == n) return c.name;
    }
    return "";
}

std::string with_commas(uint64_t v) {
    std::string s = std::to_string(v);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
    return s;
}

int64_t parse_bp(std::string_view text) {
    const auto v = io::parse_with_unit(text, {{"mb", 1e6}, {"kb", 1e3}, {"bp", 1}, {"m", 1e6}, {"k", 1e3}}, ",_");
    if (!v || *v < 0 || !std::isfinite(*v)) throw std::invalid_argument(fmt::format("'{}' is not a position (e.g. 55,000,000 or 55.2Mb)", text));
    return static_cast<int64_t>(std::llround(*v));
}

SearchHit search(std::string_view text, const Genome& g, const GeneTable& genes) {
    const std::string_view q = io::trim(text);
    if (q.empty()) throw std::invalid_argument("type a position (chr7:55,000,000) or a gene (TP53)");
    // chromosome[#copy][:position[-end]]
    const size_t colon = q.find(':');
    std::string_view head = q.substr(0, colon);
    uint16_t copy = 0;
    bool copy_given = false;
    if (const size_t hash = head.find('#'); hash != std::string_view::npos) {
        const auto c = io::parse_uint(head.substr(hash + 1));
        if (!c || *c > 0xFFFF) throw std::invalid_argument(fmt::format("'{}': the copy after # is a number (chr7#1 is the second copy)", q));
        copy = static_cast<uint16_t>(*c);
        copy_given = true;
        head = head.substr(0, hash);
    }
    const std::string name = chromosome_name(head, g);
    if (!name.empty()) {
        SearchHit hit;
        hit.spec.chromosome = name;
        hit.spec.copy_index = copy;
        if (!find_chromosome(g, name, copy))
            throw std::invalid_argument(fmt::format("{} has no copy #{} in this genome", name, copy));
        std::string where = copy_given ? fmt::format("{}#{}", name, copy) : name;
        hit.copy_given = copy_given;
        hit.end = g.chromosomes[*find_chromosome(g, name, copy)].length;
        if (colon != std::string_view::npos) {
            std::string_view pos = q.substr(colon + 1);
            int64_t bp = 0;
            if (const size_t dash = pos.find('-'); dash != std::string_view::npos) {
                const int64_t a = parse_bp(pos.substr(0, dash)), b = parse_bp(pos.substr(dash + 1));
                if (b < a) throw std::invalid_argument(fmt::format("'{}': the range ends before it starts", q));
                bp = (a + b) / 2;
                hit.begin = static_cast<uint32_t>(std::min<int64_t>(a, hit.end));
                hit.end = static_cast<uint32_t>(std::min<int64_t>(std::max(b, a + 1), hit.end));
            } else {
                bp = parse_bp(pos);
            }
            const auto& chrom = g.chromosomes[*find_chromosome(g, name, copy)];
            if (bp >= static_cast<int64_t>(chrom.length))
                throw std::invalid_argument(fmt::format("{}:{} is past the end of {} ({} bp)", where, with_commas(static_cast<uint64_t>(bp)),
                                                        name, with_commas(chrom.length)));
            hit.spec.bp = bp;
            if (pos.find('-') == std::string_view::npos) hit.begin = static_cast<uint32_t>(bp), hit.end = static_cast<uint32_t>(bp + 1);
            where += ":" + with_commas(static_cast<uint64_t>(bp));
        }
        hit.label = where;
        return hit;
    }
    if (colon != std::string_view::npos || copy_given)
        throw std::invalid_argument(fmt::format("'{}': this genome has no chromosome '{}'", q, head));
    const Gene* gene = genes.find(q);
    if (!gene) {
        const auto close = genes.complete(q, 3);
        std::string hint;
        for (const Gene* c : close) hint += (hint.empty() ? "; did you mean " : ", ") + c->symbol;
        throw std::invalid_argument(fmt::format("no chromosome or gene '{}'{}", q, hint));
    }
    if (!genes.fits(g.assembly))
        throw std::invalid_argument(fmt::format("{} is placed from the GRCh38 gene table, but this genome is {}; type its position instead",
                                                gene->symbol, g.assembly));
    const std::string cname = chromosome_name(gene->chrom, g);
    if (cname.empty()) throw std::invalid_argument(fmt::format("{} lies on {}, which this genome does not have", gene->symbol, gene->chrom));
    SearchHit hit;
    hit.spec.chromosome = cname;
    hit.spec.copy_index = copy;
    const auto& chrom = g.chromosomes[*find_chromosome(g, cname, 0)];
    if (gene->start >= chrom.length)
        throw std::invalid_argument(fmt::format("{} ({}:{}) lies past the end of this genome's {}", gene->symbol, gene->chrom,
                                                with_commas(gene->start + 1ull), cname));
    hit.spec.bp = gene->start;
    hit.gene = true;
    hit.begin = gene->start;
    hit.end = std::min(gene->end, chrom.length);
    hit.label = fmt::format("{}{}, {}:{}-{}", gene->symbol, gene->description.empty() ? "" : " (" + gene->description + ")", cname,
                            with_commas(gene->start + 1ull), with_commas(gene->end));
    return hit;
}

Region find_region(std::string_view text, const Genome& g, const GeneTable& genes) {
    const SearchHit hit = search(text, g, genes);
    Region r;
    r.begin = hit.begin;
    r.end = hit.end;
    const std::string where = hit.copy_given ? fmt::format("{}#{}", hit.spec.chromosome, hit.spec.copy_index) : hit.spec.chromosome;
    const uint32_t length = g.chromosomes[*find_chromosome(g, hit.spec.chromosome, hit.spec.copy_index)].length;
    r.label = hit.gene                                   ? hit.label
              : hit.begin == 0 && hit.end == length      ? where
              : hit.end == hit.begin + 1                 ? fmt::format("{}:{}", where, with_commas(hit.begin))
                                                         : fmt::format("{}:{}-{}", where, with_commas(hit.begin), with_commas(hit.end));
    r.chromosome = hit.spec.chromosome;
    r.copy = hit.copy_given ? hit.spec.copy_index : -1;
    return r;
}

}  // namespace st::app
