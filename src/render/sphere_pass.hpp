// The sphere pass (sphere.vert + sphere.frag or sprite.frag): impostors of
// one layer's sphere draws into its G-buffer: a point sprite per sphere for
// the runs whose spheres all fit one (the frame's run_largest_px), an
// instanced quad per sphere for the rest.
#pragma once

#include <optional>
#include <string>
#include <vector>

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
    // sphere.vert with quads (sphere.frag) or point sprites (POINTS,
    // sprite.frag): separate programs, as in the template pass; and each
    // with COLOUR_MIX (made on first use) while the colouring changes, and
    // FLAT_DEPTH for a layer whose depth is wholly flattened.
    struct Shading {
        Shading(GlApi api, const char* fragment, const std::string& defines);
        Program prog;
        SceneUniforms scene;
        GLint index, id_offset, mask_parent, base_colours, draw_alpha, by_base, fade_by_parent, point_limit, viewport;
    };
    std::optional<Shading> variants_[8];  // points + 2 * mix + 4 * flat
    const Shading& shading(bool points, bool mix, bool flat);
    GLuint vao_ = 0;
    GLuint indices_ = 0;
    std::vector<Range> large_runs_;  // scratch  // element buffer of the occlusion-culled draws, refilled per draw
    float point_limit_px_ = 0;  // largest point sprite drawn (0: quads only)
    GlApi api_;
};

}  // namespace st::render
