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

CompositePass::Variant::Variant(GlApi api, const std::string& defines)
    : prog(api, "screen.vert", "composite.frag", defines), albedo(prog.uniform("u_albedo")), normal(prog.uniform("u_normal")),
      ao(prog.uniform("u_ao")), ids(prog.uniform("u_ids")), mask_ids(prog.uniform("u_mask_ids")), mask_rect(prog.uniform("u_mask_rect")),
      mask_strength(prog.uniform("u_mask_strength")), flatten(prog.uniform("u_flatten")), opacity(prog.uniform("u_opacity")),
      ao_strength(prog.uniform("u_ao_strength")), outline_colour(prog.uniform("u_outline_colour")),
      highlight_ids(prog.uniform("u_highlight_ids")), highlight_ranges(prog.uniform("u_highlight_ranges")),
      highlight_amount(prog.uniform("u_highlight_amount")) {}

CompositePass::CompositePass(GlApi api) : api_(api) {
    variant(1u);  // AO alone, the usual one: made with the renderer
}

const CompositePass::Variant& CompositePass::variant(unsigned bits) {
    auto& slot = variants_[bits];
    if (!slot) slot.emplace(api_, variant_defines(bits, {"AO", "MASKED", "OUTLINE", "HIGHLIGHT"}));
    return *slot;
}

void CompositePass::draw(const frame::Layer& l, const frame::Theme& t, const LayerTarget& g, GLuint ao_texture,
                         const LayerTarget* mask, GlRect mask_valid) {
    const auto ranges = static_cast<GLsizei>(std::min(l.highlight_ids.size(), frame::kMaxHighlightRanges));
    const Variant& v = variant((l.ao.enabled ? 1u : 0u) | (mask ? 2u : 0u) | (l.outline ? 4u : 0u) | (ranges > 0 ? 8u : 0u));
    v.prog.use();
    glUniform4i(v.mask_rect, mask_valid.x, mask_valid.y, mask_valid.x + mask_valid.w, mask_valid.y + mask_valid.h);
    bind(0, g.albedo, v.albedo);
    bind(1, g.normal, v.normal);
    bind(2, ao_texture, v.ao);
    bind(3, g.ids, v.ids);
    bind(4, mask ? mask->ids : g.ids, v.mask_ids);
    glUniform1f(v.mask_strength, l.mask_strength);
    glUniform1f(v.flatten, l.flatten);
    glUniform1f(v.opacity, l.opacity);
    glUniform1f(v.ao_strength, l.ao.strength);
    glUniform3f(v.outline_colour, t.outline.r, t.outline.g, t.outline.b);
    std::array<GLuint, 2 * frame::kMaxHighlightRanges> ids{};
    for (GLsizei i = 0; i < ranges; ++i) ids[2 * static_cast<size_t>(i)] = l.highlight_ids[static_cast<size_t>(i)].begin, ids[2 * static_cast<size_t>(i) + 1] = l.highlight_ids[static_cast<size_t>(i)].end;
    if (ranges > 0) glUniform2uiv(v.highlight_ids, ranges, ids.data());
    glUniform1i(v.highlight_ranges, ranges);
    glUniform1f(v.highlight_amount, l.highlight_amount);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    check_gl("composite pass");
}

}  // namespace st::render
