#include "render/sphere_pass.hpp"

namespace st::render {

SpherePass::SpherePass(GlApi api)
    : prog_(api, "sphere.vert", "sphere.frag"), scene_(prog_), index_(prog_.uniform("u_index")),
      id_offset_(prog_.uniform("u_id_offset")), mask_parent_(prog_.uniform("u_mask_parent")),
      highlight_(prog_.uniform("u_highlight")), highlight_amount_(prog_.uniform("u_highlight_amount")),
      base_colours_(prog_.uniform("u_base_colours")), draw_alpha_(prog_.uniform("u_draw_alpha")),
      by_base_(prog_.uniform("u_by_base")), fade_by_parent_(prog_.uniform("u_fade_by_parent")) {
    glGenVertexArrays(1, &vao_);
}

SpherePass::~SpherePass() { glDeleteVertexArrays(1, &vao_); }

uint64_t SpherePass::draw(const frame::View& v, const frame::Layer& l, const frame::Theme& t, GpuCache& gpu, int& draws) {
    uint64_t n = 0;
    prog_.use();
    glUniform2ui(highlight_, l.highlight.begin, l.highlight.end);
    glUniform1f(highlight_amount_, l.highlight_amount);
    glUniform3fv(base_colours_, 6, &t.bases[0].r);
    glBindVertexArray(vao_);
    constexpr auto stride = static_cast<GLsizei>(sizeof(frame::SphereInstance));
    for (const frame::SphereDraw& d : l.spheres) {
        if (d.runs.empty()) continue;
        const frame::InstanceBlock& b = *d.block;
        scene_.set(v, l, t, d.fade);
        glUniform1i(mask_parent_, d.mask == frame::MaskId::Parent ? 1 : 0);
        glUniform1f(draw_alpha_, d.alpha);
        glUniform1i(by_base_, d.by_base ? 1 : 0);
        glUniform1i(fade_by_parent_, d.fade_by_parent ? 1 : 0);
        glUniform1ui(id_offset_, d.id_base - b.range.begin);
        const GLuint vbo = gpu.buffer(b.key, [&](GLuint) {
            const auto bytes = b.items.size() * sizeof(frame::SphereInstance);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), b.items.data(), GL_STATIC_DRAW);
            check_gl("instance upload");
            return bytes;
        });
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribDivisor(0, 1);
        glEnableVertexAttribArray(1);
        glVertexAttribDivisor(1, 1);
        for (const Range& run : d.runs) {
            const auto offset = static_cast<uintptr_t>(run.begin - b.range.begin) * sizeof(frame::SphereInstance);
            glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
            glVertexAttribIPointer(1, 2, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(offset + 16));
            glUniform1ui(index_, run.begin);
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(run.size()));
            n += run.size();
            ++draws;
        }
    }
    check_gl("sphere pass");
    return n;
}

}  // namespace st::render
