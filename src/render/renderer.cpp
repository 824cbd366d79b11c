// Renderer: instance buffers per level and scope, culling against the view
// at the granularity of parent elements, and the per-layer passes.
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <epoxy/gl.h>
#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <optional>

#include "render/context.hpp"
#include "core/molecule/template.hpp"
#include "render/gl_util.hpp"

namespace st::render {
namespace {

struct Instance {
    float x, y, z, r;
    uint32_t parent, chrom;
};
static_assert(sizeof(Instance) == 24);

// Instance data of one scope range of one level, uploaded once.
struct ScopeBuffer {
    GLuint vbo = 0;
    uint32_t begin = 0, end = 0;
};

struct GBuffer {
    GLuint fbo = 0, albedo = 0, normal = 0, ids = 0, depth = 0;
};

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

void check_fbo(const char* what) {
    const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (s != GL_FRAMEBUFFER_COMPLETE) throw GlError(fmt::format("{}: framebuffer incomplete (0x{:x})", what, s));
}

}  // namespace

std::array<float, 3> chromosome_colour(const std::string& name, uint16_t copy_index) {
    // One distinguishable, illustration-friendly colour per chromosome name
    // (chr1..chr22, X, Y); the second copy is a little darker.
    static constexpr uint8_t kPalette[24][3] = {
        {230, 120, 100}, {240, 170, 80},  {230, 210, 100}, {160, 200, 90},  {90, 180, 110},  {80, 180, 170},
        {90, 160, 220},  {110, 120, 210}, {160, 110, 200}, {210, 110, 180}, {200, 90, 110},  {180, 140, 100},
        {120, 150, 80},  {70, 140, 140},  {100, 110, 160}, {150, 90, 140},  {230, 150, 150}, {170, 200, 170},
        {250, 200, 150}, {140, 190, 230}, {190, 170, 230}, {210, 190, 120}, {240, 130, 60},  {120, 120, 120}};
    std::string s = name.rfind("chr", 0) == 0 ? name.substr(3) : name;
    size_t k = 0;
    if (s == "X") k = 22;
    else if (s == "Y") k = 23;
    else if (!s.empty() && s.size() <= 2 && std::all_of(s.begin(), s.end(), ::isdigit)) k = static_cast<size_t>(std::stoi(s) - 1) % 22;
    else for (char c : s) k = (k * 31 + static_cast<unsigned char>(c)) % 24;
    const float dim = copy_index % 2 ? 0.82f : 1.0f;
    return {kPalette[k][0] / 255.f * dim, kPalette[k][1] / 255.f * dim, kPalette[k][2] / 255.f * dim};
}

std::array<float, 3> nucleus_colour() { return {0.78f, 0.74f, 0.86f}; }

struct Renderer::Impl {
    int w, h;
    std::optional<HeadlessContext> ctx;
    const Genome* genome = nullptr;
    std::map<std::tuple<int, uint32_t, uint32_t>, ScopeBuffer> buffers;
    GBuffer gbuf[2];
    // SSAO targets at 1/2 and 1/4 resolution: large elements on screen have
    // smooth occlusion, which the coarser target resolves at a quarter of the cost.
    GLuint ao_fbo[2] = {}, ao_tex[2] = {};
    GLuint accum_fbo = 0, accum_tex = 0;
    GLuint vao = 0, screen_vao = 0;
    GLuint sphere_prog = 0, ssao_prog = 0, composite_prog = 0;
    int last_gbuf = -1;
    LevelId last_level = LevelId::Chromosome;
    std::vector<float> palette;  // 48 rgb
    // ST_RENDER_PROFILE=1: finish and time each pass (for tuning, not for benchmarks).
    bool profile = std::getenv("ST_RENDER_PROFILE") != nullptr;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    void mark(const char* what) {
        if (!profile) return;
        glFinish();
        const auto t = std::chrono::steady_clock::now();
        std::fprintf(stderr, "  %-10s %7.1f ms\n", what, std::chrono::duration<double, std::milli>(t - t0).count());
        t0 = t;
    }

    int ao_w(int i) const { return std::max(1, w / (2 << i)); }
    int ao_h(int i) const { return std::max(1, h / (2 << i)); }

