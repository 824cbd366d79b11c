// Reading a nucleosome template (PDB, mmCIF or mmJSON, through gemmi) from
// bytes in memory or from a file. The memory reader is in st_template_io
// (compiled as C++17, see template_reader.cpp), the file reader in
// st_io_files. molecule::load_template and friends (core/molecule/template.hpp)
// forward here. This header is valid C++17 (the span overload is C++20 only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#if __cplusplus >= 202002L
#include <span>
#endif

#include "core/molecule/template.hpp"

namespace st::io {

// The format comes from the extension of `name` (.pdb/.ent, .cif/.mmcif,
// .json), else from the content. Errors name `name`; throws InputError for
// anything that is not a structure with two DNA chains.
molecule::NucleosomeTemplate read_template(const char* data, size_t size, const std::string& name);
#if __cplusplus >= 202002L
inline molecule::NucleosomeTemplate read_template(std::span<const uint8_t> bytes, std::string_view name) {
    return read_template(reinterpret_cast<const char*>(bytes.data()), bytes.size(), std::string(name));
}
#endif

// Files (st_io_files): reads the file and calls the memory reader.
molecule::NucleosomeTemplate read_template(const std::string& path);

}  // namespace st::io
