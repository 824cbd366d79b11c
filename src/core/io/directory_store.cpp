#include "core/io/directory_store.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>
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
        std::string bytes = read_file(path);
        std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now(), ec);  // used: kept longest
        return bytes;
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
        return;
    }
    trim(name);
}

void DirectoryStore::trim(const std::string& kept) {
    namespace fs = std::filesystem;
    const size_t dash = kept.find('-');
    if (dash == std::string::npos) return;
    const std::string kind = kept.substr(0, dash + 1);
    struct Entry {
        fs::path path;
        fs::file_time_type used;
        uint64_t bytes;
    };
    std::vector<Entry> entries;
    uint64_t total = 0;
    std::error_code ec;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(kind, 0) != 0 || !it->is_regular_file(ec)) continue;
        const uint64_t bytes = it->file_size(ec);
        if (ec) continue;
        const auto used = it->last_write_time(ec);
        if (ec) continue;
        total += bytes;
        if (name != kept) entries.push_back({it->path(), used, bytes});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
    for (const Entry& e : entries) {
        if (total <= max_kind_bytes_) break;
        if (fs::remove(e.path, ec)) total -= e.bytes;
    }
}

std::shared_ptr<frame::PersistentStore> cache_dir_store() { return std::make_shared<DirectoryStore>(cache_dir()); }

}  // namespace st::io
