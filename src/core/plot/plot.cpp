// Figures as RGBA images (see plot.hpp): axes and ticks, heat maps, line
// and bar plots, the colour-bar legend of a still.
#include "core/plot/plot.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

#include "core/plot/draw.hpp"
#include "core/plot/text.hpp"

namespace st::plot {
namespace {

constexpr Rgb8 kWhite{255, 255, 255};
constexpr Rgb8 kInk{34, 34, 34};           // axes, ticks, text
constexpr Rgb8 kDefaultBar{31, 119, 180};  // tab10 blue
constexpr int kLabelScale = 2;             // tick and axis labels: 14 px capitals
constexpr int kTitleScale = 3;             // titles: 21 px capitals
constexpr int kMarginPx = 12;              // figure edge to anything
constexpr int kTickPx = 7, kMinorTickPx = 4;
constexpr int kGapPx = 6;                  // tick to its label, label to axis title
constexpr int kAxisPx = 2;                 // axis line width
constexpr int kLinePx = 2;                 // series lines
constexpr int kMarkerRadiusPx = 3;
constexpr double kLinearPad = 0.04;        // of the data's span, each side
constexpr double kLogPadDecades = 0.04;    // of the data's span in decades, each side

int label_h() { return kFontCapHeight * kLabelScale; }
int title_h() { return kFontLineHeight * kTitleScale; }

TextStyle style(int scale, double ax, double ay, TextDir dir = TextDir::right) {
    TextStyle s;
    s.scale = scale, s.colour = kInk, s.anchor_x = ax, s.anchor_y = ay, s.dir = dir;
    return s;
}

void text(Image& img, int x, int y, std::string_view t, const TextStyle& s) {
    draw_text(img.rgba, img.width, img.height, x, y, t, s);
}

// ---- axes ----------------------------------------------------------------

struct Tick {
    double value;
    std::string label;  // empty: a minor tick
};

// A linear or log axis between two pixel positions.
struct Axis {
    double lo = 0, hi = 1;
    bool log = false;
    double p_lo = 0, p_hi = 1;  // pixels of lo and hi
    double f(double v) const { return log ? std::log10(v) : v; }
    double to_px(double v) const { return p_lo + (f(v) - f(lo)) / (f(hi) - f(lo)) * (p_hi - p_lo); }
};

std::string decade_label(int k) {
    if (k >= 0 && k <= 3) return fmt::format("{}", static_cast<int>(std::lround(std::pow(10.0, k))));
    if (k < 0 && k >= -3) return fmt::format("{:.{}f}", std::pow(10.0, k), -k);
    return fmt::format("1e{}", k);
}

std::vector<Tick> linear_ticks(double lo, double hi) {
    const std::vector<double> v = nice_ticks(lo, hi);
    const double step = v.size() > 1 ? v[1] - v[0] : std::max(std::abs(hi - lo), 1e-300);
    std::vector<Tick> out;
    for (double t : v) out.push_back({t, tick_label(t, step)});
    return out;
}

// Decades labelled (every second or more where there are many), 2..9 x 10^k
// as minor ticks; a range inside one decade labels its minor ticks.
std::vector<Tick> log_ticks(double lo, double hi) {
    const int k0 = static_cast<int>(std::floor(std::log10(lo))), k1 = static_cast<int>(std::ceil(std::log10(hi)));
    const int decades = k1 - k0;
    const int every = std::max(1, (decades + 7) / 8);
    std::vector<Tick> out;
    int majors = 0;
    for (int k = k0; k <= k1; ++k) {
        const double d = std::pow(10.0, k);
        if (d >= lo * (1 - 1e-9) && d <= hi * (1 + 1e-9)) ++majors;
    }
    for (int k = k0; k <= k1; ++k)
        for (int m = 1; m <= 9; ++m) {
            const double v = m * std::pow(10.0, k);
            if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
            std::string label;
            if (m == 1 && (k % every) == 0) label = decade_label(k);
            if (majors < 2 && (m == 2 || m == 5 || m == 1)) label = tick_label(v, std::pow(10.0, k));
            if (decades > 6 && m != 1) continue;  // too dense for minor ticks
            out.push_back({v, label});
        }
    return out;
}

std::vector<Tick> ticks(const Axis& a) { return a.log ? log_ticks(a.lo, a.hi) : linear_ticks(a.lo, a.hi); }

int widest_label(const std::vector<Tick>& t) {
    int w = 0;
    for (const Tick& k : t) w = std::max(w, text_width(k.label, kLabelScale));
    return w;
}

// Pixel spans along an axis that labels took, so that a label that would
// run into another is left out (whichever way the values run).
struct Spans {
    std::vector<std::pair<int, int>> taken;
    bool take(int a, int b) {
        for (const auto& [u, v] : taken)
            if (a < v + kGapPx && u < b + kGapPx) return false;
        taken.emplace_back(a, b);
        return true;
    }
};

// Tick marks and labels below a horizontal axis at pixel row y.
void draw_x_ticks(Image& img, const Axis& a, const std::vector<Tick>& ts, int y) {
    Spans spans;
    for (const Tick& t : ts) {
        const int x = static_cast<int>(std::lround(a.to_px(t.value)));
        const int len = t.label.empty() ? kMinorTickPx : kTickPx;
        draw::fill(img, {x - kAxisPx / 2, y, x - kAxisPx / 2 + kAxisPx, y + len}, kInk);
        if (t.label.empty()) continue;
        const int w = text_width(t.label, kLabelScale);
        if (spans.take(x - w / 2, x - w / 2 + w)) text(img, x, y + kTickPx + kGapPx, t.label, style(kLabelScale, 0.5, 0));
    }
}

// Tick marks and labels left of a vertical axis at pixel column x (the axis's left edge).
void draw_y_ticks(Image& img, const Axis& a, const std::vector<Tick>& ts, int x) {
    Spans spans;
    for (const Tick& t : ts) {
        const int y = static_cast<int>(std::lround(a.to_px(t.value)));
        const int len = t.label.empty() ? kMinorTickPx : kTickPx;
        draw::fill(img, {x - len, y - kAxisPx / 2, x, y - kAxisPx / 2 + kAxisPx}, kInk);
        if (t.label.empty()) continue;
        if (spans.take(y - label_h() / 2, y - label_h() / 2 + label_h()))
            text(img, x - kTickPx - kGapPx, y - label_h() / 2, t.label, style(kLabelScale, 1, 0));
    }
}

// ---- ranges --------------------------------------------------------------

struct Range {
    double lo = INFINITY, hi = -INFINITY;
    void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
    bool empty() const { return !(lo <= hi); }
};

// The axis range for data in r: padded, or the caller's ends where given.
std::pair<double, double> axis_range(Range r, bool log, double want_lo, double want_hi) {
    if (r.empty()) r = log ? Range{1, 10} : Range{0, 1};
    double lo = r.lo, hi = r.hi;
    if (log) {
        double a = std::log10(lo), b = std::log10(hi);
        if (b - a < 1e-12) a -= 0.5, b += 0.5;
        const double pad = (b - a) * kLogPadDecades;
        lo = std::pow(10.0, a - pad), hi = std::pow(10.0, b + pad);
    } else {
        if (hi - lo < 1e-300 * std::max(1.0, std::abs(lo))) {
            const double d = lo == 0 ? 1 : std::abs(lo) * 0.1;
            lo -= d, hi += d;
        }
        const double pad = (hi - lo) * kLinearPad;
        lo -= pad, hi += pad;
    }
    if (std::isfinite(want_lo) && (!log || want_lo > 0)) lo = want_lo;
    if (std::isfinite(want_hi) && (!log || want_hi > 0)) hi = want_hi;
    if (!(hi > lo)) hi = log ? lo * 10 : lo + 1;
    return {lo, hi};
}

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// ---- legend --------------------------------------------------------------

constexpr int kLegendPadPx = 8, kSwatchPx = 30, kLegendRowPx = 26;

PlotArea legend_size(const std::vector<const Series*>& entries) {
    int w = 0;
    for (const Series* s : entries) w = std::max(w, text_width(s->name, kLabelScale));
    return {0, 0, 2 * kLegendPadPx + kSwatchPx + kGapPx + w, 2 * kLegendPadPx + kLegendRowPx * static_cast<int>(entries.size())};
}

int ink_in(const Image& img, const PlotArea& r) {
    int n = 0;
    for (int y = std::max(0, r.y0); y < std::min(img.height, r.y1); ++y)
        for (int x = std::max(0, r.x0); x < std::min(img.width, r.x1); ++x)
            if (!(draw::pixel(img, x, y) == kWhite)) ++n;
    return n;
}

// The corner of the plot area where the box covers the least drawn data
// (ties: top right, top left, bottom right, bottom left).
PlotArea place_legend(const Image& img, const PlotArea& area, const PlotArea& size) {
    const int w = size.x1, h = size.y1, in = 10;
    const PlotArea corners[] = {
        {area.x1 - in - w, area.y0 + in, area.x1 - in, area.y0 + in + h},
        {area.x0 + in, area.y0 + in, area.x0 + in + w, area.y0 + in + h},
        {area.x1 - in - w, area.y1 - in - h, area.x1 - in, area.y1 - in},
        {area.x0 + in, area.y1 - in - h, area.x0 + in + w, area.y1 - in},
    };
    PlotArea best = corners[0];
    int best_ink = -1;
    for (const PlotArea& c : corners) {
        const int ink = ink_in(img, c);
        if (best_ink < 0 || ink < best_ink) best = c, best_ink = ink;
    }
    return best;
}

void draw_legend(Image& img, const PlotArea& box, const std::vector<const Series*>& entries) {
    draw::fill(img, box, kWhite, 235);
    draw::outline(img, box, {150, 150, 150}, 1);
    int y = box.y0 + kLegendPadPx + kLegendRowPx / 2;
    for (const Series* s : entries) {
        const int x0 = box.x0 + kLegendPadPx, x1 = x0 + kSwatchPx;
        if (s->line) draw::line(img, x0, y, x1, y, {s->colour, kLinePx, s->dashed}, box);
        if (s->points) draw::disc(img, (x0 + x1) / 2.0, y, kMarkerRadiusPx, s->colour, box);
        if (!s->line && !s->points) draw::fill(img, {x0, y - kLegendRowPx / 3, x1, y + kLegendRowPx / 3}, s->colour);  // a bar's swatch
        text(img, x1 + kGapPx, y - label_h() / 2, s->name, style(kLabelScale, 0, 0));
        y += kLegendRowPx;
    }
}

// ---- colours -------------------------------------------------------------

// The 2nd and 98th percentile of the finite values (linear between ranks).
std::pair<double, double> percentile_range(std::vector<double> v) {
    if (v.empty()) return {0, 1};
    std::sort(v.begin(), v.end());
    auto at = [&](double q) {
        const double r = q * static_cast<double>(v.size() - 1);
        const size_t i = static_cast<size_t>(r);
        const size_t j = std::min(i + 1, v.size() - 1);
        return v[i] + (v[j] - v[i]) * (r - static_cast<double>(i));
    };
    return {at(0.02), at(0.98)};
}

struct ValueColours {
    const ColourMap* map;
    double lo, hi;
    bool reverse;
    Rgb8 of(double v) const {
        if (std::isnan(v)) return kMissing;
        const double t = (v - lo) / (hi - lo);
        return map->at(reverse ? 1 - t : t);
    }
};

std::pair<double, double> widen(double lo, double hi) {
    if (hi > lo) return {lo, hi};
    const double d = lo == 0 ? 1 : std::abs(lo) * 0.01;
    return {lo - d, hi + d};
}

}  // namespace

// ---- public helpers ------------------------------------------------------

std::vector<double> nice_ticks(double lo, double hi, int target) {
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {};
    const double raw = (hi - lo) / std::max(1, target);
    const double e = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / e;
    const double step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
    std::vector<double> out;
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1) {
        double v = k * step;
        if (std::abs(v) < step * 1e-9) v = 0;
        out.push_back(v);
    }
    return out;
}

