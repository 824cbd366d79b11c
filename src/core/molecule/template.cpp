// Nucleosome template from a structure file (gemmi), its frame by PCA of the
// DNA atoms, and the placement of nucleosomes and linker DNA along a fiber.
#include "core/molecule/template.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gemmi/mmread.hpp>
#include <gemmi/pdb.hpp>

#include "core/io/error.hpp"
#include "core/util/embedded_data.hpp"

namespace st::molecule {
namespace {

struct D3 {
    double x = 0, y = 0, z = 0;
};
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 unit(D3 a) {
    const double n = std::sqrt(dot(a, a));
    return n > 0 ? a * (1 / n) : D3{1, 0, 0};
}

// Eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (Jacobi).
D3 smallest_axis(double a[3][3]) {
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 50; ++sweep) {
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-12) continue;
                const double th = 0.5 * std::atan2(2 * a[p][q], a[q][q] - a[p][p]);
                const double c = std::cos(th), s = std::sin(th);
                for (int k = 0; k < 3; ++k) {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int m = 0;
    for (int i = 1; i < 3; ++i)
        if (a[i][i] < a[m][m]) m = i;
    return {v[0][m], v[1][m], v[2][m]};
}

char base_of(const std::string& resname) {
    std::string r = resname;
    if (r.size() == 2 && r[0] == 'D') r = r.substr(1);
    if (r == "A" || r == "C" || r == "G" || r == "T" || r == "U") return r[0];
    return 'N';
}

float vdw_radius_nm(gemmi::El e) {
    switch (e) {
        case gemmi::El::H: return 0.110f;
        case gemmi::El::C: return 0.170f;
        case gemmi::El::N: return 0.155f;
        case gemmi::El::O: return 0.152f;
        case gemmi::El::P: return 0.180f;
        case gemmi::El::S: return 0.180f;
        default: return 0.180f;
    }
}

NucleosomeTemplate build(const gemmi::Structure& st, const std::string& source) {
    NucleosomeTemplate t;
    t.source = source;
    if (st.models.empty()) throw io::InputError(source, 0, "no model in the structure");
    const gemmi::Model& model = st.models[0];
    // DNA chains: those whose residues are mostly nucleotides.
    std::vector<const gemmi::Chain*> dna;
    std::vector<const gemmi::Chain*> protein;
    for (const gemmi::Chain& ch : model.chains) {
        size_t nuc = 0, res = 0;
        for (const gemmi::Residue& r : ch.residues) {
            if (r.het_flag == 'H' && r.name == "HOH") continue;
            ++res;
            nuc += base_of(r.name) != 'N';
        }
        if (res == 0) continue;
        if (nuc * 2 > res) dna.push_back(&ch);
        else protein.push_back(&ch);
    }
    if (dna.size() < 2)
        throw io::InputError(source, 0, fmt::format("a nucleosome template needs two DNA chains, found {}", dna.size()));
    std::vector<D3> dna_pos;
    for (size_t s = 0; s < 2; ++s) {
        for (const gemmi::Residue& r : dna[s]->residues) {
            const char b = base_of(r.name);
            if (b == 'N') continue;
            TemplateNucleotide n{};
            n.base = b;
            n.strand = static_cast<uint8_t>(s);
            n.atom_begin = static_cast<uint32_t>(t.dna_atoms.size());
            for (const gemmi::Atom& a : r.atoms) {
                if (a.element == gemmi::El::H) continue;
                t.dna_atoms.push_back({{static_cast<float>(a.pos.x * 0.1), static_cast<float>(a.pos.y * 0.1),
                                        static_cast<float>(a.pos.z * 0.1)},
                                       vdw_radius_nm(a.element.elem), static_cast<uint8_t>(a.element.atomic_number()),
                                       static_cast<uint32_t>(t.nucleotides.size())});
                dna_pos.push_back({a.pos.x * 0.1, a.pos.y * 0.1, a.pos.z * 0.1});
            }
            n.atom_end = static_cast<uint32_t>(t.dna_atoms.size());
            if (n.atom_end == n.atom_begin) continue;
            if (s == 0) t.sequence += b;
            t.nucleotides.push_back(n);
        }
    }
    for (const gemmi::Chain* ch : protein)
        for (const gemmi::Residue& r : ch->residues)
            for (const gemmi::Atom& a : r.atoms)
                if (a.element != gemmi::El::H && r.name != "HOH")
                    t.protein_atoms.push_back({{static_cast<float>(a.pos.x * 0.1), static_cast<float>(a.pos.y * 0.1),
                                                static_cast<float>(a.pos.z * 0.1)},
                                               vdw_radius_nm(a.element.elem),
                                               static_cast<uint8_t>(a.element.atomic_number()), kNoParent});
    // Frame: centroid, superhelix axis by PCA, oriented from entry to exit.
    D3 c;
    for (const D3& p : dna_pos) c = c + p;
    c = c * (1.0 / static_cast<double>(dna_pos.size()));
    double cov[3][3] = {};
    for (const D3& p : dna_pos) {
        const D3 d = p - c;
        const double v[3] = {d.x, d.y, d.z};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) cov[i][j] += v[i] * v[j];
    }
    D3 axis = unit(smallest_axis(cov));
    auto nuc_centroid = [&](const TemplateNucleotide& n) {
        D3 s;
        for (uint32_t i = n.atom_begin; i < n.atom_end; ++i) {
            const Vec3 p = t.dna_atoms[i].pos;
            s = s + D3{p.x, p.y, p.z};
        }
        return s * (1.0 / (n.atom_end - n.atom_begin));
    };
    // Entry: first nucleotide of the first strand; exit: its last.
    const auto first_strand_end = std::find_if(t.nucleotides.begin(), t.nucleotides.end(),
                                               [](const TemplateNucleotide& n) { return n.strand == 1; });
    const D3 entry = nuc_centroid(t.nucleotides.front());
    const D3 exit = nuc_centroid(*(first_strand_end - 1));
    if (dot(exit - entry, axis) < 0) axis = axis * -1;
    const D3 mid = (entry + exit) * 0.5 - c;
    const D3 x = unit(mid - axis * dot(mid, axis));
    const D3 z = cross(x, axis);
    auto local = [&](D3 p) {
        const D3 d = p - c;
        return Vec3{static_cast<float>(dot(d, x)), static_cast<float>(dot(d, axis)), static_cast<float>(dot(d, z))};
    };
    auto local_vec = [&](Vec3 p) { return local(D3{p.x, p.y, p.z}); };
    for (auto& a : t.dna_atoms) a.pos = local_vec(a.pos);
    for (auto& a : t.protein_atoms) a.pos = local_vec(a.pos);
    for (auto& n : t.nucleotides) {
        const D3 m = nuc_centroid(n);  // already in the local frame
        n.pos = {static_cast<float>(m.x), static_cast<float>(m.y), static_cast<float>(m.z)};
        float r = 0;
        for (uint32_t i = n.atom_begin; i < n.atom_end; ++i) r = std::max(r, distance(t.dna_atoms[i].pos, n.pos));
        n.radius = std::max(0.25f, 0.8f * r);
    }
    t.entry = t.nucleotides.front().pos;
    t.exit = (first_strand_end - 1)->pos;
    const size_t n0 = static_cast<size_t>(first_strand_end - t.nucleotides.begin());
    auto dir = [&](size_t a, size_t b) {
        const Vec3 d = t.nucleotides[b].pos - t.nucleotides[a].pos;
        const float l = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        return l > 0 ? d * (1 / l) : Vec3{0, 1, 0};
    };
    t.entry_dir = dir(std::min<size_t>(3, n0 - 1), 0) * -1.0f;  // into the particle
    t.exit_dir = dir(n0 - 1 - std::min<size_t>(3, n0 - 1), n0 - 1);
    for (const auto& a : t.dna_atoms) t.radius = std::max(t.radius, std::sqrt(a.pos.x * a.pos.x + a.pos.y * a.pos.y + a.pos.z * a.pos.z) + a.radius);
    for (const auto& a : t.protein_atoms) t.radius = std::max(t.radius, std::sqrt(a.pos.x * a.pos.x + a.pos.y * a.pos.y + a.pos.z * a.pos.z) + a.radius);
    return t;
}

}  // namespace

