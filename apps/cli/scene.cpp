#include "scene.hpp"

#include <cstdlib>
#include <spdlog/spdlog.h>

#include "core/io/fasta.hpp"

namespace st::cli {
namespace {

constexpr const char* kLlvmpipeThreads = "2";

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

void prefer_llvmpipe_threads() { ::setenv("LP_NUM_THREADS", kLlvmpipeThreads, 0); }

Scene::Scene(const Genome& g, const std::string& template_file, const std::string& fasta_file, int w, int h)
    : genome_(g), context_((prefer_llvmpipe_threads(), render::GlApi::Desktop33)), renderer_(context_, {w, h}) {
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
    profile_env_ = std::getenv("ST_RENDER_PROFILE") != nullptr;
    if (profile_env_) renderer_.set_profiling(true);
}

Scene::~Scene() = default;

render::FrameStats Scene::draw(const plan::RenderPlan& p, const scale::ScaleParams& params) {
    const auto t0 = std::chrono::steady_clock::now();
    frame_ = frame::build_frame(genome_, p, params, assets_, {renderer_.width(), renderer_.height()}, cache_);
    build_ = std::chrono::steady_clock::now() - t0;
    auto stats = renderer_.draw(frame_);
    if (profile_env_)
        spdlog::info("passes: spheres {:.1f} ms, SSAO {:.1f} ms, composite {:.1f} ms, outline {:.1f} ms, rest {:.1f} ms",
                     stats.pass_ms[0], stats.pass_ms[1], stats.pass_ms[2], stats.pass_ms[3], stats.pass_ms[4]);
    return stats;
}

}  // namespace st::cli
