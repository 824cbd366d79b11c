// PDB / mmCIF bead models, one atom per bead (NucDynamics' PDB export,
// OpenMiChroM, 3D-genome-builder): read through gemmi (gemmi_read.hpp),
// one model chosen with --model. The chromosome is NucDynamics' residue code
// where its REMARK 210 says so, else the chain; the genomic position is
// NucDynamics' extended column (81-90) where every atom has one, else the
// residue number (one atom per residue) or the atom's order along its chain,
// times the bin. Compiled as C++17 in st_template_io (gemmi 0.5).
#include "core/io/bead_pdb.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fast_float/fast_float.h>
#include <gemmi/resinfo.hpp>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "core/io/beads.hpp"
#include "core/io/error.hpp"
#include "core/io/gemmi_read.hpp"

namespace st::io {
namespace {

constexpr uint32_t kAssumedBin = 100000;     // bp per bead when nothing says
constexpr uint64_t kMaxStart = 0xFFFFFFF0u;  // bp (beads.cpp's limit)
constexpr double kMaxCoordinate = 1e30;      // file units; beyond this no float holds it
constexpr size_t kExtendedColumn = 80;       // NucDynamics: bp in columns 81-90
constexpr size_t kExtendedWidth = 10;
const char* const kUnnamedChain = "chrUn";   // a chain with a blank name

// What a PDB file says beyond gemmi's reach: NucDynamics' REMARK 210 lines
// and, per atom, its line and the extended column.
struct AtomLine {
    uint64_t line = 0;
    std::optional<uint32_t> bp;
    bool repeated = false;  // two atoms of one model share the serial
};
struct PdbExtras {
    bool residue_is_chromosome = false;  // "Residue code indicates chromosome"
    uint32_t particle_size = 0;          // "Atom number increases every N bases"
    std::map<std::pair<std::string, int>, AtomLine> atoms;  // (gemmi's model name, serial)
};

std::string_view trim_blanks(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::optional<uint64_t> digits(std::string_view s) {
    s = trim_blanks(s);
    if (s.empty() || s.size() > 10) return std::nullopt;
    uint64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return std::nullopt;
        v = v * 10 + static_cast<uint64_t>(c - '0');
    }
    return v;
}

// gemmi's read_int (MODEL numbers): blanks, a sign, digits, anything after.
int leading_int(std::string_view s) {
    s = trim_blanks(s);
    bool neg = false;
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
        neg = s.front() == '-';
        s.remove_prefix(1);
    }
    long v = 0;
    for (size_t i = 0; i < s.size() && i < 9 && s[i] >= '0' && s[i] <= '9'; ++i) v = v * 10 + (s[i] - '0');
    return static_cast<int>(neg ? -v : v);
}

std::string printable(std::string_view s) {
    std::string out;
    for (char c : s) out += (c >= ' ' && c <= '~') ? c : '?';
    return out;
}

// gemmi reads an unparsable coordinate as a number anyway: each of the
// three 8-column fields must be one.
void check_coordinates(std::string_view line, uint64_t line_no, const std::string& file) {
    static constexpr size_t kFirst = 30, kWidth = 8;
    static constexpr const char* kAxis[] = {"x", "y", "z"};
    if (line.size() < kFirst + 3 * kWidth) return;  // gemmi refuses the short line
    for (size_t i = 0; i < 3; ++i) {
        std::string_view f = trim_blanks(line.substr(kFirst + i * kWidth, kWidth));
        if (!f.empty() && f.front() == '+') f.remove_prefix(1);
        double v = 0;
        const auto r = fast_float::from_chars(f.data(), f.data() + f.size(), v);  // libc++ 14 (the browser build) has no double from_chars
        if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
            throw InputError(file, line_no, fmt::format("bad {} coordinate '{}' (columns {}-{})", kAxis[i],
                                                        printable(line.substr(kFirst + i * kWidth, kWidth)), kFirst + i * kWidth + 1,
                                                        kFirst + (i + 1) * kWidth));
    }
}

bool record_is(std::string_view line, std::string_view name) {
    if (line.size() < name.size()) return false;
    for (size_t i = 0; i < name.size(); ++i)
        if (std::toupper(static_cast<unsigned char>(line[i])) != name[i]) return false;
    return true;
}

void scan_remark(std::string_view line, PdbExtras& ex) {
    static constexpr std::string_view kCode = "Residue code indicates chromosome";
    static constexpr std::string_view kSize = "Atom number increases every ";
    if (line.find(kCode) != std::string_view::npos) ex.residue_is_chromosome = true;
    if (const size_t at = line.find(kSize); at != std::string_view::npos) {
        std::string_view rest = line.substr(at + kSize.size());
        rest = rest.substr(0, rest.find(' '));
        if (const auto n = digits(rest); n && *n > 0 && *n <= kMaxStart) ex.particle_size = static_cast<uint32_t>(*n);
    }
}

// Follows gemmi's model naming: the MODEL number, or the count of models so
// far plus one for atoms outside MODEL/ENDMDL.
PdbExtras scan_pdb(const char* data, size_t size, const std::string& file) {
    PdbExtras ex;
    const std::string_view all(data, size);
    std::string model;
    bool in_model = false;
    size_t models = 0;
    uint64_t line_no = 0;
    for (size_t at = 0; at < all.size();) {
        const size_t nl = all.find('\n', at);
        const size_t end = nl == std::string_view::npos ? all.size() : nl;
        const std::string_view line = all.substr(at, end - at);
        at = end + 1;
        ++line_no;
        if (record_is(line, "REMARK")) {
            scan_remark(line, ex);
        } else if (record_is(line, "MODEL")) {
            model = std::to_string(leading_int(line.substr(std::min<size_t>(10, line.size()), 4)));
            in_model = true;
            ++models;
        } else if (record_is(line, "ENDMDL")) {
            in_model = false;
        } else if (record_is(line, "ATOM") || record_is(line, "HETATM")) {
            if (!in_model) {
                model = std::to_string(++models);
                in_model = true;
            }
            check_coordinates(line, line_no, file);
            const auto serial = digits(line.substr(std::min<size_t>(6, line.size()), 5));
            if (!serial) continue;
            AtomLine a;
            a.line = line_no;
            if (line.size() > kExtendedColumn)
                if (const auto bp = digits(line.substr(kExtendedColumn, kExtendedWidth)); bp && *bp <= kMaxStart)
                    a.bp = static_cast<uint32_t>(*bp);
            const auto [it, fresh] = ex.atoms.emplace(std::pair{model, static_cast<int>(*serial)}, a);
            if (!fresh) it->second.repeated = true;
        }
    }
    return ex;
}

struct Raw {
    Bead bead;
    std::optional<uint32_t> bp;  // the extended column
    int seq = 0;                 // residue number
    bool has_seq = false;
};

// NucDynamics' residue code: the name without "chr", padded to two with
// '_' and prefixed with 'C' ("C_1", "C10", "C_X"), or its first three letters.
std::string chromosome_of_code(const std::string& resname) {
    if (resname.size() == 3 && resname[0] == 'C') {
        std::string_view rest = std::string_view(resname).substr(1);
        while (!rest.empty() && rest.front() == '_') rest.remove_prefix(1);
        if (!rest.empty()) return std::string(rest);
    }
    return resname;
}

// A residue that is no bead: atoms of several elements, or several atoms
// in a standard residue (a protein or DNA structure, e.g. a nucleosome
// template: read those with --template).
void check_bead_residue(const gemmi::Residue& r, const gemmi::Chain& ch, uint64_t line, const std::string& file) {
    if (r.atoms.size() < 2) return;
    bool several_elements = false;
    for (const gemmi::Atom& a : r.atoms) several_elements = several_elements || a.element != r.atoms.front().element;
    const gemmi::ResidueInfo info = gemmi::find_tabulated_residue(r.name);
    const bool standard = info.found() && (info.is_amino_acid() || info.is_nucleic_acid());
    if (several_elements || standard)
        throw InputError(file, line, fmt::format("residue {} {} of chain {} has {} atoms{}: an atomic structure, not a bead "
                                                 "model (one atom per bead); a nucleosome template goes to --template",
                                                 r.name, r.seqid.str(), ch.name, r.atoms.size(),
                                                 several_elements ? " of several elements" : ""));
}

Raw raw_bead(const gemmi::Atom& a, const gemmi::Residue& r, const gemmi::Chain& ch, const PdbExtras& ex,
             const std::string& model, uint64_t record, bool pdb, const std::string& file) {
    Raw raw;
    raw.bead.line = record;
    if (pdb) {
        raw.bead.line = 0;
        const auto it = ex.atoms.find({model, a.serial});
        if (it != ex.atoms.end() && !it->second.repeated) {
            raw.bead.line = it->second.line;
            raw.bp = it->second.bp;
        }
    }
    const double xyz[3] = {a.pos.x, a.pos.y, a.pos.z};
    for (double v : xyz)
        if (std::isfinite(v) && std::abs(v) > kMaxCoordinate)
            throw InputError(file, pdb ? raw.bead.line : 0,
                             fmt::format("{}atom {} of residue {} {}: coordinate {} out of range",
                                         pdb ? "" : fmt::format("record {}: ", record), a.name, r.name, r.seqid.str(), v));
    raw.bead.p = {static_cast<float>(xyz[0]), static_cast<float>(xyz[1]), static_cast<float>(xyz[2])};
    if (ex.residue_is_chromosome) {
        raw.bead.chrom = chromosome_of_code(r.name);
        raw.bead.copy_label = ch.name;
    } else {
        raw.bead.chrom = ch.name.empty() ? kUnnamedChain : ch.name;
    }
    raw.has_seq = r.seqid.num.has_value();
    raw.seq = r.seqid.num.value;
    return raw;
}

enum class Scheme { Extended, ResidueNumber, Order };

Scheme scheme_of(const std::vector<Raw>& raws, bool one_atom_residues) {
    bool ext = true, seq = one_atom_residues;
    for (const Raw& r : raws) {
        ext = ext && r.bp.has_value();
        seq = seq && r.has_seq;
    }
    if (ext) return Scheme::Extended;
    return seq ? Scheme::ResidueNumber : Scheme::Order;
}

void fail_at(const Raw& r, bool pdb, const std::string& file, const std::string& what) {
    if (pdb) throw InputError(file, r.bead.line, what);
    throw InputError(file, 0, fmt::format("record {}: {}", r.bead.line, what));
}

// Starts from the chosen scheme; returns the note that says how.
std::string place(std::vector<Raw>& raws, Scheme s, uint32_t bin, bool pdb, const std::string& file) {
    if (s == Scheme::Extended) {
        for (Raw& r : raws) r.bead.start = *r.bp;
        return "positions from columns 81-90 (NucDynamics' extended PDB)";
    }
    std::map<std::pair<std::string, std::string>, uint64_t> next;
    for (Raw& r : raws) {
        uint64_t index = 0;
        if (s == Scheme::ResidueNumber) {
            if (r.seq < 1) fail_at(r, pdb, file, fmt::format("residue number {}: bead numbers start at 1", r.seq));
            index = static_cast<uint64_t>(r.seq) - 1;
        } else {
            index = next[{r.bead.chrom, r.bead.copy_label}]++;
        }
        if (index * bin > kMaxStart) fail_at(r, pdb, file, "bead position beyond 4 Gb");
        r.bead.start = static_cast<uint32_t>(index * bin);
    }
    return s == Scheme::ResidueNumber ? fmt::format("bead i at residue number i, {} bp each", bin)
                                      : fmt::format("beads placed in atom order along each chain, {} bp each", bin);
}

}  // namespace

