// Native format reader and writer.
#include "core/io/native.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <fcntl.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include "core/io/atomic_file.hpp"
#include "core/io/error.hpp"

namespace st::io {
namespace {

constexpr char kMagic[8] = {'S', 'T', 'G', 'E', 'N', 'O', 'M', 'E'};
constexpr uint32_t kEndian = 0x01020304;
constexpr uint64_t kAlign = 64;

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

uint64_t align_up(uint64_t v) { return (v + kAlign - 1) / kAlign * kAlign; }

struct Blob {
    uint32_t kind, level;
    const void* data;
    uint64_t size;
};

template <class T>
void add(std::vector<Blob>& out, uint32_t kind, uint32_t level, const std::vector<T>& v) {
    if (!v.empty()) out.push_back({kind, level, v.data(), v.size() * sizeof(T)});
}

}  // namespace

void write_native(const Genome& g, const std::string& path) {
    nlohmann::json meta;
    meta["assembly"] = g.assembly;
    meta["level_count"] = g.level_count;
    for (int k = 0; k < g.level_count; ++k) {
        meta["levels"].push_back({{"count", g.levels[k].size()}, {"uniform_radius", g.levels[k].uniform_radius}});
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

    AtomicFile f(path);
    static const char zeros[kAlign] = {};
    uint64_t at = 0;
    auto put = [&](const void* d, uint64_t n) {
        f.write(d, n);
        at += n;
    };
    put(&h, sizeof h);
    put(table.data(), table.size() * sizeof(Section));
    for (size_t i = 0; i < blobs.size(); ++i) {
        put(zeros, table[i].offset - at);
        put(blobs[i].data, blobs[i].size);
    }
    put(zeros, h.file_size - at);
    f.commit();
}

bool looks_native(const std::string& path) {
    char m[8] = {};
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    const size_t n = std::fread(m, 1, 8, f);
    std::fclose(f);
    return n == 8 && std::memcmp(m, kMagic, 8) == 0;
}

namespace {

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

void read_exact(int fd, const std::string& path, void* dst, uint64_t size, uint64_t offset) {
    auto* p = static_cast<char*>(dst);
    while (size > 0) {
        const ssize_t r = ::pread(fd, p, size > (1u << 30) ? (1u << 30) : size, static_cast<off_t>(offset));
        if (r <= 0) throw InputError::at_byte(path, offset, "file is truncated");
        p += r;
        size -= static_cast<uint64_t>(r);
        offset += static_cast<uint64_t>(r);
    }
}

}  // namespace

Genome read_native(const std::string& path) {
    Fd f{::open(path.c_str(), O_RDONLY)};
    if (f.fd < 0) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat sb {};
    ::fstat(f.fd, &sb);
    const auto file_size = static_cast<uint64_t>(sb.st_size);
    Header h{};
    if (file_size < sizeof h) throw InputError(path, 0, "not a ScaleTrotter genome file (too short)");
    read_exact(f.fd, path, &h, sizeof h, 0);
    if (std::memcmp(h.magic, kMagic, 8) != 0) throw InputError(path, 0, "not a ScaleTrotter genome file (bad magic)");
    if (h.endian != kEndian) throw InputError(path, 0, "written on a machine of other byte order");
    if (XXH3_64bits(&h, 40) != h.header_checksum) throw InputError::at_byte(path, 0, "header checksum mismatch (corrupted)");
    if (h.version != kNativeVersion)
        throw InputError(path, 0, fmt::format("format version {} is not the supported version {}", h.version, kNativeVersion));
    if (h.file_size != file_size)
        throw InputError(path, 0, fmt::format("file is {} bytes, header says {} (truncated?)", file_size, h.file_size));
    if (h.section_count > 4096 || sizeof h + uint64_t{h.section_count} * sizeof(Section) > file_size)
        throw InputError::at_byte(path, sizeof h, "section table out of bounds");
    std::vector<Section> table(h.section_count);
    read_exact(f.fd, path, table.data(), table.size() * sizeof(Section), sizeof h);
    if (XXH3_64bits(table.data(), table.size() * sizeof(Section)) != h.table_checksum)
        throw InputError::at_byte(path, sizeof h, "section table checksum mismatch (corrupted)");

    auto section_data = [&](const Section& s, void* dst) {
        read_exact(f.fd, path, dst, s.size, s.offset);
        if (XXH3_64bits(dst, s.size) != s.checksum)
            throw InputError::at_byte(path, s.offset, fmt::format("section {} (level {}) checksum mismatch (corrupted)", s.kind, s.level));
    };
    for (const auto& s : table)
        if (s.offset > file_size || s.size > file_size - s.offset)
            throw InputError::at_byte(path, s.offset, "section out of bounds");

    Genome g;
    const Section* meta_s = nullptr;
    for (const auto& s : table)
        if (s.kind == kMeta) meta_s = &s;
    if (!meta_s) throw InputError(path, 0, "no metadata section");
    std::string meta_text(meta_s->size, '\0');
    section_data(*meta_s, meta_text.data());
    std::vector<uint64_t> counts;
    try {
        const auto meta = nlohmann::json::parse(meta_text);
        g.assembly = meta.at("assembly").get<std::string>();
        g.level_count = meta.at("level_count").get<int>();
        if (g.level_count < 1 || g.level_count > kLevelCount) throw std::runtime_error("level_count out of range");
        for (int k = 0; k < g.level_count; ++k) {
            const auto& l = meta.at("levels").at(k);
            counts.push_back(l.at("count").get<uint64_t>());
            g.levels[k].uniform_radius = l.at("uniform_radius").get<float>();
        }
        for (const auto& c : meta.at("chromosomes")) {
            const int copy = c.at("copy").get<int>();
            if (copy < 0 || copy > 2) throw std::runtime_error("bad chromosome copy");
            g.chromosomes.push_back({c.at("name").get<std::string>(), static_cast<Copy>(copy),
                                     c.at("copy_index").get<uint16_t>(), c.at("length").get<uint32_t>()});
        }
    } catch (const std::exception& e) {
        throw InputError::at_byte(path, meta_s->offset, std::string("bad metadata: ") + e.what());
    }
    // Check every section's size first, then allocate, read and checksum
    // the sections on two threads, largest first (allocating fresh pages is
    // as costly as reading them, so it is shared out too).
    struct Job {
        const Section* s;
        std::function<void*()> allocate;
    };
    std::vector<Job> jobs;
    for (const auto& s : table) {
        if (s.kind == kMeta) continue;
        if (s.level >= static_cast<uint32_t>(g.level_count))
            throw InputError::at_byte(path, s.offset, fmt::format("section for level {} beyond level count", s.level));
        Level& lv = g.levels[s.level];
        const uint64_t n = counts[s.level];
        auto size_for = [&](auto& vec, uint64_t count) {
            using T = typename std::decay_t<decltype(vec)>::value_type;
            if (s.size != count * sizeof(T))
                throw InputError::at_byte(path, s.offset, fmt::format("section {} (level {}) has {} bytes, expected {}", s.kind, s.level, s.size, count * sizeof(T)));
            jobs.push_back({&s, [&vec, count]() -> void* {
                                vec.resize(count);
                                return vec.data();
                            }});
        };
        switch (s.kind) {
            case kPos: size_for(lv.pos, n); break;
            case kRadius: size_for(lv.radius, n); break;
            case kStart: size_for(lv.start, n); break;
            case kEnd: size_for(lv.end, n); break;
            case kParent: size_for(lv.parent, n); break;
            case kChildBegin: size_for(lv.child_begin, n + 1); break;
            case kBoundCentre: size_for(g.bounds[s.level].centre, n); break;
            case kBoundRadius: size_for(g.bounds[s.level].radius, n); break;
            default: throw InputError::at_byte(path, s.offset, fmt::format("unknown section kind {}", s.kind));
        }
    }
    std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.s->size > b.s->size; });
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_m;
    auto worker = [&] {
        for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            try {
                section_data(*jobs[j].s, jobs[j].allocate());
            } catch (...) {
                std::lock_guard lock(failure_m);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::thread helper(worker);
    worker();
    helper.join();
    if (failure) std::rethrow_exception(failure);
    // Index checks, so that a well-formed but inconsistent file cannot make
    // later code read out of bounds.
    if (g.chromosomes.size() != counts[0]) throw InputError(path, 0, "chromosome table does not match the chromosome level");
    for (int k = 0; k < g.level_count; ++k) {
        const Level& lv = g.levels[k];
        const auto name = level_name(static_cast<LevelId>(k));
        if (lv.pos.size() != counts[k] || lv.start.size() != counts[k])
            throw InputError(path, 0, fmt::format("{} level: positions or starts missing", name));
        if (k == 0 && lv.end.size() != counts[0]) throw InputError(path, 0, "chromosome level: ends missing");
        if (k > 0) {
            if (lv.parent.size() != counts[k]) throw InputError(path, 0, fmt::format("{} level: parents missing", name));
            uint32_t prev = 0;
            for (uint32_t p : lv.parent) {
                if (p >= counts[k - 1] || p < prev) throw InputError(path, 0, fmt::format("{} level: parent index out of order", name));
                prev = p;
            }
        }
        if (k + 1 < g.level_count) {
            if (lv.child_begin.size() != counts[k] + 1) throw InputError(path, 0, fmt::format("{} level: child ranges missing", name));
            if (lv.child_begin.front() != 0 || lv.child_begin.back() != counts[k + 1])
                throw InputError(path, 0, fmt::format("{} level: child ranges out of bounds", name));
            for (size_t i = 0; i + 1 < lv.child_begin.size(); ++i)
                if (lv.child_begin[i] > lv.child_begin[i + 1]) throw InputError(path, 0, fmt::format("{} level: child ranges decrease", name));
        }
        const auto& b = g.bounds[k];
        if (b.centre.size() != b.radius.size() || (!b.centre.empty() && b.centre.size() != counts[k]))
            throw InputError(path, 0, fmt::format("{} level: bounds incomplete", name));
    }
    if (g.bounds[0].centre.empty() && g.level_count > 1) compute_bounds(g);
    return g;
}

}  // namespace st::io
