// Text burnt into a picture (GL-free, on the RGBA pixels of a still or a
// tour frame): a line along the bottom edge on a dark band, e.g. that the
// picture shows generated detail. Glyphs from core/plot/text (stb_easy_font),
// each pixel of the font a square of `scale` pixels.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace st::frame {

// Pixel size of one font pixel for a picture of this height (1 up to 540 px).
int caption_scale(int height);
// Width and height in pixels of `text` at `scale`.
int caption_width(std::string_view text, int scale);
int caption_height(int scale);

// Writes `text` into rgba (width x height, 4 bytes a pixel, top row first),
// left-aligned along the bottom edge, white on a band of translucent black.
void burn_caption(std::vector<uint8_t>& rgba, int width, int height, std::string_view text);

}  // namespace st::frame
