// The on-disk layout of the native format (.stg), shared by its reader and
// writer (and the fuzz target, which repairs checksums). docs/FORMATS.md.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>

#include "core/model/genome.hpp"

namespace st::io::native_layout {

inline constexpr char kMagic[8] = {'S', 'T', 'G', 'E', 'N', 'O', 'M', 'E'};
inline constexpr uint32_t kEndian = 0x01020304;
inline constexpr uint64_t kAlign = 64;
inline constexpr uint32_t kMaxSections = 4096;

enum Kind : uint32_t {
    kMeta = 1, kPos, kRadius, kStart, kEnd, kParent, kChildBegin, kBoundCentre, kBoundRadius
};

struct Header {
    char magic[8];
    uint32_t version;
    uint32_t endian;
    uint32_t section_count;
    uint32_t reserved0;
    uint64_t file_size;
    uint64_t table_checksum;
    uint64_t header_checksum;  // of the 40 bytes before it
    uint64_t reserved1[2];
};
static_assert(sizeof(Header) == 64);

struct Section {
    uint32_t kind;
    uint32_t level;
    uint64_t offset;
    uint64_t size;
    uint64_t checksum;
};
static_assert(sizeof(Section) == 32);

inline uint64_t align_up(uint64_t v) { return (v + kAlign - 1) / kAlign * kAlign; }

// Where the reader gets its bytes: `size` bytes in all, `read` copies
// [offset, offset + n) into dst (the caller has checked the range; it may
// throw InputError). Memory: a memcpy; a file (st_io_files): pread, so that
// sections go straight from the page cache into the genome's arrays, on two
// threads. read may be called from two threads at once.
//
// A memory-mapped file sets `mapped` (the whole file) and `keep` (what keeps
// the mapping alive): the genome's arrays are then views of its sections
// (st::Array), checksummed in place, and nothing is copied.
struct Source {
    uint64_t size = 0;
    std::function<void(void* dst, uint64_t offset, uint64_t n)> read;
    const uint8_t* mapped = nullptr;
    std::shared_ptr<const void> keep;
};
Genome read_native(const Source& src, std::string_view name);

}  // namespace st::io::native_layout
