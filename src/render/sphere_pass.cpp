#include "render/sphere_pass.hpp"

#include <algorithm>

namespace st::render {
namespace {

// As in the template pass: sprites up to this side (pixels), quads above;
// no sprites where the GL's point size limit is under kMinSpritePx.
constexpr float kMaxSpritePx = 128;
constexpr float kMinSpritePx = 8;

}  // namespace

SpherePass::Shading::Shading(GlApi api, const char* fragment, const std::string& defines)
    : prog(api, "sphere.vert", fragment, defines), scene(prog), index(prog.uniform("u_index")), id_offset(prog.uniform("u_id_offset")),
      mask_parent(prog.uniform("u_mask_parent")), base_colours(prog.uniform("u_base_colours")),
      draw_alpha(prog.uniform("u_draw_alpha")), by_base(prog.uniform("u_by_base")), fade_by_parent(prog.uniform("u_fade_by_parent")),
      point_limit(prog.uniform("u_point_limit")), viewport(prog.uniform("u_viewport")) {}

SpherePass::SpherePass(GlApi api) : api_(api) {
    shading(false, false, false);
    shading(true, false, false);
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &indices_);
    point_limit_px_ = point_sprite_limit(kMaxSpritePx, kMinSpritePx);
}

const SpherePass::Shading& SpherePass::shading(bool points, bool mix, bool flat) {
    const unsigned bits = (points ? 1u : 0u) | (mix ? 2u : 0u) | (flat ? 4u : 0u);
    auto& s = variants_[bits];
    if (!s) s.emplace(api_, points ? "sprite.frag" : "sphere.frag", variant_defines(bits, {"POINTS", "COLOUR_MIX", "FLAT_DEPTH"}));
    return *s;
}

SpherePass::~SpherePass() {
    glDeleteBuffers(1, &indices_);
    glDeleteVertexArrays(1, &vao_);
}

uint64_t SpherePass::draw(const frame::View& v, const frame::Layer& l, const frame::Theme& t, GpuCache& gpu, int& draws) {
    uint64_t n = 0;
    glBindVertexArray(vao_);
    constexpr auto stride = static_cast<GLsizei>(sizeof(frame::SphereInstance));
    const Shading* bound = nullptr;
    for (const frame::SphereDraw& d : l.spheres) {
        if (d.runs.empty()) continue;
        const frame::InstanceBlock& b = *d.block;
        // Both programs get the same uniforms, each when it is first used for this draw.
        const Shading* set_for = nullptr;
        auto use = [&](const Shading& sh) {
            if (bound != &sh) sh.prog.use(), bound = &sh;
            if (set_for == &sh) return;
            set_for = &sh;
            sh.scene.set(v, l, t, d.fade);
            glUniform3fv(sh.base_colours, 6, &t.bases[0].r);
            glUniform1i(sh.mask_parent, d.mask == frame::MaskId::Parent ? 1 : 0);
            glUniform1f(sh.draw_alpha, d.alpha);
            glUniform1i(sh.by_base, d.by_base ? 1 : 0);
            glUniform1i(sh.fade_by_parent, d.fade_by_parent ? 1 : 0);
            glUniform1ui(sh.id_offset, d.id_base - b.range.begin);
            glUniform1f(sh.point_limit, point_limit_px_);
            glUniform2f(sh.viewport, static_cast<float>(v.width), static_cast<float>(v.height));
        };
        const GLuint vbo = gpu.buffer(b.key, [&](GLuint) {
            const auto bytes = b.items.size() * sizeof(frame::SphereInstance);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), b.items.data(), GL_STATIC_DRAW);
            check_gl("instance upload");
            return bytes;
        });
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glEnableVertexAttribArray(1);
        // Occlusion-culled: the sprite-sized spheres not hidden, as one draw
        // of indexed points (gl_VertexID is the index, so ids and colours are
        // the block's); the larger ones not hidden as quads, below.
        const bool culled = d.occlusion_culled && point_limit_px_ > 0 && d.occlusion_max_px <= point_limit_px_;
        const bool mix = l.colour_mix > 0;
        const bool flat = flat_depth(l);
        if (culled && !d.visible.empty()) {
            const Shading& sprites = shading(true, mix, flat);
            use(sprites);
            glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, nullptr);
            glVertexAttribIPointer(1, 2, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(uintptr_t{16}));
            glVertexAttribDivisor(0, 0);
            glVertexAttribDivisor(1, 0);
            glUniform1ui(sprites.index, b.range.begin);
            if (api_ == GlApi::Desktop33) glEnable(GL_PROGRAM_POINT_SIZE);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.visible.size() * sizeof(uint32_t)), d.visible.data(),
                         GL_STREAM_DRAW);
            glDrawElements(GL_POINTS, static_cast<GLsizei>(d.visible.size()), GL_UNSIGNED_INT, nullptr);
            n += d.visible.size();
            ++draws;
        }
        // The spheres too large for a sprite, as runs of consecutive indices.
        std::vector<Range>& large = large_runs_;
        large.clear();
        if (culled)
            for (uint32_t i : d.visible_large) {
                const uint32_t id = b.range.begin + i;
                if (!large.empty() && large.back().end == id) ++large.back().end;
                else large.push_back({id, id + 1});
            }
        const std::vector<Range>& runs = culled ? large : d.runs;
        for (size_t k = 0; k < runs.size(); ++k) {
            const Range& run = runs[k];
            // Sprites where every sphere of the run fits one, quads elsewhere.
            const bool sprites = !culled && point_limit_px_ > 0 && k < d.run_largest_px.size() && d.run_largest_px[k] <= point_limit_px_;
            const Shading& sh = shading(sprites, mix, flat);
            use(sh);
            const auto offset = static_cast<uintptr_t>(run.begin - b.range.begin) * sizeof(frame::SphereInstance);
            glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
            glVertexAttribIPointer(1, 2, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(offset + 16));
            glUniform1ui(sh.index, run.begin);
            if (sprites) {
                if (api_ == GlApi::Desktop33) glEnable(GL_PROGRAM_POINT_SIZE);  // always on in ES
                glVertexAttribDivisor(0, 0);
                glVertexAttribDivisor(1, 0);
                glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(run.size()));
            } else {
                glVertexAttribDivisor(0, 1);
                glVertexAttribDivisor(1, 1);
                glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(run.size()));
            }
            n += run.size();
            ++draws;
        }
    }
    check_gl("sphere pass");
    return n;
}

}  // namespace st::render
