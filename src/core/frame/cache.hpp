// The frame layer's cache: instance blocks of level scopes, the molecular
// data of focus strands and the template tables, shared by frames and
// evicted least-recently-used beyond a byte limit, so moving the focus
// never grows memory without bound.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/frame/frame.hpp"

namespace st::frame {

inline constexpr size_t kDefaultCacheBytes = size_t{512} << 20;  // 512 MiB

// Bytes kept between runs, for entries that cost much to make and never
// change for the same key (the template's view sets). The frame layer makes
// no file calls: the CLI and the viewer give a store on their cache
// directory (io/directory_store.hpp); a browser gives none.
class PersistentStore {
public:
    virtual ~PersistentStore() = default;
    virtual std::optional<std::string> load(const std::string& name) = 0;  // nullopt: none
    virtual void save(const std::string& name, std::string_view bytes) = 0;  // a failure keeps nothing, silently
};

class FrameCache {
public:
    explicit FrameCache(size_t max_bytes = kDefaultCacheBytes) : max_bytes_(max_bytes) {}

    // The entry under `key`, made by `make` when missing (then counted and
    // the least recently used entries evicted until the cache fits again;
    // an entry larger than the limit is returned but not kept).
    template <class T, class Make>
    std::shared_ptr<const T> get(uint64_t key, Make&& make) {
        if (auto it = index_.find(key); it != index_.end()) {
            lru_.splice(lru_.begin(), lru_, it->second);
            ++hits_;
            return std::static_pointer_cast<const T>(it->second->value);
        }
        ++misses_;
        std::shared_ptr<const T> v = std::make_shared<const T>(make());
        insert(key, v, v->bytes());
        return v;
    }

    void clear();
    void set_store(std::shared_ptr<PersistentStore> s) { store_ = std::move(s); }
    PersistentStore* store() const { return store_.get(); }
    size_t bytes() const { return bytes_; }
    size_t max_bytes() const { return max_bytes_; }
    size_t entries() const { return lru_.size(); }
    uint64_t hits() const { return hits_; }
    uint64_t misses() const { return misses_; }
    bool contains(uint64_t key) const { return index_.count(key) != 0; }

private:
    struct Entry {
        uint64_t key;
        std::shared_ptr<const void> value;
        size_t bytes;
    };
    void insert(uint64_t key, std::shared_ptr<const void> value, size_t bytes);

    size_t max_bytes_;
    std::shared_ptr<PersistentStore> store_;
    size_t bytes_ = 0;
    uint64_t hits_ = 0, misses_ = 0;
    std::list<Entry> lru_;  // most recent first
    std::unordered_map<uint64_t, std::list<Entry>::iterator> index_;
};

// Cache keys: a hash of what an entry is made from.
uint64_t cache_key(std::initializer_list<uint64_t> parts);

}  // namespace st::frame
