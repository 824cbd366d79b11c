// Queries and invariant checks on the genome model.
#include "core/model/genome.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace st {

float distance(Vec3 a, Vec3 b) {
    const Vec3 d = a - b;
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

std::string_view level_name(LevelId l) {
    switch (l) {
        case LevelId::Chromosome: return "chromosome";
        case LevelId::Locus: return "locus";
        case LevelId::Fiber: return "fiber";
        case LevelId::Nucleosome: return "nucleosome";
    }
    return "?";
}

std::optional<LevelId> level_from_name(std::string_view name) {
    for (int i = 0; i < kLevelCount; ++i)
        if (level_name(static_cast<LevelId>(i)) == name) return static_cast<LevelId>(i);
    return std::nullopt;
}

std::string_view copy_name(Copy c) {
    switch (c) {
        case Copy::Maternal: return "maternal";
        case Copy::Paternal: return "paternal";
        case Copy::Unknown: return "unknown";
    }
    return "?";
}

template <class T>
static size_t bytes_of(const Array<T>& v) {
    return v.bytes();
}

size_t Level::resident_bytes() const {
    return bytes_of(pos) + bytes_of(radius) + bytes_of(start) + bytes_of(end) + bytes_of(parent) +
           bytes_of(child_begin);
}

size_t Genome::resident_bytes() const {
    size_t n = sizeof(Genome) + assembly.capacity();
    for (const auto& c : chromosomes) n += sizeof(Chromosome) + c.name.capacity();
    for (const auto& l : levels) n += l.resident_bytes();
    for (const auto& b : bounds) n += bytes_of(b.centre) + bytes_of(b.radius);
    return n;
}

static int idx(LevelId l) { return static_cast<int>(l); }

std::optional<LevelId> Genome::first_generated() const {
    for (int k = 0; k < level_count; ++k)
        if (origin[k].generated) return static_cast<LevelId>(k);
    return std::nullopt;
}

Range genomic_range(const Genome& g, LevelId l, uint32_t i) {
    const Level& lv = g.level(l);
    const uint32_t s = lv.start[i];
    if (!lv.end.empty()) return {s, lv.end[i]};
    // Contiguous level: the end is the next sibling's start, or the parent's end.
    if (l == LevelId::Chromosome) return {s, g.chromosomes[i].length};
    const uint32_t p = lv.parent[i];
    if (i + 1 < lv.size() && lv.parent[i + 1] == p) return {s, lv.start[i + 1]};
    return {s, genomic_range(g, static_cast<LevelId>(idx(l) - 1), p).end};
}

uint32_t ancestor(const Genome& g, LevelId l, uint32_t i, LevelId at) {
    for (int k = idx(l); k > idx(at); --k) i = g.levels[k].parent[i];
    return i;
}

Range children(const Genome& g, LevelId l, uint32_t i) {
    const Level& lv = g.level(l);
    if (lv.child_begin.empty()) return {0, 0};
    return {lv.child_begin[i], lv.child_begin[i + 1]};
}

Range descendants(const Genome& g, LevelId of, uint32_t i, LevelId l) {
    Range r{i, i + 1};
    for (int k = idx(of); k < idx(l); ++k) {
        const Level& lv = g.levels[k];
        if (lv.child_begin.empty() || r.begin == r.end) return {0, 0};
        r = {lv.child_begin[r.begin], lv.child_begin[r.end]};
    }
    return r;
}

std::optional<uint32_t> prev_on_chain(const Genome& g, LevelId l, uint32_t i) {
    if (i == 0 || l == LevelId::Chromosome) return std::nullopt;
    if (chromosome_of(g, l, i - 1) != chromosome_of(g, l, i)) return std::nullopt;
    return i - 1;
}

std::optional<uint32_t> next_on_chain(const Genome& g, LevelId l, uint32_t i) {
    if (l == LevelId::Chromosome || i + 1 >= g.level(l).size()) return std::nullopt;
    if (chromosome_of(g, l, i + 1) != chromosome_of(g, l, i)) return std::nullopt;
    return i + 1;
}

std::optional<uint32_t> find_chromosome(const Genome& g, std::string_view name,
                                        uint16_t copy_index) {
    for (uint32_t i = 0; i < g.chromosomes.size(); ++i) {
        const auto& c = g.chromosomes[i];
        if (c.name == name && c.copy_index == copy_index) return i;
    }
    return std::nullopt;
}

std::optional<uint32_t> element_at(const Genome& g, uint32_t chrom, uint32_t bp, LevelId l) {
    if (!g.has(l) || chrom >= g.chromosomes.size()) return std::nullopt;
    uint32_t i = chrom;
    const Range cr = genomic_range(g, LevelId::Chromosome, chrom);
    if (bp < cr.begin || bp >= cr.end) return std::nullopt;
    for (int k = 0; k < idx(l); ++k) {
        const Range c = children(g, static_cast<LevelId>(k), i);
        if (c.begin == c.end) return std::nullopt;
        const auto& st = g.levels[k + 1].start;
        // Last child whose start is <= bp.
        auto it = std::upper_bound(st.begin() + c.begin, st.begin() + c.end, bp);
        if (it == st.begin() + c.begin) return std::nullopt;
        i = static_cast<uint32_t>(it - st.begin() - 1);
        if (bp >= genomic_range(g, static_cast<LevelId>(k + 1), i).end) return std::nullopt;
    }
    return i;
}

void compute_bounds(Genome& g) {
    for (auto& b : g.bounds) b = {};
    if (g.level_count == 0) return;
    // Bottom-up: a parent's sphere encloses its own sphere and its children's.
    for (int k = g.level_count - 2; k >= 0; --k) {
        const Level& lv = g.levels[k];
        const Level& fine = g.levels[k + 1];
        auto& out = g.bounds[k];
        out.centre.resize(lv.size());
        out.radius.resize(lv.size());
        const bool fine_is_leaf = (k + 1 == g.level_count - 1);
        for (uint32_t i = 0; i < lv.size(); ++i) {
            const Vec3 c = lv.pos[i];
            float r = lv.radius_of(i);
            for (uint32_t j = lv.child_begin[i]; j < lv.child_begin[i + 1]; ++j) {
                const Vec3 cc = fine_is_leaf ? fine.pos[j] : g.bounds[k + 1].centre[j];
                const float cr = fine_is_leaf ? fine.radius_of(j) : g.bounds[k + 1].radius[j];
                r = std::max(r, distance(c, cc) + cr);
            }
            out.centre[i] = c;
            out.radius[i] = r;
        }
    }
}

std::string validate(const Genome& g) {
    if (g.level_count < 1 || g.level_count > kLevelCount) return "level count out of range";
    if (g.chromosomes.size() != g.levels[0].size())
        return "chromosome table and chromosome level differ in size";
    for (int k = 0; k < g.level_count; ++k) {
        const Level& lv = g.levels[k];
        const auto name = level_name(static_cast<LevelId>(k));
        const size_t n = lv.size();
        if (lv.start.size() != n) return fmt::format("{} level: start array size", name);
        if (!lv.radius.empty() && lv.radius.size() != n)
            return fmt::format("{} level: radius array size", name);
        if (!lv.end.empty() && lv.end.size() != n)
            return fmt::format("{} level: end array size", name);
        if (k == 0 && lv.end.empty()) return "chromosome level needs explicit ends";
        if (k > 0 && lv.parent.size() != n) return fmt::format("{} level: parent array size", name);
        if (k + 1 < g.level_count) {
            const Level& fine = g.levels[k + 1];
            if (lv.child_begin.size() != n + 1)
                return fmt::format("{} level: child_begin size", name);
            if (lv.child_begin.front() != 0 || lv.child_begin.back() != fine.size())
                return fmt::format("{} level: child ranges do not cover the finer level", name);
            for (uint32_t i = 0; i < n; ++i) {
                if (lv.child_begin[i] > lv.child_begin[i + 1])
                    return fmt::format("{} {}: child range decreasing", name, i);
                const Range pr = genomic_range(g, static_cast<LevelId>(k), i);
                uint32_t prev_end = pr.begin;
                for (uint32_t j = lv.child_begin[i]; j < lv.child_begin[i + 1]; ++j) {
                    if (fine.parent[j] != i)
                        return fmt::format("{} {}: parent mismatch", level_name(static_cast<LevelId>(k + 1)), j);
                    const Range cr = genomic_range(g, static_cast<LevelId>(k + 1), j);
                    if (cr.begin < prev_end || cr.end <= cr.begin || cr.end > pr.end)
                        return fmt::format("{} {}: range [{}, {}) not ordered inside parent [{}, {})",
                                           level_name(static_cast<LevelId>(k + 1)), j, cr.begin,
                                           cr.end, pr.begin, pr.end);
                    prev_end = cr.end;
                }
            }
        } else if (!lv.child_begin.empty()) {
            return fmt::format("{} level: finest level has child ranges", name);
        }
        for (uint32_t i = 0; i < n; ++i) {
            const Vec3 p = lv.pos[i];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                return fmt::format("{} {}: position not finite", name, i);
            if (!(lv.radius_of(i) > 0) || !std::isfinite(lv.radius_of(i)))
                return fmt::format("{} {}: radius not positive", name, i);
        }
    }
    return {};
}

Box bounding_box(const Genome& g) {
    Box b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    if (g.level_count == 0) return {};
    const Level& lv = g.levels[g.level_count - 1];
    for (uint32_t i = 0; i < lv.size(); ++i) {
        const Vec3 p = lv.pos[i];
        const float r = lv.radius_of(i);
        b.lo = {std::min(b.lo.x, p.x - r), std::min(b.lo.y, p.y - r), std::min(b.lo.z, p.z - r)};
        b.hi = {std::max(b.hi.x, p.x + r), std::max(b.hi.y, p.y + r), std::max(b.hi.z, p.z + r)};
    }
    if (lv.size() == 0) return {};
    return b;
}

}  // namespace st

