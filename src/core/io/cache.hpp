// The cache of generated genomes in the native format, under
// $XDG_CACHE_HOME/scaletrotter (or ~/.cache/scaletrotter).
#pragma once

#include <functional>
#include <string>

#include "core/model/genome.hpp"

namespace st::io {

std::string cache_dir();
// File name for a generator options key (a hash of it).
std::string cache_path(const std::string& options_key);

struct CacheResult {
    Genome genome;
    bool from_cache = false;
    std::string path;
    std::string note;  // why the cache was (re)generated, if it was
};

// Loads the cached genome for the key, or calls make() and stores its result.
// A truncated, corrupted or older cache file is reported and regenerated.
CacheResult cached_genome(const std::string& options_key, const std::function<Genome()>& make);

}  // namespace st::io
