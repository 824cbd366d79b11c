// The genome model: a hierarchy of positioned elements (chromosome > locus >
// fiber > nucleosome), stored as one flat array per level and attribute.
// Plain data, no GL, no I/O. Everything else in ScaleTrotter reads this.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/array.hpp"

namespace st {

struct Vec3 {
    float x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
float distance(Vec3 a, Vec3 b);

// Data levels, coarse to fine. A genome holds a prefix of them: a .3dg file
// has chromosome and locus only, the built-in genome has all four.
enum class LevelId : uint8_t { Chromosome = 0, Locus = 1, Fiber = 2, Nucleosome = 3 };
inline constexpr int kLevelCount = 4;
std::string_view level_name(LevelId l);
std::optional<LevelId> level_from_name(std::string_view name);

inline constexpr uint32_t kNoParent = 0xFFFFFFFFu;

// One level of the hierarchy. Element i of this level has its children at
// [child_begin[i], child_begin[i+1]) of the next finer level; siblings are
// contiguous, so a chromosome or a strand of fibers is an index range.
struct Level {
    Array<Vec3> pos;            // centre in nm, nucleus frame
    Array<float> radius;        // nm; empty: every element has uniform_radius
    float uniform_radius = 0;
    Array<uint32_t> start;      // genomic start, 0-based, on its chromosome
    Array<uint32_t> end;        // exclusive end; empty: ranges are contiguous
                                      // (end = next sibling's start, last = parent's end)
    Array<uint32_t> parent;     // index into the coarser level; empty for chromosomes
    Array<uint32_t> child_begin;  // size()+1 entries when a finer level exists

    size_t size() const { return pos.size(); }
    float radius_of(size_t i) const { return radius.empty() ? uniform_radius : radius[i]; }
    size_t resident_bytes() const;
};

enum class Copy : uint8_t { Maternal = 0, Paternal = 1, Unknown = 2 };
std::string_view copy_name(Copy c);

struct Chromosome {
    std::string name;  // "chr1".."chr22", "chrX", "chrY" (or a file's own name)
    Copy copy = Copy::Unknown;
    uint16_t copy_index = 0;  // 0, 1, ... among chromosomes of the same name
    uint32_t length = 0;      // bp; end of the chromosome-level element's range
};

// Where a level's elements came from when ScaleTrotter made them rather than
// read them: detail filled in below a file's finest level (synth/fill.hpp).
struct LevelOrigin {
    bool generated = false;
    std::string method;  // e.g. "fractal-globule fill v1", shown with the seed
    uint64_t seed = 0;
};

struct Genome {
    std::string assembly;  // "hg38", "hg19", or "" when unknown
    std::vector<Chromosome> chromosomes;  // parallel to levels[Chromosome]
    std::array<Level, kLevelCount> levels;
    int level_count = 0;  // number of levels present (1..4)
    std::array<LevelOrigin, kLevelCount> origin;  // all read (not generated) unless marked

    // Bounding sphere per element (covers the element and all its descendants),
    // filled by compute_bounds(); empty until then.
    struct Bounds {
        Array<Vec3> centre;
        Array<float> radius;
    };
    std::array<Bounds, kLevelCount> bounds;

    Level& level(LevelId l) { return levels[static_cast<int>(l)]; }
    const Level& level(LevelId l) const { return levels[static_cast<int>(l)]; }
    bool has(LevelId l) const { return static_cast<int>(l) < level_count; }
    LevelId finest() const { return static_cast<LevelId>(level_count - 1); }
    bool generated(LevelId l) const { return has(l) && origin[static_cast<int>(l)].generated; }
    // The coarsest generated level, or nullopt when every level was read.
    std::optional<LevelId> first_generated() const;

    size_t resident_bytes() const;
};

// --- queries -------------------------------------------------------------

struct Range {
    uint32_t begin = 0, end = 0;
    uint32_t size() const { return end - begin; }
};

// Genomic [start, end) of element i of level l.
Range genomic_range(const Genome& g, LevelId l, uint32_t i);
// The ancestor of element i (level l) at the coarser level `at` (at <= l); O(l - at).
uint32_t ancestor(const Genome& g, LevelId l, uint32_t i, LevelId at);
// Chromosome index of element i of level l.
inline uint32_t chromosome_of(const Genome& g, LevelId l, uint32_t i) {
    return ancestor(g, l, i, LevelId::Chromosome);
}
// Children of element i of level l, as an index range of level l+1.
Range children(const Genome& g, LevelId l, uint32_t i);
// All elements of level l that descend from element i of the coarser level `of`.
Range descendants(const Genome& g, LevelId of, uint32_t i, LevelId l);
// Neighbours along the chain (same chromosome); nullopt at a chromosome's end.
std::optional<uint32_t> prev_on_chain(const Genome& g, LevelId l, uint32_t i);
std::optional<uint32_t> next_on_chain(const Genome& g, LevelId l, uint32_t i);
// Chromosome index by name and copy index (copy_index 0 is the first copy).
std::optional<uint32_t> find_chromosome(const Genome& g, std::string_view name,
                                        uint16_t copy_index = 0);
// The element of level l that covers bp on chromosome chrom; nullopt if none
// (outside the chromosome, in a gap of an imported structure, or level absent).
std::optional<uint32_t> element_at(const Genome& g, uint32_t chrom, uint32_t bp, LevelId l);

// Fill g.bounds for every level (finest level: the element's own sphere).
void compute_bounds(Genome& g);

// Checks the structural invariants (sizes, parent/child consistency, ranges
// inside parents and ordered); returns an empty string or the first problem.
std::string validate(const Genome& g);

// Bounding box of the finest level's spheres, nm.
struct Box {
    Vec3 lo, hi;
};
Box bounding_box(const Genome& g);

}  // namespace st

namespace st {
// For readers and generators that fill pos/start/end/parent/radius per level:
// derives child_begin from the parent arrays (which must be non-decreasing),
// drops the end array where ranges are contiguous and the radius array where
// it is uniform. Returns an empty string or the first problem found.
std::string finish_levels(Genome& g);
}  // namespace st
