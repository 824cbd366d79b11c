// P(s) and radial order of a genome (see genome_stats.hpp for the definitions).
#include "core/analysis/genome_stats.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/util/rng.hpp"

namespace st::analysis {

double typical_length(const Genome& g, LevelId l) {
    const size_t n = g.level(l).size();
    if (n == 0) return 0;
    const size_t stride = std::max<size_t>(1, n / 4096);
    std::vector<uint32_t> len;
    for (size_t i = 0; i < n; i += stride) len.push_back(genomic_range(g, l, static_cast<uint32_t>(i)).size());
    std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
    return len[len.size() / 2];
}

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

struct Beads {
    std::vector<double> x, y, z;
    std::vector<uint32_t> bin;          // genomic bin (start / bead_bp)
    std::vector<size_t> copy_begin;     // beads of copy c: [copy_begin[c], copy_begin[c+1])
};

Beads make_beads(const Genome& g, LevelId l, uint32_t bead_bp) {
    Beads b;
    const Level& lv = g.level(l);
    b.copy_begin.push_back(0);
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
        const Range r = descendants(g, LevelId::Chromosome, c, l);
        uint32_t cur = std::numeric_limits<uint32_t>::max();
        double sx = 0, sy = 0, sz = 0;
        int n = 0;
        auto flush = [&] {
            if (n == 0) return;
            b.x.push_back(sx / n);
            b.y.push_back(sy / n);
            b.z.push_back(sz / n);
            b.bin.push_back(cur);
            sx = sy = sz = 0;
            n = 0;
        };
        for (uint32_t i = r.begin; i < r.end; ++i) {
            const uint32_t bin = lv.start[i] / bead_bp;
            if (bin != cur) {
                flush();
                cur = bin;
            }
            sx += lv.pos[i].x;
            sy += lv.pos[i].y;
            sz += lv.pos[i].z;
            ++n;
        }
        flush();
        b.copy_begin.push_back(b.x.size());
    }
    return b;
}

// Pairs and contacts per separation (in beads) of one set of anchors.
struct PairCounts {
    std::vector<uint64_t> pairs, contacts;  // index: separation in bins
    uint64_t anchors = 0;
};

// Log bins of the separations and the slope over the fit range.
struct Binned {
    std::vector<ContactBin> bins;
    double slope = 0, intercept = 0;
    int fit_bins = 0;
};

Binned bin_and_fit(const PairCounts& at, const std::vector<int>& bin_of, int nbins, const ContactOptions& o) {
    std::vector<uint64_t> pairs(nbins, 0), contacts(nbins, 0);
    std::vector<double> log_sum(nbins, 0);
    for (size_t d = 1; d < at.pairs.size(); ++d) {
        if (at.pairs[d] == 0) continue;
        const int k = bin_of[d];
        pairs[k] += at.pairs[d];
        contacts[k] += at.contacts[d];
        log_sum[k] += static_cast<double>(at.pairs[d]) * std::log(static_cast<double>(d));
    }
    Binned out;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int k = 0; k < nbins; ++k) {
        if (pairs[k] == 0) continue;
        ContactBin cb;
        cb.s_min_bp = std::ceil(std::pow(10.0, static_cast<double>(k) / o.bins_per_decade) - 1e-9) * o.bead_bp;
        cb.s_max_bp = std::ceil(std::pow(10.0, static_cast<double>(k + 1) / o.bins_per_decade) - 1e-9) * o.bead_bp;
        cb.s_bp = std::exp(log_sum[k] / static_cast<double>(pairs[k])) * o.bead_bp;
        cb.pairs = pairs[k];
        cb.contacts = contacts[k];
        out.bins.push_back(cb);
        if (cb.s_bp >= o.fit_min_bp && cb.s_bp <= o.fit_max_bp && cb.contacts > 0) {
            const double x = std::log(cb.s_bp), y = std::log(cb.p());
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
            ++m;
        }
    }
    out.fit_bins = m;
    const double den = m * sxx - sx * sx;
    out.slope = m >= 2 && den > 0 ? (m * sxy - sx * sy) / den : std::numeric_limits<double>::quiet_NaN();
    out.intercept = m >= 2 && den > 0 ? (sy - out.slope * sx) / m : std::numeric_limits<double>::quiet_NaN();
    return out;
}

}  // namespace

