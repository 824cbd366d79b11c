// .3dg reader: particles grouped by chromosome copy, sorted by position.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "core/io/error.hpp"
#include "core/io/tdg.hpp"
#include "core/io/text.hpp"

namespace st::io {
namespace {

struct Particle {
    uint32_t pos;
    Vec3 p;
    uint64_t line;
};

struct CopyKey {
    int rank;
    std::string name;
    Copy copy;
    bool operator<(const CopyKey& o) const {
        if (rank != o.rank) return rank < o.rank;
        if (name != o.name) return name < o.name;
        return copy < o.copy;
    }
};

// "1(mat)", "chrX(pat)", "1a", "1b" -> name and copy; nullopt if malformed.
std::optional<std::pair<std::string, Copy>> parse_chrom(std::string_view s) {
    if (s.empty()) return std::nullopt;
    if (s.back() == ')') {
        const size_t open = s.find('(');
        if (open == std::string_view::npos || open == 0) return std::nullopt;
        const std::string_view hap = s.substr(open + 1, s.size() - open - 2);
        Copy c;
        if (hap == "mat") c = Copy::Maternal;
        else if (hap == "pat") c = Copy::Paternal;
        else return std::nullopt;
        return std::pair{normalise_chromosome_name(s.substr(0, open)), c};
    }
    // hickit: a trailing 'a' or 'b' after the name (a = paternal, b = maternal,
    // as Dip-C's converter maps them).
    const char h = s.back();
    if ((h == 'a' || h == 'b') && s.size() >= 2) {
        const std::string_view name = s.substr(0, s.size() - 1);
        const char last = name.back();
        if (std::isdigit(static_cast<unsigned char>(last)) || last == 'X' || last == 'Y' || last == 'M')
            return std::pair{normalise_chromosome_name(name), h == 'a' ? Copy::Paternal : Copy::Maternal};
    }
    return std::nullopt;
}

}  // namespace

Genome parse_3dg(std::string_view text, const std::string& file, const ImportOptions& o, const TdgOptions& t,
                 ImportReport& report) {
    if (const size_t b = find_binary_byte(text); b != std::string_view::npos)
        throw InputError::at_byte(file, b, fmt::format("not a text file (byte 0x{:02x})", static_cast<unsigned char>(text[b])));
    std::map<CopyKey, std::vector<Particle>> groups;
    std::string_view line;
    uint64_t line_no = 0, particles = 0;
    while (next_line(text, line)) {
        ++line_no;
        const std::string_view s = trim(line);
        if (s.empty() || s.front() == '#') continue;
        std::string_view f[6];
        bool more = false;
        const size_t n = split_fields(s, f, 6, &more);
        if (n < 5 || more)
            throw InputError(file, line_no, fmt::format("expected 5 or 6 fields (chromosome(haplotype) position x y z [value]), found {}",
                                                        more ? std::string("more than 6") : std::to_string(n)));
        const auto chrom = parse_chrom(f[0]);
        if (!chrom)
            throw InputError(file, line_no, fmt::format("bad chromosome {}: expected e.g. 1(mat), X(pat) or 1a", quote(f[0])));
        const auto pos = parse_uint(f[1]);
        if (!pos) throw InputError(file, line_no, fmt::format("bad position {}: expected a non-negative integer", quote(f[1])));
        if (*pos > 0xFFFFFFF0ull) throw InputError(file, line_no, "position beyond 4 Gb");
        float xyz[3];
        for (int i = 0; i < 3; ++i) {
            const auto v = parse_double(f[2 + i]);
            if (!v) throw InputError(file, line_no, fmt::format("bad coordinate {}", quote(f[2 + i])));
            if (!std::isfinite(*v)) throw InputError(file, line_no, fmt::format("coordinate {} is not finite", quote(f[2 + i])));
            xyz[i] = static_cast<float>(*v);
        }
        if (n == 6 && !parse_double(f[5])) throw InputError(file, line_no, fmt::format("bad value {} in column 6", quote(f[5])));
        CopyKey key{chromosome_rank(chrom->first), chrom->first, chrom->second};
        groups[key].push_back({static_cast<uint32_t>(*pos), {xyz[0], xyz[1], xyz[2]}, line_no});
        ++particles;
    }
    if (particles == 0) throw InputError(file, 0, "no particles in file (empty or only comments)");

    uint64_t bin = t.bin_size;
    for (auto& [key, v] : groups) {
        std::stable_sort(v.begin(), v.end(), [](const Particle& a, const Particle& b) { return a.pos < b.pos; });
        for (size_t i = 1; i < v.size(); ++i) {
            if (v[i].pos == v[i - 1].pos)
                throw InputError(file, std::max(v[i].line, v[i - 1].line),
                                 fmt::format("position {} of {}({}) repeated (also at line {})", v[i].pos, key.name,
                                             copy_name(key.copy), std::min(v[i].line, v[i - 1].line)));
            if (t.bin_size == 0) {
                const uint64_t d = v[i].pos - v[i - 1].pos;
                if (bin == 0 || d < bin) bin = d;
            }
        }
    }
    if (bin == 0) {
        bin = 100000;
        report.notes.push_back(fmt::format("{}: no two particles on one chromosome; assumed 100 kb bins (set --bin-size)", file));
    } else if (t.bin_size == 0) {
        report.notes.push_back(fmt::format("{}: bin size {} bp (smallest particle spacing)", file, bin));
    }

    Genome g;
    g.assembly = o.assembly;
    g.level_count = 2;
    Level& cl = g.levels[0];
    Level& ll = g.levels[1];
    ll.pos.reserve(particles);
    std::map<std::string, uint16_t> copy_index;
    for (auto& [key, v] : groups) {
        const auto c = static_cast<uint32_t>(cl.pos.size());
        const uint64_t end = uint64_t{v.back().pos} + bin;
        g.chromosomes.push_back({key.name, key.copy, copy_index[key.name]++, static_cast<uint32_t>(std::min<uint64_t>(end, 0xFFFFFFFFull))});
        cl.pos.push_back({});
        cl.start.push_back(v.front().pos);
        cl.end.push_back(g.chromosomes.back().length);
        for (size_t i = 0; i < v.size(); ++i) {
            ll.pos.push_back(v[i].p);
            ll.start.push_back(v[i].pos);
            const uint64_t e = std::min<uint64_t>(uint64_t{v[i].pos} + bin, i + 1 < v.size() ? v[i + 1].pos : UINT64_MAX);
            ll.end.push_back(static_cast<uint32_t>(std::min<uint64_t>(e, 0xFFFFFFFFull)));
            ll.parent.push_back(c);
        }
    }
    cl.uniform_radius = 1;
    ll.uniform_radius = 1;
    if (auto err = finish_levels(g); !err.empty()) throw InputError(file, 0, "inconsistent structure: " + err);
    apply_physical_scale(g, o, report, file);
    derive_touching_radius(g, LevelId::Locus, report, file, ".3dg particles have no radius");
    derive_chromosome_spheres(g);
    if (auto err = validate(g); !err.empty()) throw InputError(file, 0, "inconsistent structure: " + err);
    compute_bounds(g);
    return g;
}

Genome read_3dg(std::span<const uint8_t> bytes, std::string_view name, const ImportOptions& o, const TdgOptions& t,
                ImportReport& report) {
    return parse_3dg(as_text(bytes), std::string(name), o, t, report);
}

}  // namespace st::io
