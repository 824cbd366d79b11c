#include "core/io/directory_store.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/cache.hpp"
#include "core/io/files.hpp"

namespace st::io {

std::optional<std::string> DirectoryStore::load(const std::string& name) {
    const std::string path = dir_ + "/" + name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    try {
        return read_file(path);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void DirectoryStore::save(const std::string& name, std::string_view bytes) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    try {
        AtomicFile f(dir_ + "/" + name);
        f.write(bytes);
        f.commit();
    } catch (const std::exception&) {
        // A read-only or full cache directory: the sets are made again next run.
    }
}

std::shared_ptr<frame::PersistentStore> cache_dir_store() { return std::make_shared<DirectoryStore>(cache_dir()); }

}  // namespace st::io
