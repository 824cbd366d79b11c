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
// Spheres sent between flushes: llvmpipe rasterises a flushed batch on its
// threads while this thread runs the vertex stage of the next; unflushed,
// they wait for the phase's end (-4% at level 6, docs/BENCHMARKS.md).
constexpr uint64_t kFlushSpheres = 50000;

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

TemplatePass::Shading::Shading(GlApi api, const char* fragment, const std::string& defines)
    : prog(api, "template.vert", fragment, defines), scene(prog), table(prog.uniform("u_template")), bases(prog.uniform("u_bases")),
      items(prog.uniform("u_items")), parent_items(prog.uniform("u_parent_items")), mask_mode(prog.uniform("u_mask_mode")),
      radius_scale(prog.uniform("u_radius_scale")), base_colours(prog.uniform("u_base_colours")),
      element_colours(prog.uniform("u_element_colours")), histone_colours(prog.uniform("u_histone_colours")),
      histone_alpha(prog.uniform("u_histone_alpha")), parent_nucleotides(prog.uniform("u_parent_nucleotides")),
      point_limit(prog.uniform("u_point_limit")), viewport(prog.uniform("u_viewport")),
      id_base(prog.uniform("u_id_base")), occlusion(prog.uniform("u_occlusion")), occlusion_levels(prog.uniform("u_occlusion_levels")),
      occlusion_size(prog.uniform("u_occlusion_size")) {}

TemplatePass::TemplatePass(GlApi api) : api_(api) {
    shading(false, false, false, false);
    shading(true, false, false, false);
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &instances_);
    glGenBuffers(1, &own_points_);
    glGenBuffers(1, &own_quads_);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_);
    point_limit_px_ = point_sprite_limit(kMaxSpritePx, kMinSpritePx);
}

const TemplatePass::Shading& TemplatePass::shading(bool points, bool tested, bool mix, bool flat) {
    const unsigned bits = (points ? 1u : 0u) | (tested ? 2u : 0u) | (mix ? 4u : 0u) | (flat ? 8u : 0u);
    auto& s = variants_[bits];
    if (!s) s.emplace(api_, points ? "sprite.frag" : "sphere.frag", variant_defines(bits, {"POINTS", "OCCLUSION_TEST", "COLOUR_MIX", "FLAT_DEPTH"}));
    return *s;
}

