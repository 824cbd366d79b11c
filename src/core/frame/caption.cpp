// Captions burnt into pictures (see caption.hpp); the glyphs are drawn by
// core/plot/text.
#include "core/frame/caption.hpp"

#include <algorithm>
#include <string>

#include "core/plot/text.hpp"

namespace st::frame {
namespace {

constexpr int kMarginFontPixels = 3;   // around the text, font pixels
constexpr int kBandAlpha = 150;        // of 255: the band's black over the picture

}  // namespace

int caption_scale(int height) { return plot::text_scale_for_height(height); }

int caption_width(std::string_view text, int scale) {
    return plot::text_width(text, scale) + 2 * kMarginFontPixels * scale;
}

int caption_height(int scale) { return (plot::kFontLineHeight + 2 * kMarginFontPixels) * scale; }

// Words of text on lines no wider than max_px at scale s.
static std::string wrap(std::string_view text, int max_px, int s) {
    std::string out, line;
    size_t i = 0;
    while (i < text.size()) {
        size_t j = text.find(' ', i);
        if (j == std::string_view::npos) j = text.size();
        const std::string word(text.substr(i, j - i));
        const std::string longer = line.empty() ? word : line + " " + word;
        if (!line.empty() && caption_width(longer, s) > max_px) {
            out += line + "\n";
            line = word;
        } else {
            line = longer;
        }
        i = j + 1;
    }
    return out + line;
}

void burn_caption(std::vector<uint8_t>& rgba, int width, int height, std::string_view text) {
    if (text.empty() || width <= 0 || height <= 0 || rgba.size() < static_cast<size_t>(width) * height * 4) return;
    const int s = caption_scale(height);
    // A line too long for the picture goes on as many lines as it needs.
    const std::string lines = wrap(text, width, s);
    const int count = 1 + static_cast<int>(std::count(lines.begin(), lines.end(), '\n'));
    const int band_h = std::min(height, caption_height(s) + (count - 1) * plot::kFontLineHeight * s);
    int band_w = 0;
    for (size_t a = 0; a <= lines.size();) {
        const size_t b = std::min(lines.find('\n', a), lines.size());
        band_w = std::max(band_w, std::min(width, caption_width(std::string_view(lines).substr(a, b - a), s)));
        a = b + 1;
    }
    const int top = height - band_h;
    for (int y = top; y < height; ++y)
        for (int x = 0; x < band_w; ++x) {
            uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
            for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(p[c] * (255 - kBandAlpha) / 255);
            p[3] = 255;
        }
    plot::TextStyle style;
    style.scale = s;
    style.colour = {255, 255, 255};
    style.clip = {0, top, band_w, height};
    plot::draw_text(rgba, width, height, kMarginFontPixels * s, top + kMarginFontPixels * s, lines, style);
}

}  // namespace st::frame
