#include "render/screen_passes.hpp"

#include <algorithm>
#include <array>

namespace st::render {
namespace {

void bind(int unit, GLuint texture, GLint location) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, texture);
    glUniform1i(location, unit);
}

}  // namespace

SsaoPass::SsaoPass(GlApi api)
    : prog_(api, "screen.vert", "ssao.frag"), normal_(prog_.uniform("u_normal")), depth_(prog_.uniform("u_depth")),
      near_far_(prog_.uniform("u_near_far")), tan_half_(prog_.uniform("u_tan_half")), radius_(prog_.uniform("u_radius")),
      samples_(prog_.uniform("u_samples")), valid_(prog_.uniform("u_valid")) {}

void SsaoPass::draw(const frame::View& v, const frame::Ao& ao, const LayerTarget& g, Targets& targets, GlRect valid) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.ao_fbo(ao.divisor));
    const int aw = targets.ao_width(ao.divisor), ah = targets.ao_height(ao.divisor);
    glViewport(0, 0, aw, ah);
    // The AO texels the composite's taps can reach from the valid pixels.
    constexpr int kTapReach = 2;  // AO texels
    const int x0 = std::max(0, valid.x / ao.divisor - kTapReach), y0 = std::max(0, valid.y / ao.divisor - kTapReach);
    const int x1 = std::min(aw, (valid.x + valid.w) / ao.divisor + 1 + kTapReach);
    const int y1 = std::min(ah, (valid.y + valid.h) / ao.divisor + 1 + kTapReach);
    glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
    prog_.use();
    const float tw = static_cast<float>(targets.width()), th = static_cast<float>(targets.height());
    glUniform4f(valid_, static_cast<float>(valid.x) / tw, static_cast<float>(valid.y) / th, static_cast<float>(valid.x + valid.w) / tw,
                static_cast<float>(valid.y + valid.h) / th);
    bind(0, g.normal, normal_);
    bind(1, g.depth, depth_);
    glUniform2f(near_far_, static_cast<float>(v.near_nm), static_cast<float>(v.far_nm));
    glUniform2f(tan_half_, static_cast<float>(v.tan_half_x), static_cast<float>(v.tan_half_y));
    glUniform1f(radius_, ao.radius_nm);
    glUniform1i(samples_, ao.samples);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glViewport(0, 0, targets.width(), targets.height());
    glScissor(valid.x, valid.y, valid.w, valid.h);
    check_gl("SSAO pass");
}

CompositePass::CompositePass(GlApi api)
    : prog_(api, "screen.vert", "composite.frag"), albedo_(prog_.uniform("u_albedo")), normal_(prog_.uniform("u_normal")),
      ao_(prog_.uniform("u_ao")), ids_(prog_.uniform("u_ids")), mask_ids_(prog_.uniform("u_mask_ids")), mask_rect_(prog_.uniform("u_mask_rect")),
      use_ao_(prog_.uniform("u_use_ao")), masked_(prog_.uniform("u_masked")), mask_strength_(prog_.uniform("u_mask_strength")), flatten_(prog_.uniform("u_flatten")),
      opacity_(prog_.uniform("u_opacity")), ao_strength_(prog_.uniform("u_ao_strength")), outline_(prog_.uniform("u_outline")),
      outline_colour_(prog_.uniform("u_outline_colour")), highlight_ids_(prog_.uniform("u_highlight_ids")),
      highlight_ranges_(prog_.uniform("u_highlight_ranges")), highlight_amount_(prog_.uniform("u_highlight_amount")) {}

void CompositePass::draw(const frame::Layer& l, const frame::Theme& t, const LayerTarget& g, GLuint ao_texture,
                         const LayerTarget* mask, GlRect mask_valid) {
    prog_.use();
    glUniform4i(mask_rect_, mask_valid.x, mask_valid.y, mask_valid.x + mask_valid.w, mask_valid.y + mask_valid.h);
    bind(0, g.albedo, albedo_);
    bind(1, g.normal, normal_);
    bind(2, ao_texture, ao_);
    bind(3, g.ids, ids_);
    bind(4, mask ? mask->ids : g.ids, mask_ids_);
    glUniform1i(use_ao_, l.ao.enabled ? 1 : 0);
    glUniform1i(masked_, mask ? 1 : 0);
    glUniform1f(mask_strength_, l.mask_strength);
    glUniform1f(flatten_, l.flatten);
    glUniform1f(opacity_, l.opacity);
    glUniform1f(ao_strength_, l.ao.strength);
    glUniform1i(outline_, l.outline ? 1 : 0);
    glUniform3f(outline_colour_, t.outline.r, t.outline.g, t.outline.b);
    const auto ranges = static_cast<GLsizei>(std::min(l.highlight_ids.size(), frame::kMaxHighlightRanges));
    std::array<GLuint, 2 * frame::kMaxHighlightRanges> ids{};
    for (GLsizei i = 0; i < ranges; ++i) ids[2 * static_cast<size_t>(i)] = l.highlight_ids[static_cast<size_t>(i)].begin, ids[2 * static_cast<size_t>(i) + 1] = l.highlight_ids[static_cast<size_t>(i)].end;
    if (ranges > 0) glUniform2uiv(highlight_ids_, ranges, ids.data());
    glUniform1i(highlight_ranges_, ranges);
    glUniform1f(highlight_amount_, l.highlight_amount);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    check_gl("composite pass");
}

}  // namespace st::render
