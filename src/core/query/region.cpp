// Region parsing and the elements of a level in a region (see region.hpp).
#include "core/query/region.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "core/app/search.hpp"
#include "core/io/text.hpp"

namespace st::query {
namespace {

bool has_unit(std::string_view s) {
    s = io::trim(s);
    return !s.empty() && std::isalpha(static_cast<unsigned char>(s.back()));
}

// The unit letters at the end of "55.2Mb" ("Mb"), to give "55.0" in "55.0-55.2Mb" the same.
std::string_view unit_of(std::string_view s) {
    s = io::trim(s);
    size_t i = s.size();
    while (i > 0 && std::isalpha(static_cast<unsigned char>(s[i - 1]))) --i;
    return s.substr(i);
}

struct Span {
    int64_t begin = 0, end = 0;
    bool point = false;
};

// "55,000,000", "55,000,000-55,200,000", "55.0-55.2Mb".
Span parse_span(std::string_view pos, std::string_view text) {
    Span s;
    const size_t dash = pos.find('-');
    if (dash == std::string_view::npos) {
        s.begin = app::parse_bp(pos);
        s.end = s.begin + 1;
        s.point = true;
        return s;
    }
    std::string a(io::trim(pos.substr(0, dash)));
    const std::string_view b = pos.substr(dash + 1);
    if (!has_unit(a) && has_unit(b)) a += unit_of(b);
    s.begin = app::parse_bp(a);
    s.end = app::parse_bp(b);
    if (s.begin >= s.end)
        throw std::invalid_argument(fmt::format("'{}': the range must start before it ends ({} >= {})", text,
                                                app::with_commas(static_cast<uint64_t>(s.begin)),
                                                app::with_commas(static_cast<uint64_t>(s.end))));
    return s;
}

// Every copy of `name`, or copy `copy` only.
std::vector<uint32_t> copies_of(const Genome& g, const std::string& name, int copy) {
    std::vector<uint32_t> out;
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c)
        if (g.chromosomes[c].name == name && (copy < 0 || g.chromosomes[c].copy_index == copy)) out.push_back(c);
    std::sort(out.begin(), out.end(), [&](uint32_t a, uint32_t b) {
        return g.chromosomes[a].copy_index < g.chromosomes[b].copy_index;
    });
    return out;
}

void check_inside(const Genome& g, const RegionSet& rs, const Region& r) {
    const Chromosome& c = g.chromosomes[r.chromosome];
    if (r.end > c.length)
        throw std::invalid_argument(fmt::format("'{}': {} lies outside {}#{} ({} bp)", rs.text,
                                                region_label(g, r, rs.point), c.name, c.copy_index,
                                                app::with_commas(c.length)));
}

}  // namespace

std::string region_label(const Genome& g, const Region& r, bool point) {
    const Chromosome& c = g.chromosomes[r.chromosome];
    if (point) return fmt::format("{}#{}:{}", c.name, c.copy_index, app::with_commas(r.begin));
    return fmt::format("{}#{}:{}-{}", c.name, c.copy_index, app::with_commas(r.begin), app::with_commas(r.end));
}

RegionSet parse_region(std::string_view text, const Genome& g, const app::GeneTable& genes) {
    RegionSet rs;
    rs.text = std::string(io::trim(text));
    const std::string_view q = rs.text;
    if (q.empty()) throw std::invalid_argument("a region is empty (e.g. chr7:55,000,000-55,200,000 or EGFR)");
    const size_t colon = q.find(':');
    std::string_view head = q.substr(0, colon);
    int copy = -1;
    if (const size_t hash = head.find('#'); hash != std::string_view::npos) {
        const auto c = io::parse_uint(head.substr(hash + 1));
        if (!c || *c > 0xFFFF)
            throw std::invalid_argument(fmt::format("'{}': the copy after # is a number from 0 (chr7#1 is the second copy)", q));
        copy = static_cast<int>(*c);
        head = head.substr(0, hash);
    }
    rs.every_copy = copy < 0;
    rs.chromosome = app::chromosome_name(head, g);
    Span span;
    bool whole = colon == std::string_view::npos;
    if (rs.chromosome.empty()) {
        if (colon != std::string_view::npos)
            throw std::invalid_argument(fmt::format("'{}': this genome has no chromosome '{}'", q, head));
        const app::Gene* gene = genes.find(head);
        if (!gene) throw std::invalid_argument(fmt::format("'{}': no chromosome or gene of that name in this genome", q));
        if (!app::is_grch38(g.assembly))
            throw std::invalid_argument(fmt::format("'{}': genes are placed from the GRCh38 gene table, but this genome is {}; give its range instead",
                                                    q, g.assembly));
        rs.chromosome = app::chromosome_name(gene->chrom, g);
        if (rs.chromosome.empty())
            throw std::invalid_argument(fmt::format("'{}': {} lies on {}, which this genome does not have", q, gene->symbol, gene->chrom));
        rs.gene = gene->symbol;
        span = {gene->start, std::max<int64_t>(gene->end, int64_t{gene->start} + 1), false};
        whole = false;
    } else if (!whole) {
        span = parse_span(q.substr(colon + 1), q);
    }
    rs.point = span.point;
    const std::vector<uint32_t> cs = copies_of(g, rs.chromosome, copy);
    if (cs.empty()) throw std::invalid_argument(fmt::format("'{}': {} has no copy #{} in this genome", q, rs.chromosome, copy));
    for (uint32_t c : cs) {
        Region r{c, 0, g.chromosomes[c].length};
        if (!whole) {
            if (span.end > int64_t{0xFFFFFFFF})
                throw std::invalid_argument(fmt::format("'{}': {} lies outside {}", q, app::with_commas(static_cast<uint64_t>(span.end)), rs.chromosome));
            r.begin = static_cast<uint32_t>(span.begin);
            r.end = static_cast<uint32_t>(span.end);
            check_inside(g, rs, r);
        }
        rs.copies.push_back(r);
    }
    return rs;
}

double parse_length_nm(std::string_view text) {
    const auto v = io::parse_with_unit(text, {{"nm", 1}, {"um", 1e3}, {"\xc2\xb5m", 1e3}, {"mm", 1e6}});
    if (!v || !std::isfinite(*v) || !(*v > 0))
        throw std::invalid_argument(fmt::format("'{}' is not a length (e.g. 300nm, 0.3um or 300)", text));
    return *v;
}

Range elements_in(const Genome& g, LevelId l, const Region& r) {
    if (!g.has(l) || r.chromosome >= g.chromosomes.size()) return {};
    if (l == LevelId::Chromosome) {
        const Range c = genomic_range(g, l, r.chromosome);
        return c.begin < r.end && r.begin < c.end ? Range{r.chromosome, r.chromosome + 1} : Range{};
    }
    const Range all = descendants(g, LevelId::Chromosome, r.chromosome, l);
    const auto& st = g.level(l).start;
    // First element that ends after r.begin: the last starting at or before it, if it reaches past.
    auto it = std::upper_bound(st.begin() + all.begin, st.begin() + all.end, r.begin);
    uint32_t lo = static_cast<uint32_t>(it - st.begin());
    if (lo > all.begin && genomic_range(g, l, lo - 1).end > r.begin) --lo;
    const auto jt = std::lower_bound(st.begin() + lo, st.begin() + all.end, r.end);
    const uint32_t hi = static_cast<uint32_t>(jt - st.begin());
    return lo < hi ? Range{lo, hi} : Range{};
}

}  // namespace st::query
