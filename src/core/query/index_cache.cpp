// IndexCache: see index_cache.hpp.
#include "core/query/index_cache.hpp"

#include <chrono>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace st::query {

namespace {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
constexpr bool kThreads = false;
#else
constexpr bool kThreads = true;
#endif
}  // namespace

void IndexCache::reset(const Genome* g) {
    building_ = {};  // a future of std::async waits for its build when dropped
    for (auto& r : ready_) r.reset();
    errors_ = {};
    finished_ = 0;
    genome_ = g;
}

// Moves finished builds into ready_, or their error into errors_.
void IndexCache::collect() {
    for (int k = 0; k < kLevelCount; ++k) {
        auto& b = building_[k];
        if (!b.valid() || b.wait_for(std::chrono::seconds(0)) != std::future_status::ready) continue;
        finished_ |= 1u << k;
        try {
            ready_[k] = std::make_unique<SpatialIndex>(b.get());
        } catch (...) {
            errors_[k] = std::current_exception();
        }
    }
}

const SpatialIndex* IndexCache::get(LevelId l) {
    if (!genome_) throw std::logic_error("index cache: no genome");
    if (!genome_->has(l)) throw std::invalid_argument("index cache: the genome has no such level");
    const int k = static_cast<int>(l);
    collect();
    if (ready_[k]) return ready_[k].get();
    if (errors_[k]) std::rethrow_exception(std::exchange(errors_[k], nullptr));  // once; the next call tries again
    if (building_[k].valid()) return nullptr;
    const Genome* g = genome_;
    auto build = [g, l] { return SpatialIndex::of_level(*g, l); };
    if (kThreads) {
        try {
            building_[k] = std::async(std::launch::async, build);
            return nullptr;
        } catch (const std::system_error&) {
            // no thread to be had: build it here
        }
    }
    ready_[k] = std::make_unique<SpatialIndex>(build());
    return ready_[k].get();
}

unsigned IndexCache::take_finished() {
    collect();
    const unsigned f = finished_;
    finished_ = 0;
    return f;
}

bool IndexCache::busy() const {
    for (const auto& b : building_)
        if (b.valid() && b.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return true;
    return false;
}

}  // namespace st::query
