// Loading any supported genome from bytes in memory: the format as given, or
// by the native magic, the name's extension, or the content.
#include "core/io/error.hpp"
#include "core/io/formats.hpp"
#include "core/io/gss.hpp"
#include "core/io/native.hpp"
#include "core/io/tdg.hpp"

namespace st::io {

Genome load_genome_from_memory(std::span<const uint8_t> bytes, std::string_view name, std::optional<Format> format,
                               const LoadOptions& o, ImportReport& report) {
    const std::string n(name);
    if (!format) {
        if (looks_native(bytes)) format = Format::Native;
        else format = format_from_extension(n);
        if (!format) format = format_from_content(bytes);
    }
    if (!format)
        throw InputError(n, 0, "unknown format: not a native, GSS or .3dg genome (give a .stg, .gss or .3dg name, or --format)");
    switch (*format) {
        case Format::Native: return read_native(bytes, n);
        case Format::Gss: return read_gss(bytes, n, o.import, report);
        case Format::Tdg: return read_3dg(bytes, n, o.import, o.tdg, report);
    }
    return {};
}

}  // namespace st::io
