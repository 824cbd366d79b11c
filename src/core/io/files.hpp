// Whole-file helpers (st_io_files: the core's memory readers never open files).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace st::io {

// Reads a whole file; throws InputError when it cannot be opened or read.
std::string read_file(const std::string& path);

// A read-only view of a whole file: memory-mapped where it can be, else read
// into memory. Throws InputError when the file cannot be opened.
class MappedFile {
public:
    explicit MappedFile(const std::string& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    std::span<const uint8_t> bytes() const { return {data_, size_}; }

private:
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
    bool mapped_ = false;
    std::string copy_;
};

}  // namespace st::io