ContactProbability contact_probability(const Genome& g, const ContactOptions& o) {
    if (o.bead_bp == 0 || o.bins_per_decade <= 0)
        throw std::invalid_argument("contact probability: bead size and bins per decade must be positive");
    ContactProbability out;
    // The coarsest level fine enough for the beads.
    bool found = false;
    for (int k = 1; k < g.level_count && !found; ++k) {
        const auto l = static_cast<LevelId>(k);
        const double len = typical_length(g, l);
        if (len > 0 && len <= o.bead_bp) {
            out.level = l;
            out.elements_per_bead = std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(o.bead_bp / len)));
            found = true;
        }
    }
    if (!found) throw std::invalid_argument("contact probability: no level has elements of at most the bead size");
    const Beads b = make_beads(g, out.level, o.bead_bp);
    out.beads = b.x.size();
    const size_t copies = g.chromosomes.size();

    // Contact radius from the median step between beads of consecutive bins.
    std::vector<double> steps;
    uint32_t max_sep = 0;
    for (size_t c = 0; c < copies; ++c) {
        const size_t lo = b.copy_begin[c], hi = b.copy_begin[c + 1];
        if (hi > lo) max_sep = std::max(max_sep, b.bin[hi - 1] - b.bin[lo]);
        for (size_t i = lo; i + 1 < hi; ++i)
            if (b.bin[i + 1] == b.bin[i] + 1) {
                const double dx = b.x[i + 1] - b.x[i], dy = b.y[i + 1] - b.y[i], dz = b.z[i + 1] - b.z[i];
                steps.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
            }
    }
    if (steps.empty()) throw std::invalid_argument("contact probability: no chromosome has two consecutive beads");
    out.median_step_nm = median(std::move(steps));
    out.contact_radius_nm = o.contact_radius_nm > 0 ? o.contact_radius_nm : o.contact_radius_factor * out.median_step_nm;
    const double r2 = out.contact_radius_nm * out.contact_radius_nm;

    // Separation (in bins) -> log bin.
    std::vector<int> bin_of(max_sep + 1, -1);
    int nbins = 0;
    for (uint32_t d = 1; d <= max_sep; ++d) {
        bin_of[d] = static_cast<int>(std::floor(std::log10(static_cast<double>(d)) * o.bins_per_decade + 1e-9));
        nbins = bin_of[d] + 1;
    }
    PairCounts all{std::vector<uint64_t>(max_sep + 1, 0), std::vector<uint64_t>(max_sep + 1, 0), 0};
    // Per chromosome name (copies pooled), in order of first appearance.
    std::vector<std::string> names;
    std::vector<PairCounts> per_name;
    std::vector<size_t> name_of(copies, 0);
    if (o.per_chromosome)
        for (size_t c = 0; c < copies; ++c) {
            const auto it = std::find(names.begin(), names.end(), g.chromosomes[c].name);
            name_of[c] = static_cast<size_t>(it - names.begin());
            if (it == names.end()) {
                names.push_back(g.chromosomes[c].name);
                per_name.push_back(PairCounts{std::vector<uint64_t>(max_sep + 1, 0), std::vector<uint64_t>(max_sep + 1, 0), 0});
            }
        }

    for (size_t c = 0; c < copies; ++c) {
        const size_t lo = b.copy_begin[c], hi = b.copy_begin[c + 1], n = hi - lo;
        if (n < 2) continue;
        // Anchors: a partial Fisher-Yates shuffle, seeded per copy.
        Rng rng(o.seed * 0x9E3779B97F4A7C15ull + c * 104729 + 17);
        std::vector<size_t> idx(n);
        std::iota(idx.begin(), idx.end(), lo);
        const size_t na = std::min<size_t>(n, o.anchors_per_copy);
        for (size_t a = 0; a < na; ++a) {
            const size_t j = a + static_cast<size_t>(rng.uniform() * static_cast<double>(n - a));
            std::swap(idx[a], idx[std::min(j, n - 1)]);
        }
        PairCounts* own = o.per_chromosome ? &per_name[name_of[c]] : nullptr;
        all.anchors += na;
        if (own) own->anchors += na;
        for (size_t a = 0; a < na; ++a) {
            const size_t i = idx[a];
            const double ax = b.x[i], ay = b.y[i], az = b.z[i];
            const uint32_t abin = b.bin[i];
            for (size_t j = lo; j < hi; ++j) {
                if (j == i) continue;
                const uint32_t d = b.bin[j] > abin ? b.bin[j] - abin : abin - b.bin[j];
                if (d == 0) continue;
                const double dx = b.x[j] - ax, dy = b.y[j] - ay, dz = b.z[j] - az;
                const bool hit = dx * dx + dy * dy + dz * dz < r2;
                ++all.pairs[d];
                all.contacts[d] += hit;
                if (own) {
                    ++own->pairs[d];
                    own->contacts[d] += hit;
                }
            }
        }
    }
    out.anchors = all.anchors;
    Binned whole = bin_and_fit(all, bin_of, nbins, o);
    out.bins = std::move(whole.bins);
    out.slope = whole.slope;
    out.intercept = whole.intercept;
    out.fit_bins = whole.fit_bins;
    for (size_t k = 0; k < names.size(); ++k) {
        Binned one = bin_and_fit(per_name[k], bin_of, nbins, o);
        out.chromosomes.push_back({names[k], per_name[k].anchors, std::move(one.bins), one.slope, one.intercept, one.fit_bins});
    }
    return out;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
    const size_t n = a.size();
    if (n != b.size() || n < 2) return std::numeric_limits<double>::quiet_NaN();
    auto ranks = [n](const std::vector<double>& v) {
        std::vector<size_t> idx(n);
        std::iota(idx.begin(), idx.end(), size_t{0});
        std::sort(idx.begin(), idx.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
        std::vector<double> r(n);
        for (size_t i = 0; i < n;) {
            size_t j = i;
            while (j + 1 < n && v[idx[j + 1]] == v[idx[i]]) ++j;
            const double avg = 0.5 * static_cast<double>(i + j);
            for (size_t k = i; k <= j; ++k) r[idx[k]] = avg;
            i = j + 1;
        }
        return r;
    };
    const auto ra = ranks(a), rb = ranks(b);
    const double mean = 0.5 * static_cast<double>(n - 1);
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < n; ++i) {
        sab += (ra[i] - mean) * (rb[i] - mean);
        saa += (ra[i] - mean) * (ra[i] - mean);
        sbb += (rb[i] - mean) * (rb[i] - mean);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : std::numeric_limits<double>::quiet_NaN();
}

