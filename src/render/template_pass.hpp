// The template pass (template.vert + sphere.frag): two-level instancing of
// the nucleosome template. One instance per visible nucleosome; per
// instance every nucleotide or atom of the template, fetched from a table
// texture by gl_VertexID.
#pragma once

#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_cache.hpp"
#include "render/scene_uniforms.hpp"

namespace st::render {

class TemplatePass {
public:
    explicit TemplatePass(GlApi api);
    ~TemplatePass();
    uint64_t draw(const frame::View& v, const frame::Layer& l, const frame::Theme& t, GpuCache& gpu, int& draws);

private:
    Program prog_;
    SceneUniforms scene_;
    GLint template_, bases_, items_, parent_items_, mask_mode_, radius_scale_, base_colours_, element_colours_, histone_colours_, histone_alpha_, parent_nucleotides_, points_,
        point_limit_, viewport_;
    GLuint vao_ = 0, instances_ = 0;
    GLint max_texture_ = 0;
    float point_limit_px_ = 0;  // largest point sprite drawn (0: quads only)
    GlApi api_;
};

}  // namespace st::render
