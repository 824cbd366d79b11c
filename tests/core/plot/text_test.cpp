// Text into RGBA pixels: sizes scale with the scale factor, turned text is
// the horizontal text rotated a quarter turn (checked pixel by pixel), the
// colour and opacity blend as stated, anchors centre the ink, the clip holds,
// characters outside ASCII draw as '?', and the picture-height scale.
#include <algorithm>
#include <gtest/gtest.h>

#include "core/plot/text.hpp"

using namespace st::plot;

namespace {

struct Canvas {
    int w, h;
    std::vector<uint8_t> rgba;
    Canvas(int w_, int h_, uint8_t v = 255) : w(w_), h(h_), rgba(static_cast<size_t>(w_) * h_ * 4, v) {}
    const uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * w + x) * 4]; }
    bool ink(int x, int y) const { return at(x, y)[0] != 255 || at(x, y)[1] != 255 || at(x, y)[2] != 255; }
    int count() const {
        int n = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) n += ink(x, y);
        return n;
    }
};

}  // namespace

TEST(PlotText, SizesScaleAndLinesStack) {
    const int w1 = text_width("Hello 123", 1);
    EXPECT_GT(w1, 9 * 4);  // at least 4 font pixels a character
    EXPECT_EQ(text_width("Hello 123", 3), 3 * w1);
    EXPECT_EQ(text_height("one line", 2), 2 * kFontLineHeight);
    EXPECT_EQ(text_height("a\nb\nc", 1), 3 * kFontLineHeight);
    EXPECT_EQ(text_width("ab\nlonger line\nc", 2), text_width("longer line", 2));
    EXPECT_EQ(text_width("", 2), 0);
}

TEST(PlotText, InkStaysInItsBoxAndScalesByTheSquare) {
    for (int s : {1, 2, 3}) {
        Canvas c(400, 100);
        TextStyle st;
        st.scale = s;
        const TextBox b = draw_text(c.rgba, c.w, c.h, 5, 7, "Pg 42 (nm)", st);
        EXPECT_EQ(b.x, 5);
        EXPECT_EQ(b.y, 7);
        EXPECT_EQ(b.width, text_width("Pg 42 (nm)", s));
        EXPECT_EQ(b.height, text_height("Pg 42 (nm)", s));
        int top = c.h, bottom = -1;
        for (int y = 0; y < c.h; ++y)
            for (int x = 0; x < c.w; ++x)
                if (c.ink(x, y)) {
                    EXPECT_TRUE(x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height) << x << "," << y;
                    top = std::min(top, y), bottom = std::max(bottom, y);
                }
        EXPECT_EQ(top, 7);  // capitals start at the box's top
        EXPECT_GT(bottom, 7 + kFontCapHeight * s - 1);  // the descender of 'g' goes below the baseline
        Canvas one(400, 100);
        TextStyle st1;
        st1.scale = 1;
        draw_text(one.rgba, one.w, one.h, 5, 7, "Pg 42 (nm)", st1);
        EXPECT_EQ(c.count(), s * s * one.count());
    }
}

TEST(PlotText, EveryGlyphIsWholeInALongString) {
    // The string drawn at once is its characters drawn one by one at their
    // advances ('8', '@' and 'W' take the most strokes of the font).
    const std::string t = "80 3000 @@WW88 kb";
    const int w = text_width(t, 2) + 4, h = text_height(t, 2);
    Canvas whole(w, h), parts(w, h);
    draw_text(whole.rgba, w, h, 0, 0, t, TextStyle{});
    for (size_t i = 0; i < t.size(); ++i)
        draw_text(parts.rgba, w, h, text_width(t.substr(0, i), 2), 0, t.substr(i, 1), TextStyle{});
    EXPECT_EQ(whole.rgba, parts.rgba);
    EXPECT_GT(whole.count(), 300);
}

