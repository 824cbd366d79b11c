// Native format reader, from memory: every offset, size and count in the
// buffer is checked against the buffer before it is used, every section
// against its checksum, and the index arrays so that a consistent-looking but
// wrong buffer cannot cause out-of-bounds reads later.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <system_error>
#include <thread>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <xxhash.h>

#include "core/io/error.hpp"
#include "core/io/native.hpp"
#include "core/io/native_format.hpp"

namespace st::io {

using namespace native_layout;

bool looks_native(std::span<const uint8_t> bytes) {
    return bytes.size() >= 8 && std::memcmp(bytes.data(), kMagic, 8) == 0;
}

namespace {

uint64_t meta_uint(const nlohmann::json& j, const char* what, uint64_t max) {
    if (!j.is_number_unsigned() || j.get<uint64_t>() > max)
        throw std::runtime_error(fmt::format("{} is not an integer from 0 to {}", what, max));
    return j.get<uint64_t>();
}

float meta_float(const nlohmann::json& j, const char* what) {
    if (!j.is_number()) throw std::runtime_error(fmt::format("{} is not a number", what));
    const double d = j.get<double>();
    if (!std::isfinite(d) || std::abs(d) > std::numeric_limits<float>::max())
        throw std::runtime_error(fmt::format("{} is out of range", what));
    return static_cast<float>(d);
}

// Sections this large or more are copied on two threads.
constexpr uint64_t kParallelBytes = uint64_t{1} << 22;

}  // namespace

Genome read_native(std::span<const uint8_t> bytes, std::string_view name) {
    Source src;
    src.size = bytes.size();
    src.read = [base = bytes.data()](void* dst, uint64_t offset, uint64_t n) {
        if (n) std::memcpy(dst, base + offset, n);
    };
    return native_layout::read_native(src, name);
}

Genome native_layout::read_native(const Source& src, std::string_view name_view) {
    const std::string name(name_view);
    const uint64_t file_size = src.size;
    Header h{};
    if (file_size < sizeof h) {
        char magic[8] = {};
        if (file_size >= 8) src.read(magic, 0, 8);
        if (file_size >= 8 && std::memcmp(magic, kMagic, 8) == 0)
            throw InputError::at_byte(name, file_size, fmt::format("file is truncated: {} bytes, the header alone is {}", file_size, sizeof h));
        throw InputError(name, 0, "not a ScaleTrotter genome file (too short)");
    }
    src.read(&h, 0, sizeof h);
    if (std::memcmp(h.magic, kMagic, 8) != 0) throw InputError(name, 0, "not a ScaleTrotter genome file (bad magic)");
    if (h.endian != kEndian) throw InputError::at_byte(name, 12, "written on a machine of other byte order");
    if (XXH3_64bits(&h, 40) != h.header_checksum) throw InputError::at_byte(name, 0, "header checksum mismatch (corrupted)");
    if (h.version != kNativeVersion)
        throw InputError::at_byte(name, 8, fmt::format("format version {} is not the supported version {}", h.version, kNativeVersion));
    if (h.file_size != file_size)
        throw InputError::at_byte(name, std::min(file_size, h.file_size),
                                  fmt::format("file is {} bytes, header says {} ({})", file_size, h.file_size,
                                              file_size < h.file_size ? "truncated" : "trailing bytes"));
    if (h.section_count > kMaxSections || sizeof h + uint64_t{h.section_count} * sizeof(Section) > file_size)
        throw InputError::at_byte(name, sizeof h, "section table out of bounds");
    std::vector<Section> table(h.section_count);
    src.read(table.data(), sizeof h, table.size() * sizeof(Section));
    if (XXH3_64bits(table.data(), table.size() * sizeof(Section)) != h.table_checksum)
        throw InputError::at_byte(name, sizeof h, "section table checksum mismatch (corrupted)");

    for (size_t i = 0; i < table.size(); ++i) {
        const Section& s = table[i];
        if (s.offset > file_size || s.size > file_size - s.offset)
            throw InputError::at_byte(name, sizeof h + i * sizeof(Section),
                                      fmt::format("section {} (kind {}, level {}) out of bounds: [{}, +{}) in {} bytes", i,
                                                  s.kind, s.level, s.offset, s.size, file_size));
    }
    auto check_section = [&](const Section& s, const void* data) {
        if (XXH3_64bits(data, s.size) != s.checksum)
            throw InputError::at_byte(name, s.offset, fmt::format("section {} (level {}) checksum mismatch (corrupted)", s.kind, s.level));
    };
    auto section_data = [&](const Section& s, void* dst) {
        src.read(dst, s.offset, s.size);
        check_section(s, dst);
    };

    Genome g;
    const Section* meta_s = nullptr;
    for (const auto& s : table)
        if (s.kind == kMeta) {
            if (meta_s) throw InputError::at_byte(name, s.offset, "second metadata section");
            meta_s = &s;
        }
    if (!meta_s) throw InputError::at_byte(name, sizeof h, "no metadata section");
    std::string meta_text(meta_s->size, '\0');
    section_data(*meta_s, meta_text.data());
    std::vector<uint64_t> counts;
    try {
        const auto meta = nlohmann::json::parse(meta_text);
        g.assembly = meta.at("assembly").get<std::string>();
        g.level_count = static_cast<int>(meta_uint(meta.at("level_count"), "level_count", kLevelCount));
        if (g.level_count < 1) throw std::runtime_error("level_count is 0");
        for (int k = 0; k < g.level_count; ++k) {
            const auto& l = meta.at("levels").at(static_cast<size_t>(k));
            // No level can have more elements than the file has bytes: this
            // keeps count * element size from overflowing below.
            counts.push_back(meta_uint(l.at("count"), "level count", std::min<uint64_t>(file_size, kNoParent)));
            g.levels[k].uniform_radius = meta_float(l.at("uniform_radius"), "uniform_radius");
            if (l.contains("generated")) {
                const auto& gen = l.at("generated");
                g.origin[k] = {true, gen.at("method").get<std::string>(), gen.at("seed").get<uint64_t>()};
            }
        }
        const auto& chromosomes = meta.at("chromosomes");
        if (!chromosomes.is_array()) throw std::runtime_error("chromosomes is not an array");
        for (const auto& c : chromosomes) {
            const auto copy = static_cast<int>(meta_uint(c.at("copy"), "chromosome copy", 2));
            g.chromosomes.push_back({c.at("name").get<std::string>(), static_cast<Copy>(copy),
                                     static_cast<uint16_t>(meta_uint(c.at("copy_index"), "copy_index", 0xffff)),
                                     static_cast<uint32_t>(meta_uint(c.at("length"), "chromosome length", 0xffffffffu))});
        }
    } catch (const std::exception& e) {
        throw InputError::at_byte(name, meta_s->offset, std::string("bad metadata: ") + e.what());
    }
    // Check every section's size first, then read and checksum the sections,
    // largest first, on two threads when they are large (fresh pages cost as
    // much as reading them, so that is shared out too). A mapped file's
    // sections are checksummed where they lie and viewed, not copied.
    struct Job {
        const Section* s;
        std::function<void()> run;
    };
    std::vector<Job> jobs;
    uint64_t total = 0;
    std::array<std::array<bool, 10>, kLevelCount> seen{};
    for (const auto& s : table) {
        if (s.kind == kMeta) continue;
        if (s.level >= static_cast<uint32_t>(g.level_count))
            throw InputError::at_byte(name, s.offset, fmt::format("section for level {} beyond level count", s.level));
        if (s.kind < kPos || s.kind > kBoundRadius)
            throw InputError::at_byte(name, s.offset, fmt::format("unknown section kind {}", s.kind));
        if (seen[s.level][s.kind])
            throw InputError::at_byte(name, s.offset, fmt::format("section {} (level {}) appears twice", s.kind, s.level));
        seen[s.level][s.kind] = true;
        Level& lv = g.levels[s.level];
        const uint64_t n = counts[s.level];
        auto size_for = [&](auto& arr, uint64_t count) {
            using T = typename std::decay_t<decltype(arr)>::value_type;
            if (s.size != count * sizeof(T))
                throw InputError::at_byte(name, s.offset, fmt::format("section {} (level {}) has {} bytes, expected {}", s.kind, s.level, s.size, count * sizeof(T)));
            const Section* sp = &s;
            if (src.mapped && s.offset % alignof(T) == 0) {
                jobs.push_back({sp, [&, sp, count] {
                                    const uint8_t* at = src.mapped + sp->offset;
                                    check_section(*sp, at);
                                    arr = Array<T>::view(reinterpret_cast<const T*>(at), count, src.keep);
                                }});
            } else {
                jobs.push_back({sp, [&, sp, count] {
                                    arr.resize(count);
                                    src.read(arr.data(), sp->offset, sp->size);
                                    check_section(*sp, arr.data());
                                }});
            }
            total += s.size;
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
            default: break;
        }
    }
    std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.s->size > b.s->size; });
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_m;
    auto worker = [&] {
        for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            try {
                jobs[j].run();
            } catch (...) {
                std::lock_guard lock(failure_m);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::thread helper;
    if (total >= kParallelBytes) {
        try {
            helper = std::thread(worker);
        } catch (const std::system_error&) {
            // No threads (e.g. a WebAssembly build without them): one is enough.
        }
    }
    worker();
    if (helper.joinable()) helper.join();
    if (failure) std::rethrow_exception(failure);
    // Index checks, so that a well-formed but inconsistent file cannot make
    // later code read out of bounds.
    if (g.chromosomes.size() != counts[0])
        throw InputError::at_byte(name, meta_s->offset, fmt::format("chromosome table has {} entries, the chromosome level {}", g.chromosomes.size(), counts[0]));
    for (int k = 0; k < g.level_count; ++k) {
        const Level& lv = g.levels[k];
        const auto lname = level_name(static_cast<LevelId>(k));
        if (lv.pos.size() != counts[k] || lv.start.size() != counts[k])
            throw InputError(name, 0, fmt::format("{} level: positions or starts section missing", lname));
        if (k == 0 && lv.end.size() != counts[0]) throw InputError(name, 0, "chromosome level: ends section missing");
        if (k > 0) {
            if (lv.parent.size() != counts[k]) throw InputError(name, 0, fmt::format("{} level: parents section missing", lname));
            uint32_t prev = 0;
            for (uint32_t p : lv.parent) {
                if (p >= counts[k - 1] || p < prev) throw InputError(name, 0, fmt::format("{} level: parent index out of order", lname));
                prev = p;
            }
        }
        if (k + 1 < g.level_count) {
            if (lv.child_begin.size() != counts[k] + 1) throw InputError(name, 0, fmt::format("{} level: child ranges section missing", lname));
            if (lv.child_begin.front() != 0 || lv.child_begin.back() != counts[k + 1])
                throw InputError(name, 0, fmt::format("{} level: child ranges out of bounds", lname));
            for (size_t i = 0; i + 1 < lv.child_begin.size(); ++i)
                if (lv.child_begin[i] > lv.child_begin[i + 1]) throw InputError(name, 0, fmt::format("{} level: child ranges decrease", lname));
        } else if (!lv.child_begin.empty()) {
            throw InputError(name, 0, fmt::format("{} level: the finest level has child ranges", lname));
        }
        // Bounds: on every coarse level or on none (compute_bounds' layout),
        // never on the finest.
        const auto& b = g.bounds[k];
        const bool want = k + 1 < g.level_count && !g.bounds[0].centre.empty();
        if (b.centre.size() != (want ? counts[k] : 0) || b.radius.size() != b.centre.size())
            throw InputError(name, 0, fmt::format("{} level: bounds incomplete", lname));
    }
    if (g.bounds[0].centre.empty() && g.level_count > 1) compute_bounds(g);
    return g;
}

}  // namespace st::io
