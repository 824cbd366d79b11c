// Means of a track over genome elements (prefix sums + binary search),
// majority colours, percentiles and the bins of a colour scale.
#include "core/track/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace st::track {
namespace {

constexpr size_t kNamedInNote = 3;  // chromosome names a note lists
// A level's colour-scale percentiles are taken from the means of at most
// this many of its elements (an even stride through them): a 30 M nucleosome level's ends
// come out within a thousandth of a percentile of the exact ones.
constexpr size_t kPercentileSample = size_t{1} << 21;


// Cumulative value x bp and covered bp at each interval boundary of one chromosome.
struct Prefix {
    std::vector<double> sum;
    std::vector<uint64_t> covered;
    explicit Prefix(const ChromIntervals& c) : sum(c.size() + 1, 0.0), covered(c.size() + 1, 0) {
        for (size_t k = 0; k < c.size(); ++k) {
            const uint32_t len = c.end[k] - c.start[k];
            sum[k + 1] = sum[k] + static_cast<double>(c.value[k]) * len;
            covered[k + 1] = covered[k] + len;
        }
    }
};

// The intervals [first, last) of c that overlap [a, b).
std::pair<size_t, size_t> overlapping(const ChromIntervals& c, uint32_t a, uint32_t b) {
    const size_t i = static_cast<size_t>(std::upper_bound(c.end.begin(), c.end.end(), a) - c.end.begin());
    const size_t j = static_cast<size_t>(std::lower_bound(c.start.begin(), c.start.end(), b) - c.start.begin());
    return {i, std::max(i, j)};
}

// Where the last query's overlap began and ended: elements come in genomic
// order, so the next query usually moves these forward by a step or two.
struct Cursor {
    size_t i = 0, j = 0;
    uint32_t a = 0, b = 0;
};

// overlapping(c, a, b), walking on from the cursor while queries go forward.
std::pair<size_t, size_t> overlapping_from(const ChromIntervals& c, uint32_t a, uint32_t b, Cursor& k) {
    constexpr size_t kWalk = 8;  // steps before a binary search pays
    if (a < k.a || b < k.b) k = {};
    size_t i = k.i, steps = 0;
    while (i < c.size() && c.end[i] <= a && steps++ < kWalk) ++i;
    if (i < c.size() && c.end[i] <= a) i = static_cast<size_t>(std::upper_bound(c.end.begin() + static_cast<ptrdiff_t>(i), c.end.end(), a) - c.end.begin());
    size_t j = std::max(i, k.j);
    steps = 0;
    while (j < c.size() && c.start[j] < b && steps++ < kWalk) ++j;
    if (j < c.size() && c.start[j] < b) j = static_cast<size_t>(std::lower_bound(c.start.begin() + static_cast<ptrdiff_t>(j), c.start.end(), b) - c.start.begin());
    k = {i, j, a, b};
    return {i, j};
}

float mean_over(const ChromIntervals& c, const Prefix& p, uint32_t a, uint32_t b, Cursor& cursor) {
    const auto [i, j] = overlapping_from(c, a, b, cursor);
    if (i == j) return std::numeric_limits<float>::quiet_NaN();
    double sum = p.sum[j] - p.sum[i];
    int64_t cov = static_cast<int64_t>(p.covered[j] - p.covered[i]);
    if (c.start[i] < a) {
        sum -= static_cast<double>(c.value[i]) * (a - c.start[i]);
        cov -= a - c.start[i];
    }
    if (c.end[j - 1] > b) {
        sum -= static_cast<double>(c.value[j - 1]) * (c.end[j - 1] - b);
        cov -= c.end[j - 1] - b;
    }
    return cov > 0 ? static_cast<float>(sum / static_cast<double>(cov)) : std::numeric_limits<float>::quiet_NaN();
}

uint32_t majority_over(const ChromIntervals& c, uint32_t a, uint32_t b, std::vector<std::pair<uint32_t, uint64_t>>& tally) {
    const auto [i, j] = overlapping(c, a, b);
    tally.clear();
    for (size_t k = i; k < j; ++k) {
        const uint64_t bp = std::min(b, c.end[k]) - std::max(a, c.start[k]);
        auto it = std::find_if(tally.begin(), tally.end(), [&](const auto& e) { return e.first == c.rgb[k]; });
        if (it == tally.end()) tally.emplace_back(c.rgb[k], bp);
        else it->second += bp;
    }
    if (tally.empty()) return kNoColour;
    return std::max_element(tally.begin(), tally.end(), [](const auto& x, const auto& y) { return x.second < y.second; })->first;
}

// Calls f(chromosome's intervals or null, element index, genomic range) for every element of level l, chromosome by chromosome.
template <class F>
void for_each_element(const Genome& g, LevelId l, const Track& t, F&& f) {
    if (!g.has(l)) return;
    for (uint32_t c = 0; c < g.chromosomes.size(); ++c) {
        const ChromIntervals* ci = t.find(g.chromosomes[c].name);
        const Range r = descendants(g, LevelId::Chromosome, c, l);
        f(ci, c, r);
    }
}

uint32_t rgb_distance(uint32_t x, uint32_t y) {
    auto d = [&](int s) { const int a = static_cast<int>((x >> s) & 255u) - static_cast<int>((y >> s) & 255u); return static_cast<uint32_t>(a * a); };
    return d(16) + d(8) + d(0);
}

}  // namespace

