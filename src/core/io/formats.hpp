// Format names, detection by extension or content, and one entry point to
// load or save any supported genome, from a file or from bytes in memory.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/import.hpp"
#include "core/io/tdg.hpp"
#include "core/model/genome.hpp"

namespace st::io {

enum class Format { Native, Gss, Tdg };

std::optional<Format> format_from_name(const std::string& name);  // "native"/"stg", "gss", "3dg"
std::optional<Format> format_from_extension(const std::string& path);
const char* format_name(Format f);
// By content: the native magic; GSS tags (<gs>, <cs>, <ls>, <fs>, <un ...>,
// <ens-chr>, <lt>, <sp>) at the start of a line; .3dg lines
// "chrom position x y z". nullopt when none fits.
std::optional<Format> format_from_content(std::span<const uint8_t> bytes);

struct LoadOptions {
    ImportOptions import;
    TdgOptions tdg;
};

// Memory (st_core). Detects the format unless one is given: native by magic,
// else by the extension of `name`, else by content. Errors name `name`.
Genome load_genome_from_memory(std::span<const uint8_t> bytes, std::string_view name, std::optional<Format> format,
                               const LoadOptions& o, ImportReport& report);
std::vector<uint8_t> save_genome_to_memory(const Genome& g, Format format);

// Files (st_io_files). Detects the format (native by magic, else by
// extension, else by content) unless one is given.
Genome load_genome(const std::string& path, std::optional<Format> format, const LoadOptions& o,
                   ImportReport& report);
void save_genome(const Genome& g, const std::string& path, Format format);

}  // namespace st::io