Genome read_bead_structure(const char* data, size_t size, const std::string& name, const ImportOptions& o,
                           ImportReport& report) {
    const gemmi::Structure st = read_structure(data, size, name);
    const bool pdb = st.input_format == gemmi::CoorFormat::Pdb;
    const PdbExtras ex = pdb ? scan_pdb(data, size, name) : PdbExtras{};
    if (st.models.empty()) throw InputError(name, 0, "no atoms in the structure");
    const gemmi::Model& model = st.models[pick_model(o, static_cast<uint32_t>(st.models.size()), name, report)];
    std::vector<Raw> raws;
    bool one_atom_residues = true;
    for (const gemmi::Chain& ch : model.chains)
        for (const gemmi::Residue& r : ch.residues) {
            if (r.atoms.empty()) continue;
            const Raw first = raw_bead(r.atoms.front(), r, ch, ex, model.name, raws.size() + 1, pdb, name);
            check_bead_residue(r, ch, first.bead.line, name);
            one_atom_residues = one_atom_residues && r.atoms.size() == 1;
            for (const gemmi::Atom& a : r.atoms) raws.push_back(raw_bead(a, r, ch, ex, model.name, raws.size() + 1, pdb, name));
        }
    if (raws.empty()) throw InputError(name, 0, fmt::format("model {} holds no atoms", model.name));
    const Scheme s = scheme_of(raws, one_atom_residues);
    const uint32_t bin = ex.particle_size ? ex.particle_size : o.resolution ? o.resolution : kAssumedBin;
    const std::string how = place(raws, s, bin, pdb, name);
    const bool assumed = s != Scheme::Extended && !ex.particle_size && !o.resolution;
    report.notes.push_back(fmt::format("{}: {}{}; chromosomes from {}", name, how, assumed ? " (assumed; set --resolution)" : "",
                                       ex.residue_is_chromosome ? "the residue code (NucDynamics)" : "the chains"));
    std::vector<Bead> beads;
    beads.reserve(raws.size());
    for (Raw& r : raws) beads.push_back(std::move(r.bead));
    BeadSource src;
    src.file = name;
    src.what = "beads";
    src.bin_size = s == Scheme::Extended ? ex.particle_size : bin;
    src.lines_are_records = !pdb;
    return genome_from_beads(std::move(beads), src, o, report);
}

}  // namespace st::io