    Impl(int width, int height, bool headless) : w(width), h(height) {
        if (w < 1 || h < 1 || w > 16384 || h > 16384) throw std::invalid_argument("render size out of range");
        if (headless) {
            // llvmpipe is fastest with one thread per core on these machines.
            ::setenv("LP_NUM_THREADS", "2", 0);
            ctx.emplace();
        }
        sphere_prog = make_program("sphere.vert", "sphere.frag");
        ssao_prog = make_program("screen.vert", "ssao.frag");
        composite_prog = make_program("screen.vert", "composite.frag");
        template_prog = make_program("template.vert", "sphere.frag");
        glGenVertexArrays(1, &vao);
        glGenVertexArrays(1, &screen_vao);
        for (auto& g : gbuf) {
            glGenFramebuffers(1, &g.fbo);
            glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
            g.albedo = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h, GL_NEAREST);
            g.normal = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h, GL_NEAREST);
            g.ids = make_texture(GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, w, h, GL_NEAREST);
            g.depth = make_texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, w, h, GL_NEAREST);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.albedo, 0);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.normal, 0);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, g.ids, 0);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.depth, 0);
            const GLenum bufs[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
            glDrawBuffers(3, bufs);
            check_fbo("layer G-buffer");
        }
        for (int i = 0; i < 2; ++i) {
            glGenFramebuffers(1, &ao_fbo[i]);
            glBindFramebuffer(GL_FRAMEBUFFER, ao_fbo[i]);
            ao_tex[i] = make_texture(GL_R8, GL_RED, GL_UNSIGNED_BYTE, ao_w(i), ao_h(i), GL_LINEAR);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ao_tex[i], 0);
            check_fbo("SSAO target");
        }
        glGenFramebuffers(1, &accum_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, accum_fbo);
        accum_tex = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h, GL_NEAREST);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, accum_tex, 0);
        check_fbo("frame");
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_gl("renderer setup");
    }

    ~Impl() {
        for (auto& [k, b] : buffers) glDeleteBuffers(1, &b.vbo);
        for (auto& g : gbuf) {
            const GLuint t[4] = {g.albedo, g.normal, g.ids, g.depth};
            glDeleteTextures(4, t);
            glDeleteFramebuffers(1, &g.fbo);
        }
        glDeleteTextures(2, ao_tex);
        glDeleteTextures(1, &accum_tex);
        glDeleteFramebuffers(2, ao_fbo);
        glDeleteFramebuffers(1, &accum_fbo);
        glDeleteVertexArrays(1, &vao);
        glDeleteVertexArrays(1, &screen_vao);
        glDeleteProgram(sphere_prog);
        glDeleteProgram(ssao_prog);
        glDeleteProgram(composite_prog);
        glDeleteProgram(template_prog);
        const GLuint tt[3] = {tex_nucleotides, tex_atoms, tex_bases};
        glDeleteTextures(3, tt);
        const GLuint bb[2] = {nuc_vbo, link_vbo};
        glDeleteBuffers(2, bb);
    }

    const ScopeBuffer& scope_buffer(LevelId l, Range r) {
        const auto key = std::make_tuple(static_cast<int>(l), r.begin, r.end);
        auto it = buffers.find(key);
        if (it != buffers.end()) return it->second;
        const Genome& g = *genome;
        const Level& lv = g.level(l);
        std::vector<Instance> data(r.size());
        for (uint32_t i = r.begin; i < r.end; ++i) {
            const Vec3 p = lv.pos[i];
            data[i - r.begin] = {p.x, p.y, p.z, lv.radius_of(i), l == LevelId::Chromosome ? i : lv.parent[i],
                                 chromosome_of(g, l, i)};
        }
        ScopeBuffer b{0, r.begin, r.end};
        glGenBuffers(1, &b.vbo);
        glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(Instance)), data.data(), GL_STATIC_DRAW);
        check_gl("instance upload");
        return buffers.emplace(key, b).first->second;
    }

    // Attribute layout of the sphere program's instances (Instance) at a byte offset.
    void bind_instances(uintptr_t offset) {
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), reinterpret_cast<const void*>(offset));
        glVertexAttribDivisor(0, 1);
        glEnableVertexAttribArray(1);
        glVertexAttribIPointer(1, 2, GL_UNSIGNED_INT, sizeof(Instance), reinterpret_cast<const void*>(offset + 16));
        glVertexAttribDivisor(1, 1);
        for (GLuint a = 2; a < 5; ++a) glDisableVertexAttribArray(a);
    }

    // --- the nucleosome template (two-level instancing) ---------------------
    const molecule::NucleosomeTemplate* tmpl = nullptr;
    GLuint template_prog = 0;
    GLuint tex_nucleotides = 0, tex_atoms = 0, tex_dna_atoms = 0;
    uint32_t n_nucleotides = 0, n_atoms = 0, n_dna_atoms = 0;
    GLuint nuc_vbo = 0, link_vbo = 0;
    struct StrandCache {
        Range range;
        std::vector<molecule::Frame> frames;
        std::vector<Instance> links;
    } strand;
    const io::Fasta* fasta = nullptr;
    GLuint tex_bases = 0;

    static GLuint template_texture(const std::vector<std::array<float, 8>>& items) {
        // Row 0: xyz, radius; row 1: element, nucleotide (-1: none), base code, 0.
        const int w = static_cast<int>(items.size());
        std::vector<float> data(static_cast<size_t>(w) * 8);
        for (int i = 0; i < w; ++i)
            for (int k = 0; k < 4; ++k) {
                data[static_cast<size_t>(i) * 4 + k] = items[i][k];
                data[static_cast<size_t>(w) * 4 + static_cast<size_t>(i) * 4 + k] = items[i][4 + k];
            }
        GLuint t = make_texture(GL_RGBA32F, GL_RGBA, GL_FLOAT, w, 2, GL_NEAREST);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, 2, GL_RGBA, GL_FLOAT, data.data());
        return t;
    }

    void set_template(const molecule::NucleosomeTemplate* t) {
        const GLuint old[3] = {tex_nucleotides, tex_atoms, tex_dna_atoms};
        glDeleteTextures(3, old);
        tex_nucleotides = tex_atoms = tex_dna_atoms = 0;
        strand = {};
        tmpl = t;
        if (!t) return;
        auto code = [](char b) { return b == 'A' ? 0.f : b == 'C' ? 1.f : b == 'G' ? 2.f : b == 'T' ? 3.f : 4.f; };
        std::vector<std::array<float, 8>> nuc, atoms;
        for (size_t i = 0; i < t->nucleotides.size(); ++i) {
            const auto& n = t->nucleotides[i];
            nuc.push_back({n.pos.x, n.pos.y, n.pos.z, n.radius, 0.f, static_cast<float>(i), code(n.base), 0.f});
        }
        for (const auto& a : t->dna_atoms)
            atoms.push_back({a.pos.x, a.pos.y, a.pos.z, a.radius, static_cast<float>(a.element), static_cast<float>(a.nucleotide),
                             code(t->nucleotides[a.nucleotide].base), 0.f});
        const size_t dna = atoms.size();
        for (const auto& a : t->protein_atoms)
            atoms.push_back({a.pos.x, a.pos.y, a.pos.z, a.radius, static_cast<float>(a.element), -1.f, 5.f, 0.f});
        GLint max_size = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
        if (static_cast<GLint>(atoms.size()) > max_size)
            throw GlError(fmt::format("template of {} atoms exceeds the texture size {}", atoms.size(), max_size));
        tex_nucleotides = template_texture(nuc);
        tex_atoms = template_texture(atoms);
        n_nucleotides = static_cast<uint32_t>(nuc.size());
        n_atoms = static_cast<uint32_t>(atoms.size());
        n_dna_atoms = static_cast<uint32_t>(dna);
        check_gl("template upload");
    }

    template <class Uniforms>
    void draw_template_layer(const plan::Layer& layer, const scale::ScaleParams& params, const glm::dmat4& view, double tan_y,
                             double tan_x, const plan::Camera& cam, const glm::dvec3& eye, Uniforms& common, FrameStats& stats) {
        const Genome& g = *genome;
        if (layer.ranges.empty() || layer.ranges[0].size() == 0) return;
        const Range r = layer.ranges[0];
        if (strand.range.begin != r.begin || strand.range.end != r.end || strand.frames.empty()) {
            strand.range = r;
            strand.frames = molecule::nucleosome_frames(g, r);
            strand.links.clear();
            // Bases of every nucleotide of the strand: the reference (FASTA) or the template's.
            const auto codes = molecule::strand_bases(g, r, *tmpl, fasta);
            std::vector<uint8_t> texels(codes.size());
            for (size_t k = 0; k < codes.size(); ++k) texels[k] = codes[k];
            if (tex_bases) glDeleteTextures(1, &tex_bases);
            tex_bases = make_texture(GL_R8, GL_RED, GL_UNSIGNED_BYTE, static_cast<int>(n_nucleotides), static_cast<int>(r.size()), GL_NEAREST);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<int>(n_nucleotides), static_cast<int>(r.size()), GL_RED,
                            GL_UNSIGNED_BYTE, texels.data());
            check_gl("strand bases");
            for (const auto& s : molecule::linker_dna(g, r, strand.frames, *tmpl))
                strand.links.push_back({s.pos.x, s.pos.y, s.pos.z, s.radius, s.nucleosome, chromosome_of(g, LevelId::Nucleosome, s.nucleosome)});
            // The linker DNA of a strand is uploaded once, with it.
            if (!link_vbo) glGenBuffers(1, &link_vbo);
            glBindBuffer(GL_ARRAY_BUFFER, link_vbo);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(strand.links.size() * sizeof(Instance)), strand.links.data(),
                         GL_STATIC_DRAW);
        }
        // Per-instance culling: only nucleosomes whose template sphere meets the view.
        struct NucInstance {
            float p[3], r0[3], r1[3], r2[3];
            uint32_t nuc, chrom;
        };
        std::vector<NucInstance> visible;
        const auto& pos = g.level(LevelId::Nucleosome).pos;
        const double ky = std::sqrt(1 + tan_y * tan_y), kx = std::sqrt(1 + tan_x * tan_x);
        for (uint32_t i = r.begin; i < r.end; ++i) {
            const glm::dvec3 v = glm::dvec3(view * glm::dvec4(glm::dvec3(pos[i].x, pos[i].y, pos[i].z) - eye, 1.0));
            const double z = -v.z, rad = tmpl->radius;
            if (z + rad < cam.near_nm || z - rad > cam.far_nm) continue;
            if (std::abs(v.y) - z * tan_y > rad * ky || std::abs(v.x) - z * tan_x > rad * kx) continue;
            const molecule::Frame& f = strand.frames[i - r.begin];
            visible.push_back({{pos[i].x, pos[i].y, pos[i].z}, {f.m[0], f.m[1], f.m[2]}, {f.m[3], f.m[4], f.m[5]},
                               {f.m[6], f.m[7], f.m[8]}, i, chromosome_of(g, LevelId::Nucleosome, i)});
        }
        const bool atoms = layer.source == scale::DataSource::Atom;
        // The histone octamer belongs to the atoms level (with element colours);
        // at nucleotides-with-detail the atoms of the DNA are embedded alone.
        // (They join halfway through the colour change into element colours.)
        const bool histones = params.histones > 0.5 &&
                              (layer.semantic == scale::Semantic::Atoms ||
                               (layer.colouring_to == scale::Colouring::Element && layer.colour_mix >= 0.5f));
        const uint32_t items = atoms ? (histones ? n_atoms : n_dna_atoms) : n_nucleotides;
        if (!visible.empty()) {
            if (!nuc_vbo) glGenBuffers(1, &nuc_vbo);
            glBindBuffer(GL_ARRAY_BUFFER, nuc_vbo);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(visible.size() * sizeof(NucInstance)), visible.data(), GL_STREAM_DRAW);
            const GLuint tp = template_prog;
            common(tp);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, atoms ? tex_atoms : tex_nucleotides);
            glUniform1i(glGetUniformLocation(tp, "u_template"), 0);
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, tex_bases);
            glUniform1i(glGetUniformLocation(tp, "u_bases"), 1);
            glUniform1ui(glGetUniformLocation(tp, "u_items"), items);
            glUniform1ui(glGetUniformLocation(tp, "u_parent_items"), n_nucleotides);
            // Atoms over nucleotides are masked by their nucleotide; others by their nucleosome.
            glUniform1i(glGetUniformLocation(tp, "u_mask_mode"), atoms && layer.mask_layer >= 0 ? 1 : 0);
            glUniform2ui(glGetUniformLocation(tp, "u_scope"), r.begin, r.end);
            glUniform1f(glGetUniformLocation(tp, "u_radius_scale"), 1.0f);
            glBindVertexArray(vao);
            for (GLuint a = 0; a < 5; ++a) glEnableVertexAttribArray(a);
            const auto stride = static_cast<GLsizei>(sizeof(NucInstance));
            for (GLuint a = 0; a < 4; ++a) {
                glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(uintptr_t{a} * 12));
                glVertexAttribDivisor(a, 1);
            }
            glVertexAttribIPointer(4, 2, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(uintptr_t{48}));
            glVertexAttribDivisor(4, 1);
            glDrawArraysInstanced(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * items), static_cast<GLsizei>(visible.size()));
            for (GLuint a = 2; a < 5; ++a) glDisableVertexAttribArray(a);
            stats.spheres += uint64_t{items} * visible.size();
            ++stats.draws;
            check_gl("template pass");
        }
        if (layer.links && !strand.links.empty()) {
            // Linker DNA: plain spheres, masked by the nucleosome they leave.
            glBindBuffer(GL_ARRAY_BUFFER, link_vbo);
            const GLuint sp = sphere_prog;
            common(sp);
            glUniform1f(glGetUniformLocation(sp, "u_fade"), 0.0f);
            glUniform1i(glGetUniformLocation(sp, "u_mask_parent"), 1);
            glUniform2ui(glGetUniformLocation(sp, "u_highlight"), 0, 0);
            glUniform2ui(glGetUniformLocation(sp, "u_scope"), 0, static_cast<GLuint>(strand.links.size()));
            glUniform1ui(glGetUniformLocation(sp, "u_base"), 0);
            glBindVertexArray(vao);
            bind_instances(0);
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(strand.links.size()));
            stats.spheres += strand.links.size();
            ++stats.draws;
            check_gl("linker DNA pass");
        }
    }

    // Runs of elements whose parent's bounding sphere meets the view frustum.
    std::vector<Range> visible_runs(LevelId l, Range r, const glm::dmat4& view, double tan_y, double tan_x,
                                    double near_nm, double far_nm, const glm::dvec3& eye) {
        const Genome& g = *genome;
        std::vector<Range> runs;
        if (r.size() == 0) return runs;
        auto sphere_visible = [&](Vec3 c, double rad) {
            const glm::dvec3 v = glm::dvec3(view * glm::dvec4(glm::dvec3(c.x, c.y, c.z) - eye, 1.0));
            const double z = -v.z;
            if (z + rad < near_nm || z - rad > far_nm) return false;
            const double ky = std::sqrt(1 + tan_y * tan_y), kx = std::sqrt(1 + tan_x * tan_x);
            if (std::abs(v.y) - z * tan_y > rad * ky) return false;
            if (std::abs(v.x) - z * tan_x > rad * kx) return false;
            return true;
        };
        auto add = [&](uint32_t a, uint32_t b) {
            if (a >= b) return;
            if (!runs.empty() && runs.back().end == a) runs.back().end = b;
            else runs.push_back({a, b});
        };
        if (l == LevelId::Chromosome) {
            for (uint32_t i = r.begin; i < r.end; ++i)
                if (sphere_visible(g.levels[0].pos[i], g.levels[0].radius_of(i))) add(i, i + 1);
            return runs;
        }
        const auto up = static_cast<LevelId>(static_cast<int>(l) - 1);
        const Level& lv = g.level(l);
        const auto& bounds = g.bounds[static_cast<int>(up)];
        const Level& ul = g.level(up);
        for (uint32_t p = lv.parent[r.begin]; p <= lv.parent[r.end - 1]; ++p) {
            const Range kids = children(g, up, p);
            const uint32_t a = std::max(kids.begin, r.begin), b = std::min(kids.end, r.end);
            const Vec3 c = bounds.centre.empty() ? ul.pos[p] : bounds.centre[p];
            const double rad = bounds.radius.empty() ? ul.radius_of(p) : bounds.radius[p];
            if (sphere_visible(c, rad)) add(a, b);
        }
        return runs;
    }
};

