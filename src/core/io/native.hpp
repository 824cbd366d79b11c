// The native binary genome format (.stg): a header, a section table and one
// raw little-endian array per level and attribute, each 64-byte aligned with
// its own XXH3 checksum, so that a file can be memory-mapped as it is.
// Layout in docs/FORMATS.md.
//
// The memory reader and writer are in st_core (native_reader.cpp,
// native_writer.cpp); the path-based ones are in st_io_files
// (file_readers.cpp, file_writers.cpp): the file reader shares the memory
// reader's checks (native_format.hpp: Source) but preads the sections
// straight into the arrays; the memory writer's bytes go through an AtomicFile.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/sink.hpp"
#include "core/model/genome.hpp"

namespace st::io {

inline constexpr uint32_t kNativeVersion = 1;

// Memory (st_core). Errors name `name` and the byte offset or section.
// Throws InputError on a truncated, corrupted, foreign or older buffer.
Genome read_native(std::span<const uint8_t> bytes, std::string_view name);
// True when the bytes start with the native magic.
bool looks_native(std::span<const uint8_t> bytes);
// Writes the file's bytes, in order, to the sink.
void write_native(const Genome& g, const ByteSink& sink);
std::vector<uint8_t> native_bytes(const Genome& g);

// Files (st_io_files).
void write_native(const Genome& g, const std::string& path);
Genome read_native(const std::string& path);
// True when the file starts with the native magic.
bool looks_native(const std::string& path);

}  // namespace st::io
