// The spatial index of each level of one genome, built on first use on a
// thread of its own, so that a window that asks for it keeps drawing (the
// nucleosome level's grid takes about 1.5 s to build). Where there are no
// threads (a page without them) it is built at once.
// GL-free, no I/O.
#pragma once

#include <array>
#include <exception>
#include <future>
#include <memory>

#include "core/model/genome.hpp"
#include "core/query/spatial_index.hpp"

namespace st::query {

class IndexCache {
public:
    IndexCache() = default;
    ~IndexCache() = default;  // waits for a build in flight (std::async's future does)
    IndexCache(const IndexCache&) = delete;
    IndexCache& operator=(const IndexCache&) = delete;

    // Forgets every index (waiting for one being built): call before the
    // genome changes. g must outlive the cache or the next reset().
    void reset(const Genome* g);
    // The index of level l, or null while it is being built (the first call
    // starts the build). Rethrows a build's error once.
    const SpatialIndex* get(LevelId l);
    // Levels whose build has finished since the last call (bit k: level k).
    unsigned take_finished();
    bool busy() const;  // a build is in flight

private:
    const Genome* genome_ = nullptr;
    std::array<std::unique_ptr<SpatialIndex>, kLevelCount> ready_;
    std::array<std::future<SpatialIndex>, kLevelCount> building_;
    std::array<std::exception_ptr, kLevelCount> errors_;
    void collect();
    unsigned finished_ = 0;
};

}  // namespace st::query