Renderer::Renderer(int width, int height, bool headless) : impl_(std::make_unique<Impl>(width, height, headless)) {}
Renderer::~Renderer() = default;
int Renderer::width() const { return impl_->w; }
int Renderer::height() const { return impl_->h; }
std::string Renderer::gl_description() const {
    return impl_->ctx ? impl_->ctx->description() : std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION)));
}

void Renderer::set_template(const molecule::NucleosomeTemplate* t) { impl_->set_template(t); }
void Renderer::set_sequence(const io::Fasta* fasta) {
    impl_->fasta = fasta;
    impl_->strand = {};  // bases are taken again
}

void Renderer::set_genome(const Genome* g) {
    for (auto& [k, b] : impl_->buffers) glDeleteBuffers(1, &b.vbo);
    impl_->buffers.clear();
    impl_->strand = {};
    impl_->genome = g;
    impl_->palette.assign(48 * 3, 0.5f);
    if (!g) return;
    for (size_t i = 0; i < g->chromosomes.size() && i < 48; ++i) {
        const auto c = chromosome_colour(g->chromosomes[i].name, g->chromosomes[i].copy_index);
        std::copy(c.begin(), c.end(), impl_->palette.begin() + static_cast<long>(3 * i));
    }
}

FrameStats Renderer::draw(const plan::RenderPlan& plan, const scale::ScaleParams& params) {
    Impl& m = *impl_;
    if (!m.genome) throw std::logic_error("Renderer::draw without a genome");
    FrameStats stats;
    const plan::Camera& cam = plan.camera;
    const glm::dvec3 eye(cam.eye.x, cam.eye.y, cam.eye.z), target(cam.target.x, cam.target.y, cam.target.z),
        up(cam.up.x, cam.up.y, cam.up.z);
    // Camera-relative: the view matrix has no translation; positions are
    // shifted by the eye (u_origin) in the shader.
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0), target - eye, up);
    const double aspect = static_cast<double>(m.w) / m.h;
    const glm::mat4 proj = glm::perspective(glm::radians(static_cast<float>(cam.fov_deg)), static_cast<float>(aspect),
                                            static_cast<float>(cam.near_nm), static_cast<float>(cam.far_nm));
    const glm::mat4 viewf(view);
    const double tan_y = std::tan(glm::radians(cam.fov_deg) / 2), tan_x = tan_y * aspect;

    m.mark("start");
    glViewport(0, 0, m.w, m.h);
    glBindFramebuffer(GL_FRAMEBUFFER, m.accum_fbo);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    m.last_gbuf = -1;

    int drawn = 0;
    for (size_t li = 0; li < plan.layers.size(); ++li) {
        const plan::Layer& layer = plan.layers[li];
        if (layer.needs_template && !m.tmpl) {
            stats.skipped.push_back(fmt::format("{}: needs the nucleosome template", scale::info(layer.semantic).name));
            continue;
        }
        const int gi = drawn % 2;
        const GBuffer& G = m.gbuf[gi];
        glBindFramebuffer(GL_FRAMEBUFFER, G.fbo);
        const float zero[4] = {0, 0, 0, 0};
        const GLuint none[4] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0, 0};
        glClearBufferfv(GL_COLOR, 0, zero);
        glClearBufferfv(GL_COLOR, 1, zero);
        glClearBufferuiv(GL_COLOR, 2, none);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDisable(GL_BLEND);

        // Uniforms that the sphere and the template programs share.
        auto common_uniforms = [&](GLuint sp) {
            glUseProgram(sp);
            glUniformMatrix4fv(glGetUniformLocation(sp, "u_view"), 1, GL_FALSE, glm::value_ptr(viewf));
            glUniformMatrix4fv(glGetUniformLocation(sp, "u_proj"), 1, GL_FALSE, glm::value_ptr(proj));
            glUniform3f(glGetUniformLocation(sp, "u_origin"), static_cast<float>(eye.x), static_cast<float>(eye.y),
                        static_cast<float>(eye.z));
            // (u_near is shared by the vertex and fragment stages)
            glUniform1f(glGetUniformLocation(sp, "u_near"), static_cast<float>(cam.near_nm));
            glUniform1f(glGetUniformLocation(sp, "u_far"), static_cast<float>(cam.far_nm));
            auto mode = [](scale::Colouring c) { return static_cast<int>(c); };  // single, chromosome, nucleotide, element
            glUniform1i(glGetUniformLocation(sp, "u_colouring"), mode(layer.colouring));
            glUniform1i(glGetUniformLocation(sp, "u_colouring_to"), mode(layer.colouring_to));
            glUniform1f(glGetUniformLocation(sp, "u_colour_mix"), layer.colour_mix);
            const auto nc = nucleus_colour();
            glUniform3f(glGetUniformLocation(sp, "u_single"), nc[0], nc[1], nc[2]);
            glUniform3fv(glGetUniformLocation(sp, "u_palette"), 48, m.palette.data());
            glUniform1f(glGetUniformLocation(sp, "u_fade"), static_cast<float>(layer.fade_ends));
        };
        if (layer.needs_template) {
            m.draw_template_layer(layer, params, view, tan_y, tan_x, cam, eye, common_uniforms, stats);
        } else {
            const GLuint sp = m.sphere_prog;
            common_uniforms(sp);
            glUniform1i(glGetUniformLocation(sp, "u_mask_parent"), layer.mask_by_parent ? 1 : 0);
            const Range hl = layer.highlight.empty() ? Range{0, 0} : layer.highlight.front();
            glUniform2ui(glGetUniformLocation(sp, "u_highlight"), hl.begin, hl.end);
            glUniform1f(glGetUniformLocation(sp, "u_highlight_amount"), layer.highlight_amount);
            glBindVertexArray(m.vao);
            for (const Range& scope : layer.ranges) {
                if (scope.size() == 0) continue;
                glUniform2ui(glGetUniformLocation(sp, "u_scope"), scope.begin, scope.end);
                const ScopeBuffer& buf = m.scope_buffer(layer.instances, scope);
                glBindBuffer(GL_ARRAY_BUFFER, buf.vbo);
                for (const Range& run : m.visible_runs(layer.instances, scope, view, tan_y, tan_x, cam.near_nm, cam.far_nm, eye)) {
                    m.bind_instances(static_cast<uintptr_t>(run.begin - buf.begin) * sizeof(Instance));
                    glUniform1ui(glGetUniformLocation(sp, "u_base"), run.begin);
                    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(run.size()));
                    stats.spheres += run.size();
                    ++stats.draws;
                }
            }
        }
        check_gl("sphere pass");
        m.mark("spheres");
        glDisable(GL_DEPTH_TEST);

        const bool use_ao = layer.flatten < 1.0f && params.ssao_strength > 0;
        // The elements' radius on screen picks the target: 1/4 resolution from 16 px on.
        const double elem_px = layer.ssao_radius_nm / std::max(params.ssao_radius, 1e-3) / (2 * cam.distance_nm * tan_y) * m.h;
        const int ao = elem_px >= 16 ? 1 : 0;
        glBindVertexArray(m.screen_vao);
        if (use_ao) {
            glBindFramebuffer(GL_FRAMEBUFFER, m.ao_fbo[ao]);
            glViewport(0, 0, m.ao_w(ao), m.ao_h(ao));
            glUseProgram(m.ssao_prog);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, G.normal);
            glUniform1i(glGetUniformLocation(m.ssao_prog, "u_normal"), 0);
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, G.depth);
            glUniform1i(glGetUniformLocation(m.ssao_prog, "u_depth"), 1);
            glUniform2f(glGetUniformLocation(m.ssao_prog, "u_near_far"), static_cast<float>(cam.near_nm), static_cast<float>(cam.far_nm));
            glUniformMatrix4fv(glGetUniformLocation(m.ssao_prog, "u_proj"), 1, GL_FALSE, glm::value_ptr(proj));
            glUniform2f(glGetUniformLocation(m.ssao_prog, "u_tan_half"), static_cast<float>(tan_x), static_cast<float>(tan_y));
            glUniform1f(glGetUniformLocation(m.ssao_prog, "u_radius"), layer.ssao_radius_nm);
            glUniform1i(glGetUniformLocation(m.ssao_prog, "u_samples"), static_cast<int>(params.ssao_samples));
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glViewport(0, 0, m.w, m.h);
            check_gl("SSAO pass");
            m.mark("ssao");
        }

        glBindFramebuffer(GL_FRAMEBUFFER, m.accum_fbo);
        // Blending only where the layer is see-through (a fade, an end fade).
        if (layer.opacity < 1.0f || layer.fade_ends > 0) glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        const GLuint cp = m.composite_prog;
        glUseProgram(cp);
        const bool masked = layer.mask_layer >= 0 && m.last_gbuf >= 0;
        const GLuint textures[5] = {G.albedo, G.normal, m.ao_tex[ao], G.ids, masked ? m.gbuf[m.last_gbuf].ids : G.ids};
        const char* names[5] = {"u_albedo", "u_normal", "u_ao", "u_ids", "u_mask_ids"};
        for (int t = 0; t < 5; ++t) {
            glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + t));
            glBindTexture(GL_TEXTURE_2D, textures[t]);
            glUniform1i(glGetUniformLocation(cp, names[t]), t);
        }
        glUniform1i(glGetUniformLocation(cp, "u_use_ao"), use_ao ? 1 : 0);
        glUniform1i(glGetUniformLocation(cp, "u_masked"), masked ? 1 : 0);
        glUniform1i(glGetUniformLocation(cp, "u_outline"), layer.outline ? 1 : 0);
        glUniform1f(glGetUniformLocation(cp, "u_flatten"), layer.flatten);
        glUniform1f(glGetUniformLocation(cp, "u_opacity"), layer.opacity);
        glUniform1f(glGetUniformLocation(cp, "u_ao_strength"), static_cast<float>(std::min(1.0, params.ssao_strength)));
        glUniform3f(glGetUniformLocation(cp, "u_outline_colour"), 0.25f, 0.22f, 0.30f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisable(GL_BLEND);
        check_gl("composite pass");
        m.mark("composite");
        m.last_gbuf = gi;
        m.last_level = layer.instances;
        ++drawn;
        ++stats.layers;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_gl("frame");
    return stats;
}

