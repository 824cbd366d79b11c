// Readers on bytes in memory: the same genome (and template) as from a file,
// format detection for load_genome_from_memory, and clean InputErrors naming
// the given name and the byte offset for truncated or corrupted native bytes.
// Also the origin of tests/data/native/tiny.stg (see tests/data/README.md).
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <xxhash.h>

#include "core/io/error.hpp"
#include "core/io/formats.hpp"
#include "core/io/gss.hpp"
#include "core/io/native.hpp"
#include "core/io/native_format.hpp"
#include "core/io/tdg.hpp"
#include "core/io/template_reader.hpp"
#include "core/io/text.hpp"
#include "core/molecule/template.hpp"
#include "core/synth/generator.hpp"
#include "test_util.hpp"

using namespace st;

namespace {

std::vector<uint8_t> file_bytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

Genome mini() {
    synth::GeneratorOptions o;
    synth::apply_preset("mini", o);
    o.only = {"chr21"};
    return synth::generate(o);
}

}  // namespace

namespace st::test {

// A tiny hand-built genome: two chromosome copies, three loci with their own
// radii, five fibers of uniform radius with a gap in the last locus.
Genome tiny_genome() {
    Genome g;
    g.assembly = "hg38";
    g.level_count = 3;
    g.chromosomes = {{"chr21", Copy::Maternal, 0, 4000}, {"chr21", Copy::Paternal, 1, 2000}};
    Level& c = g.levels[0];
    c.pos = {{-100, 0, 0}, {100, 0, 0}};
    c.radius = {80, 60};
    c.start = {0, 0};
    c.end = {4000, 2000};
    Level& l = g.levels[1];
    l.pos = {{-120, 10, 0}, {-80, -10, 5}, {100, 0, -5}};
    l.radius = {30, 35, 40};
    l.start = {0, 2000, 0};
    l.end = {2000, 4000, 2000};
    l.parent = {0, 0, 1};
    Level& f = g.levels[2];
    f.pos = {{-125, 12, 1}, {-115, 8, -1}, {-80, -10, 5}, {95, 2, -4}, {105, -2, -6}};
    f.uniform_radius = 12.5f;
    f.start = {0, 1000, 2000, 0, 1500};
    f.end = {1000, 2000, 4000, 1000, 2000};
    f.parent = {0, 0, 1, 2, 2};
    for (auto* lv : {&c, &l, &f})
        if (lv->radius.empty()) lv->radius.assign(lv->pos.size(), lv->uniform_radius);
    if (const auto err = finish_levels(g); !err.empty()) ADD_FAILURE() << err;
    compute_bounds(g);
    return g;
}

}  // namespace st::test

TEST(NativeFixture, TinyFileIsTheWritersOutput) {
    const Genome g = test::tiny_genome();
    ASSERT_EQ(validate(g), "");
    const std::vector<uint8_t> bytes = io::native_bytes(g);
    const std::string path = std::string(ST_TEST_DATA) + "/native/tiny.stg";
    if (std::getenv("ST_WRITE_FIXTURES")) io::write_native(g, path);  // regenerate after a format change
    EXPECT_EQ(file_bytes(path), bytes) << "tests/data/native/tiny.stg is not what the writer writes; "
                                          "regenerate it with ST_WRITE_FIXTURES=1";
    test::expect_same_genome(g, io::read_native(bytes, "tiny.stg"), 0.f);
}

TEST(Memory, NativeFromMemoryEqualsFromPath) {
    const Genome g = mini();
    const std::string p = test::temp_path("mem.stg");
    io::write_native(g, p);
    const std::vector<uint8_t> bytes = io::native_bytes(g);
    EXPECT_EQ(file_bytes(p), bytes);
    EXPECT_TRUE(io::looks_native(bytes));
    const Genome a = io::read_native(p);
    const Genome b = io::read_native(bytes, "in memory");
    test::expect_same_genome(a, b, 0.f);
    test::expect_same_genome(g, b, 0.f);
    EXPECT_EQ(b.bounds[1].radius, a.bounds[1].radius);
    EXPECT_EQ(b.assembly, a.assembly);
    // Through the dispatcher, with and without a name to go by.
    io::ImportReport rep;
    test::expect_same_genome(g, io::load_genome_from_memory(bytes, "blob", std::nullopt, {}, rep), 0.f);
    EXPECT_EQ(io::save_genome_to_memory(g, io::Format::Native), bytes);
}

