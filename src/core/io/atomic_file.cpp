#include "core/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace st::io {

static std::runtime_error sys_error(const std::string& what, const std::string& path) {
    return std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    tmp_ = path_ + ".tmp." + std::to_string(::getpid());
    f_ = std::fopen(tmp_.c_str(), "wb");
    if (!f_) throw sys_error("cannot create", tmp_);
    std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
}

AtomicFile::~AtomicFile() {
    if (f_) std::fclose(f_);
    if (!committed_) std::remove(tmp_.c_str());
}

void AtomicFile::write(const void* data, size_t n) {
    if (n && std::fwrite(data, 1, n, f_) != n) throw sys_error("write failed", tmp_);
}

void AtomicFile::commit() {
    if (std::fflush(f_) != 0) throw sys_error("write failed", tmp_);
    ::fsync(fileno(f_));
    if (std::fclose(f_) != 0) {
        f_ = nullptr;
        throw sys_error("write failed", tmp_);
    }
    f_ = nullptr;
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw sys_error("cannot rename into place", path_);
    committed_ = true;
}

}  // namespace st::io
