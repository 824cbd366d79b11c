// libFuzzer target: the native (.stg) reader on bytes in memory must either
// read them or throw InputError; anything else (a crash, a sanitizer report,
// another exception) is a bug. Checksums would stop almost every mutation at
// the header, so most inputs are read with their checksums repaired (header,
// table, and every section inside the buffer): that reaches the metadata,
// size and index checks behind them.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>
#include <xxhash.h>

#include "core/io/error.hpp"
#include "core/io/native.hpp"
#include "core/io/native_format.hpp"

namespace {

using namespace st::io::native_layout;

void read_one(std::span<const uint8_t> bytes) {
    try {
        const st::Genome g = st::io::read_native(bytes, "fuzz.stg");
        // What the reader accepts must be safe to use: walk it the way the
        // rest of the program does (out-of-bounds reads show under ASan).
        (void)st::validate(g);
        (void)st::bounding_box(g);
        for (int k = 0; k < g.level_count; ++k) {
            const auto l = static_cast<st::LevelId>(k);
            const bool coarse = k + 1 < g.level_count;
            for (uint32_t i = 0; i < g.levels[k].size(); ++i) {
                (void)st::genomic_range(g, l, i);
                (void)st::chromosome_of(g, l, i);
                (void)g.levels[k].radius_of(i);
                if (!coarse) continue;
                // The renderer's culling: a coarse element's sphere and its children's.
                float r = g.bounds[k].radius.at(i);
                const st::Range c = st::children(g, l, i);
                for (uint32_t j = c.begin; j < c.end; ++j)
                    r += k + 2 < g.level_count ? g.bounds[k + 1].radius[j] : g.levels[k + 1].radius_of(j);
                (void)r;
            }
        }
    } catch (const st::io::InputError&) {
    }
}

std::vector<uint8_t> repaired(const uint8_t* data, size_t size) {
    std::vector<uint8_t> b(data, data + size);
    if (size < sizeof(Header)) return b;
    Header h;
    std::memcpy(&h, b.data(), sizeof h);
    std::memcpy(h.magic, kMagic, 8);
    h.endian = kEndian;
    const uint64_t n = std::min<uint64_t>(h.section_count, (size - sizeof h) / sizeof(Section));
    for (uint64_t i = 0; i < n; ++i) {
        Section s;
        std::memcpy(&s, b.data() + sizeof h + i * sizeof s, sizeof s);
        if (s.offset <= size && s.size <= size - s.offset) {
            s.checksum = XXH3_64bits(b.data() + s.offset, s.size);
            std::memcpy(b.data() + sizeof h + i * sizeof s, &s, sizeof s);
        }
    }
    if (h.section_count <= n) h.table_checksum = XXH3_64bits(b.data() + sizeof h, h.section_count * sizeof(Section));
    h.file_size = size;
    h.header_checksum = XXH3_64bits(&h, 40);
    std::memcpy(b.data(), &h, sizeof h);
    return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // The last byte (padding, 0, in a real file) picks: even, the input with
    // its checksums repaired; odd, the input as it is.
    if (size > 0 && (data[size - 1] & 1)) {
        read_one({data, size});
    } else {
        const std::vector<uint8_t> fixed = repaired(data, size);
        read_one(fixed);
    }
    return 0;
}