TEST(PlotText, TurnedTextIsTheHorizontalTextAQuarterTurnAnticlockwise) {
    const std::string t = "Pg 4.5 kb";
    const int w = text_width(t, 2), h = text_height(t, 2);
    Canvas across(w, h), up(h, w);
    TextStyle st;
    draw_text(across.rgba, w, h, 0, 0, t, st);
    st.dir = TextDir::up;
    const TextBox b = draw_text(up.rgba, h, w, 0, 0, t, st);
    EXPECT_EQ(b.width, h);
    EXPECT_EQ(b.height, w);
    // Anticlockwise: (u, v) of the line goes to (v, w - 1 - u); reads bottom to top.
    int inked = 0;
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            ASSERT_EQ(across.ink(u, v), up.ink(v, w - 1 - u)) << u << "," << v;
            inked += across.ink(u, v);
        }
    EXPECT_GT(inked, 100);
}

TEST(PlotText, ColourAndOpacityBlendOverThePicture) {
    Canvas c(100, 40, 255);
    TextStyle st;
    st.colour = {200, 10, 40};
    draw_text(c.rgba, c.w, c.h, 2, 2, "M", st);
    Canvas half(100, 40, 255);
    st.alpha = 128;
    draw_text(half.rgba, half.w, half.h, 2, 2, "M", st);
    int inked = 0;
    for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x) {
            if (!c.ink(x, y)) {
                EXPECT_FALSE(half.ink(x, y));
                continue;
            }
            ++inked;
            EXPECT_EQ(c.at(x, y)[0], 200);
            EXPECT_EQ(c.at(x, y)[1], 10);
            EXPECT_EQ(c.at(x, y)[2], 40);
            // 128/255 of the colour over white, once even where strokes meet.
            EXPECT_NEAR(half.at(x, y)[1], 10 * 128.0 / 255 + 255 * 127.0 / 255, 1.0);
            EXPECT_EQ(half.at(x, y)[3], 255);
        }
    EXPECT_GT(inked, 20);
}

TEST(PlotText, AnchorsCentreTheBoxAndTheClipHolds) {
    Canvas c(300, 100);
    TextStyle st;
    st.anchor_x = 0.5, st.anchor_y = 0.5;
    const TextBox b = draw_text(c.rgba, c.w, c.h, 150, 50, "centred", st);
    EXPECT_NEAR(b.x + b.width / 2.0, 150, 1);
    EXPECT_NEAR(b.y + b.height / 2.0, 50, 1);
    st.anchor_x = 1, st.anchor_y = 1;
    EXPECT_EQ(text_box(150, 50, "x", st).x, 150 - text_width("x", 2));
    Canvas clipped(300, 100);
    st.anchor_x = 0, st.anchor_y = 0;
    st.clip = {0, 0, 20, 100};
    draw_text(clipped.rgba, clipped.w, clipped.h, 5, 5, "a long line of text", st);
    for (int y = 0; y < clipped.h; ++y)
        for (int x = 20; x < clipped.w; ++x) ASSERT_FALSE(clipped.ink(x, y));
    EXPECT_GT(clipped.count(), 0);
    // Off the picture: nothing drawn, nothing broken.
    Canvas off(50, 50);
    draw_text(off.rgba, off.w, off.h, -500, 700, "far away", TextStyle{});
    EXPECT_EQ(off.count(), 0);
}

TEST(PlotText, CharactersOutsideAsciiDrawAsQuestionMarks) {
    Canvas a(200, 40), b(200, 40);
    draw_text(a.rgba, a.w, a.h, 0, 0, "\xc3\xa9\t", TextStyle{});  // UTF-8 e-acute (2 bytes) and a tab
    draw_text(b.rgba, b.w, b.h, 0, 0, "???", TextStyle{});
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_GT(a.count(), 0);
}

TEST(PlotText, ScaleForPictureHeight) {
    EXPECT_EQ(text_scale_for_height(1), 1);
    EXPECT_EQ(text_scale_for_height(540), 1);
    EXPECT_EQ(text_scale_for_height(541), 2);
    EXPECT_EQ(text_scale_for_height(1080), 2);
    EXPECT_EQ(text_scale_for_height(2160), 4);
}
