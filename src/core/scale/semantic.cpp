#include "core/scale/semantic.hpp"

#include <algorithm>
#include <cmath>

namespace st::scale {

const std::array<SemanticInfo, kSemanticCount>& semantic_table() {
    using S = Semantic;
    using D = DataSource;
    using C = Colouring;
    using P = Scope;
    using T = Transition;
    static const std::array<SemanticInfo, kSemanticCount> t = {{
        {S::Nucleus, "nucleus", D::Chromosome, C::Single, P::All, false, true, T::Embedding, 8000},
        {S::Chromosome, "chromosome", D::Locus, C::Chromosome, P::All, false, false, T::Embedding, 2600},
        {S::ChromosomeDetail, "chromosome-detail", D::Fiber, C::Chromosome, P::All, false, false, T::Embedding, 900},
        {S::Fibers, "fibers", D::Nucleosome, C::Chromosome, P::FocusChromosome, false, false, T::Embedding, 320},
        {S::Nucleosomes, "nucleosomes", D::Nucleotide, C::Chromosome, P::FocusStrand, true, false, T::ColourChange, 140},
        {S::Nucleotides, "nucleotides", D::Nucleotide, C::Nucleotide, P::FocusStrand, false, false, T::Embedding, 45},
        {S::NucleotidesDetail, "nucleotides-detail", D::Atom, C::Nucleotide, P::FocusStrand, false, false, T::ColourChange, 16},
        {S::Atoms, "atoms", D::Atom, C::Element, P::FocusStrand, false, false, T::None, 6},
    }};
    return t;
}

std::optional<Semantic> semantic_from_name(std::string_view n) {
    for (const auto& r : semantic_table())
        if (r.name == n) return r.level;
    return std::nullopt;
}

std::string_view name(DataSource d) {
    static constexpr std::string_view n[] = {"chromosome", "locus", "fiber", "nucleosome", "nucleotide", "atom"};
    return n[static_cast<int>(d)];
}
std::string_view name(Colouring c) {
    static constexpr std::string_view n[] = {"single", "chromosome", "nucleotide", "element"};
    return n[static_cast<int>(c)];
}
std::string_view name(Scope s) {
    static constexpr std::string_view n[] = {"all", "focus-chromosome", "focus-strand"};
    return n[static_cast<int>(s)];
}
std::string_view name(Transition t) {
    static constexpr std::string_view n[] = {"embedding", "colour-change", "none"};
    return n[static_cast<int>(t)];
}

namespace {

double table_height(double s) {
    const auto& t = semantic_table();
    s = std::clamp(s, 0.0, static_cast<double>(kSemanticCount - 1));
    const int k = std::min(static_cast<int>(s), kSemanticCount - 2);
    const double f = s - k;
    return std::exp(std::log(t[k].view_height_nm) * (1 - f) + std::log(t[k + 1].view_height_nm) * f);
}

// The table's height times the genome's size against the reference nucleus,
// a factor that goes log-linearly to 1 at kFramedUntilScale.
double view_height(double s, double diameter_nm) {
    s = std::clamp(s, 0.0, static_cast<double>(kSemanticCount - 1));
    const double ratio = diameter_nm > 0 ? diameter_nm / kNucleusDiameterNm : 1.0;
    const double w = std::max(0.0, 1.0 - s / kFramedUntilScale);
    return table_height(s) * std::pow(ratio, w);
}

}  // namespace

double distance_for_scale(double s, double fov_deg, double genome_diameter_nm) {
    return view_height(s, genome_diameter_nm) / (2 * std::tan(fov_deg * M_PI / 360));
}

double scale_for_distance(double d, double fov_deg, double genome_diameter_nm) {
    // The height falls monotonically with the scale: bisection.
    const double h = d * 2 * std::tan(fov_deg * M_PI / 360);
    double lo = 0, hi = kSemanticCount - 1;
    if (h >= view_height(lo, genome_diameter_nm)) return lo;
    if (h <= view_height(hi, genome_diameter_nm)) return hi;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (view_height(mid, genome_diameter_nm) > h ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace st::scale
