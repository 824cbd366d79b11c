// Raster primitives of the plot module (see draw.hpp).
#include "core/plot/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace st::plot::draw {
namespace {

size_t offset(const Image& img, int x, int y) {
    return (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4;
}

// Liang-Barsky: cuts the segment to the box [bx0, bx1] x [by0, by1]; false
// where nothing of it is inside.
bool clip_segment(double& x0, double& y0, double& x1, double& y1, double bx0, double by0, double bx1, double by1) {
    double t0 = 0, t1 = 1;
    const double dx = x1 - x0, dy = y1 - y0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {x0 - bx0, bx1 - x0, y0 - by0, by1 - y0};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
    x1 = x0 + t1 * dx, y1 = y0 + t1 * dy;
    x0 = ax, y0 = ay;
    return true;
}

void stamp(Image& img, int x, int y, const Pen& pen, const PlotArea& clip) {
    const int lo = -(pen.thickness - 1) / 2, hi = pen.thickness / 2;
    for (int dy = lo; dy <= hi; ++dy)
        for (int dx = lo; dx <= hi; ++dx) put(img, x + dx, y + dy, pen.colour, 255, &clip);
}

}  // namespace

Image blank(int width, int height, Rgb8 colour) {
    Image img{width, height, std::vector<uint8_t>(static_cast<size_t>(width) * static_cast<size_t>(height) * 4)};
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        img.rgba[i] = colour.r, img.rgba[i + 1] = colour.g, img.rgba[i + 2] = colour.b, img.rgba[i + 3] = 255;
    }
    return img;
}

bool inside(const PlotArea& r, int x, int y) { return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1; }

void put(Image& img, int x, int y, Rgb8 colour, uint8_t alpha, const PlotArea* clip) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    if (clip && !inside(*clip, x, y)) return;
    uint8_t* p = &img.rgba[offset(img, x, y)];
    const int a = alpha;
    p[0] = static_cast<uint8_t>((colour.r * a + p[0] * (255 - a) + 127) / 255);
    p[1] = static_cast<uint8_t>((colour.g * a + p[1] * (255 - a) + 127) / 255);
    p[2] = static_cast<uint8_t>((colour.b * a + p[2] * (255 - a) + 127) / 255);
    p[3] = static_cast<uint8_t>(a + (p[3] * (255 - a) + 127) / 255);
}

Rgb8 pixel(const Image& img, int x, int y) {
    const uint8_t* p = &img.rgba[offset(img, x, y)];
    return {p[0], p[1], p[2]};
}

void fill(Image& img, const PlotArea& r, Rgb8 colour, uint8_t alpha) {
    for (int y = std::max(0, r.y0); y < std::min(img.height, r.y1); ++y)
        for (int x = std::max(0, r.x0); x < std::min(img.width, r.x1); ++x) put(img, x, y, colour, alpha);
}

void outline(Image& img, const PlotArea& r, Rgb8 colour, int thickness) {
    fill(img, {r.x0, r.y0, r.x1, r.y0 + thickness}, colour);
    fill(img, {r.x0, r.y1 - thickness, r.x1, r.y1}, colour);
    fill(img, {r.x0, r.y0, r.x0 + thickness, r.y1}, colour);
    fill(img, {r.x1 - thickness, r.y0, r.x1, r.y1}, colour);
}

void line(Image& img, double x0, double y0, double x1, double y1, const Pen& pen, const PlotArea& clip,
          DashState* dash) {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
    const double seg_len = std::hypot(x1 - x0, y1 - y0);
    // Cut to the clip box (a margin of the pen's width) so that far-off
    // points cost nothing; the dash phase skips what was cut before.
    const double sx = x0, sy = y0;
    const double m = pen.thickness;
    if (!clip_segment(x0, y0, x1, y1, clip.x0 - m, clip.y0 - m, clip.x1 + m, clip.y1 + m)) {
        if (dash) dash->along += seg_len;
        return;
    }
    double along = dash ? dash->along + std::hypot(x0 - sx, y0 - sy) : 0;
    int ax = static_cast<int>(std::lround(x0)), ay = static_cast<int>(std::lround(y0));
    const int bx = static_cast<int>(std::lround(x1)), by = static_cast<int>(std::lround(y1));
    const int dx = std::abs(bx - ax), dy = -std::abs(by - ay);
    const int stx = ax < bx ? 1 : -1, sty = ay < by ? 1 : -1;
    const int steps = std::max(dx, -dy);
    const double step_len = steps > 0 ? std::hypot(x1 - x0, y1 - y0) / steps : 0;
    int err = dx + dy;
    for (;;) {
        const bool on = !pen.dashed || std::fmod(along, kDashOnPx + kDashOffPx) < kDashOnPx;
        if (on) stamp(img, ax, ay, pen, clip);
        if (ax == bx && ay == by) break;
        const int e2 = 2 * err;
        if (e2 >= dy) err += dy, ax += stx;
        if (e2 <= dx) err += dx, ay += sty;
        along += step_len;
    }
    if (dash) dash->along += seg_len;
}

void disc(Image& img, double x, double y, int r, Rgb8 colour, const PlotArea& clip) {
    const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (dx * dx + dy * dy <= r * r + r) put(img, cx + dx, cy + dy, colour, 255, &clip);
}

}  // namespace st::plot::draw
