// Format names and detection by name, extension or content.
#include "core/io/formats.hpp"

#include <algorithm>

#include "core/io/bead_formats.hpp"
#include "core/io/error.hpp"
#include "core/io/native.hpp"
#include "core/io/text.hpp"

namespace st::io {

bool format_is_writable(Format f) { return f == Format::Native || f == Format::Gss || f == Format::Tdg; }

std::optional<Format> format_from_name(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), ::tolower);
    if (n == "native" || n == "stg") return Format::Native;
    for (Format f : kAllFormats)
        if (n == format_name(f)) return f;
    if (n == "cif" || n == "mmcif" || n == "ent") return Format::BeadPdb;
    if (n == "swt") return Format::Sw;  // Spacewalk's newer name for the same text
    return std::nullopt;
}

std::string format_list(bool writable_only) {
    std::string s;
    for (Format f : kAllFormats) {
        if (writable_only && !format_is_writable(f)) continue;
        if (!s.empty()) s += ", ";
        s += format_name(f);
    }
    return s;
}

// Chimera markers (detected in every build; read where pugixml is).
bool looks_cmm(std::string_view head) {
    const size_t at = head.find("<marker_set");
    if (at == std::string_view::npos) return false;
    // Only an XML declaration, comments or space before it.
    const std::string_view before = trim(head.substr(0, at));
    return before.empty() || before.front() == '<';
}

bool looks_cndb(Bytes head) {
    static constexpr uint8_t kHdf5[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    return head.size() >= 8 && std::equal(kHdf5, kHdf5 + 8, head.begin());
}

bool looks_bead_pdb(std::string_view head) {
    // A PDB file's records, or an mmCIF data block with atom_site.
    std::string_view line;
    for (int seen = 0; seen < 200 && next_line(head, line); ++seen) {
        const std::string_view s = line;
        if (s.substr(0, 5) == "data_" && head.find("_atom_site.") != std::string_view::npos) return true;
        if (s.substr(0, 6) == "ATOM  " || s.substr(0, 6) == "HETATM") return true;
    }
    return false;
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
        case Format::Ndb: return "ndb";
        case Format::Cndb: return "cndb";
        case Format::BeadPdb: return "pdb";
        case Format::N3d: return "n3d";
        case Format::G3d: return "g3d";
        case Format::Nucle3d: return "nucle3d";
        case Format::Cmm: return "cmm";
        case Format::Sw: return "sw";
    }
    return "?";
}

std::optional<Format> format_from_content(std::span<const uint8_t> bytes) {
    if (looks_native(bytes)) return Format::Native;
    const Bytes head = bytes.first(std::min<size_t>(bytes.size(), 1 << 16));
    if (looks_cndb(head)) return Format::Cndb;
    if (looks_g3d(head)) return Format::G3d;
    std::string_view text = as_text(head);
    if (find_binary_byte(text) != std::string_view::npos) return std::nullopt;
    // Formats with a telling keyword first; .3dg and GSS by their lines.
    if (looks_cmm(text)) return Format::Cmm;
    if (looks_nucle3d(text)) return Format::Nucle3d;
    if (looks_sw(text)) return Format::Sw;
    if (looks_ndb(text)) return Format::Ndb;
    if (looks_bead_pdb(text)) return Format::BeadPdb;
    if (looks_n3d(text)) return Format::N3d;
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
