#include "core/app/genes.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <cctype>
#include <fmt/format.h>
#include <stdexcept>

#include "core/io/error.hpp"
#include "core/io/text.hpp"
#include "core/util/embedded_data.hpp"

namespace st::app {
namespace {

std::string upper(std::string_view s) {
    std::string u(s);
    for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return u;
}

// Splits a tab-separated line into at most n fields.
std::vector<std::string_view> fields(std::string_view line, size_t n) {
    std::vector<std::string_view> out;
    while (out.size() + 1 < n) {
        const size_t tab = line.find('\t');
        if (tab == std::string_view::npos) break;
        out.push_back(line.substr(0, tab));
        line.remove_prefix(tab + 1);
    }
    out.push_back(io::trim(line));
    return out;
}

uint32_t to_u32(std::string_view s, size_t line_no, const char* what) {
    const auto v = io::parse_uint(s);
    if (!v || *v > 0xFFFFFFFFu) throw std::invalid_argument(fmt::format("line {}: {} '{}' is not a position", line_no, what, s));
    return static_cast<uint32_t>(*v);
}

uint32_t to_u32_at(std::string_view s, const std::string& file, size_t line_no, const char* what) {
    const auto v = io::parse_uint(s);
    if (!v || *v > 0xFFFFFFFFu) throw io::InputError(file, line_no, fmt::format("{} '{}' is not a position", what, s));
    return static_cast<uint32_t>(*v);
}

// The value of a GTF attribute (key "value"; ...), or "".
std::string gtf_attribute(std::string_view attrs, std::string_view key) {
    size_t at = 0;
    while ((at = attrs.find(key, at)) != std::string_view::npos) {
        const bool starts = at == 0 || attrs[at - 1] == ' ' || attrs[at - 1] == ';' || attrs[at - 1] == '\t';
        size_t v = at + key.size();
        at = v;
        if (!starts || v >= attrs.size() || attrs[v] != ' ') continue;
        while (v < attrs.size() && attrs[v] == ' ') ++v;
        if (v < attrs.size() && attrs[v] == '"') {
            const size_t close = attrs.find('"', v + 1);
            return std::string(attrs.substr(v + 1, (close == std::string_view::npos ? attrs.size() : close) - v - 1));
        }
        const size_t end = attrs.find(';', v);
        return std::string(io::trim(attrs.substr(v, (end == std::string_view::npos ? attrs.size() : end) - v)));
    }
    return "";
}

size_t tab_fields(std::string_view line, std::array<std::string_view, 5>& out) {
    size_t n = 0;
    while (n < out.size()) {
        const size_t tab = line.find('\t');
        out[n++] = io::trim(line.substr(0, tab));
        if (tab == std::string_view::npos) break;
        line.remove_prefix(tab + 1);
    }
    return n;
}

}  // namespace

bool is_grch38(std::string_view assembly) {
    const std::string a = upper(assembly);
    return a.empty() || a == "HG38" || a == "GRCH38";
}

GeneTable GeneTable::parse(std::string_view text) {
    GeneTable t;
    std::string_view line;
    size_t line_no = 0;
    while (io::next_line(text, line)) {
        ++line_no;
        line = io::trim(line);
        if (line.empty() || line.front() == '#' || line.starts_with("chrom\t")) continue;
        const auto f = fields(line, 6);
        if (f.size() < 4) throw std::invalid_argument(fmt::format("line {}: expected chrom, start, end, symbol", line_no));
        Gene g;
        g.chrom = std::string(f[0]);
        const uint32_t start1 = to_u32(f[1], line_no, "start");
        g.start = start1 > 0 ? start1 - 1 : 0;
        g.end = std::max(g.start + 1, to_u32(f[2], line_no, "end"));
        g.symbol = std::string(f[3]);
        if (f.size() > 5) g.description = std::string(f[5]);
        g.rank = static_cast<uint32_t>(t.genes_.size());
        t.genes_.push_back(std::move(g));
    }
    t.index();
    t.assembly_ = "GRCh38";
    return t;
}

void GeneTable::index() {
    const auto n = static_cast<uint32_t>(genes_.size());
    by_symbol_.resize(n);
    by_position_.resize(n);
    for (uint32_t i = 0; i < n; ++i) by_symbol_[i] = by_position_[i] = i;
    std::vector<std::string> keys(n);
    for (uint32_t i = 0; i < n; ++i) keys[i] = upper(genes_[i].symbol);
    // Equal symbols keep table order, so the most cited one is found first.
    std::stable_sort(by_symbol_.begin(), by_symbol_.end(), [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
    symbol_keys_.reserve(n);
    for (uint32_t i : by_symbol_) symbol_keys_.push_back(std::move(keys[i]));
    std::sort(by_position_.begin(), by_position_.end(), [&](uint32_t a, uint32_t b) {
        const Gene &x = genes_[a], &y = genes_[b];
        return x.chrom != y.chrom ? x.chrom < y.chrom : x.start < y.start;
    });
    // The largest end so far along each chromosome: bounds how near the genes left of a position can be.
    max_end_.resize(n);
    for (uint32_t k = 0; k < n; ++k) {
        const Gene& g = genes_[by_position_[k]];
        const bool same = k > 0 && genes_[by_position_[k - 1]].chrom == g.chrom;
        max_end_[k] = same ? std::max(max_end_[k - 1], g.end) : g.end;
    }
}

GeneTable GeneTable::from_genes(std::vector<Gene> genes, std::string assembly) {
    GeneTable t;
    t.genes_ = std::move(genes);
    for (size_t i = 0; i < t.genes_.size(); ++i) t.genes_[i].rank = static_cast<uint32_t>(i);
    t.assembly_ = std::move(assembly);
    t.index();
    return t;
}

GeneTable GeneTable::parse_gtf(std::string_view text, const std::string& name) {
    std::vector<Gene> genes;
    std::map<std::string, size_t, std::less<>> by_id;
    std::string_view line;
    size_t line_no = 0;
    while (io::next_line(text, line)) {
        ++line_no;
        line = io::trim(line);
        if (line.empty() || line.front() == '#') continue;
        const auto f = fields(line, 9);
        if (f.size() < 9) throw io::InputError(name, line_no, "expected 9 tab-separated GTF columns");
        const uint32_t start1 = to_u32_at(f[3], name, line_no, "start"), end1 = to_u32_at(f[4], name, line_no, "end");
        if (start1 == 0 || end1 < start1) throw io::InputError(name, line_no, fmt::format("start {} and end {} are not a 1-based range", start1, end1));
        const std::string id = gtf_attribute(f[8], "gene_id");
        if (id.empty()) continue;  // not a gene's row
        auto it = by_id.find(id);
        if (it == by_id.end()) {
            Gene g;
            g.chrom = std::string(f[0]);
            g.start = start1 - 1;
            g.end = end1;
            g.symbol = gtf_attribute(f[8], "gene_name");
            if (g.symbol.empty()) g.symbol = id;
            g.description = gtf_attribute(f[8], "gene_biotype");
            if (g.description.empty()) g.description = gtf_attribute(f[8], "gene_type");
            by_id.emplace(id, genes.size());
            genes.push_back(std::move(g));
            continue;
        }
        Gene& g = genes[it->second];
        g.start = std::min(g.start, start1 - 1);
        g.end = std::max(g.end, end1);
    }
    if (genes.empty()) throw io::InputError(name, 0, "no gene in the GTF file (no row with a gene_id attribute)");
    return from_genes(std::move(genes), "");
}

GeneTable GeneTable::parse_bed(std::string_view text, const std::string& name) {
    std::vector<Gene> genes;
    std::string_view line;
    size_t line_no = 0;
    while (io::next_line(text, line)) {
        ++line_no;
        line = io::trim(line);
        if (line.empty() || line.front() == '#' || line.starts_with("track") || line.starts_with("browser")) continue;
        std::array<std::string_view, 5> f{};
        const size_t n = line.find('\t') != std::string_view::npos ? tab_fields(line, f) : io::split_fields(line, f.data(), f.size());
        if (n < 4) throw io::InputError(name, line_no, "expected chrom, start, end, name (BED with a name column)");
        Gene g;
        g.chrom = std::string(f[0]);
        g.start = to_u32_at(f[1], name, line_no, "start");
        g.end = to_u32_at(f[2], name, line_no, "end");
        if (g.end < g.start) throw io::InputError(name, line_no, fmt::format("end {} is before start {}", g.end, g.start));
        g.end = std::max(g.end, g.start + 1);
        g.symbol = std::string(f[3]);
        genes.push_back(std::move(g));
    }
    if (genes.empty()) throw io::InputError(name, 0, "no gene in the BED file");
    return from_genes(std::move(genes), "");
}

GeneTable GeneTable::parse_user(std::string_view text, const std::string& name) {
    std::string_view probe = text, line;
    while (io::next_line(probe, line)) {
        line = io::trim(line);
        if (line.empty() || line.front() == '#' || line.starts_with("track") || line.starts_with("browser")) continue;
        return fields(line, 9).size() == 9 && line.find("gene_id") != std::string_view::npos ? parse_gtf(text, name) : parse_bed(text, name);
    }
    throw io::InputError(name, 0, "no gene in the file (expected GTF or BED with a name column)");
}

const GeneTable& GeneTable::builtin() {
    static const GeneTable t = parse(embedded::genes_grch38_tsv());
    return t;
}

const Gene* GeneTable::find(std::string_view symbol) const {
    const std::string key = upper(io::trim(symbol));
    const auto it = std::lower_bound(symbol_keys_.begin(), symbol_keys_.end(), key);
    if (it == symbol_keys_.end() || *it != key) return nullptr;
    return &genes_[by_symbol_[static_cast<size_t>(it - symbol_keys_.begin())]];
}

std::vector<const Gene*> GeneTable::complete(std::string_view prefix, size_t limit) const {
    const std::string key = upper(io::trim(prefix));
    std::vector<const Gene*> out;
    if (key.empty()) return out;
    for (auto it = std::lower_bound(symbol_keys_.begin(), symbol_keys_.end(), key); it != symbol_keys_.end() && it->starts_with(key); ++it)
        out.push_back(&genes_[by_symbol_[static_cast<size_t>(it - symbol_keys_.begin())]]);
    // The exact match first (they sort first: the key is their prefix), then the most cited.
    const auto exact = static_cast<ptrdiff_t>(std::find_if(out.begin(), out.end(), [&](const Gene* g) { return g->symbol.size() != key.size(); }) -
                                              out.begin());
    std::stable_sort(out.begin() + exact, out.end(), [](const Gene* a, const Gene* b) { return a->rank < b->rank; });
    if (out.size() > limit) out.resize(limit);
    return out;
}

std::vector<NearGene> GeneTable::nearest(std::string_view chrom, uint32_t begin, uint32_t end, size_t limit) const {
    end = std::max(end, begin + 1);
    auto lo = std::lower_bound(by_position_.begin(), by_position_.end(), chrom,
                               [&](uint32_t i, std::string_view c) { return genes_[i].chrom < c; });
    auto hi = std::upper_bound(lo, by_position_.end(), chrom,
                               [&](std::string_view c, uint32_t i) { return c < genes_[i].chrom; });
    auto distance = [&](const Gene& g) -> uint32_t { return end <= g.start ? g.start - end + 1 : begin >= g.end ? begin - g.end + 1 : 0; };
    auto before = [](const NearGene& a, const NearGene& b) {
        return a.distance_bp != b.distance_bp ? a.distance_bp < b.distance_bp : a.gene->rank < b.gene->rank;
    };
    // Candidates: every gene that could be among the `limit` nearest. Right
    // of the range (start >= end) distances grow with the start; left of
    // it, no gene at or before k is nearer than begin - max_end_[k] + 1. The
    // scan stops where a bound exceeds the limit-th smallest distance seen.
    std::vector<NearGene> out;
    if (limit == 0 || lo == hi) return out;
    const auto split = std::lower_bound(lo, hi, end, [&](uint32_t i, uint32_t e) { return genes_[i].start < e; });
    std::vector<uint32_t> kth;  // max-heap of the `limit` smallest distances seen
    auto seen = [&](uint32_t d) {
        if (kth.size() < limit) {
            kth.push_back(d);
            std::push_heap(kth.begin(), kth.end());
        } else if (d < kth.front()) {
            std::pop_heap(kth.begin(), kth.end());
            kth.back() = d;
            std::push_heap(kth.begin(), kth.end());
        }
    };
    auto beyond = [&](uint32_t bound) { return kth.size() == limit && bound > kth.front(); };
    for (auto it = split; it != hi; ++it) {
        const uint32_t d = distance(genes_[*it]);
        if (beyond(d)) break;
        out.push_back({&genes_[*it], d});
        seen(d);
    }
    for (auto it = split; it != lo;) {
        --it;
        const uint32_t max_end = max_end_[static_cast<size_t>(it - by_position_.begin())];
        if (beyond(begin >= max_end ? begin - max_end + 1 : 0)) break;
        const uint32_t d = distance(genes_[*it]);
        out.push_back({&genes_[*it], d});
        seen(d);
    }
    const size_t k = std::min(limit, out.size());
    std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(k), out.end(), before);
    out.resize(k);
    return out;
}

Cytobands Cytobands::parse(std::string_view text) {
    Cytobands c;
    std::string_view line;
    size_t line_no = 0;
    while (io::next_line(text, line)) {
        ++line_no;
        line = io::trim(line);
        if (line.empty() || line.front() == '#') continue;
        const auto f = fields(line, 5);
        if (f.size() < 5) throw std::invalid_argument(fmt::format("line {}: expected chrom, start, end, name, stain", line_no));
        if (c.chroms_.empty() || c.chroms_.back().first != f[0]) c.chroms_.emplace_back(std::string(f[0]), std::vector<Cytoband>{});
        c.chroms_.back().second.push_back(
            {to_u32(f[1], line_no, "start"), to_u32(f[2], line_no, "end"), std::string(f[3]), std::string(f[4])});
    }
    return c;
}

const Cytobands& Cytobands::builtin() {
    static const Cytobands c = parse(embedded::hg38_cytobands());
    return c;
}

const std::vector<Cytoband>& Cytobands::of(std::string_view chrom) const {
    static const std::vector<Cytoband> none;
    for (const auto& [name, bands] : chroms_)
        if (name == chrom) return bands;
    return none;
}

std::string Cytobands::band_at(std::string_view chrom, uint32_t bp) const {
    for (const Cytoband& b : of(chrom))
        if (bp >= b.start && bp < b.end) return b.name;
    return "";
}

float Cytobands::shade(std::string_view stain) {
    if (stain.starts_with("gpos")) {
        const auto v = io::parse_uint(stain.substr(4));
        return v ? 1.0f - 0.85f * static_cast<float>(*v) / 100.0f : 0.3f;
    }
    if (stain == "acen") return 0.55f;
    if (stain == "gvar" || stain == "stalk") return 0.7f;
    return 0.95f;  // gneg
}

}  // namespace st::app