TEST(Memory, GssFromMemoryEqualsFromPath) {
    for (const char* f : {"gss/multi_level.gss", "gss/single_level_1based_crlf.gss"}) {
        const std::string path = std::string(ST_TEST_DATA) + "/" + f;
        io::ImportReport r1, r2, r3;
        const Genome a = io::read_gss(path, {}, r1);
        const std::vector<uint8_t> bytes = file_bytes(path);
        const Genome b = io::read_gss(bytes, path, {}, r2);
        test::expect_same_genome(a, b, 0.f);
        EXPECT_EQ(r1.notes, r2.notes);
        // Detected by content when the name says nothing.
        test::expect_same_genome(a, io::load_genome_from_memory(bytes, "blob", std::nullopt, {}, r3), 0.f);
    }
    // Writer: the same text in memory as in the file.
    const Genome g = mini();
    const std::string p = test::temp_path("mem.gss");
    io::write_gss(g, p);
    const std::string text = io::gss_text(g);
    const auto fb = file_bytes(p);
    EXPECT_EQ(std::string(fb.begin(), fb.end()), text);
    io::ImportOptions o;
    o.nm_per_unit = 1;
    io::ImportReport r1, r2;
    test::expect_same_genome(io::read_gss(p, o, r1), io::read_gss(io::as_bytes(text), "mem.gss", o, r2), 0.f);
}

TEST(Memory, TdgFromMemoryEqualsFromPath) {
    for (const char* f : {"3dg/dipc_excerpt.3dg", "3dg/hickit_unsorted_gap.3dg"}) {
        const std::string path = std::string(ST_TEST_DATA) + "/" + f;
        io::ImportReport r1, r2, r3;
        const Genome a = io::read_3dg(path, {}, {}, r1);
        const std::vector<uint8_t> bytes = file_bytes(path);
        const Genome b = io::read_3dg(bytes, path, {}, {}, r2);
        test::expect_same_genome(a, b, 0.f);
        EXPECT_EQ(r1.notes, r2.notes);
        test::expect_same_genome(a, io::load_genome_from_memory(bytes, "blob", std::nullopt, {}, r3), 0.f);
    }
    const Genome g = mini();
    const std::string p = test::temp_path("mem.3dg");
    io::write_3dg(g, p);
    const auto fb = file_bytes(p);
    EXPECT_EQ(std::string(fb.begin(), fb.end()), io::tdg_text(g));
}

TEST(Memory, ErrorsNameTheGivenNameAndLine) {
    io::ImportReport rep;
    const std::string bad = "<ens-chr>1</ens-chr>\n<cs>1\n<lt>1</lt>\n<un 1>1 2 x 4</un>\n</cs>\n";
    try {
        io::read_gss(io::as_bytes(bad), "upload.gss", {}, rep);
        FAIL();
    } catch (const io::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("upload.gss:4: ", 0), 0u) << e.what();
        EXPECT_EQ(e.line(), 4u);
    }
    const std::string text = "hello\nworld\n";
    try {
        io::load_genome_from_memory(io::as_bytes(text), "upload", std::nullopt, {}, rep);
        FAIL();
    } catch (const io::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("upload: unknown format", 0), 0u) << e.what();
    }
}

TEST(Memory, TruncatedNativeBytesNameTheByteOffset) {
    const std::vector<uint8_t> good = io::native_bytes(test::tiny_genome());
    auto message = [](std::span<const uint8_t> b) -> std::string {
        try {
            io::read_native(b, "cut.stg");
        } catch (const io::InputError& e) {
            return e.what();
        }
        return "no error";
    };
    const std::span<const uint8_t> all(good);
    // Cut inside the sections, inside the table, inside the header.
    for (size_t n : {good.size() - 1, good.size() / 2, size_t{100}, size_t{40}}) {
        const std::string m = message(all.first(n));
        EXPECT_EQ(m.rfind("cut.stg: byte " + std::to_string(n) + ": ", 0), 0u) << m;
        EXPECT_NE(m.find("truncated"), std::string::npos) << m;
    }
    EXPECT_EQ(message(all.first(0)), "cut.stg: not a ScaleTrotter genome file (too short)");
}

