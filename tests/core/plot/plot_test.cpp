// Figures: heat-map cells at their computed pixels in the map's colours
// (reversed too), NaN grey, the percentile range, the colour bar's ends;
// y = x on log-log axes on the plot area's diagonal; the legend's colours
// and its corner away from the data; bar heights; nice ticks and labels;
// the colour-bar card changes only its corner. Each test figure is also
// written to a PNG in the temp directory (ST_PLOT_PNG_DIR overrides) to look at.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

#include "core/io/png.hpp"
#include "core/plot/plot.hpp"
#include "core/synth/hilbert.hpp"

using namespace st::plot;

namespace {

Rgb8 px(const Image& img, int x, int y) {
    const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
    return {p[0], p[1], p[2]};
}

bool has_colour_near(const Image& img, int x, int y, Rgb8 c, int r = 1) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (px(img, x + dx, y + dy) == c) return true;
    return false;
}

int count_colour(const Image& img, const PlotArea& a, Rgb8 c) {
    int n = 0;
    for (int y = a.y0; y < a.y1; ++y)
        for (int x = a.x0; x < a.x1; ++x) n += px(img, x, y) == c;
    return n;
}

void save(const Image& img, const std::string& name) {
    const char* dir = std::getenv("ST_PLOT_PNG_DIR");
    const std::filesystem::path p = std::filesystem::path(dir ? dir : std::filesystem::temp_directory_path().string()) / name;
    st::io::write_png(p.string(), img.width, img.height, img.rgba);
}

void expect_opaque_size(const Image& img, int w, int h) {
    EXPECT_EQ(img.width, w);
    EXPECT_EQ(img.height, h);
    ASSERT_EQ(img.rgba.size(), static_cast<size_t>(w) * h * 4);
    for (size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

// Centre pixel of cell (row r, column c) of an n x n panel drawn in `a`.
std::pair<int, int> cell_centre(const PlotArea& a, int n, int r, int c) {
    const int side = a.x1 - a.x0;
    return {a.x0 + (2 * c + 1) * side / (2 * n), a.y0 + (2 * r + 1) * side / (2 * n)};
}

}  // namespace

TEST(PlotHeatMap, CellsHaveTheirValuesColours) {
    const int n = 5;
    HeatMap h{"chr7 (maternal)", n, {}, 0, 5e6};
    for (int i = 0; i < n * n; ++i) h.values.push_back(static_cast<float>(i));
    h.values[7] = NAN;  // row 1, column 2
    HeatMapStyle st;
    st.lo = 0, st.hi = 24, st.panel_px = 200, st.value_label = "distance (nm)", st.title = "test";
    for (bool reverse : {false, true}) {
        st.reverse = reverse;
        HeatMapLayout lay;
        const Image img = heat_maps({h}, st, &lay);
        ASSERT_EQ(lay.panels.size(), 1u);
        const PlotArea& a = lay.panels[0];
        EXPECT_EQ(a.x1 - a.x0, 200);
        EXPECT_EQ(a.y1 - a.y0, 200);
        const ColourMap& map = colour_map("viridis");
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c) {
                const auto [x, y] = cell_centre(a, n, r, c);
                const double t = (r * n + c) / 24.0;
                const Rgb8 want = (r == 1 && c == 2) ? kMissing : map.at(reverse ? 1 - t : t);
                EXPECT_EQ(px(img, x, y), want) << r << "," << c << " reverse " << reverse;
            }
        // The bar: hi at its top row, lo at its bottom row.
        const PlotArea& b = lay.colour_bar;
        const int mid = (b.x0 + b.x1) / 2;
        EXPECT_EQ(px(img, mid, b.y0), reverse ? map.table.front() : map.table.back());
        EXPECT_EQ(px(img, mid, b.y1 - 1), reverse ? map.table.back() : map.table.front());
        EXPECT_GT(b.x0, a.x1);
        EXPECT_LE(b.x1, img.width);
        EXPECT_EQ(lay.lo, 0);
        EXPECT_EQ(lay.hi, 24);
        if (!reverse) save(img, "st_plot_heat_known.png");
    }
}