std::vector<uint32_t> track_colours(const Track& t, uint32_t limit) {
    std::map<uint32_t, uint64_t> bp;
    for (const auto& c : t.chroms)
        for (size_t k = 0; k < c.rgb.size(); ++k) bp[c.rgb[k]] += c.end[k] - c.start[k];
    std::vector<std::pair<uint32_t, uint64_t>> byc(bp.begin(), bp.end());
    std::stable_sort(byc.begin(), byc.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<uint32_t> out;
    for (size_t k = 0; k < std::min<size_t>(byc.size(), limit); ++k) out.push_back(byc[k].first);
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

// Calls f(i, mean) for every stride-th element of level l that the track covers.
template <class F>
void visit_means(const Genome& g, LevelId l, const Track& t, size_t stride, F&& f) {
    std::map<const ChromIntervals*, Prefix> prefixes;
    size_t n = 0;
    for_each_element(g, l, t, [&](const ChromIntervals* ci, uint32_t, Range r) {
        if (!ci || ci->size() == 0) {
            n += r.size();
            return;
        }
        auto it = prefixes.find(ci);
        if (it == prefixes.end()) it = prefixes.emplace(ci, Prefix(*ci)).first;
        Cursor cursor;
        for (uint32_t i = r.begin; i < r.end; ++i) {
            if (n++ % stride != 0) continue;
            const Range gr = genomic_range(g, l, i);
            const float m = mean_over(*ci, it->second, gr.begin, gr.end, cursor);
            if (std::isfinite(m)) f(i, m);
        }
    });
}

}  // namespace

std::vector<float> level_means(const Genome& g, LevelId l, const Track& t) {
    std::vector<float> out(g.has(l) ? g.level(l).size() : 0, std::numeric_limits<float>::quiet_NaN());
    if (t.kind != TrackKind::Values) return out;
    visit_means(g, l, t, 1, [&](uint32_t i, float m) { out[i] = m; });
    return out;
}

std::vector<uint32_t> level_colours(const Genome& g, LevelId l, const Track& t) {
    std::vector<uint32_t> out(g.has(l) ? g.level(l).size() : 0, kNoColour);
    if (t.kind != TrackKind::Colours) return out;
    std::vector<std::pair<uint32_t, uint64_t>> tally;
    for_each_element(g, l, t, [&](const ChromIntervals* ci, uint32_t, Range r) {
        if (!ci) return;
        for (uint32_t i = r.begin; i < r.end; ++i) {
            const Range gr = genomic_range(g, l, i);
            out[i] = majority_over(*ci, gr.begin, gr.end, tally);
        }
    });
    return out;
}

double percentile(std::span<const float> values, double p) {
    std::vector<float> v;
    v.reserve(values.size());
    for (float x : values)
        if (std::isfinite(x)) v.push_back(x);
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
    const auto k = static_cast<size_t>(std::floor(rank));
    std::nth_element(v.begin(), v.begin() + static_cast<ptrdiff_t>(k), v.end());
    const double a = v[k];
    if (k + 1 >= v.size()) return a;
    const double b = *std::min_element(v.begin() + static_cast<ptrdiff_t>(k) + 1, v.end());
    return a + (b - a) * (rank - static_cast<double>(k));
}

std::string unmatched_note(const Genome& g, const Track& t) {
    std::set<std::string> have;
    for (const auto& c : g.chromosomes) have.insert(c.name);
    size_t intervals = 0;
    std::vector<std::string> missing;
    for (const auto& c : t.chroms) {
        bool found = false;
        for (const auto& n : have) found |= t.find(n) == &c;
        if (found) continue;
        intervals += c.size();
        missing.push_back(c.name);
    }
    if (missing.empty()) return "";
    std::string names;
    for (size_t k = 0; k < std::min(missing.size(), kNamedInNote); ++k) names += (k ? ", " : "") + missing[k];
    if (missing.size() > kNamedInNote) names += ", ...";
    return fmt::format("track {}: {} intervals on {} chromosome{} this genome lacks ({}) skipped", t.name, intervals, missing.size(),
                       missing.size() == 1 ? "" : "s", names);
}

LevelBins bin_level(const Genome& g, LevelId l, const Track& t, const ScaleSpec& s, uint32_t bins) {
    LevelBins out;
    out.level = l;
    out.bins = std::clamp<uint32_t>(bins, 1, 255);
    if (t.kind == TrackKind::Colours) {
        const auto colours = level_colours(g, l, t);
        out.colours = track_colours(t, out.bins);
        out.bins = static_cast<uint32_t>(out.colours.size());
        out.bin.resize(colours.size(), kMissingBin);
        for (size_t i = 0; i < colours.size(); ++i) {
            if (colours[i] == kNoColour) continue;
            ++out.covered;
            auto it = std::lower_bound(out.colours.begin(), out.colours.end(), colours[i]);
            if (it != out.colours.end() && *it == colours[i]) {
                out.bin[i] = static_cast<uint8_t>(it - out.colours.begin());
                continue;
            }
            size_t best = 0;
            for (size_t k = 1; k < out.colours.size(); ++k)
                if (rgb_distance(out.colours[k], colours[i]) < rgb_distance(out.colours[best], colours[i])) best = k;
            out.bin[i] = static_cast<uint8_t>(best);
        }
        return out;
    }
    // The ends from a stride sample of the elements' means, then each element's bin in one more pass (no array of means).
    const size_t n = g.has(l) ? g.level(l).size() : 0;
    if (s.absolute) {
        out.lo = s.lo, out.hi = s.hi;
    } else {
        std::vector<float> sample;
        const size_t stride = std::max<size_t>(1, (n + kPercentileSample - 1) / kPercentileSample);
        visit_means(g, l, t, stride, [&](uint32_t, float m) { sample.push_back(m); });
        out.lo = percentile(sample, s.lo);
        out.hi = percentile(sample, s.hi);
    }
    out.bin.assign(n, kMissingBin);
    const double span = out.hi - out.lo, scale = span > 0 ? out.bins / span : 0.0, top = out.bins - 1;
    const auto middle = static_cast<uint8_t>(out.bins / 2);
    visit_means(g, l, t, 1, [&](uint32_t i, float m) {
        ++out.covered;
        out.bin[i] = span > 0 ? static_cast<uint8_t>(std::clamp(std::floor((m - out.lo) * scale), 0.0, top)) : middle;
    });
    return out;
}

}  // namespace st::track
