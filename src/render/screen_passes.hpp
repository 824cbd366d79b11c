// The full-screen passes, one class per program: SSAO from a layer's
// normals and depth, and the composite that shades a layer and blends it
// over the frame (flattening, opacity, the mask against an earlier layer's
// ids, the outline around the layer's shape where it has one: in the same
// pass, since a pass of its own cost llvmpipe 7 ms a frame).
#pragma once

#include <optional>
#include <string>

#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"
#include "render/targets.hpp"

namespace st::render {

// A rectangle of a render target in GL's window coordinates (rows from the
// bottom): what a pass clears, shades or reads.
struct GlRect {
    int x = 0, y = 0, w = 0, h = 0;
};

class SsaoPass {
public:
    explicit SsaoPass(GlApi api);
    // valid: the part of the layer's G-buffer that this frame cleared and
    // drew (full resolution); the AO is made only around it, and samples
    // outside it count as empty.
    void draw(const frame::View& v, const frame::Ao& ao, const LayerTarget& g, Targets& targets, GlRect valid);

private:
    Program prog_;
    GLint normal_, depth_, near_far_, tan_half_, radius_, samples_, valid_;
};

class CompositePass {
public:
    explicit CompositePass(GlApi api);
    // mask: the ids of the layer this one is masked by (null: none), valid
    // only inside mask_valid (elsewhere that layer drew nothing this frame).
    void draw(const frame::Layer& l, const frame::Theme& t, const LayerTarget& g, GLuint ao_texture, const LayerTarget* mask,
              GlRect mask_valid);

private:
    // composite.frag with the features a layer uses (AO, MASKED, OUTLINE,
    // HIGHLIGHT: one bit each), made on first use.
    struct Variant {
        Variant(GlApi api, const std::string& defines);
        Program prog;
        GLint albedo, normal, ao, ids, mask_ids, mask_rect, mask_strength, flatten, opacity, ao_strength, outline_colour, highlight_ids,
            highlight_ranges, highlight_amount;
    };
    std::optional<Variant> variants_[16];  // by the features' bits, in that order
    const Variant& variant(unsigned bits);
    GlApi api_;
};

// The vertex array bound while the full-screen passes draw (screen.vert
// makes its triangle from gl_VertexID; core GL needs a vertex array bound).
class ScreenTriangle {
public:
    ScreenTriangle() { glGenVertexArrays(1, &vao_); }
    ~ScreenTriangle() { glDeleteVertexArrays(1, &vao_); }
    ScreenTriangle(const ScreenTriangle&) = delete;
    ScreenTriangle& operator=(const ScreenTriangle&) = delete;
    void bind() const { glBindVertexArray(vao_); }

private:
    GLuint vao_ = 0;
};

}  // namespace st::render