TEST(Memory, BitFlippedNativeBytesNameTheSection) {
    const std::vector<uint8_t> good = io::native_bytes(test::tiny_genome());
    io::native_layout::Header h;
    std::memcpy(&h, good.data(), sizeof h);
    std::vector<io::native_layout::Section> table(h.section_count);
    std::memcpy(table.data(), good.data() + sizeof h, table.size() * sizeof table[0]);
    auto message = [](const std::vector<uint8_t>& b) -> std::string {
        try {
            io::read_native(b, "flip.stg");
        } catch (const io::InputError& e) {
            return e.what();
        }
        return "no error";
    };
    // One bit in every section's data: that section's checksum, at its offset.
    for (const auto& s : table) {
        if (s.size == 0) continue;
        std::vector<uint8_t> b = good;
        b[s.offset + s.size / 2] ^= 0x10;
        const std::string m = message(b);
        EXPECT_EQ(m, fmt::format("flip.stg: byte {}: section {} (level {}) checksum mismatch (corrupted)", s.offset, s.kind, s.level));
    }
    std::vector<uint8_t> b = good;
    b[sizeof h + 8] ^= 1;  // a section offset
    EXPECT_EQ(message(b), "flip.stg: byte 64: section table checksum mismatch (corrupted)");
    b = good;
    b[9] ^= 0x80;  // the version
    EXPECT_EQ(message(b), "flip.stg: byte 0: header checksum mismatch (corrupted)");
}

TEST(Memory, TemplateFromMemoryEqualsFromPath) {
    for (const char* f : {"/pdb/1aoi_trimmed.pdb", "/pdb/1aoi_trimmed.cif"}) {
        const std::string path = std::string(ST_TEST_DATA) + f;
        const molecule::NucleosomeTemplate a = molecule::load_template(path);
        const std::vector<uint8_t> bytes = file_bytes(path);
        const molecule::NucleosomeTemplate b = io::read_template(bytes, path);
        EXPECT_EQ(a.source, b.source);
        EXPECT_EQ(a.nucleotides.size(), 4u);
        EXPECT_EQ(a.sequence, "AT");  // chain I starts DA DT
        ASSERT_EQ(a.nucleotides.size(), b.nucleotides.size());
        ASSERT_EQ(a.dna_atoms.size(), b.dna_atoms.size());
        ASSERT_EQ(a.protein_atoms.size(), b.protein_atoms.size());
        for (size_t i = 0; i < a.dna_atoms.size(); ++i) {
            EXPECT_EQ(a.dna_atoms[i].pos.x, b.dna_atoms[i].pos.x);
            EXPECT_EQ(a.dna_atoms[i].pos.y, b.dna_atoms[i].pos.y);
            EXPECT_EQ(a.dna_atoms[i].pos.z, b.dna_atoms[i].pos.z);
            EXPECT_EQ(a.dna_atoms[i].element, b.dna_atoms[i].element);
        }
        EXPECT_EQ(a.radius, b.radius);
        EXPECT_EQ(a.entry.x, b.entry.x);
        EXPECT_EQ(a.exit_dir.z, b.exit_dir.z);
        // Detected by content without an extension: the same template.
        const auto c = io::read_template(bytes, "upload");
        EXPECT_EQ(c.dna_atoms.size(), a.dna_atoms.size());
        EXPECT_EQ(c.radius, a.radius);
    }
    // The built-in template is the embedded 1AOI read from memory: the same as the file.
    const auto file = molecule::load_template(ST_DATA_DIR "/pdb/1AOI.pdb");
    EXPECT_EQ(file.dna_atoms.size(), molecule::builtin_template().dna_atoms.size());
    EXPECT_EQ(file.radius, molecule::builtin_template().radius);
    const std::string junk = "data_x\nloop_\n_atom_site.id\n";
    EXPECT_THROW(io::read_template(io::as_bytes(junk), "upload.cif"), io::InputError);
}

