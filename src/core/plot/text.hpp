// Text drawn into RGBA pixels (GL-free): the glyphs of stb_easy_font (Debian
// libstb-dev), each font pixel a square of `scale` pixels, in any colour,
// horizontal or turned 90 degrees to read upwards (y-axis labels). The one
// glyph rasteriser of the project: captions (core/frame/caption) use it too.
#pragma once

#include <climits>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/plot/colour_map.hpp"

namespace st::plot {

// stb_easy_font's metrics, in font pixels.
inline constexpr int kFontLineHeight = 12;  // one line to the next
inline constexpr int kFontCapHeight = 7;    // top of a line to the baseline (capitals, digits)

enum class TextDir {
    right,  // horizontal, left to right
    up,     // turned 90 degrees anticlockwise: reads bottom to top
};

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = INT_MAX, y1 = INT_MAX;  // [x0, x1) x [y0, y1)
};

struct TextStyle {
    int scale = 2;              // pixels per font pixel
    Rgb8 colour{0, 0, 0};
    uint8_t alpha = 255;        // opacity of the glyphs over the picture
    TextDir dir = TextDir::right;
    // Which point of the text's box (as drawn, after any turn) lands on the
    // given (x, y): 0 = left/top, 0.5 = centre, 1 = right/bottom.
    double anchor_x = 0, anchor_y = 0;
    PixelRect clip{};           // glyph pixels outside are not drawn
};

// Pixel size of one font pixel for text on a picture of this height: 1 up
// to 540 px, 2 up to 1080 px, ... (captions and colour bars on stills).
int text_scale_for_height(int height);

// Width of the widest line and height of all lines of `text` (lines split
// at '\n'), in pixels at `scale`, unturned. The height of one line is
// kFontLineHeight * scale (room below for descenders and spacing).
int text_width(std::string_view text, int scale);
int text_height(std::string_view text, int scale);

struct TextBox {
    int x = 0, y = 0, width = 0, height = 0;  // as drawn, in the picture
};
// Where draw_text puts the text's box for these arguments.
TextBox text_box(int x, int y, std::string_view text, const TextStyle& style);

// Draws `text` into rgba (width x height, 4 bytes a pixel, top row first),
// blending style.colour at style.alpha over what is there (the pixel's own
// alpha becomes opaque where the glyph is). Characters outside printable
// ASCII are drawn as '?'. Returns the box it drew in.
TextBox draw_text(std::vector<uint8_t>& rgba, int width, int height, int x, int y, std::string_view text,
                  const TextStyle& style);

}  // namespace st::plot