Image Renderer::read_image() {
    Impl& m = *impl_;
    Image img{m.w, m.h, std::vector<uint8_t>(static_cast<size_t>(m.w) * m.h * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.accum_fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<uint8_t> tmp(img.rgba.size());
    glReadPixels(0, 0, m.w, m.h, GL_RGBA, GL_UNSIGNED_BYTE, tmp.data());
    check_gl("read image");
    const size_t row = static_cast<size_t>(m.w) * 4;
    for (int y = 0; y < m.h; ++y)
        std::copy_n(tmp.data() + static_cast<size_t>(m.h - 1 - y) * row, row, img.rgba.data() + static_cast<size_t>(y) * row);
    return img;
}

Renderer::Pick Renderer::pick(int x, int y) {
    Impl& m = *impl_;
    Pick p;
    if (m.last_gbuf < 0 || x < 0 || y < 0 || x >= m.w || y >= m.h) return p;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.gbuf[m.last_gbuf].fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    GLuint ids[2] = {0xFFFFFFFFu, 0};
    glReadPixels(x, m.h - 1 - y, 1, 1, GL_RG_INTEGER, GL_UNSIGNED_INT, ids);
    check_gl("pick");
    if (ids[0] == 0xFFFFFFFFu) return p;
    return {true, m.last_level, ids[0]};
}

}  // namespace st::render
