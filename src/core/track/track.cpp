// Track: lookup by chromosome name, and the sort that makes a reader's
// intervals non-overlapping.
#include "core/track/track.hpp"

#include <algorithm>
#include <cstring>

namespace st::track {
namespace {

std::string_view without_chr(std::string_view s) { return s.starts_with("chr") ? s.substr(3) : s; }

// FNV-1a over bytes, folded into h.
uint64_t fnv(uint64_t h, const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

// Paints intervals in order into a sorted, non-overlapping list: a new one
// replaces what it covers of the earlier ones.
void paint(std::vector<RawInterval>& out, const RawInterval& iv) {
    std::vector<RawInterval> tails;  // parts of earlier intervals beyond the new one's end
    while (!out.empty() && out.back().end > iv.start) {
        RawInterval b = out.back();
        out.pop_back();
        if (b.end > iv.end) tails.push_back({std::max(b.start, iv.end), b.end, b.value, b.rgb, b.order});
        if (b.start < iv.start) out.push_back({b.start, iv.start, b.value, b.rgb, b.order});
        if (b.start < iv.start) break;  // everything before it ends at or before iv.start
    }
    out.push_back(iv);
    std::sort(tails.begin(), tails.end(), [](const RawInterval& a, const RawInterval& b) { return a.start < b.start; });
    out.insert(out.end(), tails.begin(), tails.end());
}

}  // namespace

const ChromIntervals* Track::find(std::string_view chrom) const {
    auto it = std::lower_bound(chroms.begin(), chroms.end(), chrom, [](const ChromIntervals& c, std::string_view n) { return c.name < n; });
    if (it != chroms.end() && it->name == chrom) return &*it;
    for (const auto& c : chroms)
        if (without_chr(c.name) == without_chr(chrom)) return &c;
    return nullptr;
}

size_t Track::interval_count() const {
    size_t n = 0;
    for (const auto& c : chroms) n += c.size();
    return n;
}

void finish_track(Track& t, std::vector<std::pair<std::string, std::vector<RawInterval>>> by_chrom) {
    std::sort(by_chrom.begin(), by_chrom.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    t.chroms.clear();
    uint64_t h = 0xcbf29ce484222325ull;
    h = fnv(h, t.source.data(), t.source.size());
    for (auto& [name, ivs] : by_chrom) {
        std::stable_sort(ivs.begin(), ivs.end(), [](const RawInterval& a, const RawInterval& b) {
            return a.start != b.start ? a.start < b.start : a.order < b.order;
        });
        std::vector<RawInterval> flat;
        flat.reserve(ivs.size());
        for (const RawInterval& iv : ivs) {
            if (iv.end <= iv.start) continue;
            if (!flat.empty() && flat.back().end > iv.start) paint(flat, iv);
            else flat.push_back(iv);
        }
        ChromIntervals c;
        c.name = name;
        c.start.reserve(flat.size());
        c.end.reserve(flat.size());
        for (const RawInterval& iv : flat) {
            c.start.push_back(iv.start);
            c.end.push_back(iv.end);
            if (t.kind == TrackKind::Values) c.value.push_back(iv.value);
            else c.rgb.push_back(iv.rgb);
        }
        h = fnv(h, name.data(), name.size());
        h = fnv(h, c.start.data(), c.start.size() * sizeof(uint32_t));
        h = fnv(h, c.end.data(), c.end.size() * sizeof(uint32_t));
        h = fnv(h, c.value.data(), c.value.size() * sizeof(float));
        h = fnv(h, c.rgb.data(), c.rgb.size() * sizeof(uint32_t));
        t.chroms.push_back(std::move(c));
    }
    t.identity = h;
}

}  // namespace st::track
