#include "builtin.hpp"

#include "core/io/cache.hpp"
#include "progress.hpp"

namespace st::cli {

Genome generate_with_progress(const synth::GeneratorOptions& o, const synth::Progress& also) {
    ProgressBar bar("generating genome");
    Genome g = synth::generate(o, [&](uint64_t d, uint64_t t) {
        bar.update(d, t);
        if (also) also(d, t);
    });
    bar.finish();
    return g;
}

Genome builtin_genome(const synth::GeneratorOptions& o, std::vector<std::string>& notes, const synth::Progress& also) {
    auto r = io::cached_genome(synth::options_key(o), [&] { return generate_with_progress(o, also); });
    if (!r.note.empty()) notes.push_back(r.note);
    notes.push_back(r.from_cache ? "loaded from cache " + r.path : "generated and cached in " + r.path);
    return std::move(r.genome);
}

}  // namespace st::cli
