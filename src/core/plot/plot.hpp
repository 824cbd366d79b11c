// Figures as RGBA images, GL-free and file-free (io::write_png writes them):
// heat maps of distance or contact matrices, line plots (P(s), radial
// profiles) on linear or log axes, bar plots, and a colour-bar legend burnt
// into a rendered still. White background, dark axes, ticks at 1, 2, 5 x
// 10^k, labels at font scale 2 (core/plot/text), a legend box placed where
// it covers the least data.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/plot/colour_map.hpp"

namespace st::plot {

// 4 bytes a pixel, top row first (what io::write_png takes).
struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// A rectangle of pixels, [x0, x1) x [y0, y1).
struct PlotArea {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct HeatMap {                   // one square panel
    std::string title;             // e.g. "chr7 (maternal)"
    int n = 0;                     // n x n cells
    std::vector<float> values;     // row-major, NaN = missing (drawn kMissing)
    double axis_begin_bp = 0, axis_end_bp = 0;  // genomic span of both axes; ticks labelled in Mb
};

struct HeatMapStyle {
    std::string colour_map = "viridis";
    bool reverse = false;          // distance maps: near = bright (reverse viridis)
    double lo = NAN, hi = NAN;     // colour range; NaN: the data's 2nd and 98th percentile over all panels
    std::string value_label;       // colour bar label, e.g. "distance (nm)" or "contact probability"
    std::string title;             // figure title above the panels
    int panel_px = 600;            // side of each panel's cell area (cells are resampled to it, nearest)
};

// Where heat_maps put things: each panel's cell area (row r, column c of a
// panel covers x0 + [c, c+1) * side / n, y0 + [r, r+1) * side / n), the
// colour bar's strip (hi at the top row, lo at the bottom) and the range used.
struct HeatMapLayout {
    std::vector<PlotArea> panels;
    PlotArea colour_bar;
    double lo = 0, hi = 0;
};

// Panels side by side, one shared colour bar at the right with ticks.
// Throws std::invalid_argument for a panel whose values are not n x n, or
// an unknown colour map.
Image heat_maps(const std::vector<HeatMap>& panels, const HeatMapStyle& style, HeatMapLayout* layout = nullptr);

struct Series {
    std::string name;              // empty: left out of the legend
    std::vector<double> x, y;
    Rgb8 colour{};
    bool points = true, line = true;
    bool dashed = false;
};

struct LinePlot {
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;  // log axes: decades labelled 0.001 ... 1000, then 1e4, 1e-4 ...; minor ticks at 2..9
    std::vector<Series> series;         // legend lists every named series
    int width = 900, height = 600;
    // Axis ranges; NaN: from the data, padded by 4% of its span each side
    // (on a log axis, of its span in decades; only positive data counts).
    double x_min = NAN, x_max = NAN, y_min = NAN, y_max = NAN;
};

// Where line_plot put things: the plot area (inside the axes) and the data
// range it spans (x_lo at x0, x_hi at x1 - 1, y_lo at y1 - 1, y_hi at y0;
// log axes linear in log10), and the legend box (all zero without one).
struct LinePlotLayout {
    PlotArea area;
    double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
    PlotArea legend;
};

// Non-finite points, and non-positive ones on a log axis, are skipped (a
// line breaks there).
Image line_plot(const LinePlot& p, LinePlotLayout* layout = nullptr);

struct BarPlot {
    std::string title, y_label;
    std::vector<std::string> labels;
    std::vector<double> values;
    std::vector<Rgb8> colours;     // one per bar, or one for all, or none (category_colour(0))
    std::vector<Series> legend;    // named swatches (only name and colour are used), in a corner off the bars
    int width = 1000, height = 500;
};

// Bars from 0; labels under the bars, turned to read upwards when they do
// not fit side by side. `area` gets the plot area (y from 0 or the lowest
// negative value at y1 - 1 up to the top tick at y0).
Image bar_plot(const BarPlot& p, PlotArea* area = nullptr);

// A colour bar legend burnt into a rendered still (rgba w x h), bottom-right
// corner, on a translucent white card: the map from lo to hi with a few
// ticks and the label. The card sits above the band a one-line caption
// (core/frame/caption) takes, so the two do not overlap; it scales with the
// picture's height like the caption. `card` gets where it went.
void burn_colour_bar(std::vector<uint8_t>& rgba, int width, int height, const ColourMap& map, double lo, double hi,
                     std::string_view label, PlotArea* card = nullptr);

// Distinct colours for series / chromosomes: matplotlib's tab10 (Tableau
// 10), then tab20's ten lighter partners, then round again.
Rgb8 category_colour(size_t i);

// Tick positions at 1, 2 or 5 x 10^k between lo and hi, about `target` of
// them (at least 2 where the range allows); exposed for tests and callers.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// A tick's text: as few decimals as `step` needs; 1e6 and up (or under 1e-3)
// as "2e6" / "5e-4".
std::string tick_label(double value, double step);

}  // namespace st::plot
