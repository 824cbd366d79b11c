// Loading any supported genome from bytes in memory: the format as given, or
// by the native magic, the name's extension, or the content (st_formats).
#include "core/io/bead_formats.hpp"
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
        throw InputError(n, 0, "unknown format: not a genome file ScaleTrotter reads (" + format_list() + "); name its format with --format");
    switch (*format) {
        case Format::Native: return read_native(bytes, n);
        case Format::Gss: return read_gss(bytes, n, o.import, report);
        case Format::Tdg: return read_3dg(bytes, n, o.import, o.tdg, report);
        case Format::Ndb: return read_ndb(bytes, n, o.import, report);
        case Format::BeadPdb: return read_bead_pdb(bytes, n, o.import, report);
        case Format::N3d: return read_n3d(bytes, n, o.import, report);
        case Format::G3d: return read_g3d(bytes, n, o.import, report);
        case Format::Nucle3d: return read_nucle3d(bytes, n, o.import, report);
        case Format::Cmm:
#if ST_WITH_PUGIXML
            return read_cmm(bytes, n, o.import, report);
#else
            throw InputError(n, 0, "Chimera .cmm files need a build with pugixml (this one has none); "
                                   "convert it to .3dg or .stg with the desktop scaletrotter");
#endif
        case Format::Sw: return read_sw(bytes, n, o.import, report);
        case Format::Cndb:
#if ST_WITH_HDF5
            return read_cndb(bytes, n, o.import, report);
#else
            throw InputError(n, 0, "HDF5 .cndb files need a build with HDF5 (this one has none); "
                                   "convert it to .3dg or .stg with the desktop scaletrotter");
#endif
    }
    return {};
}

}  // namespace st::io