TemplatePass::~TemplatePass() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &instances_);
    glDeleteBuffers(1, &own_points_);
    glDeleteBuffers(1, &own_quads_);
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
        // Every variant gets the same uniforms; the variant (points or
        // quads) and `limit` say which spheres a draw takes (see template.vert).
        auto use = [&](bool points, float limit, bool tested) {
            const Shading& sh = shading(points, tested, l.colour_mix > 0, flat_depth(l));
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
        // Instances drawn from a list of their own: the nearest ones' per-
        // frame lists (frame::TemplateDraw::seen_instance), and in a tested
        // phase those with some of their atom clusters (TemplateTables::
        // atom_clusters) hidden behind what is drawn. A phase's lists are
        // streamed at its draw: 16-bit sprite indices, and 32-bit quad
        // vertex indices for the instances with spheres too large for one.
        seen_of_.assign(d.visible.size(), -1);
        if (sprites)
            for (size_t j = 0; j < d.seen_instance.size(); ++j) seen_of_[d.seen_instance[j]] = static_cast<int32_t>(j);
        const frame::Frustum frustum(v);
        const auto& clusters = tt.atom_clusters;
        const uint32_t cluster_count = d.atoms ? (d.items + frame::TemplateTables::kClusterItems - 1) / frame::TemplateTables::kClusterItems : 0;
        // visible[k]'s own list (appended to own_items_; own_ gets its place), or -1: none, or -2: nothing to draw.
        auto own_list_of = [&](GLsizei k, bool tested) -> int32_t {
            const auto i = static_cast<size_t>(k);
            const uint32_t at = static_cast<uint32_t>(own_items_.size());
            if (seen_of_[i] >= 0) {
                const auto j = static_cast<size_t>(seen_of_[i]);
                own_items_.insert(own_items_.end(), d.seen_items.begin() + d.seen_offsets[j], d.seen_items.begin() + d.seen_offsets[j + 1]);
            } else {
                if (!tested || !sprites || k < all_big || cluster_count == 0 || clusters.size() < cluster_count) return -1;
                const frame::NucleosomeInstance& inst = d.visible[i];
                cluster_seen_.assign(cluster_count, 0);
                uint32_t seen = 0;
                for (uint32_t c = 0; c < cluster_count; ++c) {
                    const auto& b = clusters[c];
                    const float w[3] = {inst.pos[0] + inst.rot[0] * b.x + inst.rot[1] * b.y + inst.rot[2] * b.z,
                                        inst.pos[1] + inst.rot[3] * b.x + inst.rot[4] * b.y + inst.rot[5] * b.z,
                                        inst.pos[2] + inst.rot[6] * b.x + inst.rot[7] * b.y + inst.rot[8] * b.z};
                    cluster_seen_[c] = occlusion->pyramid->hides(v, frustum, w, b.r) ? 0 : 1;
                    seen += cluster_seen_[c];
                }
                if (seen == cluster_count) return -1;
                if (seen == 0) return -2;
                const int32_t set = d.view_set.empty() || !set_items ? -1 : d.view_set[i];
                constexpr uint32_t kPer = frame::TemplateTables::kClusterItems;
                if (set >= 0) {
                    const frame::ViewSets& vs = *d.view_sets;
                    for (uint32_t q = vs.offsets[static_cast<size_t>(set)]; q < vs.offsets[static_cast<size_t>(set) + 1]; ++q)
                        if (cluster_seen_[vs.items[q] / kPer]) own_items_.push_back(vs.items[q]);
                } else {
                    for (uint32_t c = 0; c < cluster_count; ++c)
                        if (cluster_seen_[c])
                            for (uint32_t item = c * kPer; item < std::min(d.items, (c + 1) * kPer); ++item) own_items_.push_back(static_cast<uint16_t>(item));
                }
            }
            own_.push_back({at, static_cast<uint32_t>(own_items_.size()) - at});
            return static_cast<int32_t>(own_.size()) - 1;
        };
        // A list of instances (uploaded, from the first), their view sets
        // (null: none) and own lists (-1: none): all as sprites, each
        // sphere too large for one left out, and [0, big) as quads for
        // those; or, without sprites, all as quads. Grouped here: those
        // with a list of their own each drawn from it; then those drawn
        // whole; then those with a view set, a draw per set (the big ones
        // keep every item of a set).
        std::vector<frame::NucleosomeInstance>& ordered = ordered_;
        std::vector<std::pair<int32_t, GLsizei>>& by_set = by_set_;
        constexpr int32_t kOwnList = -2;
        uint64_t unflushed = 0;
        auto pace = [&](uint64_t spheres) {
            unflushed += spheres;
            if (unflushed >= kFlushSpheres) {
                glFlush();
                unflushed = 0;
            }
        };
        auto draw_list = [&](const frame::NucleosomeInstance* list, const int32_t* sets, const int32_t* own, GLsizei count, GLsizei big, bool tested) {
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
                by_set.push_back({own[i] >= 0 ? kOwnList : sets && set_items && i >= big ? sets[i] : -1, i});
            std::stable_sort(by_set.begin(), by_set.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            ordered.clear();
            for (const auto& [set, i] : by_set) ordered.push_back(list[i]);
            auto first_key_over = [&](int32_t key) {
                return static_cast<GLsizei>(std::find_if(by_set.begin(), by_set.end(), [key](const auto& e) { return e.first > key; }) - by_set.begin());
            };
            const GLsizei owning = first_key_over(kOwnList), full = first_key_over(-1);
            GLsizei full_big = owning;  // the big ones drawn whole: a prefix of that group (the sort is stable)
            while (full_big < full && by_set[static_cast<size_t>(full_big)].second < big) ++full_big;
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(frame::NucleosomeInstance)), ordered.data(), GL_STREAM_DRAW);
            uint64_t spheres = uint64_t{d.items} * static_cast<uint64_t>(full - owning);
            auto own_of = [&](GLsizei e) { return own_[static_cast<size_t>(own[by_set[static_cast<size_t>(e)].second])]; };
            if (owning > 0) {
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, own_points_);
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(own_items_.size() * sizeof(uint16_t)), own_items_.data(), GL_STREAM_DRAW);
            }
            if (api_ == GlApi::Desktop33) glEnable(GL_PROGRAM_POINT_SIZE);  // always on in ES
            use(true, point_limit_px_, tested);
            for (GLsizei e = 0; e < owning; ++e) {
                const OwnList o = own_of(e);
                if (o.size == 0) continue;
                set_instance_attributes(static_cast<size_t>(e));
                glDrawElementsInstanced(GL_POINTS, static_cast<GLsizei>(o.size), GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(uintptr_t{o.at} * sizeof(uint16_t)), 1);
                ++draws;
                spheres += o.size;
                pace(o.size);
            }
            if (full > owning) {
                set_instance_attributes(static_cast<size_t>(owning));
                glDrawArraysInstanced(GL_POINTS, 0, static_cast<GLsizei>(d.items), full - owning);
                ++draws;
                pace(uint64_t{d.items} * static_cast<uint64_t>(full - owning));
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
                const uint64_t drawn = static_cast<uint64_t>(set_size) * static_cast<uint64_t>(last - first);
                spheres += drawn;
                pace(drawn);
                first = last;
            }
            // Quads for the spheres too large for a sprite: the big ones with
            // a list of their own (as quad vertex indices), then those whole.
            quad_indices_.clear();
            std::vector<std::pair<GLsizei, uint32_t>>& big_own = big_own_;
            big_own.clear();
            for (GLsizei e = 0; e < owning; ++e) {
                const OwnList o = own_of(e);
                if (o.size == 0 || by_set[static_cast<size_t>(e)].second >= big) continue;
                big_own.push_back({e, static_cast<uint32_t>(quad_indices_.size())});
                for (uint32_t q = o.at; q < o.at + o.size; ++q)
                    for (uint32_t c = 0; c < 6; ++c) quad_indices_.push_back(uint32_t{own_items_[q]} * 6 + c);
            }
            if (!big_own.empty() || full_big > owning) use(false, point_limit_px_, tested);
            if (!big_own.empty()) {
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, own_quads_);
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(quad_indices_.size() * sizeof(uint32_t)), quad_indices_.data(), GL_STREAM_DRAW);
                for (const auto& [e, at] : big_own) {
                    set_instance_attributes(static_cast<size_t>(e));
                    glDrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(6 * own_of(e).size), GL_UNSIGNED_INT,
                                            reinterpret_cast<const void*>(uintptr_t{at} * sizeof(uint32_t)), 1);
                    ++draws;
                }
            }
            if (full_big > owning) {
                set_instance_attributes(static_cast<size_t>(owning));
                glDrawArraysInstanced(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * d.items), full_big - owning);
                ++draws;
            }
            return spheres;
        };
        // The draw's occlusion phases (one, untested, without): the first
        // untested, each later one tested against the depth pyramid of all
        // drawn before it: whole instances and their atom clusters here
        // (their bounding spheres against the pyramid's read back levels),
        // their spheres in the vertex stage.
        const auto count = static_cast<GLsizei>(d.visible.size());
        const bool phased = occlusion && !d.occlusion_phases.empty();
        std::vector<frame::NucleosomeInstance>& list = list_;
        GLsizei from = 0;
        for (size_t k = 0; from < count; ++k) {
            const GLsizei to = phased && k < d.occlusion_phases.size() ? std::clamp(static_cast<GLsizei>(d.occlusion_phases[k]), from, count) : count;
            if (to == from) continue;
            const bool tested = phased && from > 0;
            if (tested) {
                occlusion->build();
                bind_draw_state(occlusion->pyramid->texture());
            }
            list.clear();
            list_sets_.clear();
            list_own_.clear();
            own_items_.clear();
            own_.clear();
            GLsizei big = 0;
            for (GLsizei i = from; i < to; ++i) {
                if (tested && occlusion->pyramid->hides(v, frustum, d.visible[static_cast<size_t>(i)].pos, tt.radius)) continue;
                const int32_t own = own_list_of(i, tested);
                if (own == -2) continue;  // every cluster hidden
                list.push_back(d.visible[static_cast<size_t>(i)]);
                if (!d.view_set.empty()) list_sets_.push_back(d.view_set[static_cast<size_t>(i)]);
                list_own_.push_back(own);
                if (i < all_big) ++big;
            }
            if (!list.empty())
                n += draw_list(list.data(), list_sets_.empty() ? nullptr : list_sets_.data(), list_own_.data(), static_cast<GLsizei>(list.size()), big, tested);
            from = to;
        }
        check_gl("template pass");
    }
    return n;
}

}  // namespace st::render
