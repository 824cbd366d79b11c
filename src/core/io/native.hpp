// The native binary genome format (.stg): a header, a section table and one
// raw little-endian array per level and attribute, each 64-byte aligned with
// its own XXH3 checksum, so that a file can be memory-mapped as it is.
// Layout in docs/FORMATS.md.
#pragma once

#include <string>

#include "core/model/genome.hpp"

namespace st::io {

inline constexpr uint32_t kNativeVersion = 1;

void write_native(const Genome& g, const std::string& path);
// Throws InputError on a truncated, corrupted, foreign or older file.
Genome read_native(const std::string& path);
// True when the file starts with the native magic.
bool looks_native(const std::string& path);

}  // namespace st::io
