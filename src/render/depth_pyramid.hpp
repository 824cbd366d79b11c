// The max-depth pyramid of a layer's depth (the occlusion phases of the
// template pass, frame::TemplateDraw::occlusion_phases): level 0 holds, per block
// of kBlockPx x kBlockPx pixels, the farthest depth in it; each level above
// the farthest of two by two texels of the one below, all in one R32UI
// atlas (the bits of the depth), read with texelFetch by the vertex stage: a sphere whose nearest point lies behind every texel its square
// touches cannot pass the depth test anywhere.
#pragma once

#include <cstdint>
#include <vector>

#include "core/frame/culler.hpp"
#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"
#include "render/screen_passes.hpp"
#include "render/targets.hpp"

namespace st::render {

class DepthPyramid {
public:
    static constexpr int kBlockPx = 4;    // shaders/depth_pyramid.frag's kDepthPyramidBlockPx
    static constexpr int kMaxLevels = 8;  // the top texel stands for 512 pixels a side

    explicit DepthPyramid(GlApi api);
    ~DepthPyramid();
    DepthPyramid(const DepthPyramid&) = delete;
    DepthPyramid& operator=(const DepthPyramid&) = delete;

    // Builds the pyramid of g's depth for a target of w x h pixels, where
    // `valid` is what this frame cleared (outside it counts as far). Leaves
    // the program, framebuffer and viewport changed: the caller restores its
    // own. The screen triangle's vertex array must be bound.
    void build(const LayerTarget& g, int w, int h, GlRect valid);
    // Whether a sphere (world nm) is hidden wherever it could be drawn: its
    // nearest point behind every texel that its silhouette's box touches,
    // at the finest level read back by build (kFirstReadLevel to
    // kReadLevel) where the box spans at most kMostTexels a side.
    // Frustum::extend's box, a margin of 1e-5 in depth: conservative. `fr`
    // is Frustum(v), made once by the caller for all its spheres.
    bool hides(const frame::View& v, const frame::Frustum& fr, const float centre[3], double radius) const;
    static constexpr int kFirstReadLevel = 1;  // 8 pixels a texel: 400 kB to read back at 1280x720
    static constexpr int kReadLevel = 3;       // 32 pixels a texel
    static constexpr int kMostTexels = 8;
    GLuint texture() const { return tex_; }  // the atlas of the levels (see allocate)
    int levels() const { return levels_; }
    int level0_width() const { return level_w_.empty() ? 0 : level_w_[0]; }
    int level0_height() const { return level_h_.empty() ? 0 : level_h_[0]; }

private:
    void allocate(int w, int h);
    void release();
    Program prog_;
    GLint depth_, below_, first_, valid_, below_size_;
    GLuint tex_ = 0;
    std::vector<GLuint> fbos_, level_tex_;
    std::vector<int> level_w_, level_h_;
    std::vector<uint32_t> read_[kReadLevel - kFirstReadLevel + 1];  // levels kFirstReadLevel.., RGBA per texel (GLES 3.0 reads integers so)
    int w_ = 0, h_ = 0, levels_ = 0, atlas_w_ = 0, atlas_h_ = 0;
};

}  // namespace st::render
