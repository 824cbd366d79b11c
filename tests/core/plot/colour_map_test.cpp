// Colour maps: the ends are the published first and last entries, the
// sequential maps' lightness (CIE L*, computed here from sRGB) runs one way,
// at() interpolates and clamps, NaN is the missing grey, names are looked up
// case-insensitively and an unknown one is named with the known ones.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

#include "core/plot/colour_map.hpp"

using namespace st::plot;

namespace {

// 8-bit value of a published component in 0..1, rounded to nearest.
uint8_t byte(double v) { return static_cast<uint8_t>(std::lround(v * 255.0)); }
Rgb8 rgb(double r, double g, double b) { return {byte(r), byte(g), byte(b)}; }

// CIE L* of an sRGB colour (D65): linearise, relative luminance Y, then L*.
double lightness(Rgb8 c) {
    auto lin = [](uint8_t v) {
        const double s = v / 255.0;
        return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    };
    const double y = 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
    return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : y * 24389.0 / 27.0;
}

}  // namespace

TEST(ColourMap, EndsAreThePublishedFirstAndLastEntries) {
    // First and last rows of matplotlib's _cm_listed.py tables.
    struct Ends {
        const char* name;
        Rgb8 first, last;
    };
    const Ends ends[] = {
        {"viridis", rgb(0.267004, 0.004874, 0.329415), rgb(0.993248, 0.906157, 0.143936)},
        {"magma", rgb(0.001462, 0.000466, 0.013866), rgb(0.987053, 0.991438, 0.749504)},
        {"inferno", rgb(0.001462, 0.000466, 0.013866), rgb(0.988362, 0.998364, 0.644924)},
        {"plasma", rgb(0.050383, 0.029803, 0.527975), rgb(0.940015, 0.975158, 0.131326)},
        {"cividis", rgb(0.0, 0.135112, 0.304751), rgb(0.995737, 0.909344, 0.217772)},
        {"greys", {255, 255, 255}, {0, 0, 0}},
        // Moreland's coolwarm ends (matplotlib _cm.py).
        {"coolwarm", rgb(0.2298057, 0.298717966, 0.753683153), rgb(0.705673158, 0.01555616, 0.150232812)},
    };
    for (const Ends& e : ends) {
        const ColourMap& m = colour_map(e.name);
        ASSERT_EQ(m.table.size(), 256u) << e.name;
        EXPECT_EQ(m.at(0.0), e.first) << e.name;
        EXPECT_EQ(m.at(1.0), e.last) << e.name;
        EXPECT_EQ(m.table.front(), e.first) << e.name;
        EXPECT_EQ(m.table.back(), e.last) << e.name;
    }
}

TEST(ColourMap, SequentialMapsChangeLightnessOneWay) {
    // 8-bit rounding wobbles L* by well under 0.5 between neighbours.
    constexpr double kSlack = 0.5;
    for (const char* name : {"viridis", "magma", "inferno", "plasma", "cividis"}) {
        const ColourMap& m = colour_map(name);
        for (size_t i = 1; i < m.table.size(); ++i)
            EXPECT_GE(lightness(m.table[i]) + kSlack, lightness(m.table[i - 1])) << name << " entry " << i;
        EXPECT_GT(lightness(m.table.back()) - lightness(m.table.front()), 50.0) << name;
    }
    const ColourMap& g = colour_map("greys");
    for (size_t i = 1; i < g.table.size(); ++i) {
        EXPECT_LE(lightness(g.table[i]), lightness(g.table[i - 1])) << "greys entry " << i;
        // Even in L*: 100/255 per step, give or take 8-bit rounding.
        EXPECT_NEAR(lightness(g.table[i - 1]) - lightness(g.table[i]), 100.0 / 255.0, 0.5) << "greys entry " << i;
    }
}

TEST(ColourMap, CoolwarmIsDivergingThroughALightMiddle) {
    const ColourMap& m = colour_map("coolwarm");
    const double mid = lightness(m.at(0.5));
    EXPECT_GT(mid, lightness(m.at(0.0)) + 20.0);
    EXPECT_GT(mid, lightness(m.at(1.0)) + 20.0);
    EXPECT_GT(m.at(0.0).b, m.at(0.0).r);  // blue low
    EXPECT_GT(m.at(1.0).r, m.at(1.0).b);  // red high
}

TEST(ColourMap, AtInterpolatesBetweenNeighboursAndClamps) {
    const ColourMap& m = colour_map("viridis");
    // 0.5 * 255 = 127.5: halfway between entries 127 and 128.
    const Rgb8 a = m.table[127], b = m.table[128], c = m.at(0.5);
    auto between = [](uint8_t v, uint8_t x, uint8_t y) { return v >= std::min(x, y) && v <= std::max(x, y); };
    EXPECT_TRUE(between(c.r, a.r, b.r) && between(c.g, a.g, b.g) && between(c.b, a.b, b.b));
    EXPECT_NEAR(c.g, (a.g + b.g) / 2.0, 0.51);
    EXPECT_EQ(m.at(10.0 / 255.0), m.table[10]);
    EXPECT_EQ(m.at(-3.0), m.table.front());
    EXPECT_EQ(m.at(7.0), m.table.back());
    EXPECT_EQ(m.at(-INFINITY), m.table.front());
    EXPECT_EQ(m.at(INFINITY), m.table.back());
}

TEST(ColourMap, NanIsTheMissingGrey) {
    for (const std::string& name : colour_map_names()) EXPECT_EQ(colour_map(name).at(NAN), kMissing) << name;
    EXPECT_EQ(kMissing, (Rgb8{190, 190, 190}));
}

TEST(ColourMap, NamesAreCaseInsensitiveAndViridisComesFirst) {
    const std::vector<std::string>& names = colour_map_names();
    ASSERT_GE(names.size(), 6u);
    EXPECT_EQ(names.front(), "viridis");
    EXPECT_EQ(names.front(), kDefaultColourMap);
    for (const char* n : {"viridis", "magma", "inferno", "plasma", "cividis", "greys"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_EQ(&colour_map("Viridis"), &colour_map("viridis"));
    EXPECT_EQ(&colour_map("MAGMA"), &colour_map("magma"));
    EXPECT_EQ(colour_map("CiViDiS").name, "cividis");
}

TEST(ColourMap, UnknownNameSaysWhichAreKnown) {
    try {
        colour_map("jet");
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind("unknown colour map 'jet' (known: viridis, magma", 0), 0u) << msg;
        for (const std::string& n : colour_map_names()) EXPECT_NE(msg.find(n), std::string::npos) << n;
        EXPECT_EQ(msg.back(), ')');
    }
}
