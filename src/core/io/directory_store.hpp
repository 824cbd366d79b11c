// The frame layer's PersistentStore on a directory (the cache directory of
// io/cache.hpp): one file per name, written atomically; a file that cannot
// be read or written is no entry. Bounded: after a save, the files of the
// same kind (the name up to its first '-', as "viewsets-") beyond
// `max_kind_bytes` go, least recently used first (a load counts as a use),
// so that sets of older makings or templates do not pile up (18-25 MB each).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/frame/cache.hpp"

namespace st::io {

inline constexpr uint64_t kStoreKindBytes = 128ull << 20;  // per kind: five sets of the built-in nucleosome's atoms

class DirectoryStore : public frame::PersistentStore {
public:
    explicit DirectoryStore(std::string dir, uint64_t max_kind_bytes = kStoreKindBytes)
        : dir_(std::move(dir)), max_kind_bytes_(max_kind_bytes) {}
    std::optional<std::string> load(const std::string& name) override;
    void save(const std::string& name, std::string_view bytes) override;

private:
    void trim(const std::string& kept);
    std::string dir_;
    uint64_t max_kind_bytes_;
};

// The store on the cache directory (io/cache.hpp's cache_dir()).
std::shared_ptr<frame::PersistentStore> cache_dir_store();

}  // namespace st::io
