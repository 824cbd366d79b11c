// A genomic track: per chromosome name, sorted non-overlapping intervals
// with a value each (a signal: bedGraph, bigWig, BED scores) or a colour
// each (BED itemRgb). Plain data, GL-free, no I/O: the readers on bytes are
// in track_reader.hpp, the bigWig reader (a path, libBigWig) in
// bigwig_reader.hpp (st_io_files).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace st::track {

// The intervals of one chromosome, 0-based half-open, sorted by start and
// non-overlapping (start[k] < end[k] <= start[k+1]).
struct ChromIntervals {
    std::string name;
    std::vector<uint32_t> start, end;
    std::vector<float> value;  // values tracks: one per interval
    std::vector<uint32_t> rgb; // colour tracks: 0xRRGGBB per interval
    size_t size() const { return start.size(); }
};

enum class TrackKind : uint8_t { Values, Colours };

struct Track {
    std::string name;         // the track line's name=, else the file's stem
    std::string unit;         // the track line's unit= (a ScaleTrotter key), or ""
    std::string description;  // the track line's description=, or ""
    std::string source;       // the file (or name) it was read from
    TrackKind kind = TrackKind::Values;
    std::vector<ChromIntervals> chroms;  // sorted by name
    uint64_t identity = 0;    // a hash of the content, for cache keys (set by finish_track)

    // The intervals of a chromosome: exact name, else with or without a
    // "chr" prefix ("7" finds "chr7"); null when the track has none.
    const ChromIntervals* find(std::string_view chrom) const;
    size_t interval_count() const;
};

// One interval as a reader collects it, before finish_track sorts them.
struct RawInterval {
    uint32_t start = 0, end = 0;
    float value = 0;
    uint32_t rgb = 0;
    uint64_t order = 0;  // the row it came from: later rows are drawn over earlier ones where they overlap
};

// Sorts each chromosome's intervals and makes them non-overlapping: where
// intervals overlap, the one that starts later (or, starting together,
// comes later in the file) is kept over the earlier one, as painting them
// in order would. Sets `identity`.
void finish_track(Track& t, std::vector<std::pair<std::string, std::vector<RawInterval>>> by_chrom);

}  // namespace st::track
