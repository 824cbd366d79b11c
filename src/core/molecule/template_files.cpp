// The parts of the template API that need files (library st_io_files): a
// template read from a path, and nucleotide letters from an indexed FASTA
// (htslib). Declared in core/molecule/template.hpp; kept out of st_molecule
// so that it links without htslib or POSIX file calls.
#include "core/io/fasta.hpp"
#include "core/io/template_reader.hpp"
#include "core/molecule/template.hpp"

namespace st::molecule {

NucleosomeTemplate load_template(const std::string& path) { return io::read_template(path); }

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
