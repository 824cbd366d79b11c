#include "render/targets.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "render/gl_util.hpp"

namespace st::render {
namespace {

void check_fbo(const char* what) {
    const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (s != GL_FRAMEBUFFER_COMPLETE) throw GlError(fmt::format("{}: framebuffer incomplete (0x{:x})", what, s));
}

}  // namespace

GLuint make_texture(GLenum internal, GLenum format, GLenum type, int w, int h, GLint filter) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

Targets::Targets(int w, int h) : w_(w), h_(h) {
    for (int i = 0; i < 2; ++i) {
        const int d = i ? 4 : 2;
        glGenFramebuffers(1, &ao_fbo_[i]);
        glBindFramebuffer(GL_FRAMEBUFFER, ao_fbo_[i]);
        ao_tex_[i] = make_texture(GL_R8, GL_RED, GL_UNSIGNED_BYTE, ao_width(d), ao_height(d), GL_LINEAR);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ao_tex_[i], 0);
        check_fbo("SSAO target");
    }
    glGenFramebuffers(1, &frame_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, frame_fbo_);
    frame_tex_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h, GL_NEAREST);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, frame_tex_, 0);
    check_fbo("frame");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_gl("render targets");
}

Targets::~Targets() {
    for (auto& g : layers_) {
        const GLuint t[4] = {g.albedo, g.normal, g.ids, g.depth};
        glDeleteTextures(4, t);
        glDeleteFramebuffers(1, &g.fbo);
    }
    glDeleteTextures(2, ao_tex_);
    glDeleteTextures(1, &frame_tex_);
    glDeleteFramebuffers(2, ao_fbo_);
    glDeleteFramebuffers(1, &frame_fbo_);
}

int Targets::ao_width(int divisor) const { return std::max(1, w_ / divisor); }
int Targets::ao_height(int divisor) const { return std::max(1, h_ / divisor); }

const LayerTarget& Targets::layer(size_t i) {
    while (layers_.size() <= i) {
        LayerTarget g;
        glGenFramebuffers(1, &g.fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
        g.albedo = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w_, h_, GL_NEAREST);
        g.normal = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w_, h_, GL_NEAREST);
        g.ids = make_texture(GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, w_, h_, GL_NEAREST);
        g.depth = make_texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, w_, h_, GL_NEAREST);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.albedo, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.normal, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, g.ids, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.depth, 0);
        const GLenum bufs[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
        glDrawBuffers(3, bufs);
        check_fbo("layer G-buffer");
        layers_.push_back(g);
    }
    return layers_[i];
}

}  // namespace st::render
