// The template pass (template.vert + sphere.frag): two-level instancing of
// the nucleosome template. One instance per visible nucleosome; per
// instance every nucleotide or atom of the template, fetched from a table
// texture by gl_VertexID; a large draw in occlusion phases.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/frame/frame.hpp"
#include "render/gl_util.hpp"
#include "render/gpu_cache.hpp"
#include "render/scene_uniforms.hpp"

namespace st::render {

class DepthPyramid;

class TemplatePass {
public:
    explicit TemplatePass(GlApi api);
    ~TemplatePass();
    // The occlusion phases of a draw (frame::TemplateDraw::occlusion_phases):
    // before each phase after the first, `build` makes the depth pyramid of
    // what the layer holds so far (it may change any GL state the pass sets;
    // the framebuffer and viewport it must restore).
    struct Occlusion {
        std::function<void()> build;
        const DepthPyramid* pyramid = nullptr;
    };
    // occlusion: null draws every instance without the test.
    uint64_t draw(const frame::View& v, const frame::Layer& l, const frame::Theme& t, GpuCache& gpu, int& draws,
                  const Occlusion* occlusion = nullptr);

private:
    // template.vert with one of the two fragment shaders: quads (sphere.frag)
    // or point sprites (sprite.frag); separate programs, so that neither
    // fragment shader pays a branch for the other (17% of the fibers-to-
    // nucleosomes frame, where the sphere pass shares sphere.frag).
    struct Shading {
        Shading(GlApi api, const char* fragment, const std::string& defines);
        Program prog;
        SceneUniforms scene;
        GLint table, bases, items, parent_items, mask_mode, radius_scale, base_colours, element_colours, histone_colours,
            histone_alpha, parent_nucleotides, point_limit, viewport, id_base, occlusion, occlusion_levels, occlusion_size;
    };
    // template.vert's variants (points: POINTS with sprite.frag, else
    // sphere.frag; tested: OCCLUSION_TEST; mix: COLOUR_MIX; flat:
    // FLAT_DEPTH), each made on its first draw but the two plain ones, made here.
    std::optional<Shading> variants_[16];
    const Shading& shading(bool points, bool tested, bool mix, bool flat);
    GLuint vao_ = 0, instances_ = 0;
    // Instances drawn from lists of their own (a phase's, streamed): where
    // in own_items_ each list lies.
    struct OwnList {
        uint32_t at, size;
    };
    GLuint own_points_ = 0, own_quads_ = 0;   // element buffers: sprite indices, quad vertex indices
    std::vector<uint16_t> own_items_;         // scratch: a phase's lists
    std::vector<OwnList> own_;
    std::vector<uint32_t> quad_indices_;      // scratch: the big ones' quad vertex indices
    std::vector<std::pair<GLsizei, uint32_t>> big_own_;  // (entry, first quad index)
    std::vector<int32_t> seen_of_;            // scratch: per visible instance, its per-frame list (-1: none)
    std::vector<uint8_t> cluster_seen_;       // scratch: per atom cluster of an instance, not hidden
    std::vector<int32_t> list_own_;           // per instance of one phase, its own list (-1: none)
    std::vector<frame::NucleosomeInstance> list_;  // scratch: the instances of one phase
    std::vector<int32_t> list_sets_;                 // and their view sets
    std::vector<frame::NucleosomeInstance> ordered_;  // a list grouped by view set
    std::vector<std::pair<int32_t, GLsizei>> by_set_;  // (view set, index in the list), grouped
    GLint max_texture_ = 0;
    float point_limit_px_ = 0;  // largest point sprite drawn (0: quads only)
    GlApi api_;
};

}  // namespace st::render
