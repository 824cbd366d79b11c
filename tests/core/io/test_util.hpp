// Helpers for I/O tests: temporary paths and genome comparison.
#pragma once

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <gtest/gtest.h>
#include <string>

#include "core/io/error.hpp"
#include "core/io/formats.hpp"
#include "core/model/genome.hpp"

namespace st::test {

// A path in this test process's own temporary folder, which is removed
// with everything in it when the process ends.
inline std::string temp_path(const std::string& name) {
    struct Folder {
        std::filesystem::path path = std::filesystem::temp_directory_path() / ("st_test_" + std::to_string(::getpid()));
        ~Folder() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static const Folder folder;
    std::filesystem::create_directories(folder.path);
    return (folder.path / name).string();
}

// Same hierarchy, names, ranges; positions and radii within tol nm.
inline void expect_same_genome(const Genome& a, const Genome& b, float tol) {
    ASSERT_EQ(a.level_count, b.level_count);
    ASSERT_EQ(a.chromosomes.size(), b.chromosomes.size());
    for (size_t c = 0; c < a.chromosomes.size(); ++c) {
        EXPECT_EQ(a.chromosomes[c].name, b.chromosomes[c].name);
        EXPECT_EQ(a.chromosomes[c].copy_index, b.chromosomes[c].copy_index);
        EXPECT_EQ(a.chromosomes[c].length, b.chromosomes[c].length);
    }
    for (int k = 0; k < a.level_count; ++k) {
        const auto l = static_cast<LevelId>(k);
        const Level& la = a.levels[k];
        const Level& lb = b.levels[k];
        ASSERT_EQ(la.size(), lb.size()) << level_name(l);
        EXPECT_EQ(la.child_begin, lb.child_begin) << level_name(l);
        for (uint32_t i = 0; i < la.size(); ++i) {
            ASSERT_NEAR(la.pos[i].x, lb.pos[i].x, tol);
            ASSERT_NEAR(la.pos[i].y, lb.pos[i].y, tol);
            ASSERT_NEAR(la.pos[i].z, lb.pos[i].z, tol);
            ASSERT_NEAR(la.radius_of(i), lb.radius_of(i), tol);
            ASSERT_EQ(genomic_range(a, l, i).begin, genomic_range(b, l, i).begin);
            ASSERT_EQ(genomic_range(a, l, i).end, genomic_range(b, l, i).end);
        }
    }
}

// A malformed file must fail to load with an InputError that names the file
// (its message starts with the path), the line (0: a whole-file or byte or
// record message) and contains `message`. One check for every reader's corpus.
inline void expect_input_error(const std::string& path, uint64_t line, const std::string& message) {
    try {
        io::ImportReport rep;
        io::load_genome(path, std::nullopt, {}, rep);
        ADD_FAILURE() << path << " was accepted";
    } catch (const io::InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(message), std::string::npos) << msg;
        EXPECT_EQ(e.file(), path) << msg;
        EXPECT_EQ(msg.rfind(path, 0), 0u) << "message must start with the file name: " << msg;
        EXPECT_EQ(e.line(), line) << msg;
        if (line) {
            EXPECT_NE(msg.find(path + ":" + std::to_string(line) + ": "), std::string::npos) << msg;
        }
    }
}

// A test name from a fixture's file name.
inline std::string case_name(std::string n) {
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

}  // namespace st::test
