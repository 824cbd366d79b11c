#include "render/template_pass.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <functional>
#include <vector>

#include "core/frame/cache.hpp"
#include "core/frame/view_sets.hpp"
#include "render/depth_pyramid.hpp"
#include "render/targets.hpp"

namespace st::render {
namespace {

// Point sprites up to this side (pixels; llvmpipe allows 255), quads above,
// where six vertices are a small part of a sphere's cost (chosen, not tuned).
constexpr float kMaxSpritePx = 128;
constexpr float kMinSpritePx = 8;  // a smaller GL limit: quads only

// Tags that make the two tables' GPU cache keys from the template's key.
constexpr uint64_t kNucleotideTableTag = 0x4e55434cull;  // "NUCL"
constexpr uint64_t kAtomTableTag = 0x41544f4dull;        // "ATOM"
constexpr uint64_t kCoarseTableTag = 0x434f5253ull;      // "CORS"

// Items in blocks of kTableColumns (template.vert's kTableColumns): item i
// is column i % kTableColumns of rows 2 * (i / kTableColumns) (xyz, radius)
// and the row after it (colour index, nucleotide (-1: none), base code,
// atomic number). GLES 3.0 and WebGL 2 promise textures 2048 wide, no more:
// the 1AOI atoms (12,366) are seven blocks.
constexpr int kTableColumns = 2048;

GLuint table_texture(const std::vector<frame::TemplateItem>& items, size_t& bytes) {
    static_assert(sizeof(frame::TemplateItem) == 32);
    const int n = static_cast<int>(items.size());
    const int w = std::min(n, kTableColumns), blocks = (n + kTableColumns - 1) / kTableColumns, h = 2 * blocks;
    std::vector<float> data(static_cast<size_t>(w) * h * 4, 0.0f);
    for (int i = 0; i < n; ++i) {
        const auto& it = items[static_cast<size_t>(i)];
        const float row0[4] = {it.x, it.y, it.z, it.r}, row1[4] = {it.colour, it.nucleotide, it.base, it.atomic_number};
        const size_t at0 = (static_cast<size_t>(2 * (i / kTableColumns)) * w + i % kTableColumns) * 4, at1 = at0 + static_cast<size_t>(w) * 4;
        for (int k = 0; k < 4; ++k) {
            data[at0 + k] = row0[k];
            data[at1 + k] = row1[k];
        }
    }
    const GLuint t = make_texture(GL_RGBA32F, GL_RGBA, GL_FLOAT, w, h, GL_NEAREST);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, data.data());
    bytes = data.size() * sizeof(float);
    check_gl("template upload");
    return t;
}

}  // namespace

TemplatePass::Shading::Shading(GlApi api, const char* fragment, const char* defines)
    : prog(api, "template.vert", fragment, defines), scene(prog), table(prog.uniform("u_template")), bases(prog.uniform("u_bases")),
      items(prog.uniform("u_items")), parent_items(prog.uniform("u_parent_items")), mask_mode(prog.uniform("u_mask_mode")),
      radius_scale(prog.uniform("u_radius_scale")), base_colours(prog.uniform("u_base_colours")),
      element_colours(prog.uniform("u_element_colours")), histone_colours(prog.uniform("u_histone_colours")),
      histone_alpha(prog.uniform("u_histone_alpha")), parent_nucleotides(prog.uniform("u_parent_nucleotides")),
      points(prog.uniform("u_points")), point_limit(prog.uniform("u_point_limit")), viewport(prog.uniform("u_viewport")),
      id_base(prog.uniform("u_id_base")), occlusion(prog.uniform("u_occlusion")), occlusion_levels(prog.uniform("u_occlusion_levels")),
      occlusion_size(prog.uniform("u_occlusion_size")) {}

TemplatePass::TemplatePass(GlApi api) : quads_(api, "sphere.frag"), sprites_(api, "sprite.frag"), api_(api) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &instances_);
    glGenBuffers(1, &seen_points_);
    glGenBuffers(1, &seen_quads_);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_);
    point_limit_px_ = point_sprite_limit(kMaxSpritePx, kMinSpritePx);
}

const TemplatePass::Shading& TemplatePass::shading(bool points, bool tested) {
    if (!tested) return points ? sprites_ : quads_;
    constexpr const char* kTest = "#define OCCLUSION_TEST\n";
    auto& s = points ? sprites_tested_ : quads_tested_;
    if (!s) s.emplace(api_, points ? "sprite.frag" : "sphere.frag", kTest);
    return *s;
}

