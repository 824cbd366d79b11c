// Colour maps for plots and genomic tracks (GL-free): the perceptually
// uniform maps of matplotlib (viridis, magma, inferno, plasma, cividis), a
// grey ramp even in CIE L* and Moreland's diverging coolwarm, each as a
// 256-entry sRGB table (origins in colour_map_data.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace st::plot {

struct Rgb8 {
    uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

// The colour of a missing value (NaN).
inline constexpr Rgb8 kMissing{190, 190, 190};
inline constexpr std::string_view kDefaultColourMap = "viridis";

struct ColourMap {
    std::string name;
    std::vector<Rgb8> table;  // 256 entries, low to high
    // t clamped to [0,1], linear between entries; NaN -> kMissing.
    Rgb8 at(double t) const;
};

// The map of this name, case-insensitive: viridis, magma, inferno, plasma,
// cividis, greys (white at 0, black at 1), coolwarm (blue, grey-white, red).
// Throws std::invalid_argument("unknown colour map 'x' (known: viridis, ...)").
const ColourMap& colour_map(std::string_view name);
// Every map's name, "viridis" first.
const std::vector<std::string>& colour_map_names();

}  // namespace st::plot
