#include "render/depth_pyramid.hpp"

#include "core/frame/culler.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>

namespace st::render {

DepthPyramid::DepthPyramid(GlApi api)
    : prog_(api, "screen.vert", "depth_pyramid.frag"), depth_(prog_.uniform("u_depth")), below_(prog_.uniform("u_below")),
      first_(prog_.uniform("u_first")), valid_(prog_.uniform("u_valid")), below_size_(prog_.uniform("u_below_size")) {}

DepthPyramid::~DepthPyramid() { release(); }

void DepthPyramid::release() {
    if (!fbos_.empty()) glDeleteFramebuffers(static_cast<GLsizei>(fbos_.size()), fbos_.data());
    if (!level_tex_.empty()) glDeleteTextures(static_cast<GLsizei>(level_tex_.size()), level_tex_.data());
    if (tex_) glDeleteTextures(1, &tex_);
    fbos_.clear();
    level_tex_.clear();
    level_w_.clear();
    level_h_.clear();
    tex_ = 0;
    levels_ = 0;
}

void DepthPyramid::allocate(int w, int h) {
    release();
    w_ = w, h_ = h;
    // Level 0 padded to a whole number of top texels, so that each texel
    // of a level stands for exactly two by two of the one below (the
    // padding counts as far).
    constexpr int top = 1 << (kMaxLevels - 1);
    int lw = ((w + kBlockPx - 1) / kBlockPx + top - 1) / top * top, lh = ((h + kBlockPx - 1) / kBlockPx + top - 1) / top * top;
    // Each level is drawn into a texture of its own (reading the one below:
    // no feedback loop) and copied into the atlas that the vertex stage
    // reads: level 0 at the origin, level k > 0 to its right, from row
    // h0 - (h0 >> (k - 1)). One texture read at level of detail 0:
    // llvmpipe's texelFetch takes one level for all the lanes of a vertex
    // batch, so a level chosen per sphere cannot be a mipmap level.
    atlas_w_ = lw + lw / 2, atlas_h_ = lh;
    tex_ = make_texture(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, atlas_w_, atlas_h_, GL_NEAREST);
    for (int k = 0; k < kMaxLevels; ++k, lw /= 2, lh /= 2) {
        level_w_.push_back(lw);
        level_h_.push_back(lh);
        ++levels_;
    }
    fbos_.resize(static_cast<size_t>(levels_));
    level_tex_.resize(static_cast<size_t>(levels_));
    glGenFramebuffers(levels_, fbos_.data());
    for (size_t k = 0; k < fbos_.size(); ++k) {
        level_tex_[k] = make_texture(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, level_w_[k], level_h_[k], GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, fbos_[k]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, level_tex_[k], 0);
        const GLenum buf = GL_COLOR_ATTACHMENT0;
        glDrawBuffers(1, &buf);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        if (const GLenum st = glCheckFramebufferStatus(GL_FRAMEBUFFER); st != GL_FRAMEBUFFER_COMPLETE)
            throw GlError(fmt::format("depth pyramid framebuffer incomplete (0x{:x}, level {})", st, k));
    }
    check_gl("depth pyramid setup");
}

void DepthPyramid::build(const LayerTarget& g, int w, int h, GlRect valid) {
    if (w != w_ || h != h_ || !tex_) allocate(w, h);
    prog_.use();
    glUniform1i(depth_, 0);
    glUniform1i(below_, 1);
    glUniform4i(valid_, valid.x, valid.y, valid.x + valid.w, valid.y + valid.h);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.depth);
    for (size_t k = 0; k < fbos_.size(); ++k) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, k == 0 ? 0 : level_tex_[k - 1]);
        glBindFramebuffer(GL_FRAMEBUFFER, fbos_[k]);
        glViewport(0, 0, level_w_[k], level_h_[k]);
        glUniform1i(first_, k == 0 ? 1 : 0);
        if (k == 0) glUniform2i(below_size_, w, h);
        else glUniform2i(below_size_, level_w_[k - 1], level_h_[k - 1]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindTexture(GL_TEXTURE_2D, tex_);
        const int x = k == 0 ? 0 : level_w_[0], y = k == 0 ? 0 : level_h_[0] - (level_h_[0] >> (k - 1));
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, x, y, 0, 0, level_w_[k], level_h_[k]);
    }
    for (int k = kFirstReadLevel; k <= kReadLevel; ++k) {
        auto& read = read_[static_cast<size_t>(k - kFirstReadLevel)];
        const auto r = static_cast<size_t>(k);
        read.resize(static_cast<size_t>(level_w_[r]) * level_h_[r] * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbos_[r]);
        glReadPixels(0, 0, level_w_[r], level_h_[r], GL_RGBA_INTEGER, GL_UNSIGNED_INT, read.data());
    }
    check_gl("depth pyramid");
}

bool DepthPyramid::hides(const frame::View& v, const frame::Frustum& fr, const float centre[3], double radius) const {
    if (read_[kReadLevel - kFirstReadLevel].empty()) return false;
    frame::PixelRect box;
    fr.extend(box, {centre[0], centre[1], centre[2]}, radius);
    if (box.empty() || box.area() >= static_cast<long long>(w_) * h_) return false;  // off screen, or around the eye
    // The nearest point's view depth (the view is a rotation: its z row).
    const double d[3] = {centre[0] - v.origin[0], centre[1] - v.origin[1], centre[2] - v.origin[2]};
    const double z = v.view[2] * d[0] + v.view[6] * d[1] + v.view[10] * d[2] + radius;
    if (-z <= v.near_nm) return false;
    const double depth = ((v.proj[10] * z + v.proj[14]) / -z) * 0.5 + 0.5;
    // The finest level read back where the box spans at most kMostTexels a side.
    int level = kFirstReadLevel;
    while (level < kReadLevel && std::max(box.x1 - box.x0, box.y1 - box.y0) > kMostTexels * (kBlockPx << level)) ++level;
    const auto& read = read_[static_cast<size_t>(level - kFirstReadLevel)];
    const int block = kBlockPx << level, lw = level_w_[static_cast<size_t>(level)], lh = level_h_[static_cast<size_t>(level)];
    // The box's rows count from the top, the pyramid's from the bottom.
    const int x0 = box.x0 / block, x1 = std::min(lw - 1, (box.x1 - 1) / block);
    const int y0 = (h_ - box.y1) / block, y1 = std::min(lh - 1, (h_ - box.y0 - 1) / block);
    for (int y = std::max(0, y0); y <= y1; ++y)
        for (int x = std::max(0, x0); x <= x1; ++x) {
            float far_depth;
            const uint32_t bits = read[(static_cast<size_t>(y) * lw + x) * 4];
            std::memcpy(&far_depth, &bits, sizeof far_depth);
            if (depth <= far_depth + 1e-5) return false;
        }
    return true;
}

}  // namespace st::render
