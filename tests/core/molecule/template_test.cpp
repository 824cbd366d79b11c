// The nucleosome template from PDB 1AOI (and any other structure file),
// nucleosome orientations along a fiber, and linker DNA.
#include "core/molecule/template.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>

#include "core/io/error.hpp"
#include "core/io/fasta.hpp"
#include <filesystem>
#include <unistd.h>
#include "core/synth/generator.hpp"

using namespace st;
using namespace st::molecule;

TEST(Template, BuiltIn1AOIHas292NucleotidesAndItsAtoms) {
    const NucleosomeTemplate& t = builtin_template();
    ASSERT_EQ(t.nucleotides.size(), 292u);  // chains I and J, 146 each
    EXPECT_EQ(t.sequence.size(), 146u);
    EXPECT_EQ(t.sequence.substr(0, 5), "ATCAA");  // SEQRES of chain I: DA DT DC DA DA
    // Heavy atoms of the DNA (5980 ATOM records of chains I and J) and of the histones.
    EXPECT_EQ(t.dna_atoms.size(), 5980u);
    // Histones: the 6386 ATOM records of chains A-H plus the few non-water hetero atoms.
    EXPECT_GE(t.protein_atoms.size(), 6386u);
    EXPECT_LE(t.protein_atoms.size(), 6386u + 19u);
    size_t sulfur = 0;
    for (const auto& a : t.protein_atoms) sulfur += a.element == 16;
    EXPECT_EQ(sulfur, 12u);
    std::map<int, size_t> el;
    for (const auto& a : t.dna_atoms) el[a.element]++;
    EXPECT_EQ(el.size(), 4u);  // C, N, O, P
    EXPECT_EQ(el[15], 290u);   // one phosphate per nucleotide, less the two 5' ends
    EXPECT_GT(el[6], el[8]);
    size_t strand1 = 0;
    for (const auto& n : t.nucleotides) {
        strand1 += n.strand == 1;
        EXPECT_TRUE(n.base == 'A' || n.base == 'C' || n.base == 'G' || n.base == 'T');
        EXPECT_GT(n.atom_end, n.atom_begin);
    }
    EXPECT_EQ(strand1, 146u);
    // A core particle is about 11 nm across and 6 nm high (histone tails reach farther).
    EXPECT_GT(t.radius, 4.5f);
    EXPECT_LT(t.radius, 10.0f);
    float ymin = 1e9f, ymax = -1e9f;
    for (const auto& n : t.nucleotides) {
        ymin = std::min(ymin, n.pos.y);
        ymax = std::max(ymax, n.pos.y);
    }
    EXPECT_LT(ymax - ymin, 8.0f);  // the superhelix axis is the short one
    EXPECT_GT(t.exit.y, t.entry.y);  // y points from entry to exit
}

namespace {

// A second structure in another format: 1AOI's atoms as a minimal mmCIF,
// less the last base pair at one end (145 bp, 290 nucleotides).
std::string trimmed_mmcif() {
    std::ifstream in(ST_DATA_DIR "/pdb/1AOI.pdb");
    std::string out =
        "data_trimmed\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
        "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n"
        "_atom_site.Cartn_x\n_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n"
        "_atom_site.auth_seq_id\n_atom_site.auth_asym_id\n_atom_site.pdbx_PDB_model_num\n";
    std::string line;
    int id = 0;
    while (std::getline(in, line)) {
        if (line.rfind("ATOM", 0) != 0) continue;
        auto field = [&](size_t a, size_t n) {
            std::string f = line.substr(a, n);
            f.erase(0, f.find_first_not_of(' '));
            f.erase(f.find_last_not_of(' ') + 1);
            return f;
        };
        const std::string chain = field(21, 1), seq = field(22, 4);
        if ((chain == "I" && seq == "146") || (chain == "J" && seq == "147")) continue;  // chain J is numbered 147-292
        out += "ATOM " + std::to_string(++id) + " " + field(76, 2) + " \"" + field(12, 4) + "\" . " + field(17, 3) + " " + chain +
               " " + seq + " " + field(30, 8) + " " + field(38, 8) + " " + field(46, 8) + " 1.0 20.0 " + seq + " " + chain + " 1\n";
    }
    return out;
}

}  // namespace

