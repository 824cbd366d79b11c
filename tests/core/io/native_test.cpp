// Native format: exact round trip; truncated, corrupted, foreign and older
// files are detected; the cache regenerates a bad file.
#include "core/io/native.hpp"

#include <cstdlib>
#include <fstream>
#include <chrono>
#include <filesystem>
#include <gtest/gtest.h>

#include "core/io/cache.hpp"
#include "core/io/directory_store.hpp"
#include "core/io/error.hpp"
#include "core/synth/generator.hpp"
#include "test_util.hpp"

using namespace st;

namespace {

Genome mini() {
    synth::GeneratorOptions o;
    synth::apply_preset("mini", o);
    return synth::generate(o);
}

std::string bytes_of(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const std::string& p, const std::string& s) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << s;
}

std::string message_of(const std::string& path) {
    try {
        io::read_native(path);
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(Native, RoundTripIsExact) {
    const Genome g = mini();
    const std::string p = test::temp_path("mini.stg");
    io::write_native(g, p);
    EXPECT_TRUE(io::looks_native(p));
    const Genome h = io::read_native(p);
    test::expect_same_genome(g, h, 0.f);
    EXPECT_EQ(h.assembly, "hg38");
    EXPECT_EQ(h.chromosomes[1].copy, Copy::Paternal);
    EXPECT_EQ(h.bounds[1].radius, g.bounds[1].radius);
    EXPECT_EQ(validate(h), "");
    // Sections are 64-byte aligned so that the file can be mapped as it is.
    EXPECT_EQ(bytes_of(p).size() % 64, 0u);
}

TEST(Native, DetectsTruncationCorruptionAndOldVersions) {
    const Genome g = mini();
    const std::string p = test::temp_path("bad.stg");
    io::write_native(g, p);
    const std::string good = bytes_of(p);

    write_bytes(p, good.substr(0, good.size() / 2));
    EXPECT_NE(message_of(p).find("truncated"), std::string::npos) << message_of(p);

    std::string flipped = good;
    flipped[good.size() - 1000] ^= 0x40;
    write_bytes(p, flipped);
    EXPECT_NE(message_of(p).find("checksum mismatch"), std::string::npos) << message_of(p);

    std::string old = good;
    old[8] = 0;  // version 0 (header checksum then fails first, so fix it too)
    write_bytes(p, old);
    EXPECT_NE(message_of(p).find("corrupted"), std::string::npos);

    write_bytes(p, "GSS? no: <ens-chr>1</ens-chr>\n");
    EXPECT_NE(message_of(p).find("not a ScaleTrotter genome file"), std::string::npos);
    write_bytes(p, "");
    EXPECT_NE(message_of(p).find("too short"), std::string::npos);
    EXPECT_NE(message_of(test::temp_path("missing.stg")).find("cannot open"), std::string::npos);
}

TEST(Native, CacheLoadsAndRegeneratesBadFiles) {
    const std::string dir = test::temp_path("cache");
    ::setenv("XDG_CACHE_HOME", dir.c_str(), 1);
    int made = 0;
    auto make = [&] {
        ++made;
        return mini();
    };
    auto a = io::cached_genome("test-key", make);
    EXPECT_FALSE(a.from_cache);
    auto b = io::cached_genome("test-key", make);
    EXPECT_TRUE(b.from_cache);
    EXPECT_EQ(made, 1);
    write_bytes(b.path, bytes_of(b.path).substr(0, 100));
    auto c = io::cached_genome("test-key", make);
    EXPECT_FALSE(c.from_cache);
    EXPECT_EQ(made, 2);
    EXPECT_NE(c.note.find("regenerating"), std::string::npos);
    test::expect_same_genome(a.genome, c.genome, 0.f);
    ::unsetenv("XDG_CACHE_HOME");
}

TEST(DirectoryStore, KeepsBytesByNameAndAnswersNoneWhenItCannot) {
    // The frame layer's store on a directory (the view sets): bytes back
    // by name, a missing name none, a directory it cannot make no entry.
    io::DirectoryStore store(test::temp_path("store") + "/nested");
    EXPECT_FALSE(store.load("a.bin").has_value());
    const std::string bytes("\0\1\2 three", 9);
    store.save("a.bin", bytes);
    ASSERT_TRUE(store.load("a.bin").has_value());
    EXPECT_EQ(*store.load("a.bin"), bytes);
    store.save("a.bin", "new");
    EXPECT_EQ(*store.load("a.bin"), "new");
    const std::string file = test::temp_path("a-file");
    write_bytes(file, "x");
    io::DirectoryStore under_a_file(file + "/sub");
    EXPECT_NO_THROW(under_a_file.save("b.bin", bytes));
    EXPECT_FALSE(under_a_file.load("b.bin").has_value());
}

TEST(DirectoryStore, DropsTheLeastRecentlyUsedOfAKindBeyondItsBound) {
    // Sets of older makings must not pile up in the cache directory: past
    // the bound, the files of the saved one's kind go, oldest use first;
    // other kinds and the file just saved stay.
    namespace fs = std::filesystem;
    const std::string dir = test::temp_path("bounded-store");
    io::DirectoryStore store(dir, 25);
    const auto age = [&](const std::string& name, int seconds) {
        fs::last_write_time(dir + "/" + name, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
    };
    store.save("viewsets-a.bin", std::string(10, 'a'));
    age("viewsets-a.bin", 300);
    store.save("viewsets-b.bin", std::string(10, 'b'));
    age("viewsets-b.bin", 200);
    store.save("other-x.bin", std::string(40, 'x'));  // another kind: counted apart, and kept though over the bound alone
    EXPECT_TRUE(store.load("viewsets-a.bin").has_value());  // a is used now: b is the least recently used
    store.save("viewsets-c.bin", std::string(10, 'c'));
    EXPECT_TRUE(store.load("viewsets-a.bin").has_value());
    EXPECT_FALSE(store.load("viewsets-b.bin").has_value()) << "the least recently used of the kind goes";
    EXPECT_TRUE(store.load("viewsets-c.bin").has_value());
    EXPECT_TRUE(store.load("other-x.bin").has_value());
    store.save("viewsets-big.bin", std::string(30, 'z'));  // alone over the bound: every other of its kind goes, it stays
    EXPECT_TRUE(store.load("viewsets-big.bin").has_value());
    EXPECT_FALSE(store.load("viewsets-a.bin").has_value());
    EXPECT_FALSE(store.load("viewsets-c.bin").has_value());
}

// A native file is mapped: the genome's arrays are views of the file's
// sections (no copy), a change copies only the array changed (copy on
// write, other genomes sharing the mapping untouched), and the mapping
// outlives the file's name (the cache replaces files by rename).
TEST(Native, FilesAreMappedAndCopiedOnWrite) {
    const Genome g = mini();
    const std::string p = test::temp_path("mapped.stg");
    io::write_native(g, p);
    Genome a = io::read_native(p);
    for (int k = 0; k < a.level_count; ++k) {
        EXPECT_TRUE(a.levels[k].pos.is_view()) << k;
        EXPECT_TRUE(a.levels[k].start.is_view()) << k;
    }
    const Genome b = a;  // shares the mapping
    std::remove(p.c_str());
    const auto copies = detail::array_view_copies().load();
    const Vec3 moved{1, 2, 3};
    a.levels[3].pos[5] = moved;
    EXPECT_EQ(detail::array_view_copies().load(), copies + 1);
    EXPECT_FALSE(a.levels[3].pos.is_view());
    EXPECT_TRUE(a.levels[3].start.is_view());
    EXPECT_EQ(a.levels[3].pos[5].x, 1.f);
    EXPECT_EQ(b.levels[3].pos[5].x, g.levels[3].pos[5].x);
    test::expect_same_genome(g, b, 0.f);
    // Bytes in memory are copied: the caller owns them.
    const std::vector<uint8_t> bytes = io::native_bytes(g);
    const Genome c = io::read_native(std::span<const uint8_t>(bytes), "mem");
    EXPECT_FALSE(c.levels[3].pos.is_view());
    test::expect_same_genome(g, c, 0.f);
}
