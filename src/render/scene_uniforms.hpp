// The uniforms that the sphere and template programs share (the view, the
// colouring of the layer, the palette), looked up once per program.
#pragma once

#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"

namespace st::render {

inline constexpr GLint kPaletteUnit = 7;  // texture unit of the palette (no pass uses 5 or more)

class SceneUniforms {
public:
    explicit SceneUniforms(const Program& p);
    // Sets them for one layer; the program must be in use.
    void set(const frame::View& v, const frame::Layer& l, const frame::Theme& t, const frame::Fade& fade) const;

private:
    GLint view_, proj_, origin_, near_, far_, colouring_, colouring_to_, colour_mix_, single_, palette_, scope_, fade_;
};

}  // namespace st::render