TEST(PlotHeatMap, DefaultRangeIsThe2ndTo98thPercentileOverAllPanels) {
    // Values 0..15 in one panel, 16..31 in the other: over all 32, rank
    // 0.02 * 31 = 0.62 and 0.98 * 31 = 30.38, linear between neighbours.
    HeatMap a{"a", 4, {}, 0, 0}, b{"b", 4, {}, 0, 0};
    for (int i = 0; i < 16; ++i) a.values.push_back(static_cast<float>(i)), b.values.push_back(static_cast<float>(16 + i));
    a.values[0] = NAN;  // NaN is left out: 1..31, ranks over 31 values
    HeatMapLayout lay;
    HeatMapStyle st;
    st.panel_px = 120;
    const Image img = heat_maps({a, b}, st, &lay);
    EXPECT_NEAR(lay.lo, 1 + 0.02 * 30, 1e-9);
    EXPECT_NEAR(lay.hi, 1 + 0.98 * 30, 1e-9);
    ASSERT_EQ(lay.panels.size(), 2u);
    EXPECT_GT(lay.panels[1].x0, lay.panels[0].x1);
    EXPECT_EQ(lay.panels[0].y0, lay.panels[1].y0);
    EXPECT_EQ(px(img, cell_centre(lay.panels[0], 4, 0, 0).first, cell_centre(lay.panels[0], 4, 0, 0).second), kMissing);
    // Below lo and above hi: the map's ends.
    const auto lo_cell = cell_centre(lay.panels[0], 4, 0, 1), hi_cell = cell_centre(lay.panels[1], 4, 3, 3);
    EXPECT_EQ(px(img, lo_cell.first, lo_cell.second), colour_map("viridis").table.front());
    EXPECT_EQ(px(img, hi_cell.first, hi_cell.second), colour_map("viridis").table.back());
    EXPECT_THROW(heat_maps({HeatMap{"bad", 3, {1, 2}, 0, 0}}, st), std::invalid_argument);
    st.colour_map = "nope";
    EXPECT_THROW(heat_maps({a}, st), std::invalid_argument);
}

TEST(PlotHeatMap, HilbertDistanceMapsSideBySide) {
    // A fractal-globule chain's distance matrix: near along the chain, near in space.
    auto distances = [](uint64_t n, double scale_nm) {
        std::vector<st::synth::Point3d> p(n);
        st::synth::hilbert_fill(n, p.data());
        std::vector<float> d(n * n);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                d[i * n + j] = static_cast<float>(scale_nm * std::hypot(p[i].x - p[j].x, p[i].y - p[j].y, p[i].z - p[j].z));
        return d;
    };
    HeatMap m{"chr7 (maternal)", 160, distances(160, 3000), 0, 159.3e6};
    HeatMap f{"chr7 (paternal)", 160, distances(160, 2500), 0, 159.3e6};
    for (int i = 0; i < 160; ++i) f.values[static_cast<size_t>(40 * 160 + i)] = NAN;  // an unmapped bin
    HeatMapStyle st;
    st.reverse = true, st.value_label = "distance (nm)", st.title = "chr7 distance maps", st.panel_px = 400;
    HeatMapLayout lay;
    const Image img = heat_maps({m, f}, st, &lay);
    EXPECT_GT(img.width, 2 * 400);
    EXPECT_GT(img.height, 400);
    expect_opaque_size(img, img.width, img.height);
    // The diagonal is distance 0, below lo: near = bright, the map's top end.
    const auto d = cell_centre(lay.panels[0], 160, 80, 80);
    EXPECT_EQ(px(img, d.first, d.second), colour_map("viridis").table.back());
    const auto g = cell_centre(lay.panels[1], 160, 40, 100);
    EXPECT_EQ(px(img, g.first, g.second), kMissing);
    save(img, "st_plot_heat_hilbert.png");
}