namespace {

// Decimals that write every multiple of step exactly (0.25 -> 2, 20 -> 0).
int decimals_for(double step) {
    for (int d = 0; d < 9; ++d) {
        const double scaled = step * std::pow(10.0, d);
        if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
    }
    return 9;
}

}  // namespace

std::string tick_label(double value, double step) {
    if (value == 0) return "0";
    const double a = std::abs(value);
    if (a >= 1e6 || a < 1e-3) {
        const int k = static_cast<int>(std::floor(std::log10(a) + 1e-9));
        const double unit = std::pow(10.0, k);
        const int d = std::min(decimals_for(std::abs(step) / unit), decimals_for(a / unit));
        return fmt::format("{:.{}f}e{}", value / unit, d, k);
    }
    return fmt::format("{:.{}f}", value, decimals_for(std::abs(step)));
}

Rgb8 category_colour(size_t i) {
    // matplotlib's tab10 and the lighter half of tab20 (Tableau's palettes).
    static constexpr Rgb8 kPalette[20] = {
        {31, 119, 180},  {255, 127, 14},  {44, 160, 44},   {214, 39, 40},   {148, 103, 189},
        {140, 86, 75},   {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
        {174, 199, 232}, {255, 187, 120}, {152, 223, 138}, {255, 152, 150}, {197, 176, 213},
        {196, 156, 148}, {247, 182, 210}, {199, 199, 199}, {219, 219, 141}, {158, 218, 229},
    };
    return kPalette[i % 20];
}

// ---- heat maps -----------------------------------------------------------

namespace {

constexpr int kBarGapPx = 36;     // last panel to the colour bar
constexpr int kBarWidthPx = 26;
constexpr int kPanelGapPx = 30;   // between a panel and the next one's tick labels

struct PanelAxis {
    Axis axis;  // in Mb (or bins)
    std::vector<Tick> ticks;
    std::string label;
};

PanelAxis panel_axis(const HeatMap& h) {
    PanelAxis a;
    if (h.axis_end_bp > h.axis_begin_bp) {
        a.axis = {h.axis_begin_bp / 1e6, h.axis_end_bp / 1e6, false, 0, 1};
        a.label = "position (Mb)";
    } else {
        a.axis = {0, static_cast<double>(std::max(1, h.n)), false, 0, 1};
        a.label = "bin";
    }
    a.ticks = linear_ticks(a.axis.lo, a.axis.hi);
    return a;
}

}  // namespace

Image heat_maps(const std::vector<HeatMap>& panels, const HeatMapStyle& st, HeatMapLayout* layout) {
    for (const HeatMap& h : panels)
        if (h.n < 0 || h.values.size() != static_cast<size_t>(h.n) * static_cast<size_t>(h.n))
            throw std::invalid_argument(fmt::format("heat map '{}': {} values for {} x {} cells", h.title,
                                                    h.values.size(), h.n, h.n));
    const ColourMap& map = colour_map(st.colour_map);
    std::vector<double> finite;
    for (const HeatMap& h : panels)
        for (float v : h.values)
            if (std::isfinite(v)) finite.push_back(v);
    auto [plo, phi] = percentile_range(finite);
    auto [lo, hi] = widen(std::isfinite(st.lo) ? st.lo : plo, std::isfinite(st.hi) ? st.hi : phi);
    const ValueColours colours{&map, lo, hi, st.reverse};
    const int side = std::max(16, st.panel_px);

    std::vector<PanelAxis> axes;
    int tick_w = 0;
    for (const HeatMap& h : panels) {
        axes.push_back(panel_axis(h));
        tick_w = std::max(tick_w, widest_label(axes.back().ticks));
    }
    const int y_label_w = text_height("M", kLabelScale);
    const int gutter = kTickPx + kGapPx + tick_w;  // left of each panel
    const int top = kMarginPx + (st.title.empty() ? 0 : title_h() + kGapPx) + text_height("M", kLabelScale) + kGapPx;
    const int n = static_cast<int>(panels.size());
    int x = kMarginPx + y_label_w + kGapPx + gutter;
    HeatMapLayout lay;
    for (int i = 0; i < n; ++i) {
        lay.panels.push_back({x, top, x + side, top + side});
        x += side + kPanelGapPx + gutter;
    }
    if (n == 0) x += kPanelGapPx + gutter;
    const int bar_x = x - kPanelGapPx - gutter + kBarGapPx;
    lay.colour_bar = {bar_x, top, bar_x + kBarWidthPx, top + side};
    lay.lo = lo, lay.hi = hi;
    const std::vector<Tick> bar_ticks = linear_ticks(lo, hi);
    const int width = bar_x + kBarWidthPx + kTickPx + kGapPx + widest_label(bar_ticks) + kGapPx +
                      (st.value_label.empty() ? 0 : text_height("M", kLabelScale)) + kMarginPx;
    const int height = top + side + kTickPx + kGapPx + label_h() + 2 * kGapPx + label_h() + kMarginPx;
    Image img = draw::blank(width, height, kWhite);

    if (!st.title.empty()) text(img, width / 2, kMarginPx, st.title, style(kTitleScale, 0.5, 0));
    for (int i = 0; i < n; ++i) {
        const HeatMap& h = panels[static_cast<size_t>(i)];
        const PlotArea& r = lay.panels[static_cast<size_t>(i)];
        for (int py = 0; py < side; ++py) {
            const size_t row = static_cast<size_t>(py) * static_cast<size_t>(h.n) / static_cast<size_t>(side);
            for (int px = 0; px < side; ++px) {
                const size_t col = static_cast<size_t>(px) * static_cast<size_t>(h.n) / static_cast<size_t>(side);
                const double v = h.n > 0 ? h.values[row * static_cast<size_t>(h.n) + col] : NAN;
                draw::put(img, r.x0 + px, r.y0 + py, colours.of(v));
            }
        }
        draw::outline(img, {r.x0 - 1, r.y0 - 1, r.x1 + 1, r.y1 + 1}, kInk, 1);
        text(img, (r.x0 + r.x1) / 2, r.y0 - kGapPx - label_h(), h.title, style(kLabelScale, 0.5, 0));
        PanelAxis a = axes[static_cast<size_t>(i)];
        a.axis.p_lo = r.x0, a.axis.p_hi = r.x1;
        draw_x_ticks(img, a.axis, a.ticks, r.y1 + 1);
        text(img, (r.x0 + r.x1) / 2, r.y1 + kTickPx + 2 * kGapPx + label_h() + kGapPx, a.label, style(kLabelScale, 0.5, 0));
        a.axis.p_lo = r.y0, a.axis.p_hi = r.y1;
        draw_y_ticks(img, a.axis, a.ticks, r.x0 - 1);
        if (i == 0)
            text(img, kMarginPx, (r.y0 + r.y1) / 2, a.label, style(kLabelScale, 0, 0.5, TextDir::up));
    }
    // The colour bar: hi at the top row, lo at the bottom one.
    const PlotArea& b = lay.colour_bar;
    for (int py = b.y0; py < b.y1; ++py) {
        const double v = hi - (hi - lo) * (py - b.y0) / std::max(1, b.y1 - b.y0 - 1);
        draw::fill(img, {b.x0, py, b.x1, py + 1}, colours.of(v));
    }
    draw::outline(img, {b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1}, kInk, 1);
    const Axis bar_axis{lo, hi, false, static_cast<double>(b.y1 - 1), static_cast<double>(b.y0)};
    Spans spans;
    for (const Tick& t : bar_ticks) {
        const int y = static_cast<int>(std::lround(bar_axis.to_px(t.value)));
        draw::fill(img, {b.x1 + 1, y - kAxisPx / 2, b.x1 + 1 + kTickPx, y - kAxisPx / 2 + kAxisPx}, kInk);
        if (spans.take(y - label_h() / 2, y - label_h() / 2 + label_h()))
            text(img, b.x1 + kTickPx + kGapPx, y - label_h() / 2, t.label, style(kLabelScale, 0, 0));
    }
    if (!st.value_label.empty())
        text(img, width - kMarginPx, (b.y0 + b.y1) / 2, st.value_label, style(kLabelScale, 1, 0.5, TextDir::up));
    if (layout) *layout = lay;
    return img;
}

// ---- line plots ----------------------------------------------------------

Image line_plot(const LinePlot& p, LinePlotLayout* layout) {
    Range xr, yr;
    for (const Series& s : p.series)
        for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
            if (usable(s.x[i], p.log_x) && usable(s.y[i], p.log_y)) xr.add(s.x[i]), yr.add(s.y[i]);
    const auto [x_lo, x_hi] = axis_range(xr, p.log_x, p.x_min, p.x_max);
    const auto [y_lo, y_hi] = axis_range(yr, p.log_y, p.y_min, p.y_max);
    Axis xa{x_lo, x_hi, p.log_x, 0, 1}, ya{y_lo, y_hi, p.log_y, 0, 1};
    const std::vector<Tick> xt = ticks(xa), yt = ticks(ya);

    const int top = kMarginPx + (p.title.empty() ? 0 : title_h() + kGapPx) + label_h() / 2;
    const int left = kMarginPx + (p.y_label.empty() ? 0 : text_height("M", kLabelScale) + kGapPx) + widest_label(yt) +
                     kGapPx + kTickPx;
    const int bottom = kMarginPx + (p.x_label.empty() ? 0 : label_h() + 2 * kGapPx) + label_h() + kGapPx + kTickPx;
    const int right = kMarginPx + std::max(kGapPx, text_width(xt.empty() ? "" : xt.back().label, kLabelScale) / 2);
    const int w = std::max(p.width, left + right + 50), h = std::max(p.height, top + bottom + 50);
    const PlotArea area{left, top, w - right, h - bottom};
    xa.p_lo = area.x0, xa.p_hi = area.x1 - 1;
    ya.p_lo = area.y1 - 1, ya.p_hi = area.y0;
    Image img = draw::blank(w, h, kWhite);

    for (const Series& s : p.series) {
        const size_t m = std::min(s.x.size(), s.y.size());
        draw::DashState dash;
        bool have_prev = false;
        double px0 = 0, py0 = 0;
        for (size_t i = 0; i < m; ++i) {
            if (!usable(s.x[i], p.log_x) || !usable(s.y[i], p.log_y)) {
                have_prev = false;
                continue;
            }
            const double px = xa.to_px(s.x[i]), py = ya.to_px(s.y[i]);
            if (s.line && have_prev) draw::line(img, px0, py0, px, py, {s.colour, kLinePx, s.dashed}, area, &dash);
            px0 = px, py0 = py, have_prev = true;
        }
        if (s.points)
            for (size_t i = 0; i < m; ++i)
                if (usable(s.x[i], p.log_x) && usable(s.y[i], p.log_y))
                    draw::disc(img, xa.to_px(s.x[i]), ya.to_px(s.y[i]), kMarkerRadiusPx, s.colour, area);
    }
    // Axes: a frame round the plot area, ticks outside it.
    const PlotArea frame{area.x0 - kAxisPx, area.y0 - kAxisPx, area.x1 + kAxisPx, area.y1 + kAxisPx};
    draw::outline(img, frame, kInk, kAxisPx);
    draw_x_ticks(img, xa, xt, frame.y1);
    draw_y_ticks(img, ya, yt, frame.x0);
    if (!p.title.empty()) text(img, (area.x0 + area.x1) / 2, kMarginPx, p.title, style(kTitleScale, 0.5, 0));
    if (!p.x_label.empty())
        text(img, (area.x0 + area.x1) / 2, h - kMarginPx - label_h(), p.x_label, style(kLabelScale, 0.5, 0));
    if (!p.y_label.empty())
        text(img, kMarginPx, (area.y0 + area.y1) / 2, p.y_label, style(kLabelScale, 0, 0.5, TextDir::up));

    LinePlotLayout lay{area, x_lo, x_hi, y_lo, y_hi, {}};
    std::vector<const Series*> named;
    for (const Series& s : p.series)
        if (!s.name.empty()) named.push_back(&s);
    if (!named.empty()) {
        lay.legend = place_legend(img, area, legend_size(named));
        draw_legend(img, lay.legend, named);
    }
    if (layout) *layout = lay;
    return img;
}

// ---- bar plots -----------------------------------------------------------

Image bar_plot(const BarPlot& p, PlotArea* area_out) {
    const size_t n = p.values.size();
    Range vr;
    vr.add(0);
    for (double v : p.values)
        if (std::isfinite(v)) vr.add(v);
    if (vr.hi <= vr.lo) vr.hi = 1;
    // The axis runs to the ticks round the data, so the top bar ends under a tick.
    std::vector<double> nt = nice_ticks(vr.lo, vr.hi);
    const double step = nt.size() > 1 ? nt[1] - nt[0] : 1;
    const double y_lo = vr.lo < 0 ? std::floor(vr.lo / step - 1e-9) * step : 0;
    double y_hi = std::ceil(vr.hi / step - 1e-9) * step;
    // Headroom over the bars for the legend, in whole steps: 30% of the axis
    // for every two entries (a legend row is about a tenth of a default plot's height).
    if (!p.legend.empty()) {
        const double rows = std::ceil(static_cast<double>(p.legend.size()) / 2.0);
        y_hi += std::ceil(0.3 * rows * (y_hi - y_lo) / step - 1e-9) * step;
    }
    Axis ya{y_lo, y_hi, false, 0, 1};
    const std::vector<Tick> yt = linear_ticks(y_lo, y_hi);

    const int top = kMarginPx + (p.title.empty() ? 0 : title_h() + kGapPx) + label_h() / 2;
    const int left = kMarginPx + (p.y_label.empty() ? 0 : text_height("M", kLabelScale) + kGapPx) + widest_label(yt) +
                     kGapPx + kTickPx;
    const int right = kMarginPx + kGapPx;
    const int w0 = std::max(p.width, left + right + static_cast<int>(n) * 4);
    const double slot = static_cast<double>(w0 - left - right) / static_cast<double>(std::max<size_t>(1, n));
    int label_w = 0;
    for (const std::string& l : p.labels) label_w = std::max(label_w, text_width(l, kLabelScale));
    const bool turned = label_w + kGapPx > slot;
    const int label_space = turned ? label_w : label_h();
    const int bottom = kMarginPx + label_space + kGapPx + kTickPx;
    const int h = std::max(p.height, top + bottom + 50);
    const PlotArea area{left, top, w0 - right, h - bottom};
    ya.p_lo = area.y1 - 1, ya.p_hi = area.y0;
    Image img = draw::blank(w0, h, kWhite);

    const int y0 = static_cast<int>(std::lround(ya.to_px(0)));
    for (size_t i = 0; i < n; ++i) {
        const Rgb8 c = p.colours.size() == n ? p.colours[i] : !p.colours.empty() ? p.colours[0] : kDefaultBar;
        const double cx = area.x0 + slot * (static_cast<double>(i) + 0.5);
        const int bx0 = static_cast<int>(std::lround(cx - slot * 0.35)), bx1 = static_cast<int>(std::lround(cx + slot * 0.35));
        if (std::isfinite(p.values[i])) {
            const int yv = static_cast<int>(std::lround(ya.to_px(p.values[i])));
            draw::fill(img, {bx0, std::min(y0, yv), std::max(bx1, bx0 + 1), std::max(y0, yv) + 1}, c);
        }
        const int xc = static_cast<int>(std::lround(cx));
        draw::fill(img, {xc - kAxisPx / 2, area.y1 + kAxisPx, xc - kAxisPx / 2 + kAxisPx, area.y1 + kAxisPx + kTickPx}, kInk);
        if (i < p.labels.size()) {
            const int ly = area.y1 + kAxisPx + kTickPx + kGapPx;
            if (turned)
                text(img, xc, ly, p.labels[i], style(kLabelScale, 0.5, 0, TextDir::up));
            else
                text(img, xc, ly, p.labels[i], style(kLabelScale, 0.5, 0));
        }
    }
    if (y_lo < 0) draw::fill(img, {area.x0, y0 - 1, area.x1, y0 + 1}, kInk);
    // Axes: left and bottom lines only, ticks outside.
    draw::fill(img, {area.x0 - kAxisPx, area.y0, area.x0, area.y1 + kAxisPx}, kInk);
    draw::fill(img, {area.x0 - kAxisPx, area.y1, area.x1, area.y1 + kAxisPx}, kInk);
    draw_y_ticks(img, ya, yt, area.x0 - kAxisPx);
    if (!p.title.empty()) text(img, (area.x0 + area.x1) / 2, kMarginPx, p.title, style(kTitleScale, 0.5, 0));
    if (!p.y_label.empty())
        text(img, kMarginPx, (area.y0 + area.y1) / 2, p.y_label, style(kLabelScale, 0, 0.5, TextDir::up));
    std::vector<Series> swatches = p.legend;
    std::vector<const Series*> named;
    for (Series& sw : swatches) {
        sw.line = sw.points = false;
        if (!sw.name.empty()) named.push_back(&sw);
    }
    if (!named.empty()) draw_legend(img, place_legend(img, area, legend_size(named)), named);
    if (area_out) *area_out = area;
    return img;
}

// ---- colour bar on a still -----------------------------------------------

void burn_colour_bar(std::vector<uint8_t>& rgba, int width, int height, const ColourMap& map, double lo, double hi,
                     std::string_view label, PlotArea* card_out) {
    if (card_out) *card_out = {};
    if (width <= 0 || height <= 0 || rgba.size() < static_cast<size_t>(width) * static_cast<size_t>(height) * 4) return;
    const int s = text_scale_for_height(height);
    constexpr int kBarFontPx = 100, kBarHeightFontPx = 8, kPadFontPx = 5;
    // The band a one-line caption takes along the bottom (core/frame/caption).
    const int caption_band = (kFontLineHeight + 6) * s;
    auto [a, b] = widen(lo, hi);
    const std::vector<double> tv = nice_ticks(a, b, 4);
    const double step = tv.size() > 1 ? tv[1] - tv[0] : 1;
    int widest = 0;
    for (double v : tv) widest = std::max(widest, text_width(tick_label(v, step), s));
    const int overhang = widest / 2;
    // Long enough that neighbouring tick labels, one step apart, keep a gap
    // of two glyphs between them.
    const int pad = kPadFontPx * s, bar_h = kBarHeightFontPx * s;
    const double steps_on_bar = b > a ? (b - a) / step : 1.0;
    const int bar_w = std::max(kBarFontPx * s, static_cast<int>(std::ceil(steps_on_bar * (widest + 12 * s))));
    const int label_w = text_width(label, s);
    const int inner_w = std::max(bar_w + 2 * overhang, label_w);
    const int card_w = inner_w + 2 * pad;
    const int card_h = pad + (label.empty() ? 0 : kFontLineHeight * s) + bar_h + kTickPx * s / 2 +
                       kFontLineHeight * s + pad;
    const int margin = kPadFontPx * s;
    const PlotArea card{width - margin - card_w, height - caption_band - margin - card_h, width - margin,
                        height - caption_band - margin};
    if (card.x0 < 0 || card.y0 < 0) return;  // too small a picture for it
    Image img{width, height, std::move(rgba)};
    draw::fill(img, card, kWhite, 200);
    int y = card.y0 + pad;
    if (!label.empty()) {
        text(img, card.x0 + pad, y, label, style(s, 0, 0));
        y += kFontLineHeight * s;
    }
    const int bx = card.x0 + pad + (inner_w - bar_w) / 2;
    for (int x = 0; x < bar_w; ++x) draw::fill(img, {bx + x, y, bx + x + 1, y + bar_h}, map.at(x / double(bar_w - 1)));
    draw::outline(img, {bx - 1, y - 1, bx + bar_w + 1, y + bar_h + 1}, kInk, 1);
    y += bar_h;
    const Axis axis{a, b, false, static_cast<double>(bx), static_cast<double>(bx + bar_w - 1)};
    for (double v : tv) {
        const int x = static_cast<int>(std::lround(axis.to_px(v)));
        draw::fill(img, {x, y, x + std::max(1, s / 2), y + kTickPx * s / 2}, kInk);
        text(img, x, y + kTickPx * s / 2 + s, tick_label(v, step), style(s, 0.5, 0));
    }
    rgba = std::move(img.rgba);
    if (card_out) *card_out = card;
}

}  // namespace st::plot
