// Placement of nucleosomes and linker DNA along a fiber, and the template's
// entry points (the reading itself is in core/io/template_reader.cpp).
#include "core/molecule/template.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/io/template_reader.hpp"
#include "core/util/d3.hpp"
#include "core/util/embedded_data.hpp"

namespace st::molecule {
namespace {

using util::D3;
using util::cross;
using util::dot;
using util::unit;

}  // namespace

NucleosomeTemplate template_from_pdb_text(const std::string& text, const std::string& name) {
    return io::read_template(text.data(), text.size(), name);
}

const NucleosomeTemplate& builtin_template() {
    static const NucleosomeTemplate t = [] {
        const std::string_view pdb = embedded::pdb_1aoi();
        NucleosomeTemplate r = io::read_template(pdb.data(), pdb.size(), "1AOI.pdb");
        r.source = "built-in PDB 1AOI";
        return r;
    }();
    return t;
}

std::vector<Frame> nucleosome_frames(const Genome& g, Range r) {
    std::vector<Frame> out(r.size());
    if (!g.has(LevelId::Nucleosome) || r.size() == 0) return out;
    const auto& pos = g.level(LevelId::Nucleosome).pos;
    auto get = [&](uint32_t i) { return D3{pos[i].x, pos[i].y, pos[i].z}; };
    D3 x_prev{1, 0, 0};
    bool have = false;
    for (uint32_t i = r.begin; i < r.end; ++i) {
        const uint32_t a = prev_on_chain(g, LevelId::Nucleosome, i).value_or(i);
        const uint32_t b = next_on_chain(g, LevelId::Nucleosome, i).value_or(i);
        D3 tan = get(b) - get(a);
        if (dot(tan, tan) < 1e-12) tan = {0, 1, 0};
        tan = unit(tan);
        // Carry the previous x along (project out the tangent): no twist, no flips.
        D3 x = have ? x_prev - tan * dot(x_prev, tan) : cross(tan, std::abs(tan.z) < 0.9 ? D3{0, 0, 1} : D3{1, 0, 0});
        if (dot(x, x) < 1e-8) x = cross(tan, std::abs(tan.z) < 0.9 ? D3{0, 0, 1} : D3{1, 0, 0});
        x = unit(x);
        const D3 z = cross(x, tan);
        x_prev = x;
        have = true;
        // Columns: template x, y (= tangent), z in world coordinates.
        out[i - r.begin] = {{static_cast<float>(x.x), static_cast<float>(tan.x), static_cast<float>(z.x),
                             static_cast<float>(x.y), static_cast<float>(tan.y), static_cast<float>(z.y),
                             static_cast<float>(x.z), static_cast<float>(tan.z), static_cast<float>(z.z)}};
    }
    return out;
}

std::vector<LinkerSphere> linker_dna(const Genome& g, Range r, const std::vector<Frame>& frames,
                                     const NucleosomeTemplate& t) {
    std::vector<LinkerSphere> out;
    const auto& pos = g.level(LevelId::Nucleosome).pos;
    for (uint32_t i = r.begin; i + 1 < r.end; ++i) {
        if (!next_on_chain(g, LevelId::Nucleosome, i)) continue;
        const Frame& fa = frames[i - r.begin];
        const Frame& fb = frames[i + 1 - r.begin];
        const Vec3 p0 = pos[i] + fa.apply(t.exit), p1 = pos[i + 1] + fb.apply(t.entry);
        const Vec3 d = p1 - p0;
        const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        const Vec3 m0 = fa.apply(t.exit_dir) * len, m1 = fb.apply(t.entry_dir) * len;
        const int bp = std::max(2, static_cast<int>(len / 0.34f));
        Vec3 prev_tan = fa.apply(t.exit_dir);
        for (int k = 1; k < bp; ++k) {
            const float s = static_cast<float>(k) / static_cast<float>(bp);
            const float h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
                        h11 = s * s * s - s * s;
            const Vec3 c = p0 * h00 + m0 * h10 + p1 * h01 + m1 * h11;
            // A double helix around the path: 10.5 bp per turn, 1 nm radius.
            const Vec3 tan = fa.apply(t.exit_dir) * (1 - s) + fb.apply(t.entry_dir) * s;
            prev_tan = tan;
            D3 tn = unit(D3{tan.x, tan.y, tan.z});
            D3 u = unit(cross(tn, std::abs(tn.z) < 0.9 ? D3{0, 0, 1} : D3{1, 0, 0}));
            D3 v = cross(tn, u);
            const double th = k * 2 * M_PI / 10.5;
            for (int strand = 0; strand < 2; ++strand) {
                const double a = th + strand * M_PI * 0.8;
                const D3 off = (u * std::cos(a) + v * std::sin(a)) * 0.85;
                out.push_back({{c.x + static_cast<float>(off.x), c.y + static_cast<float>(off.y), c.z + static_cast<float>(off.z)}, 0.45f, i});
            }
        }
        (void)prev_tan;
    }
    return out;
}

uint8_t base_code(char b) {
    switch (b) {
        case 'A': return 0;
        case 'C': return 1;
        case 'G': return 2;
        case 'T': case 'U': return 3;
        default: return 4;
    }
}

std::vector<uint8_t> strand_bases(const Genome& g, Range r, const NucleosomeTemplate& t, const SequenceSource* seq) {
    const size_t n = t.nucleotides.size();
    std::vector<uint8_t> out(r.size() * n);
    size_t first = 0;  // nucleotides of the first strand
    while (first < n && t.nucleotides[first].strand == 0) ++first;
    for (uint32_t i = r.begin; i < r.end; ++i) {
        uint8_t* row = out.data() + static_cast<size_t>(i - r.begin) * n;
        if (!seq) {
            for (size_t k = 0; k < n; ++k) row[k] = base_code(t.nucleotides[k].base);
            continue;
        }
        const uint32_t chrom = chromosome_of(g, LevelId::Nucleosome, i);
        const uint32_t start = genomic_range(g, LevelId::Nucleosome, i).begin;
        const std::string ref = seq->fetch(g.chromosomes[chrom].name, start, start + static_cast<uint32_t>(first));
        static const uint8_t complement[5] = {3, 2, 1, 0, 4};
        for (size_t k = 0; k < n; ++k) {
            if (k < first) {
                row[k] = k < ref.size() ? base_code(ref[k]) : 4;
            } else {
                // The second strand runs antiparallel: its k-th nucleotide pairs with first-1-(k-first).
                const size_t partner = first - 1 - std::min(first - 1, k - first);
                row[k] = complement[partner < ref.size() ? base_code(ref[partner]) : 4];
            }
        }
    }
    return out;
}

}  // namespace st::molecule