namespace st {

std::string finish_levels(Genome& g) {
    for (int k = 0; k < g.level_count; ++k) {
        Level& lv = g.levels[k];
        const size_t n = lv.size();
        const auto name = level_name(static_cast<LevelId>(k));
        if (k + 1 < g.level_count) {
            const Level& fine = g.levels[k + 1];
            lv.child_begin.assign(n + 1, 0);
            uint32_t prev = 0;
            for (uint32_t j = 0; j < fine.size(); ++j) {
                const uint32_t p = fine.parent[j];
                if (p >= n || p < prev)
                    return fmt::format("{} {}: parent {} out of order", level_name(static_cast<LevelId>(k + 1)), j, p);
                prev = p;
                ++lv.child_begin[p + 1];
            }
            for (size_t i = 0; i < n; ++i) lv.child_begin[i + 1] += lv.child_begin[i];
        } else {
            lv.child_begin.clear();
        }
        if (!lv.radius.empty()) {
            const float r0 = lv.radius[0];
            if (std::all_of(lv.radius.begin(), lv.radius.end(), [&](float r) { return r == r0; })) {
                lv.uniform_radius = r0;
                lv.radius.clear();
                lv.radius.shrink_to_fit();
            }
        }
        if (k > 0 && !lv.end.empty()) {
            if (lv.end.size() != n) return fmt::format("{} level: end array size", name);
            bool contiguous = true;
            for (uint32_t i = 0; i < n && contiguous; ++i) {
                const bool last = (i + 1 == n) || lv.parent[i + 1] != lv.parent[i];
                if (!last) {
                    contiguous = lv.end[i] == lv.start[i + 1];
                } else {
                    // The parent's range comes from the coarser level alone.
                    const auto pl = static_cast<LevelId>(k - 1);
                    contiguous = lv.end[i] == genomic_range(g, pl, lv.parent[i]).end;
                }
            }
            if (contiguous) {
                lv.end.clear();
                lv.end.shrink_to_fit();
            }
        }
    }
    return {};
}

}  // namespace st
