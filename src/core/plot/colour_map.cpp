// Colour maps (see colour_map.hpp): the tables of colour_map_data.cpp as
// 8-bit sRGB, looked up by name.
#include "core/plot/colour_map.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "core/plot/colour_map_data.hpp"

namespace st::plot {
namespace {

constexpr size_t kEntries = 256;

uint8_t to_byte(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

std::vector<ColourMap> build_maps() {
    std::vector<ColourMap> maps;
    for (const data::Table& t : data::kTables) {
        ColourMap m{std::string(t.name), {}};
        m.table.reserve(kEntries);
        for (size_t i = 0; i < kEntries; ++i)
            m.table.push_back({to_byte(t.rows[i][0]), to_byte(t.rows[i][1]), to_byte(t.rows[i][2])});
        maps.push_back(std::move(m));
    }
    return maps;
}

const std::vector<ColourMap>& all_maps() {
    static const std::vector<ColourMap> maps = build_maps();
    return maps;
}

bool iequal(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

uint8_t lerp(uint8_t a, uint8_t b, double f) { return static_cast<uint8_t>(std::lround(a + (b - a) * f)); }

}  // namespace

Rgb8 ColourMap::at(double t) const {
    if (std::isnan(t) || table.empty()) return kMissing;
    const double x = std::clamp(t, 0.0, 1.0) * static_cast<double>(table.size() - 1);
    const size_t i = std::min(static_cast<size_t>(x), table.size() - 1);
    const size_t j = std::min(i + 1, table.size() - 1);
    const double f = x - static_cast<double>(i);
    const Rgb8 a = table[i], b = table[j];
    return {lerp(a.r, b.r, f), lerp(a.g, b.g, f), lerp(a.b, b.b, f)};
}

const ColourMap& colour_map(std::string_view name) {
    for (const ColourMap& m : all_maps())
        if (iequal(m.name, name)) return m;
    std::string known;
    for (const std::string& n : colour_map_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown colour map '" + std::string(name) + "' (known: " + known + ")");
}

const std::vector<std::string>& colour_map_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const ColourMap& m : all_maps()) out.push_back(m.name);
        return out;
    }();
    return names;
}

}  // namespace st::plot