NucleosomeTemplate load_template(const std::string& path) {
    try {
        return build(gemmi::read_structure_file(path), path);
    } catch (const io::InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw io::InputError(path, 0, std::string("cannot read the structure: ") + e.what());
    }
}

NucleosomeTemplate template_from_pdb_text(const std::string& text, const std::string& name) {
    try {
        return build(gemmi::read_pdb_string(text, name), name);
    } catch (const io::InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw io::InputError(name, 0, std::string("cannot read the structure: ") + e.what());
    }
}

const NucleosomeTemplate& builtin_template() {
    static const NucleosomeTemplate t = [] {
        NucleosomeTemplate r = template_from_pdb_text(std::string(embedded::pdb_1aoi()), "1AOI.pdb");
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

}  // namespace st::molecule

#include "core/io/fasta.hpp"

namespace st::molecule {

uint8_t base_code(char b) {
    switch (b) {
        case 'A': return 0;
        case 'C': return 1;
        case 'G': return 2;
        case 'T': case 'U': return 3;
        default: return 4;
    }
}

std::vector<uint8_t> strand_bases(const Genome& g, Range r, const NucleosomeTemplate& t, const io::Fasta* fasta) {
    const size_t n = t.nucleotides.size();
    std::vector<uint8_t> out(r.size() * n);
    size_t first = 0;  // nucleotides of the first strand
    while (first < n && t.nucleotides[first].strand == 0) ++first;
    for (uint32_t i = r.begin; i < r.end; ++i) {
        uint8_t* row = out.data() + static_cast<size_t>(i - r.begin) * n;
        if (!fasta) {
            for (size_t k = 0; k < n; ++k) row[k] = base_code(t.nucleotides[k].base);
            continue;
        }
        const uint32_t chrom = chromosome_of(g, LevelId::Nucleosome, i);
        const uint32_t start = genomic_range(g, LevelId::Nucleosome, i).begin;
        const std::string seq = fasta->fetch(g.chromosomes[chrom].name, start, start + static_cast<uint32_t>(first));
        static const uint8_t complement[5] = {3, 2, 1, 0, 4};
        for (size_t k = 0; k < n; ++k) {
            if (k < first) {
                row[k] = k < seq.size() ? base_code(seq[k]) : 4;
            } else {
                // The second strand runs antiparallel: its k-th nucleotide pairs with first-1-(k-first).
                const size_t partner = first - 1 - std::min(first - 1, k - first);
                row[k] = complement[partner < seq.size() ? base_code(seq[partner]) : 4];
            }
        }
    }
    return out;
}

}  // namespace st::molecule
