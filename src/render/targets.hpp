// Render targets: a G-buffer per layer (colour, normal, ids, depth), the
// AO targets at 1/2 and 1/4 resolution, and the frame's colour target.
// Made for one viewport size; resize makes them anew.
#pragma once

#include "render/gl.hpp"
#include <vector>

namespace st::render {

GLuint make_texture(GLenum internal, GLenum format, GLenum type, int w, int h, GLint filter);

struct LayerTarget {
    GLuint fbo = 0, albedo = 0, normal = 0, ids = 0, depth = 0;
};

class Targets {
public:
    Targets(int w, int h);
    ~Targets();
    Targets(const Targets&) = delete;
    Targets& operator=(const Targets&) = delete;

    int width() const { return w_; }
    int height() const { return h_; }
    // The G-buffer of layer i (made on first use).
    const LayerTarget& layer(size_t i);
    size_t layer_count() const { return layers_.size(); }
    // AO target of a divisor (2 or 4).
    GLuint ao_fbo(int divisor) const { return ao_fbo_[divisor >= 4 ? 1 : 0]; }
    GLuint ao_texture(int divisor) const { return ao_tex_[divisor >= 4 ? 1 : 0]; }
    int ao_width(int divisor) const;
    int ao_height(int divisor) const;
    GLuint frame_fbo() const { return frame_fbo_; }

private:
    int w_, h_;
    std::vector<LayerTarget> layers_;
    GLuint ao_fbo_[2] = {}, ao_tex_[2] = {};
    GLuint frame_fbo_ = 0, frame_tex_ = 0;
};

}  // namespace st::render
