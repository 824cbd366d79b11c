// Format names, detection by extension or content, and one entry point to
// load or save any supported genome file.
#pragma once

#include <optional>
#include <string>

#include "core/io/import.hpp"
#include "core/io/tdg.hpp"
#include "core/model/genome.hpp"

namespace st::io {

enum class Format { Native, Gss, Tdg };

std::optional<Format> format_from_name(const std::string& name);  // "native"/"stg", "gss", "3dg"
std::optional<Format> format_from_extension(const std::string& path);
const char* format_name(Format f);

struct LoadOptions {
    ImportOptions import;
    TdgOptions tdg;
};

// Detects the format (native by magic, else by extension) unless one is given.
Genome load_genome(const std::string& path, std::optional<Format> format, const LoadOptions& o,
                   ImportReport& report);
void save_genome(const Genome& g, const std::string& path, Format format);

}  // namespace st::io
