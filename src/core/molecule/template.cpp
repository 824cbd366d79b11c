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

namespace {

// Template coordinates to chain coordinates: rows are the template's
// directions that go to the chain frame's x, y (tangent) and z.
struct ChordBasis {
    D3 x, y, z;
};
ChordBasis chord_basis(const NucleosomeTemplate& t) {
    D3 y = D3{t.exit.x - t.entry.x, t.exit.y - t.entry.y, t.exit.z - t.entry.z};
    if (dot(y, y) < 1e-12) y = {0, 1, 0};
    y = unit(y);
    // x stays toward the entry/exit side (the template's x), made orthogonal.
    D3 x = D3{1, 0, 0} - y * y.x;
    if (dot(x, x) < 1e-8) x = cross(y, D3{0, 0, 1});
    x = unit(x);
    return {x, y, cross(x, y)};
}

double component(const D3& v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

}  // namespace

std::vector<Frame> nucleosome_frames(const Genome& g, Range r, const NucleosomeTemplate& t) {
    std::vector<Frame> out(r.size());
    const ChordBasis cb = chord_basis(t);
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
        // World = chain frame (columns x, tangent, z) times the chord basis (rows).
        const D3 col[3] = {x, tan, z}, row[3] = {cb.x, cb.y, cb.z};
        Frame& f = out[i - r.begin];
        for (int w = 0; w < 3; ++w)
            for (int c = 0; c < 3; ++c) {
                double sum = 0;
                for (int k = 0; k < 3; ++k) sum += component(col[k], w) * component(row[k], c);
                f.m[3 * w + c] = static_cast<float>(sum);
            }
    }
    return out;
}

namespace {

// Samples of the path that measure its length and place the base pairs.
constexpr int kLinkerPathSamples = 64;
constexpr double kBpPerTurn = 10.5;
// Base-pair spheres: the helix radius plus the sphere radius is half the diameter.
constexpr float kLinkerSphereRadiusNm = 0.45f;
constexpr double kLinkerHelixRadiusNm = 0.5 * kLinkerDiameterNm - kLinkerSphereRadiusNm;
// Angle between the two strands' backbones around the axis (minor groove).
constexpr double kStrandOffsetRad = M_PI * 0.8;

struct Hermite {
    D3 p0, p1, m0, m1;
    D3 at(double s) const {
        const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
                     h11 = s * s * s - s * s;
        return p0 * h00 + m0 * h10 + p1 * h01 + m1 * h11;
    }
    double length() const {
        double l = 0;
        D3 prev = p0;
        for (int k = 1; k <= kLinkerPathSamples; ++k) {
            const D3 q = at(static_cast<double>(k) / kLinkerPathSamples);
            l += norm(q - prev);
            prev = q;
        }
        return l;
    }
};

D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }

// The exit-to-entry path with tangents scaled so that its length is the
// contour length (as near as the tangent directions allow).
Hermite linker_path(D3 p0, D3 t0, D3 p1, D3 t1, double contour) {
    Hermite h{p0, p1, t0, t1};
    auto with = [&](double m) {
        Hermite c = h;
        c.m0 = t0 * m;
        c.m1 = t1 * m;
        return c;
    };
    const double gap = norm(p1 - p0);
    double lo = 0, hi = std::max(gap, contour) * 4;
    if (with(lo).length() >= contour) return with(gap);  // stretched: no slack to take up
    if (with(hi).length() < contour) return with(hi);
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (with(mid).length() < contour ? lo : hi) = mid;
    }
    return with(0.5 * (lo + hi));
}

}  // namespace

uint32_t linker_bp(const Genome& g, uint32_t i, const NucleosomeTemplate& t) {
    if (!next_on_chain(g, LevelId::Nucleosome, i)) return 0;
    uint32_t core = 0;
    for (const auto& n : t.nucleotides) core += n.strand == 0;
    const Range gr = genomic_range(g, LevelId::Nucleosome, i);
    const uint32_t next_start = genomic_range(g, LevelId::Nucleosome, i + 1).begin;
    const uint32_t repeat = next_start > gr.begin ? next_start - gr.begin : gr.size();
    return repeat > core ? repeat - core : 0;
}

std::vector<LinkerSphere> linker_dna(const Genome& g, Range r, const std::vector<Frame>& frames, const NucleosomeTemplate& t,
                                     const SequenceSource* seq) {
    std::vector<LinkerSphere> out;
    const auto& pos = g.level(LevelId::Nucleosome).pos;
    uint32_t core = 0;
    for (const auto& n : t.nucleotides) core += n.strand == 0;
    static const uint8_t complement[5] = {3, 2, 1, 0, 4};
    for (uint32_t i = r.begin; i + 1 < r.end; ++i) {
        const uint32_t bp = linker_bp(g, i, t);
        if (bp == 0) continue;
        const Frame& fa = frames[i - r.begin];
        const Frame& fb = frames[i + 1 - r.begin];
        const D3 t0 = unit(d3(fa.apply(t.exit_dir))), t1 = unit(d3(fb.apply(t.entry_dir)));
        const Hermite path = linker_path(d3(pos[i] + fa.apply(t.exit)), t0, d3(pos[i + 1] + fb.apply(t.entry)), t1,
                                         bp * static_cast<double>(kBasePairRiseNm));
        // Arc length along the path, to place base pair k at its share of it.
        std::vector<double> arc(kLinkerPathSamples + 1, 0.0);
        for (int k = 1; k <= kLinkerPathSamples; ++k)
            arc[k] = arc[k - 1] + norm(path.at(static_cast<double>(k) / kLinkerPathSamples) -
                                        path.at(static_cast<double>(k - 1) / kLinkerPathSamples));
        std::string ref;
        if (seq) {
            const uint32_t start = genomic_range(g, LevelId::Nucleosome, i).begin + core;
            ref = seq->fetch(g.chromosomes[chromosome_of(g, LevelId::Nucleosome, i)].name, start, start + bp);
        }
        for (uint32_t k = 0; k < bp; ++k) {
            const double want = (k + 0.5) / bp * arc.back();
            const size_t j = static_cast<size_t>(std::lower_bound(arc.begin(), arc.end(), want) - arc.begin());
            const size_t j1 = std::clamp<size_t>(j, 1, kLinkerPathSamples);
            const double seg = arc[j1] - arc[j1 - 1];
            const double s = (static_cast<double>(j1 - 1) + (seg > 0 ? (want - arc[j1 - 1]) / seg : 0)) / kLinkerPathSamples;
            const D3 c = path.at(s);
            const D3 tn = unit(path.at(std::min(1.0, s + 1e-3)) - path.at(std::max(0.0, s - 1e-3)));
            const D3 u = unit(cross(tn, std::abs(tn.z) < 0.9 ? D3{0, 0, 1} : D3{1, 0, 0}));
            const D3 v = cross(tn, u);
            const double th = k * 2 * M_PI / kBpPerTurn;
            const uint8_t b = k < ref.size() ? base_code(ref[k]) : 4;
            for (int strand = 0; strand < 2; ++strand) {
                const double a = th + strand * kStrandOffsetRad;
                const D3 q = c + (u * std::cos(a) + v * std::sin(a)) * kLinkerHelixRadiusNm;
                out.push_back({{static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)}, kLinkerSphereRadiusNm, i,
                               strand == 0 ? b : complement[b]});
            }
        }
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