TEST(Template, ASecondStructureInMmcif) {
    const auto path = std::filesystem::temp_directory_path() / ("st_trimmed_" + std::to_string(::getpid()) + ".cif");
    std::ofstream(path) << trimmed_mmcif();
    const NucleosomeTemplate t = load_template(path.string());
    std::filesystem::remove(path);
    EXPECT_EQ(t.nucleotides.size(), 290u);
    EXPECT_EQ(t.sequence.size(), 145u);
    EXPECT_GE(t.protein_atoms.size(), 6386u);
    EXPECT_LT(t.dna_atoms.size(), builtin_template().dna_atoms.size());
    EXPECT_GT(t.radius, 4.5f);
}

TEST(Template, AnyStructureFileIsReadTheSameWay) {
    // The same entry as a file on disk (the PDB reader and mmCIF-capable path).
    const NucleosomeTemplate t = load_template(ST_DATA_DIR "/pdb/1AOI.pdb");
    EXPECT_EQ(t.nucleotides.size(), 292u);
    EXPECT_EQ(t.dna_atoms.size(), builtin_template().dna_atoms.size());
    // A structure with one DNA chain is no nucleosome template.
    const std::string one_chain =
        "ATOM      1  P    DA I   1      10.000  10.000  10.000  1.00 20.00           P\n"
        "ATOM      2  C1'  DA I   1      11.000  10.000  10.000  1.00 20.00           C\n"
        "END\n";
    EXPECT_THROW(template_from_pdb_text(one_chain, "one.pdb"), io::InputError);
    EXPECT_THROW(load_template("/nonexistent/x.cif"), io::InputError);
}

TEST(Template, FramesAreContinuousAlongTheFiber) {
    synth::GeneratorOptions o;
    synth::apply_preset("mini", o);
    o.only = {"chr21"};
    const Genome g = synth::generate(o);
    const Range r{0, 500};
    const auto frames = nucleosome_frames(g, r, builtin_template());
    ASSERT_EQ(frames.size(), 500u);
    double worst = 1;
    for (size_t i = 1; i < frames.size(); ++i) {
        // Orthonormal, and x turns little from one nucleosome to the next.
        const Vec3 x0 = frames[i - 1].apply({1, 0, 0}), x1 = frames[i].apply({1, 0, 0});
        const Vec3 y1 = frames[i].apply({0, 1, 0});
        EXPECT_NEAR(x1.x * y1.x + x1.y * y1.y + x1.z * y1.z, 0.0, 1e-4);
        worst = std::min<double>(worst, x0.x * x1.x + x0.y * x1.y + x0.z * x1.z);
    }
    EXPECT_GT(worst, -0.2);  // no flips
    // Each core's entry-to-exit chord follows the chain: it points along the
    // step from the previous nucleosome to the next.
    const auto& t = builtin_template();
    const auto& pos = g.level(LevelId::Nucleosome).pos;
    double along = 0;
    for (uint32_t i = 1; i + 1 < r.end; ++i) {
        const Vec3 chord = frames[i].apply(t.exit - t.entry), step = pos[i + 1] - pos[i - 1];
        along += (chord.x * step.x + chord.y * step.y + chord.z * step.z) / (distance(chord, {}) * distance(step, {}));
    }
    EXPECT_GT(along / (r.end - 2), 0.999);
    const auto links = linker_dna(g, r, frames, builtin_template());
    EXPECT_GT(links.size(), 499u * 10);  // tens of base pairs each, two strands
    for (const auto& s : links) EXPECT_LT(s.nucleosome, 500u);
}

