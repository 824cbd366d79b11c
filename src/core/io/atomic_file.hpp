// Writes a file through a temporary next to it and renames it into place on
// commit(), so that a failed or interrupted write never leaves a half file.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace st::io {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);  // throws std::runtime_error
    ~AtomicFile();                          // removes the temporary unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const void* data, size_t n);
    void write(std::string_view s) { write(s.data(), s.size()); }
    FILE* handle() { return f_; }
    void commit();  // flush, fsync, rename

private:
    std::string path_, tmp_;
    FILE* f_ = nullptr;
    bool committed_ = false;
};

}  // namespace st::io
