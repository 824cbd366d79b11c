// Format names and detection by name, extension or content.
#include "core/io/formats.hpp"

#include <algorithm>

#include "core/io/error.hpp"
#include "core/io/native.hpp"
#include "core/io/text.hpp"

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

std::optional<Format> format_from_content(std::span<const uint8_t> bytes) {
    if (looks_native(bytes)) return Format::Native;
    std::string_view text = as_text(bytes.first(std::min<size_t>(bytes.size(), 1 << 16)));
    if (find_binary_byte(text) != std::string_view::npos) return std::nullopt;
    static constexpr std::string_view kGssTags[] = {"<gs>", "<cs>", "<ls>", "<fs>", "<un ", "<ens-chr>", "<lt>", "<sp>"};
    std::string_view line;
    for (int seen = 0; seen < 50 && next_line(text, line);) {
        const std::string_view s = trim(line);
        if (s.empty() || s.front() == '#') continue;
        ++seen;
        for (std::string_view tag : kGssTags)
            if (s.substr(0, tag.size()) == tag) return Format::Gss;
        std::string_view f[6];
        bool more = false;
        const size_t n = split_fields(s, f, 6, &more);
        if ((n == 5 || n == 6) && !more && parse_uint(f[1]) && parse_double(f[2]) && parse_double(f[3]) && parse_double(f[4]))
            return Format::Tdg;
        if (s.front() != '<') return std::nullopt;  // neither: a GSS file starts with tags
    }
    return std::nullopt;
}

}  // namespace st::io