RadialOrder radial_order(const Genome& g, const std::map<std::string, double>& genes_per_mb,
                         const RadialOptions& o) {
    RadialOrder out;
    out.level = std::min(o.level, g.finest());
    if (out.level == LevelId::Chromosome && g.level_count > 1) out.level = LevelId::Locus;
    const Level& lv = g.level(out.level);
    if (lv.size() == 0) return out;
    std::vector<double> r(lv.size());
    for (size_t i = 0; i < lv.size(); ++i) {
        const Vec3 p = lv.pos[i];
        r[i] = std::sqrt(double{p.x} * p.x + double{p.y} * p.y + double{p.z} * p.z);
    }
    {
        std::vector<double> s = r;
        const double q = std::clamp(o.percentile, 0.0, 1.0) * static_cast<double>(s.size() - 1);
        const auto k = static_cast<size_t>(std::llround(q));
        std::nth_element(s.begin(), s.begin() + k, s.end());
        out.scale_nm = s[k];
    }
    if (!(out.scale_nm > 0)) return out;
    std::vector<double> dens, minus_r;
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
        const auto it = genes_per_mb.find(g.chromosomes[c].name);
        if (it == genes_per_mb.end()) continue;
        const Range rg = out.level == LevelId::Chromosome ? Range{c, c + 1}
                                                          : descendants(g, LevelId::Chromosome, c, out.level);
        if (rg.size() == 0) continue;
        double s = 0;
        for (uint32_t i = rg.begin; i < rg.end; ++i) s += r[i];
        CopyRadius cr{c, s / rg.size() / out.scale_nm, it->second};
        out.copies.push_back(cr);
        dens.push_back(cr.gene_density);
        minus_r.push_back(-cr.mean_radius);
    }
    out.rho = spearman(dens, minus_r);
    return out;
}

RadialOfValues radial_of_top(const Genome& g, LevelId level, std::span<const float> values, double scale_nm,
                             double top_fraction) {
    const Level& lv = g.level(level);
    if (values.size() != lv.size())
        throw std::invalid_argument(fmt::format("{} values for the {} elements of the {} level", values.size(), lv.size(),
                                                level_name(level)));
    std::vector<float> finite;
    finite.reserve(values.size());
    for (float v : values)
        if (std::isfinite(v)) finite.push_back(v);
    if (finite.empty()) throw std::invalid_argument(fmt::format("no element of the {} level has a value", level_name(level)));
    const auto k = static_cast<size_t>(std::ceil((1.0 - std::clamp(top_fraction, 0.0, 1.0)) * static_cast<double>(finite.size() - 1) - 1e-9));
    std::nth_element(finite.begin(), finite.begin() + static_cast<long>(k), finite.end());
    RadialOfValues out;
    out.threshold = finite[k];
    double top = 0, all = 0;
    for (size_t i = 0; i < lv.size(); ++i) {
        if (!std::isfinite(values[i])) continue;
        const Vec3 p = lv.pos[i];
        const double r = std::sqrt(double{p.x} * p.x + double{p.y} * p.y + double{p.z} * p.z) / scale_nm;
        all += r;
        ++out.with_value;
        if (values[i] >= out.threshold) top += r, ++out.top;
    }
    out.top_mean = top / static_cast<double>(out.top);
    out.all_mean = all / static_cast<double>(out.with_value);
    return out;
}

std::map<std::string, double> count_genes(std::string_view table) {
    std::map<std::string, double> out;
    size_t pos = 0;
    while (pos < table.size()) {
        size_t eol = table.find('\n', pos);
        if (eol == std::string_view::npos) eol = table.size();
        const std::string_view line = table.substr(pos, eol - pos);
        pos = eol + 1;
        if (line.empty() || line[0] == '#' || line.substr(0, 5) == "chrom") continue;
        const size_t tab = line.find('\t');
        std::string_view name = line.substr(0, tab);
        if (!name.empty() && name.back() == '\r') name.remove_suffix(1);
        if (!name.empty()) out[std::string(name)] += 1;
    }
    return out;
}

std::map<std::string, double> genes_per_mb(const Genome& g, const std::map<std::string, double>& gene_counts) {
    std::map<std::string, double> out;
    for (const auto& c : g.chromosomes) {
        if (out.count(c.name) || c.length == 0) continue;
        const auto it = gene_counts.find(c.name);
        if (it != gene_counts.end()) out[c.name] = it->second / (static_cast<double>(c.length) / 1e6);
    }
    return out;
}

}  // namespace st::analysis
