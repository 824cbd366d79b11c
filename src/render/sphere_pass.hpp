// The sphere pass (sphere.vert + sphere.frag): instanced impostors of one
// layer's sphere draws into its G-buffer.
#pragma once

#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_cache.hpp"
#include "render/scene_uniforms.hpp"

namespace st::render {

class SpherePass {
public:
    explicit SpherePass(GlApi api);
    ~SpherePass();
    // Returns the instances submitted.
    uint64_t draw(const frame::View& v, const frame::Layer& l, const frame::Theme& t, GpuCache& gpu, int& draws);

private:
    Program prog_;
    SceneUniforms scene_;
    GLint index_, id_offset_, mask_parent_, highlight_, highlight_amount_, base_colours_, draw_alpha_, by_base_, fade_by_parent_;
    GLuint vao_ = 0;
};

}  // namespace st::render