TEST(Template, NucleotideLettersFromAFasta) {
    // The index (.fai) is written next to the FASTA: use a copy.
    const auto dir = std::filesystem::temp_directory_path() / ("st_fasta_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto fa = dir / "tiny.fa";
    std::filesystem::copy_file(ST_TEST_DATA "/fasta/tiny.fa", fa, std::filesystem::copy_options::overwrite_existing);
    const io::Fasta fasta(fa.string());
    struct FastaSource : SequenceSource {
        const io::Fasta& f;
        explicit FastaSource(const io::Fasta& x) : f(x) {}
        std::string fetch(const std::string& c, uint32_t b, uint32_t e) const override { return f.fetch(c, b, e); }
        std::string id() const override { return f.path(); }
    } source(fasta);
    const std::string head = fasta.fetch("chr21", 0, 10);
    ASSERT_EQ(head.size(), 10u);
    EXPECT_EQ(fasta.fetch("21", 0, 10), head);
    EXPECT_THROW(fasta.fetch("chr22", 0, 10), io::InputError);

    synth::GeneratorOptions o;
    synth::apply_preset("mini", o);
    o.only = {"chr21"};
    const Genome g = synth::generate(o);
    const auto& t = builtin_template();
    const auto codes = strand_bases(g, {0, 2}, t, &source);
    ASSERT_EQ(codes.size(), 2 * t.nucleotides.size());
    const std::string ref = fasta.fetch("chr21", 0, 146);
    for (size_t k = 0; k < 146; ++k) EXPECT_EQ(codes[k], base_code(ref[k]));
    // The second strand pairs antiparallel: its first nucleotide with the first strand's last.
    EXPECT_EQ(codes[146], 3 - base_code(ref[145]));
    EXPECT_EQ(codes[291], 3 - base_code(ref[0]));
    // The second nucleosome starts 200 bp further.
    EXPECT_EQ(codes[292], base_code(fasta.fetch("chr21", 200, 201)[0]));
    // Linker DNA takes the reference's bases after the core (146 bp in 1AOI),
    // each base pair as two spheres (the strands), complementary.
    const auto frames = nucleosome_frames(g, {0, 2}, t);
    const auto links = linker_dna(g, {0, 2}, frames, t, &source);
    ASSERT_EQ(links.size(), 2u * linker_bp(g, 0, t));
    const std::string linker_ref = fasta.fetch("chr21", 146, 146 + linker_bp(g, 0, t));
    for (size_t k = 0; k < linker_ref.size(); ++k) {
        EXPECT_EQ(links[2 * k].base, base_code(linker_ref[k]));
        EXPECT_EQ(links[2 * k + 1].base, 3 - base_code(linker_ref[k]));
    }
    for (const auto& l : linker_dna(g, {0, 2}, frames, t)) EXPECT_EQ(l.base, 4);  // no reference: N
    // Without a FASTA: the template's own sequence.
    const auto own = strand_bases(g, {0, 1}, t, nullptr);
    EXPECT_EQ(own[0], base_code(t.sequence[0]));
    std::filesystem::remove_all(dir);
}

TEST(Template, LinkerDnaIsAsLongAsItsBasePairs) {
    // 200 bp per nucleosome, 146 on 1AOI's core: 54 bp of linker, 0.34 nm
    // each along the path (18.4 nm), 2 nm across.
    synth::GeneratorOptions o;
    synth::apply_preset("mini", o);
    o.only = {"chr21"};
    const Genome g = synth::generate(o);
    const auto& t = builtin_template();
    const Range r{0, 300};
    const auto frames = nucleosome_frames(g, r, builtin_template());
    const auto links = linker_dna(g, r, frames, t);
    EXPECT_EQ(linker_bp(g, 0, t), 54u);
    size_t at = 0, matching = 0, linkers = 0;
    double widest = 0;
    for (uint32_t i = r.begin; i + 1 < r.end; ++i) {
        const uint32_t bp = linker_bp(g, i, t);
        if (bp == 0) continue;
        ++linkers;
        ASSERT_LE(at + 2 * bp, links.size());
        double contour = 0;
        Vec3 prev{};
        for (uint32_t k = 0; k < bp; ++k) {
            const auto& a = links[at + 2 * k];
            const auto& b = links[at + 2 * k + 1];
            EXPECT_EQ(a.nucleosome, i);
            const Vec3 mid = (a.pos + b.pos) * 0.5f;
            widest = std::max<double>(widest, distance(a.pos, mid) + a.radius);
            if (k > 0) contour += distance(prev, mid);
            prev = mid;
        }
        // Centre to centre of the first and last base pair: bp - 1 rises.
        const double want = (bp - 1) * kBasePairRiseNm;
        const bool fits = std::abs(contour - want) < 0.1 * want;
        matching += fits;
        if (!fits) {
            EXPECT_GT(contour, want) << "only a gap longer than the linker stretches it";
        }
        at += 2 * bp;
    }
    EXPECT_EQ(at, links.size());
    EXPECT_LE(widest, 0.5 * kLinkerDiameterNm + 1e-3);
    EXPECT_GT(widest, 0.4 * kLinkerDiameterNm);
    // Linkers whose ends lie further apart than 18 nm are drawn straight and
    // longer. With the generator's bound on consecutive centres and the
    // cores turned so that their entry-to-exit chord follows the chain, all
    // but a rare corner fit (82% before both; 2 of 2998 on the first 3000).
    EXPECT_GE(matching, linkers * 99 / 100) << matching << " of " << linkers;
}
