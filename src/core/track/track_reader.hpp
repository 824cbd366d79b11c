// Readers of genomic tracks on bytes in memory: BED (BED3 to BED9+) and
// bedGraph, with format detection (bigWig by its magic number; it is read
// from a path by read_bigwig in bigwig_reader.hpp, st_io_files). Errors name
// the file and line (io::InputError).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/track/track.hpp"

namespace st::track {

enum class TrackFormat : uint8_t { Bed, BedGraph, BigWig };
std::string_view format_name(TrackFormat f);

inline constexpr uint32_t kBigWigMagic = 0x888FFC26u;

// By content first (the bigWig magic in either byte order; a track line's
// type=bedGraph), then by the name's extension (.bw/.bigwig, .bedgraph/.bdg/.bg,
// .bed), then by the first data row (four fields, the fourth a number:
// bedGraph; else BED).
TrackFormat detect_track_format(std::span<const uint8_t> bytes, std::string_view name);

// BED: chrom, start, end, then optional name, score, strand, thickStart,
// thickEnd, itemRgb (more columns are ignored). Each interval's value is its
// score (BED3/BED4 rows, or a score of '.', count 1: a presence track),
// unless the track is one of colours: its track line says itemRgb="On", or
// its rows have an itemRgb column and no score (every score 0 or '.'); then
// each interval has its itemRgb colour ("r,g,b"; "0" is black).
Track read_bed(std::string_view text, const std::string& name);
// bedGraph: chrom, start, end, value.
Track read_bedgraph(std::string_view text, const std::string& name);
// Either text format by detect_track_format; a bigWig throws io::InputError
// (it is read from a path: read_bigwig).
Track read_track(std::span<const uint8_t> bytes, const std::string& name);

// The tracks built into the binary: "cpg" (CpG density per 1 Mb of hg38,
// data/tracks/hg38.cpg_density_1mb.bedGraph).
const std::vector<std::string>& builtin_names();
std::optional<Track> builtin_track(std::string_view name);

}  // namespace st::track
