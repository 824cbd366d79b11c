// The nucleosome template: one nucleosome core particle (PDB 1AOI by
// default, any PDB or mmCIF one on request) as nucleotides and atoms in a
// local frame, placed at every nucleosome of the genome. Data, not code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/genome.hpp"

namespace st::molecule {

struct TemplateAtom {
    Vec3 pos;             // nm, template frame
    float radius;         // van der Waals radius, nm
    uint8_t element;      // atomic number
    uint32_t nucleotide;  // index into nucleotides; kNoParent for protein atoms
    uint8_t chain = 0;    // protein atoms: index of the chain among the protein chains (file order)
};

struct TemplateNucleotide {
    Vec3 pos;        // centroid of its atoms, nm, template frame
    float radius;    // enclosing radius of its atoms' centres
    char base;       // A, C, G, T (U, or N when unknown)
    uint8_t strand;  // 0 or 1: which DNA chain
    uint32_t atom_begin, atom_end;  // its atoms in dna_atoms
};

// Frame: origin at the DNA centroid; y along the superhelix axis, pointing
// from the DNA's entry to its exit; x toward the entry/exit side.
struct NucleosomeTemplate {
    std::string source;   // file name, or "built-in 1AOI"
    std::vector<TemplateNucleotide> nucleotides;
    std::vector<TemplateAtom> dna_atoms;
    std::vector<TemplateAtom> protein_atoms;  // the histone octamer
    Vec3 entry, exit;     // where the DNA enters and leaves (nm, template frame)
    Vec3 entry_dir, exit_dir;  // direction of the DNA there, pointing along the chain
    std::string sequence;      // bases of the first DNA chain
    float radius = 0;          // of the sphere enclosing every atom
};

// Reads a PDB or mmCIF file (gemmi); throws io::InputError when the file has
// no two DNA chains.
NucleosomeTemplate load_template(const std::string& path);
// PDB 1AOI, built into the binary.
const NucleosomeTemplate& builtin_template();
NucleosomeTemplate template_from_pdb_text(const std::string& text, const std::string& name);

// Orientations of consecutive nucleosomes from their neighbours along the
// fiber: the template's entry-to-exit chord along the chain tangent, so each
// core hands its DNA on toward the next one, and the rest carried along
// without twisting (a rotation-minimising frame), so no sudden flips.
// Row-major 3x3, template to world.
struct Frame {
    float m[9];
    Vec3 apply(Vec3 v) const {
        return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
                m[6] * v.x + m[7] * v.y + m[8] * v.z};
    }
};
std::vector<Frame> nucleosome_frames(const Genome& g, Range nucleosomes, const NucleosomeTemplate& t);

// Linker DNA from each nucleosome's exit to the next one's entry, as two
// helical strands of nucleotide spheres on a smooth (Hermite) path.
struct LinkerSphere {
    Vec3 pos;
    float radius;
    uint32_t nucleosome;  // the nucleosome it leaves
    uint8_t base = 4;     // base code (A0 C1 G2 T3, N4 without a reference)
};
// The DNA between two nucleosome cores: its base pairs (the nucleosome's
// genomic length less the template's core), 0.34 nm each along a path of
// that contour length (kBasePairRiseNm), 2 nm across. A linker whose ends
// lie further apart than its contour length is drawn straight, its base
// pairs spread over the gap.
inline constexpr float kBasePairRiseNm = 0.34f;
inline constexpr float kLinkerDiameterNm = 2.0f;
class SequenceSource;
std::vector<LinkerSphere> linker_dna(const Genome& g, Range nucleosomes, const std::vector<Frame>& frames,
                                     const NucleosomeTemplate& t, const SequenceSource* seq = nullptr);
// Base pairs of linker DNA after nucleosome i (0 when it ends its chain).
uint32_t linker_bp(const Genome& g, uint32_t nucleosome, const NucleosomeTemplate& t);

}  // namespace st::molecule

namespace st::molecule {

// Nucleotide letters of a reference (a FASTA, a 2bit, bytes in memory).
class SequenceSource {
public:
    virtual ~SequenceSource() = default;
    // Bases [begin, end) of a chromosome, upper or lower case; shorter (or
    // empty) where the reference ends or lacks the chromosome.
    virtual std::string fetch(const std::string& chromosome, uint32_t begin, uint32_t end) const = 0;
    virtual std::string id() const = 0;  // names the source in cache keys
};

// Base of every template nucleotide at every nucleosome of a range, as codes
// A=0, C=1, G=2, T=3, other=4, row-major (nucleosome, nucleotide). With a
// reference, the first strand reads it from the nucleosome's start, the
// second its complement; without one, the template's own sequence.
std::vector<uint8_t> strand_bases(const Genome& g, Range nucleosomes, const NucleosomeTemplate& t, const SequenceSource* seq);
uint8_t base_code(char b);

}  // namespace st::molecule
