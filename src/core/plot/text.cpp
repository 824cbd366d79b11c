// Text into RGBA pixels with stb_easy_font's glyphs (see text.hpp).
#include "core/plot/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace st::plot {
namespace {

// stb_easy_font writes 4 vertices of 16 bytes a quad; its glyphs take at most
// 11 quads ('@'). (270 bytes a character, its own example's guess, cuts off
// the end of "80": 15 quads.)
constexpr size_t kVertexBytesPerChar = 64 * 12;
constexpr int kScaleStepPx = 540;            // picture height per font-pixel size

struct Quad {
    int u0, v0, u1, v1;  // font pixels, u along the line, v down
};

// Printable ASCII and newlines only: stb_easy_font indexes its tables by
// character - 32 and has glyphs up to '~'.
std::string printable(std::string_view text) {
    std::string s(text);
    for (char& c : s)
        if (c != '\n' && (c < 32 || c > 126)) c = '?';
    return s;
}

std::vector<Quad> glyph_quads(std::string s) {
    std::vector<char> buf((s.size() + 1) * kVertexBytesPerChar);
    const int quads = stb_easy_font_print(0, 0, s.data(), nullptr, buf.data(), static_cast<int>(buf.size()));
    struct Vertex {
        float x, y, z;
        unsigned char c[4];
    };
    static_assert(sizeof(Vertex) == 16);
    std::vector<Quad> out;
    out.reserve(static_cast<size_t>(quads));
    for (int q = 0; q < quads; ++q) {
        Vertex a{}, c{};
        std::memcpy(&a, buf.data() + 64 * q, sizeof a);
        std::memcpy(&c, buf.data() + 64 * q + 32, sizeof c);
        out.push_back({static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(c.x), static_cast<int>(c.y)});
    }
    return out;
}

void blend(uint8_t* p, Rgb8 c, uint8_t alpha) {
    const int a = alpha;
    p[0] = static_cast<uint8_t>((c.r * a + p[0] * (255 - a) + 127) / 255);
    p[1] = static_cast<uint8_t>((c.g * a + p[1] * (255 - a) + 127) / 255);
    p[2] = static_cast<uint8_t>((c.b * a + p[2] * (255 - a) + 127) / 255);
    p[3] = static_cast<uint8_t>(a + (p[3] * (255 - a) + 127) / 255);
}

}  // namespace

int text_scale_for_height(int height) { return std::max(1, (height + kScaleStepPx - 1) / kScaleStepPx); }

int text_width(std::string_view text, int scale) {
    std::string s = printable(text);
    return stb_easy_font_width(s.data()) * scale;
}

int text_height(std::string_view text, int scale) {
    const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
    return static_cast<int>(lines) * kFontLineHeight * scale;
}

TextBox text_box(int x, int y, std::string_view text, const TextStyle& style) {
    int w = text_width(text, style.scale), h = text_height(text, style.scale);
    if (style.dir == TextDir::up) std::swap(w, h);
    return {x - static_cast<int>(std::lround(style.anchor_x * w)), y - static_cast<int>(std::lround(style.anchor_y * h)),
            w, h};
}

TextBox draw_text(std::vector<uint8_t>& rgba, int width, int height, int x, int y, std::string_view text,
                  const TextStyle& style) {
    const TextBox box = text_box(x, y, text, style);
    if (width <= 0 || height <= 0 || rgba.size() < static_cast<size_t>(width) * static_cast<size_t>(height) * 4)
        return box;
    const int s = std::max(1, style.scale);
    const int cx0 = std::max(0, style.clip.x0), cy0 = std::max(0, style.clip.y0);
    const int cx1 = std::min(width, style.clip.x1), cy1 = std::min(height, style.clip.y1);
    // The glyphs as a mask of font pixels first, so that where two strokes
    // overlap a translucent colour is blended once.
    const std::string str = printable(text);
    const int mw = text_width(str, 1), mh = text_height(str, 1);
    std::vector<uint8_t> mask(static_cast<size_t>(mw) * static_cast<size_t>(mh), 0);
    for (const Quad& q : glyph_quads(str))
        for (int v = std::max(0, q.v0); v < std::min(mh, q.v1); ++v)
            for (int u = std::max(0, q.u0); u < std::min(mw, q.u1); ++u) mask[static_cast<size_t>(v * mw + u)] = 1;
    for (int v = 0; v < mh; ++v)
        for (int u = 0; u < mw; ++u) {
            if (!mask[static_cast<size_t>(v * mw + u)]) continue;
            // Turned up: glyph tops face left, the line runs up from the box's bottom.
            const bool up = style.dir == TextDir::up;
            const int x0 = box.x + (up ? v : u) * s, y0 = box.y + (up ? mw - 1 - u : v) * s;
            for (int py = std::max(cy0, y0); py < std::min(cy1, y0 + s); ++py)
                for (int px = std::max(cx0, x0); px < std::min(cx1, x0 + s); ++px)
                    blend(&rgba[(static_cast<size_t>(py) * static_cast<size_t>(width) + static_cast<size_t>(px)) * 4],
                          style.colour, style.alpha);
        }
    return box;
}

}  // namespace st::plot
