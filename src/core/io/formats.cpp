#include "core/io/formats.hpp"

#include <algorithm>

#include "core/io/error.hpp"
#include "core/io/gss.hpp"
#include "core/io/native.hpp"

namespace st::io {

std::optional<Format> format_from_name(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), ::tolower);
    if (n == "native" || n == "stg") return Format::Native;
    if (n == "gss") return Format::Gss;
    if (n == "3dg") return Format::Tdg;
    return std::nullopt;
}

std::optional<Format> format_from_extension(const std::string& path) {
    const size_t dot = path.rfind('.');
    const size_t slash = path.rfind('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::nullopt;
    return format_from_name(path.substr(dot + 1));
}

const char* format_name(Format f) {
    switch (f) {
        case Format::Native: return "native";
        case Format::Gss: return "gss";
        case Format::Tdg: return "3dg";
    }
    return "?";
}

Genome load_genome(const std::string& path, std::optional<Format> format, const LoadOptions& o,
                   ImportReport& report) {
    if (!format) {
        if (looks_native(path)) format = Format::Native;
        else format = format_from_extension(path);
    }
    if (!format)
        throw InputError(path, 0, "unknown format: use a .stg, .gss or .3dg extension, or --format");
    switch (*format) {
        case Format::Native: return read_native(path);
        case Format::Gss: return read_gss(path, o.import, report);
        case Format::Tdg: return read_3dg(path, o.import, o.tdg, report);
    }
    return {};
}

void save_genome(const Genome& g, const std::string& path, Format format) {
    switch (format) {
        case Format::Native: return write_native(g, path);
        case Format::Gss: return write_gss(g, path);
        case Format::Tdg: return write_3dg(g, path);
    }
}

}  // namespace st::io
