// The path-based readers (st_io_files): each reads or maps the file and hands
// the bytes to the memory reader in st_core, naming the file in errors.
#include <cstdio>
#include <cstring>

#include "core/io/error.hpp"
#include "core/io/files.hpp"
#include "core/io/formats.hpp"
#include "core/io/gss.hpp"
#include "core/io/native.hpp"
#include "core/io/tdg.hpp"
#include "core/io/text.hpp"

namespace st::io {

Genome read_native(const std::string& path) {
    const MappedFile f(path);
    return read_native(f.bytes(), path);
}

bool looks_native(const std::string& path) {
    uint8_t m[8] = {};
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    const size_t n = std::fread(m, 1, 8, f);
    std::fclose(f);
    return looks_native(std::span<const uint8_t>(m, n));
}

Genome read_gss(const std::string& path, const ImportOptions& o, ImportReport& report) {
    const std::string text = read_file(path);
    return parse_gss(text, path, o, report);
}

Genome read_3dg(const std::string& path, const ImportOptions& o, const TdgOptions& t, ImportReport& report) {
    const std::string text = read_file(path);
    return parse_3dg(text, path, o, t, report);
}

Genome load_genome(const std::string& path, std::optional<Format> format, const LoadOptions& o,
                   ImportReport& report) {
    if (!format) {
        if (looks_native(path)) format = Format::Native;
        else format = format_from_extension(path);
    }
    if (!format) {
        // No extension to go by: the content decides.
        const MappedFile f(path);
        format = format_from_content(f.bytes());
        if (!format) throw InputError(path, 0, "unknown format: use a .stg, .gss or .3dg extension, or --from");
        return load_genome_from_memory(f.bytes(), path, format, o, report);
    }
    switch (*format) {
        case Format::Native: return read_native(path);
        case Format::Gss: return read_gss(path, o.import, report);
        case Format::Tdg: return read_3dg(path, o.import, o.tdg, report);
    }
    return {};
}

}  // namespace st::io