namespace {

// A native buffer made by hand: metadata text and raw sections, with correct
// checksums, so that each case reaches the check behind the checksums.
struct RawSection {
    uint32_t kind, level;
    std::vector<uint8_t> data;
};

std::vector<uint8_t> craft(const std::string& meta, const std::vector<RawSection>& sections) {
    using namespace io::native_layout;
    std::vector<RawSection> all = {{kMeta, 0, {meta.begin(), meta.end()}}};
    all.insert(all.end(), sections.begin(), sections.end());
    std::vector<Section> table(all.size());
    uint64_t off = align_up(sizeof(Header) + table.size() * sizeof(Section));
    for (size_t i = 0; i < all.size(); ++i) {
        table[i] = {all[i].kind, all[i].level, off, all[i].data.size(), XXH3_64bits(all[i].data.data(), all[i].data.size())};
        off = align_up(off + all[i].data.size());
    }
    Header h{};
    std::memcpy(h.magic, kMagic, 8);
    h.version = io::kNativeVersion;
    h.endian = kEndian;
    h.section_count = static_cast<uint32_t>(table.size());
    h.file_size = off;
    h.table_checksum = XXH3_64bits(table.data(), table.size() * sizeof(Section));
    h.header_checksum = XXH3_64bits(&h, 40);
    std::vector<uint8_t> out(off, 0);
    std::memcpy(out.data(), &h, sizeof h);
    std::memcpy(out.data() + sizeof h, table.data(), table.size() * sizeof(Section));
    for (size_t i = 0; i < all.size(); ++i)
        if (!all[i].data.empty()) std::memcpy(out.data() + table[i].offset, all[i].data.data(), all[i].data.size());
    return out;
}

std::string native_message(const std::vector<uint8_t>& b) {
    try {
        io::read_native(b, "crafted.stg");
    } catch (const io::InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("not an InputError: ") + e.what();
    }
    return "no error";
}

std::string one_level_meta(const std::string& count, const std::string& radius = "1.0") {
    return R"({"assembly":"hg38","level_count":1,"levels":[{"count":)" + count + R"(,"uniform_radius":)" + radius +
           R"(}],"chromosomes":[]})";
}

}  // namespace

// Regressions: each of these reached undefined behaviour or an allocation of
// exabytes (std::length_error or bad_alloc instead of InputError) before the
// reader checked them.
TEST(Memory, NativeMetadataCannotOverflowOrAllocateFromACount) {
    using namespace io::native_layout;
    const std::vector<uint8_t> four(4, 0);
    // count * 4 wraps to 4 bytes: used to match the section and resize to 2^62 elements.
    EXPECT_NE(native_message(craft(one_level_meta("4611686018427387905"), {{kStart, 0, four}})).find("level count is not an integer from 0 to"),
              std::string::npos);
    EXPECT_NE(native_message(craft(one_level_meta("-1"), {})).find("level count is not an integer"), std::string::npos);
    EXPECT_NE(native_message(craft(one_level_meta("1.5"), {})).find("level count is not an integer"), std::string::npos);
    // A float cast of 1e300 is undefined behaviour.
    EXPECT_NE(native_message(craft(one_level_meta("0", "1e300"), {})).find("uniform_radius is out of range"), std::string::npos);
    const std::string m = native_message(craft(one_level_meta("0"), {{kStart, 0, {}}, {kStart, 0, {}}}));
    EXPECT_NE(m.find("appears twice"), std::string::npos) << m;
    EXPECT_EQ(m.rfind("crafted.stg: byte ", 0), 0u) << m;
    // Bounds on the finest level (compute_bounds never writes them).
    const std::vector<uint8_t> one_pos(12, 0), one_u32(4, 0), one_f(4, 0);
    const std::string meta1 = R"({"assembly":"","level_count":1,"levels":[{"count":1,"uniform_radius":1.0}],)"
                              R"("chromosomes":[{"name":"chr1","copy":0,"copy_index":0,"length":10}]})";
    const std::vector<RawSection> ok = {{kPos, 0, one_pos}, {kStart, 0, one_u32}, {kEnd, 0, {10, 0, 0, 0}}};
    EXPECT_EQ(native_message(craft(meta1, ok)), "no error");
    auto with_bounds = ok;
    with_bounds.push_back({kBoundCentre, 0, one_pos});
    with_bounds.push_back({kBoundRadius, 0, one_f});
    EXPECT_NE(native_message(craft(meta1, with_bounds)).find("bounds incomplete"), std::string::npos);
}

