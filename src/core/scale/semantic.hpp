// The paper's eight semantic levels (Table 1) and the continuous scale value
// that moves between them. Level k is shown at scale S = k; S = k + t is the
// transition from level k to level k+1.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace st::scale {

enum class Semantic : uint8_t {
    Nucleus, Chromosome, ChromosomeDetail, Fibers, Nucleosomes, Nucleotides, NucleotidesDetail, Atoms
};
inline constexpr int kSemanticCount = 8;

// What a level draws: a data level of the genome, or the nucleosome template.
enum class DataSource : uint8_t { Chromosome, Locus, Fiber, Nucleosome, Nucleotide, Atom };
enum class Colouring : uint8_t { Single, Chromosome, Nucleotide, Element };
enum class Scope : uint8_t { All, FocusChromosome, FocusStrand };
enum class Transition : uint8_t { Embedding, ColourChange, None };

struct SemanticInfo {
    Semantic level;
    std::string_view name;
    DataSource data;
    Colouring colouring;
    Scope scope;
    bool links;           // linker DNA drawn (nucleosomes level only)
    bool outline;         // one outline around the whole shape (nucleus level)
    Transition to_next;   // how this level turns into the next
    double view_height_nm;  // height of the view at the focus when the level is shown
};

// Table 1 of the paper, one row per level.
const std::array<SemanticInfo, kSemanticCount>& semantic_table();
inline const SemanticInfo& info(Semantic s) { return semantic_table()[static_cast<int>(s)]; }
std::optional<Semantic> semantic_from_name(std::string_view name);
std::string_view name(DataSource d);
std::string_view name(Colouring c);
std::string_view name(Scope s);
std::string_view name(Transition t);

// Physical sizes the levels are tied to (paper, section 1).
inline constexpr double kNucleusDiameterNm = 6000;
inline constexpr double kBasePairNm = 2.0;
inline constexpr double kAtomNm = 0.12;

// Until this scale the view heights of the coarse levels are fitted to the
// genome's own diameter (the table's are for a nucleus of kNucleusDiameterNm);
// from here on they are the physical scales of the table.
inline constexpr double kFramedUntilScale = 2.0;

// Camera distance to the focus at which scale S is shown (log-linear between
// the levels' view heights), for a genome of the given diameter, and its
// inverse, clamped to [0, 7].
double distance_for_scale(double s, double fov_deg, double genome_diameter_nm = kNucleusDiameterNm);
double scale_for_distance(double d, double fov_deg, double genome_diameter_nm = kNucleusDiameterNm);

}  // namespace st::scale
