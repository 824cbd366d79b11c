// Native format writer, to memory: the header, the section table and the
// 64-byte aligned sections go to a ByteSink in file order.
#include <cstring>
#include <nlohmann/json.hpp>
#include <xxhash.h>

#include "core/io/native.hpp"
#include "core/io/native_format.hpp"

namespace st::io {
namespace {

using namespace native_layout;

struct Blob {
    uint32_t kind, level;
    const void* data;
    uint64_t size;
};

template <class T>
void add(std::vector<Blob>& out, uint32_t kind, uint32_t level, const Array<T>& v) {
    if (!v.empty()) out.push_back({kind, level, v.data(), v.size() * sizeof(T)});
}

}  // namespace

void write_native(const Genome& g, const ByteSink& sink) {
    nlohmann::json meta;
    meta["assembly"] = g.assembly;
    meta["level_count"] = g.level_count;
    for (int k = 0; k < g.level_count; ++k) {
        nlohmann::json l{{"count", g.levels[k].size()}, {"uniform_radius", g.levels[k].uniform_radius}};
        // Generated detail stays marked as such in the file (synth/fill.hpp).
        if (g.origin[k].generated) l["generated"] = {{"method", g.origin[k].method}, {"seed", g.origin[k].seed}};
        meta["levels"].push_back(l);
    }
    for (const auto& c : g.chromosomes)
        meta["chromosomes"].push_back({{"name", c.name},
                                       {"copy", static_cast<int>(c.copy)},
                                       {"copy_index", c.copy_index},
                                       {"length", c.length}});
    const std::string meta_text = meta.dump();

    std::vector<Blob> blobs;
    blobs.push_back({kMeta, 0, meta_text.data(), meta_text.size()});
    for (int k = 0; k < g.level_count; ++k) {
        const Level& lv = g.levels[k];
        const auto uk = static_cast<uint32_t>(k);
        add(blobs, kPos, uk, lv.pos);
        add(blobs, kRadius, uk, lv.radius);
        add(blobs, kStart, uk, lv.start);
        add(blobs, kEnd, uk, lv.end);
        add(blobs, kParent, uk, lv.parent);
        add(blobs, kChildBegin, uk, lv.child_begin);
        add(blobs, kBoundCentre, uk, g.bounds[k].centre);
        add(blobs, kBoundRadius, uk, g.bounds[k].radius);
    }
    std::vector<Section> table(blobs.size());
    uint64_t off = align_up(sizeof(Header) + table.size() * sizeof(Section));
    for (size_t i = 0; i < blobs.size(); ++i) {
        table[i] = {blobs[i].kind, blobs[i].level, off, blobs[i].size, XXH3_64bits(blobs[i].data, blobs[i].size)};
        off = align_up(off + blobs[i].size);
    }
    Header h{};
    std::memcpy(h.magic, kMagic, 8);
    h.version = kNativeVersion;
    h.endian = kEndian;
    h.section_count = static_cast<uint32_t>(table.size());
    h.file_size = off;
    h.table_checksum = XXH3_64bits(table.data(), table.size() * sizeof(Section));
    h.header_checksum = XXH3_64bits(&h, 40);

    static const char zeros[kAlign] = {};
    uint64_t at = 0;
    auto put = [&](const void* d, uint64_t n) {
        if (n) sink(d, n);
        at += n;
    };
    put(&h, sizeof h);
    put(table.data(), table.size() * sizeof(Section));
    for (size_t i = 0; i < blobs.size(); ++i) {
        put(zeros, table[i].offset - at);
        put(blobs[i].data, blobs[i].size);
    }
    put(zeros, h.file_size - at);
}

std::vector<uint8_t> native_bytes(const Genome& g) {
    std::vector<uint8_t> out;
    write_native(g, [&out](const void* d, size_t n) {
        const auto* p = static_cast<const uint8_t*>(d);
        out.insert(out.end(), p, p + n);
    });
    return out;
}

}  // namespace st::io
