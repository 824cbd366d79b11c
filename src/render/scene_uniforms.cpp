#include "render/scene_uniforms.hpp"

#include <algorithm>

namespace st::render {

SceneUniforms::SceneUniforms(const Program& p)
    : view_(p.uniform("u_view")), proj_(p.uniform("u_proj")), origin_(p.uniform("u_origin")), near_(p.uniform("u_near")),
      far_(p.uniform("u_far")), colouring_(p.uniform("u_colouring")), colouring_to_(p.uniform("u_colouring_to")),
      colour_mix_(p.uniform("u_colour_mix")), single_(p.uniform("u_single")), palette_(p.uniform("u_palette")),
      scope_(p.uniform("u_scope")), fade_(p.uniform("u_fade")), near_fade_(p.uniform("u_near_fade")),
      depth_flatten_(p.uniform("u_depth_flatten")) {}

void SceneUniforms::set(const frame::View& v, const frame::Layer& l, const frame::Theme& t, const frame::Fade& fade) const {
    glUniformMatrix4fv(view_, 1, GL_FALSE, v.view.data());
    glUniformMatrix4fv(proj_, 1, GL_FALSE, v.proj.data());
    glUniform3f(origin_, static_cast<float>(v.origin[0]), static_cast<float>(v.origin[1]), static_cast<float>(v.origin[2]));
    glUniform1f(near_, static_cast<float>(v.near_nm));
    glUniform1f(far_, static_cast<float>(v.far_nm));
    glUniform1i(colouring_, static_cast<int>(l.colouring));
    glUniform1i(colouring_to_, static_cast<int>(l.colouring_to));
    glUniform1f(colour_mix_, l.colour_mix);
    glUniform3f(single_, t.single.r, t.single.g, t.single.b);
    glUniform3fv(palette_, std::min<GLsizei>(kPaletteSize, static_cast<GLsizei>(t.palette.size())), &t.palette[0].r);
    glUniform2ui(scope_, fade.scope.begin, fade.scope.end);
    glUniform1f(fade_, fade.ends);
    glUniform2f(near_fade_, v.near_fade_nm[0], v.near_fade_nm[1]);
    glUniform1f(depth_flatten_, std::clamp(l.depth_flatten, 0.0f, 1.0f));
}

}  // namespace st::render
