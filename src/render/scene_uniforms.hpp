// The uniforms that the sphere and template programs share (the view, the
// colouring of the layer, the palette), looked up once per program.
#pragma once

#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"

namespace st::render {

// Palette entries the shaders hold (uniform vec3 u_palette[128]): two per
// chromosome, so 64 chromosome copies have colours of their own; further
// ones wrap. A uniform array, not a texture: llvmpipe pays per draw for a
// texture sampled in the vertex stage (20% at the fibers level).
inline constexpr int kPaletteSize = 128;

// Whether a layer is drawn with the FLAT_DEPTH variants: its depth wholly
// flattened (frame::Layer::depth_flatten), no depth written per fragment.
inline bool flat_depth(const frame::Layer& l) { return l.depth_flatten >= 1.0f; }

class SceneUniforms {
public:
    explicit SceneUniforms(const Program& p);
    // Sets them for one layer; the program must be in use.
    void set(const frame::View& v, const frame::Layer& l, const frame::Theme& t, const frame::Fade& fade) const;

private:
    GLint view_, proj_, origin_, near_, far_, colouring_, colouring_to_, colour_mix_, single_, palette_, scope_, fade_, near_fade_, depth_flatten_;
};

}  // namespace st::render
