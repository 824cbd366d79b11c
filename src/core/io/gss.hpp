// GSS, the Genome Scale System text format of GMOL and GenomeFlow
// (see docs/FORMATS.md): single-level files (chromosome blocks of loci) and
// nested multi-level ones (loci > fibers > nucleosomes).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/io/import.hpp"
#include "core/io/sink.hpp"
#include "core/model/genome.hpp"

namespace st::io {

// Memory (st_core). Parses GSS text; `file` / `name` names it in messages
// (with the line). Throws InputError.
Genome parse_gss(std::string_view text, const std::string& file, const ImportOptions& o, ImportReport& report);
Genome read_gss(std::span<const uint8_t> bytes, std::string_view name, const ImportOptions& o, ImportReport& report);
// Writes every level, nested, coordinates in nm, ranges 0-based half-open.
void write_gss(const Genome& g, const ByteSink& sink);
std::string gss_text(const Genome& g);

// Files (st_io_files).
Genome read_gss(const std::string& path, const ImportOptions& o, ImportReport& report);
void write_gss(const Genome& g, const std::string& path);

}  // namespace st::io
