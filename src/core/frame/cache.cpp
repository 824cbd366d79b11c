#include "core/frame/cache.hpp"

namespace st::frame {

void FrameCache::insert(uint64_t key, std::shared_ptr<const void> value, size_t bytes) {
    if (bytes > max_bytes_) return;  // used by this frame, not kept
    lru_.push_front({key, std::move(value), bytes});
    index_[key] = lru_.begin();
    bytes_ += bytes;
    while (bytes_ > max_bytes_ && !lru_.empty()) {
        const Entry& e = lru_.back();
        bytes_ -= e.bytes;
        index_.erase(e.key);
        lru_.pop_back();
    }
}

void FrameCache::clear() {
    lru_.clear();
    index_.clear();
    bytes_ = 0;
}

uint64_t cache_key(std::initializer_list<uint64_t> parts) {
    // FNV-1a over the parts' bytes, then a final mix (splitmix64).
    uint64_t h = 1469598103934665603ull;
    for (uint64_t p : parts)
        for (int i = 0; i < 8; ++i) {
            h ^= (p >> (8 * i)) & 0xFF;
            h *= 1099511628211ull;
        }
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebull;
    return h ^ (h >> 31);
}

}  // namespace st::frame