TEST(PlotLine, YEqualsXOnLogLogAxesLiesOnTheDiagonal) {
    Series s{"y = x", {}, {}, {214, 39, 40}, true, true, false};
    for (double x = 1; x <= 1e4 * 1.0001; x *= std::sqrt(10.0)) s.x.push_back(x), s.y.push_back(x);
    s.x.push_back(0), s.y.push_back(5);     // left out: x not positive
    s.x.push_back(10), s.y.push_back(-1);   // left out: y not positive
    LinePlot p{"y = x", "x", "y", true, true, {s}, 900, 600};
    LinePlotLayout lay;
    const Image img = line_plot(p, &lay);
    expect_opaque_size(img, 900, 600);
    // Same data on both axes: the same range, so y = x is the diagonal.
    EXPECT_DOUBLE_EQ(lay.x_lo, lay.y_lo);
    EXPECT_DOUBLE_EQ(lay.x_hi, lay.y_hi);
    EXPECT_GT(lay.x_lo, 0);
    EXPECT_LT(lay.x_lo, 1);
    EXPECT_GT(lay.x_hi, 1e4);
    const PlotArea& a = lay.area;
    const double span = std::log10(lay.x_hi) - std::log10(lay.x_lo);
    for (size_t i = 0; i + 2 < s.x.size(); ++i) {
        const double t = (std::log10(s.x[i]) - std::log10(lay.x_lo)) / span;  // along the diagonal
        const int x = static_cast<int>(std::lround(a.x0 + t * (a.x1 - 1 - a.x0)));
        const int y = static_cast<int>(std::lround(a.y1 - 1 - t * (a.y1 - 1 - a.y0)));
        EXPECT_TRUE(has_colour_near(img, x, y, s.colour)) << s.x[i];
    }
    // The line between the points too: the mid-point of the diagonal.
    EXPECT_TRUE(has_colour_near(img, (a.x0 + a.x1 - 1) / 2, (a.y0 + a.y1 - 1) / 2, s.colour));
    // The legend is off the diagonal (top left or bottom right) and holds the colour.
    const PlotArea& L = lay.legend;
    const bool top_left = L.x1 < (a.x0 + a.x1) / 2 && L.y1 < (a.y0 + a.y1) / 2;
    const bool bottom_right = L.x0 > (a.x0 + a.x1) / 2 && L.y0 > (a.y0 + a.y1) / 2;
    EXPECT_TRUE(top_left || bottom_right) << L.x0 << "," << L.y0;
    EXPECT_GT(count_colour(img, L, s.colour), 20);
}

TEST(PlotLine, ContactProbabilityWithTwoSeriesAndAFit) {
    // P(s) of two fractal globules (pairs closer than a contact radius), and
    // the s^-1 guide dashed: the kind of plot the analysis commands make.
    auto contact_probability = [](uint64_t n, double radius) {
        std::vector<st::synth::Point3d> p(n);
        st::synth::hilbert_fill(n, p.data());
        Series out;
        for (uint64_t s = 1; s < n / 4; s = std::max(s + 1, s * 5 / 4)) {
            int hit = 0;
            for (uint64_t i = 0; i + s < n; ++i)
                hit += std::hypot(p[i].x - p[i + s].x, p[i].y - p[i + s].y, p[i].z - p[i + s].z) < radius;
            out.x.push_back(static_cast<double>(s) * 1e4);  // 10 kb bins
            out.y.push_back(static_cast<double>(hit) / static_cast<double>(n - s));
        }
        return out;
    };
    Series a = contact_probability(4096, 0.12), b = contact_probability(4096, 0.09);
    a.name = "cell 1", a.colour = category_colour(0);
    b.name = "cell 2", b.colour = category_colour(1);
    Series fit{"fit: s^-1", {1e4, 1e7}, {0.9, 0.9e-3}, {40, 40, 40}, false, true, true};
    LinePlot p{"contact probability P(s)", "genomic distance s (bp)", "P(s)", true, true, {a, b, fit}, 900, 600};
    LinePlotLayout lay;
    const Image img = line_plot(p, &lay);
    expect_opaque_size(img, 900, 600);
    for (const Series* s : {&a, &b, &fit}) {
        EXPECT_GT(count_colour(img, lay.legend, s->colour), 10) << s->name;
        EXPECT_GT(count_colour(img, lay.area, s->colour) - count_colour(img, lay.legend, s->colour), 200) << s->name;
    }
    // The dashed fit has gaps: along its course some pixels are not its colour.
    int on = 0, off = 0;
    for (double t = 0.1; t < 0.9; t += 0.005) {
        const double lx = std::log10(1e4) + t * 3, ly = std::log10(0.9) - t * 3;
        const double fx = (lx - std::log10(lay.x_lo)) / (std::log10(lay.x_hi) - std::log10(lay.x_lo));
        const double fy = (ly - std::log10(lay.y_lo)) / (std::log10(lay.y_hi) - std::log10(lay.y_lo));
        const int x = static_cast<int>(std::lround(lay.area.x0 + fx * (lay.area.x1 - 1 - lay.area.x0)));
        const int y = static_cast<int>(std::lround(lay.area.y1 - 1 - fy * (lay.area.y1 - 1 - lay.area.y0)));
        if (x >= lay.legend.x0 && x < lay.legend.x1 && y >= lay.legend.y0 && y < lay.legend.y1) continue;
        (has_colour_near(img, x, y, fit.colour, 0) ? on : off) += 1;
    }
    EXPECT_GT(on, 20);
    EXPECT_GT(off, 10);
    save(img, "st_plot_ps.png");
}

