#include "loader.hpp"

namespace st::viewer {

GenomeLoader::~GenomeLoader() {
    if (thread_.joinable()) thread_.join();
}

void GenomeLoader::start(const cli::GenomeOptions& o, const std::string& label) {
    if (thread_.joinable()) thread_.join();
    {
        std::lock_guard lock(m_);
        done_.reset();
    }
    label_ = label;
    start_ = std::chrono::steady_clock::now();
    progress_ = -1;
    busy_ = true;
    thread_ = std::thread([this, o] {
        LoadResult r;
        try {
            cli::LoadedGenome g = cli::load_genome(o, [this](uint64_t d, uint64_t t) {
                if (t > 0) progress_ = static_cast<float>(static_cast<double>(d) / static_cast<double>(t));
            });
            r.genome = std::make_unique<Genome>(std::move(g.genome));
            r.source = g.source;
            r.notes = std::move(g.notes);
        } catch (const std::exception& e) {
            r.error = e.what();
            r.source = o.file;
        }
        std::lock_guard lock(m_);
        done_ = std::move(r);
        busy_ = false;
    });
}

double GenomeLoader::seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

std::optional<LoadResult> GenomeLoader::take() {
    std::lock_guard lock(m_);
    if (!done_) return std::nullopt;
    std::optional<LoadResult> r = std::move(done_);
    done_.reset();
    return r;
}

}  // namespace st::viewer
