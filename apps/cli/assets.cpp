#include "assets.hpp"

#include <spdlog/spdlog.h>

#include "core/io/fasta.hpp"

namespace st::cli {
namespace {

// The reference as the frame layer reads it.
class FastaSequence : public frame::SequenceSource {
public:
    explicit FastaSequence(const io::Fasta& f) : fasta_(f) {}
    std::string fetch(const std::string& chromosome, uint32_t begin, uint32_t end) const override {
        return fasta_.fetch(chromosome, begin, end);
    }
    std::string id() const override { return "fasta:" + fasta_.path(); }

private:
    const io::Fasta& fasta_;
};

}  // namespace

SceneAssets::SceneAssets(const std::string& template_file, const std::string& fasta_file) {
    assets_.nucleosome_template = &molecule::builtin_template();
    if (!template_file.empty()) {
        own_template_ = molecule::load_template(template_file);
        spdlog::info("template {}: {} nucleotides, {} DNA atoms, {} protein atoms", template_file, own_template_.nucleotides.size(),
                     own_template_.dna_atoms.size(), own_template_.protein_atoms.size());
        assets_.nucleosome_template = &own_template_;
    }
    if (!fasta_file.empty()) {
        fasta_ = std::make_unique<io::Fasta>(fasta_file);
        sequence_ = std::make_unique<FastaSequence>(*fasta_);
        assets_.sequence = sequence_.get();
    }
}

SceneAssets::~SceneAssets() = default;

}  // namespace st::cli
