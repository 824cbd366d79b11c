// The built-in genome for the commands: generated with a progress bar, and
// cached in the native format so that the next start loads it.
#pragma once

#include <string>
#include <vector>

#include "core/model/genome.hpp"
#include "core/synth/generator.hpp"

namespace st::cli {

// `also` (optional) hears the progress too (the viewer's progress bar).
Genome generate_with_progress(const synth::GeneratorOptions& o, const synth::Progress& also = {});
// From the cache, or generated and cached; `notes` says which (and why).
Genome builtin_genome(const synth::GeneratorOptions& o, std::vector<std::string>& notes, const synth::Progress& also = {});

}  // namespace st::cli