TEST(PlotLine, LinearAxesAutoRangeAroundTheData) {
    Series s{"", {0, 1, 2, 3}, {10, 30, 20, 40}, {0, 0, 255}, true, false, false};
    LinePlot p{"", "radius (um)", "density", false, false, {s}, 600, 400};
    LinePlotLayout lay;
    const Image img = line_plot(p, &lay);
    expect_opaque_size(img, 600, 400);
    EXPECT_LT(lay.x_lo, 0);
    EXPECT_GT(lay.x_hi, 3);
    EXPECT_LT(lay.y_lo, 10);
    EXPECT_GT(lay.y_hi, 40);
    EXPECT_EQ(lay.legend.x1, 0);  // no named series, no legend
    for (size_t i = 0; i < 4; ++i) {
        const PlotArea& a = lay.area;
        const int x = static_cast<int>(std::lround(a.x0 + (s.x[i] - lay.x_lo) / (lay.x_hi - lay.x_lo) * (a.x1 - 1 - a.x0)));
        const int y = static_cast<int>(std::lround(a.y1 - 1 - (s.y[i] - lay.y_lo) / (lay.y_hi - lay.y_lo) * (a.y1 - 1 - a.y0)));
        EXPECT_EQ(px(img, x, y), s.colour) << i;
    }
    save(img, "st_plot_linear.png");
    // A radial profile: large x, small y, a named series, a fixed y range.
    Series r{"chr1", {}, {}, category_colour(2), false, true, false};
    for (int i = 0; i <= 60; ++i) r.x.push_back(i * 100.0), r.y.push_back(2.5e-4 * std::exp(-i / 20.0) * (1 + 0.2 * std::sin(i)));
    LinePlot q{"radial density", "distance from the centre (nm)", "beads per nm^3", false, false, {r}, 900, 600};
    q.y_min = 0;
    const Image radial = line_plot(q, &lay);
    EXPECT_EQ(lay.y_lo, 0);
    save(radial, "st_plot_radial.png");
}

TEST(PlotBar, BarsRiseToTheirValues) {
    BarPlot p;
    p.title = "genes per chromosome", p.y_label = "genes";
    for (int i = 1; i <= 20; ++i) {
        p.labels.push_back(i <= 18 ? "chr" + std::to_string(i) : i == 19 ? "chrX" : "chrY");
        p.values.push_back(5 * i);  // max 100: the top tick
        p.colours.push_back(category_colour(static_cast<size_t>(i - 1)));
    }
    PlotArea a;
    const Image img = bar_plot(p, &a);
    expect_opaque_size(img, 1000, 500);
    const double slot = (a.x1 - a.x0) / 20.0;
    for (int i = 0; i < 20; ++i) {
        const int x = static_cast<int>(std::lround(a.x0 + slot * (i + 0.5)));
        int run = 0;
        for (int y = a.y1 - 1; y >= a.y0 && px(img, x, y) == p.colours[static_cast<size_t>(i)]; --y) ++run;
        const double want = p.values[static_cast<size_t>(i)] / 100.0 * (a.y1 - 1 - a.y0);
        EXPECT_NEAR(run, want, 1.5) << p.labels[static_cast<size_t>(i)];
    }
    save(img, "st_plot_bars.png");
}

// A legend of named swatches sits in headroom above the tallest bar: every
// bar keeps its full height, and the legend's colours show above the bars.
TEST(PlotBar, LegendInHeadroomCoversNoBar) {
    BarPlot p;
    const Rgb8 a_col = category_colour(0), b_col = category_colour(1);
    for (int i = 0; i < 30; ++i) {
        p.labels.push_back("c" + std::to_string(i));
        p.values.push_back(0.9);
        p.colours.push_back(i % 2 ? b_col : a_col);
    }
    p.legend = {{"first", {}, {}, a_col}, {"second", {}, {}, b_col}};
    PlotArea a;
    const Image img = bar_plot(p, &a);
    const double slot = (a.x1 - a.x0) / 30.0;
    int top_of_bars = a.y1;
    for (int i = 0; i < 30; ++i) {
        const int x = static_cast<int>(std::lround(a.x0 + slot * (i + 0.5)));
        int y = a.y1 - 1;
        while (y >= a.y0 && px(img, x, y) == p.colours[static_cast<size_t>(i)]) --y;
        top_of_bars = std::min(top_of_bars, y + 1);
        EXPECT_GT(a.y1 - 1 - y, (a.y1 - a.y0) * 0.6) << i;  // 0.9 of an axis of at most 1.5
    }
    int swatch_a = 0, swatch_b = 0;
    for (int y = a.y0; y < top_of_bars; ++y)
        for (int x = a.x0; x < a.x1; ++x) {
            swatch_a += px(img, x, y) == a_col;
            swatch_b += px(img, x, y) == b_col;
        }
    EXPECT_GT(swatch_a, 100);
    EXPECT_GT(swatch_b, 100);
    save(img, "st_plot_bar_legend.png");
}