// Regressions of the template reader: a first DNA chain without heavy atoms
// read before the start of the nucleotide array; a coordinate of 1e300 was
// cast to float (undefined behaviour).
TEST(Memory, MalformedTemplatesFailWithAReason) {
    const std::string dir = std::string(ST_TEST_DATA) + "/malformed/";
    auto message = [](const std::string& path) -> std::string {
        try {
            molecule::load_template(path);
        } catch (const io::InputError& e) {
            return e.what();
        }
        return "no error";
    };
    EXPECT_EQ(message(dir + "no_heavy_atoms.pdb"), dir + "no_heavy_atoms.pdb: DNA chain I has no nucleotide with heavy atoms");
    const std::string m = message(dir + "huge_coordinate.cif");
    EXPECT_EQ(m.rfind(dir + "huge_coordinate.cif: atom O5' of residue DA 1 in chain I: coordinates out of range", 0), 0u) << m;
    // A fuzz find: gemmi 0.5 reads past the end of an SSBOND record of 73
    // columns and its newline (ASan: heap-buffer-overflow). The reader hands
    // gemmi only atom, model and end records now, so the file reads like the
    // one without that record.
    const auto with_ssbond = molecule::load_template(std::string(ST_TEST_DATA) + "/pdb/1aoi_trimmed_short_ssbond.pdb");
    const auto without = molecule::load_template(std::string(ST_TEST_DATA) + "/pdb/1aoi_trimmed.pdb");
    EXPECT_EQ(with_ssbond.dna_atoms.size(), without.dna_atoms.size());
    EXPECT_EQ(with_ssbond.protein_atoms.size(), without.protein_atoms.size());
    EXPECT_EQ(with_ssbond.radius, without.radius);
    // The campaign's third find, as libFuzzer wrote it: gemmi again reached
    // a connection record (through the rest of a long line); records are cut
    // to 80 columns now. A template or an InputError, nothing else (ASan
    // builds would see the overflow).
    try {
        molecule::load_template(dir + "gemmi_conn_overflow.pdb");
    } catch (const io::InputError&) {
    }
    // The fourth, after 4.7 million inputs of a later run: a NUL or a byte
    // above 127 in an atom line made gemmi read what followed as a LINK
    // record. Records reach gemmi as printable ASCII now.
    try {
        molecule::load_template(dir + "gemmi_conn_overflow_2.pdb");
    } catch (const io::InputError&) {
    }
    {
        std::vector<uint8_t> text = file_bytes(std::string(ST_TEST_DATA) + "/pdb/1aoi_trimmed.pdb");
        const std::string_view view(reinterpret_cast<const char*>(text.data()), text.size());
        const size_t atom = view.find("\nATOM");
        ASSERT_NE(atom, std::string::npos);
        const size_t eol = view.find('\n', atom + 1);
        ASSERT_EQ(eol - atom, 79u);  // 78 columns and the newline
        // Columns 79-80 (the charge, unused by a template): a NUL and a byte
        // above 127, then the next line.
        const uint8_t charge[] = {0, 0xcf};
        text.insert(text.begin() + static_cast<std::ptrdiff_t>(eol), std::begin(charge), std::end(charge));
        const auto dirty = io::read_template(text, "dirty.pdb");
        EXPECT_EQ(dirty.dna_atoms.size(), without.dna_atoms.size());
        EXPECT_EQ(dirty.protein_atoms.size(), without.protein_atoms.size());
    }
    // A fuzz find: gemmi 0.5 converts integers with signed overflow (UBSan)
    // from 10 digits on; such values are refused before it converts them.
    const std::string mi = message(dir + "huge_integer.cif");
    EXPECT_NE(mi.find("has 11 digits: too large a number for a structure file"), std::string::npos) << mi;
    EXPECT_EQ(mi.rfind(dir + "huge_integer.cif:", 0), 0u) << mi;
    const auto bytes = file_bytes(dir + "no_heavy_atoms.pdb");
    try {
        io::read_template(bytes, "upload.pdb");
        FAIL();
    } catch (const io::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("upload.pdb: ", 0), 0u) << e.what();
    }
}

TEST(Memory, LoadGenomeFromAFileWithoutExtensionGoesByContent) {
    const std::string src = std::string(ST_TEST_DATA) + "/3dg/dipc_excerpt.3dg";
    const std::string p = test::temp_path("cell_without_extension");
    {
        const auto b = file_bytes(src);
        std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    }
    io::ImportReport r1, r2;
    test::expect_same_genome(io::read_3dg(src, {}, {}, r1), io::load_genome(p, std::nullopt, {}, r2), 0.f);
}
