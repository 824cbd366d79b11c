// The frame layer's PersistentStore on a directory (the cache directory of
// io/cache.hpp): one file per name, written atomically; a file that cannot
// be read or written is no entry.
#pragma once

#include <memory>
#include <string>

#include "core/frame/cache.hpp"

namespace st::io {

class DirectoryStore : public frame::PersistentStore {
public:
    explicit DirectoryStore(std::string dir) : dir_(std::move(dir)) {}
    std::optional<std::string> load(const std::string& name) override;
    void save(const std::string& name, std::string_view bytes) override;

private:
    std::string dir_;
};

// The store on the cache directory (io/cache.hpp's cache_dir()).
std::shared_ptr<frame::PersistentStore> cache_dir_store();

}  // namespace st::io