TemplatePass::~TemplatePass() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &instances_);
    glDeleteBuffers(1, &seen_points_);
    glDeleteBuffers(1, &seen_quads_);
}

uint64_t TemplatePass::draw(const frame::View& v, const frame::Layer& l, const frame::Theme& t, GpuCache& gpu, int& draws,
                            const Occlusion* occlusion) {
    uint64_t n = 0;
    for (const frame::TemplateDraw& d : l.templates) {
        if (d.visible.empty()) continue;
        const frame::TemplateTables& tt = *d.tables;
        const auto& items = tt.table(d.atoms, d.coarse);
        if (static_cast<GLint>((items.size() + kTableColumns - 1) / kTableColumns * 2) > max_texture_)
            throw GlError(fmt::format("template of {} spheres exceeds the texture size {}", items.size(), max_texture_));
        const GLuint table = gpu.texture(frame::cache_key({tt.key, d.atoms ? kAtomTableTag : d.coarse ? kCoarseTableTag : kNucleotideTableTag}), [&](size_t& bytes) { return table_texture(items, bytes); });
        const frame::StrandData& s = *d.strand;
        const auto nn = static_cast<int>(tt.nucleotide_count), ns = static_cast<int>(s.nucleosomes.size());
        const GLuint bases = gpu.texture(s.key, [&](size_t& bytes) {
            const GLuint tex = make_texture(GL_R8, GL_RED, GL_UNSIGNED_BYTE, nn, ns, GL_NEAREST);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, nn, ns, GL_RED, GL_UNSIGNED_BYTE, s.bases.data());
            bytes = s.bases.size();
            check_gl("strand bases");
            return tex;
        });
        // Both programs get the same uniforms; `points` and `limit` say
        // which spheres a draw takes (see template.vert).
        auto use = [&](bool points, float limit, bool tested) {
            const Shading& sh = shading(points, tested);
            sh.prog.use();
            sh.scene.set(v, l, t, d.fade);
            glUniform3fv(sh.base_colours, 6, &t.bases[0].r);
            glUniform3fv(sh.element_colours, static_cast<GLsizei>(t.elements.size()), &t.elements[0].r);
            glUniform1ui(sh.id_base, d.id_base);
            glUniform3fv(sh.histone_colours, 4, &t.histones[0].r);
            glUniform1f(sh.histone_alpha, d.histone_alpha);
            glUniform1ui(sh.parent_nucleotides, tt.nucleotide_count);
            glUniform1i(sh.table, 0);
            glUniform1i(sh.bases, 1);
            glUniform1ui(sh.items, d.items);
            glUniform1ui(sh.parent_items, d.parent_items);
            glUniform1i(sh.mask_mode, d.mask == frame::MaskId::Nucleotide ? 1 : 0);
            glUniform1f(sh.radius_scale, 1.0f);
            glUniform2f(sh.viewport, static_cast<float>(v.width), static_cast<float>(v.height));
            glUniform1i(sh.points, points ? 1 : 0);
            glUniform1f(sh.point_limit, limit);
            if (tested) {
                glUniform1i(sh.occlusion, 2);
                glUniform1i(sh.occlusion_levels, occlusion->pyramid->levels());
                glUniform2i(sh.occlusion_size, occlusion->pyramid->level0_width(), occlusion->pyramid->level0_height());
            }
        };
        auto bind_draw_state = [&](GLuint pyramid) {
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, table);
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, bases);
            glActiveTexture(GL_TEXTURE2);
            glBindTexture(GL_TEXTURE_2D, pyramid);
            glBindVertexArray(vao_);
            glBindBuffer(GL_ARRAY_BUFFER, instances_);
        };
        bind_draw_state(0);
        auto set_instance_attributes = [](size_t first) {
            constexpr auto stride = static_cast<GLsizei>(sizeof(frame::NucleosomeInstance));
            const uintptr_t at = first * sizeof(frame::NucleosomeInstance);
            for (GLuint a = 0; a < 5; ++a) {
                glEnableVertexAttribArray(a);
                glVertexAttribDivisor(a, 1);
            }
            for (GLuint a = 0; a < 4; ++a)
                glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(at + uintptr_t{a} * 12));
            glVertexAttribIPointer(4, 2, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(at + 48));
        };
        auto first_below = [](const std::vector<float>& px, float limit) {
            return static_cast<GLsizei>(std::upper_bound(px.begin(), px.end(), limit, std::greater<>()) - px.begin());
        };
        // Every sphere a point sprite, where the GL allows them; the frame
        // lists the largest on screen first, so those too large for a
        // sprite are a prefix of the instances [0, big), drawn as quads as
        // well. (Quads for small nucleotides, llvmpipe's small-triangle
        // path, were once faster; no longer at any level, docs/BENCHMARKS.md.)
        const bool sprites = point_limit_px_ > 0;
        const GLsizei all_big = sprites ? first_below(d.largest_px, point_limit_px_ - 1) : 0;
        // The view sets' items as an index buffer (gl_VertexID is the index:
        // template.vert reads that item), uploaded once per set.
        GLuint set_items = 0;
        if (d.view_sets && sprites) {
            const frame::ViewSets& vs = *d.view_sets;
            glBindVertexArray(vao_);
            set_items = gpu.buffer(vs.key, [&](GLuint) {
                const auto bytes = static_cast<GLsizeiptr>(vs.items.size() * sizeof(uint16_t));
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, bytes, vs.items.data(), GL_STATIC_DRAW);
                return static_cast<size_t>(bytes);
            }, GL_ELEMENT_ARRAY_BUFFER);
        }
        // The nearest instances' per-frame lists (frame::TemplateDraw::
        // seen_instance): streamed each frame, as sprite indices and, for
        // those with spheres too large for a sprite, quad vertex indices.
        seen_of_.assign(d.visible.size(), -1);
        const bool any_seen = sprites && !d.seen_instance.empty();
        if (any_seen) {
            for (size_t j = 0; j < d.seen_instance.size(); ++j) seen_of_[d.seen_instance[j]] = static_cast<int32_t>(j);
            glBindVertexArray(vao_);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, seen_points_);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.seen_items.size() * sizeof(uint16_t)), d.seen_items.data(), GL_STREAM_DRAW);
            seen_quad_indices_.clear();
            for (const uint16_t item : d.seen_items)
                for (uint32_t c = 0; c < 6; ++c) seen_quad_indices_.push_back(uint32_t{item} * 6 + c);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, seen_quads_);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(seen_quad_indices_.size() * sizeof(uint32_t)), seen_quad_indices_.data(), GL_STREAM_DRAW);
        }
        // A list of instances (uploaded, from the first), their view sets
        // (null: none) and per-frame lists (null: none): all as sprites,
        // each sphere too large for one left out, and [0, big) as quads for
        // those; or, without sprites, all as quads. Grouped here: those
        // with a per-frame list each drawn from it; then those drawn whole;
        // then those with a view set, a draw per set (the big ones keep
        // every item of a set).
        std::vector<frame::NucleosomeInstance>& ordered = ordered_;
        std::vector<std::pair<int32_t, GLsizei>>& by_set = by_set_;
        constexpr int32_t kOwnList = -2;
        auto draw_list = [&](const frame::NucleosomeInstance* list, const int32_t* sets, const int32_t* seen, GLsizei count, GLsizei big, bool tested) {
            if (!sprites) {
                glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(frame::NucleosomeInstance)), list, GL_STREAM_DRAW);
                set_instance_attributes(0);
                use(false, 0.0f, tested);
                glDrawArraysInstanced(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * d.items), count);
                ++draws;
                return uint64_t{d.items} * static_cast<uint64_t>(count);
            }
            by_set.clear();
            for (GLsizei i = 0; i < count; ++i)
                by_set.push_back({seen && seen[i] >= 0 ? kOwnList : sets && set_items && i >= big ? sets[i] : -1, i});
            std::stable_sort(by_set.begin(), by_set.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            ordered.clear();
            for (const auto& [set, i] : by_set) ordered.push_back(list[i]);
            auto first_key_over = [&](int32_t key) {
                return static_cast<GLsizei>(std::find_if(by_set.begin(), by_set.end(), [key](const auto& e) { return e.first > key; }) - by_set.begin());
            };
            const GLsizei own = first_key_over(kOwnList), full = first_key_over(-1);
            GLsizei full_big = own;  // the big ones drawn whole: a prefix of that group (the sort is stable)
            while (full_big < full && by_set[static_cast<size_t>(full_big)].second < big) ++full_big;
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(frame::NucleosomeInstance)), ordered.data(), GL_STREAM_DRAW);
            uint64_t spheres = uint64_t{d.items} * static_cast<uint64_t>(full - own);
            auto own_list = [&](GLsizei e) {
                const auto j = static_cast<size_t>(seen[by_set[static_cast<size_t>(e)].second]);
                return std::pair<uint32_t, GLsizei>{d.seen_offsets[j], static_cast<GLsizei>(d.seen_offsets[j + 1] - d.seen_offsets[j])};
            };
            if (api_ == GlApi::Desktop33) glEnable(GL_PROGRAM_POINT_SIZE);  // always on in ES
            use(true, point_limit_px_, tested);
            if (own > 0) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, seen_points_);
            for (GLsizei e = 0; e < own; ++e) {
                const auto [at, size] = own_list(e);
                if (size == 0) continue;
                set_instance_attributes(static_cast<size_t>(e));
                glDrawElementsInstanced(GL_POINTS, size, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(uintptr_t{at} * sizeof(uint16_t)), 1);
                ++draws;
                spheres += static_cast<uint64_t>(size);
            }
            if (full > own) {
                set_instance_attributes(static_cast<size_t>(own));
                glDrawArraysInstanced(GL_POINTS, 0, static_cast<GLsizei>(d.items), full - own);
                ++draws;
            }
            if (full < count) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, set_items);
            for (GLsizei first = full; first < count;) {
                const int32_t set = by_set[static_cast<size_t>(first)].first;
                GLsizei last = first;
                while (last < count && by_set[static_cast<size_t>(last)].first == set) ++last;
                const frame::ViewSets& vs = *d.view_sets;
                const auto set_size = static_cast<GLsizei>(vs.set_size(set));
                set_instance_attributes(static_cast<size_t>(first));
                glDrawElementsInstanced(GL_POINTS, set_size, GL_UNSIGNED_SHORT,
                                        reinterpret_cast<const void*>(uintptr_t{vs.offsets[static_cast<size_t>(set)]} * sizeof(uint16_t)), last - first);
                ++draws;
                spheres += static_cast<uint64_t>(set_size) * static_cast<uint64_t>(last - first);
                first = last;
            }
            bool quads_in_use = false;
            auto use_quads = [&] {
                if (!quads_in_use) use(false, point_limit_px_, tested);
                quads_in_use = true;
            };
            for (GLsizei e = 0; e < own; ++e) {
                const auto [at, size] = own_list(e);
                if (size == 0 || by_set[static_cast<size_t>(e)].second >= big) continue;
                use_quads();
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, seen_quads_);
                set_instance_attributes(static_cast<size_t>(e));
                glDrawElementsInstanced(GL_TRIANGLES, 6 * size, GL_UNSIGNED_INT, reinterpret_cast<const void*>(uintptr_t{at} * 6 * sizeof(uint32_t)), 1);
                ++draws;
            }
            if (full_big > own) {
                use_quads();
                set_instance_attributes(static_cast<size_t>(own));
                glDrawArraysInstanced(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * d.items), full_big - own);
                ++draws;
            }
            return spheres;
        };
        // The draw's occlusion phases: the first untested, each later one
        // tested against the depth pyramid of all drawn before it: whole
        // instances here (their bounding spheres against the pyramid's read
        // back level), their spheres in the vertex stage.
        const auto count = static_cast<GLsizei>(d.visible.size());
        const bool phased = occlusion && !d.occlusion_phases.empty();
        if (!phased) {  // the frame's list as it is
            if (count > 0) n += draw_list(d.visible.data(), d.view_set.empty() ? nullptr : d.view_set.data(), any_seen ? seen_of_.data() : nullptr, count, all_big, false);
            check_gl("template pass");
            continue;
        }
        const frame::Frustum frustum(v);
        std::vector<frame::NucleosomeInstance>& list = list_;
        GLsizei from = 0;
        for (size_t k = 0; from < count; ++k) {
            const GLsizei to = k < d.occlusion_phases.size() ? std::clamp(static_cast<GLsizei>(d.occlusion_phases[k]), from, count) : count;
            if (to == from) continue;
            const bool tested = from > 0;
            if (tested) {
                occlusion->build();
                bind_draw_state(occlusion->pyramid->texture());
            }
            list.clear();
            list_sets_.clear();
            list_seen_.clear();
            GLsizei big = 0;
            for (GLsizei i = from; i < to; ++i) {
                if (tested && occlusion->pyramid->hides(v, frustum, d.visible[static_cast<size_t>(i)].pos, tt.radius)) continue;
                list.push_back(d.visible[static_cast<size_t>(i)]);
                if (!d.view_set.empty()) list_sets_.push_back(d.view_set[static_cast<size_t>(i)]);
                list_seen_.push_back(seen_of_[static_cast<size_t>(i)]);
                if (i < all_big) ++big;
            }
            if (!list.empty())
                n += draw_list(list.data(), list_sets_.empty() ? nullptr : list_sets_.data(), any_seen ? list_seen_.data() : nullptr,
                               static_cast<GLsizei>(list.size()), big, tested);
            from = to;
        }
        check_gl("template pass");
    }
    return n;
}

}  // namespace st::render
