// The colour-map tables as data (colour_map_data.cpp, written by
// scripts/gen_colour_maps.py): 256 sRGB rows per map, components 0..1.
#pragma once

#include <array>
#include <string_view>

namespace st::plot::data {

struct Table {
    std::string_view name;
    const float (*rows)[3];  // 256 rows, low to high
};

extern const std::array<Table, 7> kTables;

}  // namespace st::plot::data
