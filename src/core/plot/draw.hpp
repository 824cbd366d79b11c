// Raster primitives of the plot module (internal to st_plot): filled and
// outlined rectangles, thick solid or dashed lines clipped to a rectangle,
// round markers, on an Image.
#pragma once

#include "core/plot/plot.hpp"

namespace st::plot::draw {

Image blank(int width, int height, Rgb8 colour);
bool inside(const PlotArea& r, int x, int y);
// Blends colour at alpha (255: opaque) over the pixel, if inside the image and clip.
void put(Image& img, int x, int y, Rgb8 colour, uint8_t alpha = 255, const PlotArea* clip = nullptr);
Rgb8 pixel(const Image& img, int x, int y);
void fill(Image& img, const PlotArea& r, Rgb8 colour, uint8_t alpha = 255);
// A frame `thickness` pixels wide just inside r.
void outline(Image& img, const PlotArea& r, Rgb8 colour, int thickness = 1);

struct Pen {
    Rgb8 colour{};
    int thickness = 2;  // pixels, a square stamped at each step
    bool dashed = false;
};
// Dash pattern along a polyline, carried from segment to segment.
struct DashState {
    double along = 0;  // pixels drawn so far
};
inline constexpr int kDashOnPx = 9, kDashOffPx = 6;

// A line from (x0, y0) to (x1, y1) (pixel centres), continuous (Bresenham),
// clipped to `clip`.
void line(Image& img, double x0, double y0, double x1, double y1, const Pen& pen, const PlotArea& clip,
          DashState* dash = nullptr);
// A filled disc of radius r pixels centred on (x, y), clipped to `clip`.
void disc(Image& img, double x, double y, int r, Rgb8 colour, const PlotArea& clip);

}  // namespace st::plot::draw
