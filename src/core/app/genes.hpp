// The gene table (data/genome/genes_GRCh38.tsv, built into the binary) and
// the cytobands (data/genome/hg38.cytoBandIdeo.txt): lookup by symbol,
// completion, the genes nearest a position, the bands of a chromosome for
// an ideogram. Plain data, GL-free.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace st::app {

struct Gene {
    std::string chrom;        // "chr17"
    uint32_t start = 0;       // 0-based, half-open
    uint32_t end = 0;
    std::string symbol;       // "TP53"
    std::string description;  // "tumor protein p53"
    uint32_t rank = 0;        // row in the table: 0 is the most cited
};

struct NearGene {
    const Gene* gene = nullptr;
    uint32_t distance_bp = 0;  // 0 when the position is inside the gene
};

// Whether a genome's assembly is the gene table's (GRCh38 / hg38; an
// unknown assembly is taken to be).
bool is_grch38(std::string_view assembly);

class GeneTable {
public:
    GeneTable() = default;
    // Parses a table of chrom, start (1-based), end, symbol, id, description
    // ('#' comments and the header skipped); throws std::invalid_argument
    // naming the line on a malformed row.
    static GeneTable parse(std::string_view text);
    // A user's gene table (--genes): GTF (every row with a gene_id extends
    // that gene's span; its symbol is gene_name, else gene_id; its
    // description gene_biotype or gene_type) or BED with a name column (the
    // symbol), by content; throws io::InputError naming `name` and the line.
    static GeneTable parse_gtf(std::string_view text, const std::string& name);
    static GeneTable parse_bed(std::string_view text, const std::string& name);
    static GeneTable parse_user(std::string_view text, const std::string& name);
    // The genes in table order (the first is found first among equal symbols).
    static GeneTable from_genes(std::vector<Gene> genes, std::string assembly);
    // The built-in GRCh38 table.
    static const GeneTable& builtin();

    // The table's assembly ("GRCh38" for the built-in one; "" for a user's
    // table: taken to be the genome's).
    const std::string& assembly() const { return assembly_; }
    // Whether the table places genes on a genome of this assembly.
    bool fits(std::string_view genome_assembly) const { return assembly_.empty() || is_grch38(genome_assembly); }

    size_t size() const { return genes_.size(); }
    const std::vector<Gene>& genes() const { return genes_; }
    // Case-insensitive exact symbol; null when unknown.
    const Gene* find(std::string_view symbol) const;
    // Symbols starting with `prefix` (case-insensitive), most cited first.
    std::vector<const Gene*> complete(std::string_view prefix, size_t limit) const;
    // The `limit` genes nearest the range [begin, end) of chrom, nearest
    // first (distance 0: overlapping it).
    std::vector<NearGene> nearest(std::string_view chrom, uint32_t begin, uint32_t end, size_t limit) const;

private:
    void index();
    std::string assembly_;
    std::vector<Gene> genes_;              // table order (most cited first)
    std::vector<uint32_t> by_symbol_;      // indices sorted by upper-case symbol
    std::vector<std::string> symbol_keys_; // the upper-case symbols in by_symbol_'s order (made once)
    std::vector<uint32_t> by_position_;    // indices sorted by (chrom, start)
    std::vector<uint32_t> max_end_;        // per by_position_ entry: the largest end up to it on its chromosome
};

struct Cytoband {
    uint32_t start = 0, end = 0;  // 0-based, half-open
    std::string name;             // "p36.33"
    std::string stain;            // gneg, gpos25..gpos100, acen, gvar, stalk
};

class Cytobands {
public:
    // UCSC cytoBandIdeo rows: chrom, start, end, name, gieStain.
    static Cytobands parse(std::string_view text);
    static const Cytobands& builtin();  // hg38
    // The bands of a chromosome, in order (empty when unknown).
    const std::vector<Cytoband>& of(std::string_view chrom) const;
    // The band holding bp ("" when none).
    std::string band_at(std::string_view chrom, uint32_t bp) const;
    // Grey level 0..1 of a band's stain for drawing (gneg light, gpos100 dark).
    static float shade(std::string_view stain);

private:
    std::vector<std::pair<std::string, std::vector<Cytoband>>> chroms_;
};

}  // namespace st::app
