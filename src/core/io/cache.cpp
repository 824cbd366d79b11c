#include "core/io/cache.hpp"

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <xxhash.h>

#include "core/io/error.hpp"
#include "core/io/native.hpp"

namespace st::io {

std::string cache_dir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/scaletrotter";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/scaletrotter";
    return "/tmp/scaletrotter-cache";
}

std::string cache_path(const std::string& key) {
    const std::string full = fmt::format("v{}|{}", kNativeVersion, key);
    return fmt::format("{}/genome-{:016x}.stg", cache_dir(), XXH3_64bits(full.data(), full.size()));
}

CacheResult cached_genome(const std::string& key, const std::function<Genome()>& make) {
    CacheResult r;
    r.path = cache_path(key);
    std::error_code ec;
    if (std::filesystem::exists(r.path, ec)) {
        try {
            r.genome = read_native(r.path);
            r.from_cache = true;
            return r;
        } catch (const InputError& e) {
            r.note = fmt::format("cache unusable ({}); regenerating", e.what());
        }
    }
    r.genome = make();
    std::filesystem::create_directories(cache_dir(), ec);
    try {
        write_native(r.genome, r.path);
    } catch (const std::exception& e) {
        r.note += (r.note.empty() ? "" : "; ") + fmt::format("could not write the cache: {}", e.what());
    }
    return r;
}

}  // namespace st::io