TEST(PlotTicks, NiceStepsAndLabels) {
    EXPECT_EQ(nice_ticks(0, 10), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    const std::vector<double> t = nice_ticks(0.013, 0.087);
    ASSERT_EQ(t.size(), 7u);
    EXPECT_NEAR(t.front(), 0.02, 1e-12);
    EXPECT_NEAR(t.back(), 0.08, 1e-12);
    // Any range: steps of 1, 2 or 5 x 10^k, ticks inside, a handful of them.
    for (double lo : {-3.7, 0.0, 12.5, 1e5})
        for (double span : {0.003, 1.0, 77.0, 4.2e6}) {
            const std::vector<double> v = nice_ticks(lo, lo + span);
            ASSERT_GE(v.size(), 3u) << lo << " " << span;
            EXPECT_LE(v.size(), 12u);
            const double step = v[1] - v[0];
            const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
            EXPECT_TRUE(std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6) << step;
            EXPECT_GE(v.front(), lo - step * 1e-6);
            EXPECT_LE(v.back(), lo + span + step * 1e-6);
        }
    EXPECT_EQ(tick_label(0.2, 0.2), "0.2");
    EXPECT_EQ(tick_label(150, 50), "150");
    EXPECT_EQ(tick_label(0, 0.5), "0");
    EXPECT_EQ(tick_label(1.25, 0.25), "1.25");
    EXPECT_EQ(tick_label(2e6, 1e6), "2e6");
    EXPECT_EQ(tick_label(2.5e6, 5e5), "2.5e6");
    EXPECT_EQ(tick_label(-4e-4, 2e-4), "-4e-4");
}

TEST(PlotColourBar, BurnsOnlyTheBottomRightCorner) {
    const int w = 800, h = 600;
    std::vector<uint8_t> img(static_cast<size_t>(w) * h * 4, 90);
    const std::vector<uint8_t> before = img;
    PlotArea card;
    const ColourMap& map = colour_map("magma");
    burn_colour_bar(img, w, h, map, 0, 1500, "distance (nm)", &card);
    ASSERT_GT(card.x1, card.x0);
    EXPECT_GT(card.x0, w / 2);
    EXPECT_GT(card.y0, h / 2);
    EXPECT_LE(card.x1, w);
    EXPECT_LE(card.y1, h);
    int changed_inside = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = (static_cast<size_t>(y) * w + x) * 4;
            const bool same = std::equal(&img[i], &img[i] + 4, &before[i]);
            const bool in = x >= card.x0 && x < card.x1 && y >= card.y0 && y < card.y1;
            if (!in) {
                ASSERT_TRUE(same) << x << "," << y;
            }
            changed_inside += !same;
        }
    EXPECT_EQ(changed_inside, (card.x1 - card.x0) * (card.y1 - card.y0));  // the card covers its box
    const Image out{w, h, img};
    EXPECT_GT(count_colour(out, card, map.table.front()), 5);  // lo end of the bar
    EXPECT_GT(count_colour(out, card, map.table.back()), 5);   // hi end
    save(out, "st_plot_colour_bar.png");
    // A picture too small for the card is left alone.
    std::vector<uint8_t> tiny(20 * 20 * 4, 7);
    burn_colour_bar(tiny, 20, 20, map, 0, 1, "x", &card);
    EXPECT_TRUE(std::all_of(tiny.begin(), tiny.end(), [](uint8_t v) { return v == 7; }));
    EXPECT_EQ(card.x1, 0);
}

TEST(PlotColours, CategoryColoursAreDistinct) {
    for (size_t i = 0; i < 20; ++i)
        for (size_t j = 0; j < i; ++j) EXPECT_FALSE(category_colour(i) == category_colour(j)) << i << " " << j;
    EXPECT_EQ(category_colour(0), category_colour(20));
    EXPECT_EQ(category_colour(0), (Rgb8{31, 119, 180}));  // tab10's first, #1f77b4
}
