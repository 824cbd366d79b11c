// .3dg single-cell 3D genome structures (Dip-C and hickit; docs/FORMATS.md):
// one particle per line, "chrom(hap) position x y z [feature]". A structure
// becomes a chromosome level (one element per chromosome copy) and a locus
// level (the particles, one genomic bin each).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/io/import.hpp"
#include "core/io/sink.hpp"
#include "core/model/genome.hpp"

namespace st::io {

struct TdgOptions {
    uint32_t bin_size = 0;  // 0: the smallest spacing of consecutive particles
};

// Memory (st_core). `file` / `name` names the text in messages (with the line).
Genome parse_3dg(std::string_view text, const std::string& file, const ImportOptions& o, const TdgOptions& t,
                 ImportReport& report);
Genome read_3dg(std::span<const uint8_t> bytes, std::string_view name, const ImportOptions& o, const TdgOptions& t,
                ImportReport& report);
// Writes the elements of one level (default: the locus level, or the finest
// below it) as Dip-C lines; coordinates in nm.
void write_3dg(const Genome& g, const ByteSink& sink, LevelId level = LevelId::Locus);
std::string tdg_text(const Genome& g, LevelId level = LevelId::Locus);

// Files (st_io_files).
Genome read_3dg(const std::string& path, const ImportOptions& o, const TdgOptions& t, ImportReport& report);
void write_3dg(const Genome& g, const std::string& path, LevelId level = LevelId::Locus);

}  // namespace st::io
