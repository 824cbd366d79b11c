#include "core/frame/seen_now.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/frame/view_sets.hpp"
#include "core/model/parallel.hpp"

namespace st::frame {
namespace {

constexpr float kMiss = std::numeric_limits<float>::infinity();
constexpr size_t kThreads = 2;  // threads for the rays (chosen, not tuned: this project's VM has two cores)

// One sphere as the shaders draw it: view-space centre, radius after the
// near fade, and the box of grid rays its silhouette may cover.
struct Disc {
    float x, y, z, r;
    int i0, i1, j0, j1;
    uint32_t list;  // which judged instance
    uint16_t item;
};

struct Grid {
    int step = 4, w = 0, h = 0;
    std::vector<float> rx, ry, rz;  // unit view-space ray through each sample's pixel centre, row-major
    std::vector<float> front;       // nearest depth (view-space -z, nm) at each ray
};

Grid make_grid(const View& v, int step) {
    Grid g;
    g.step = std::max(1, step);
    g.w = (v.width + g.step - 1) / g.step, g.h = (v.height + g.step - 1) / g.step;
    const size_t n = static_cast<size_t>(g.w) * static_cast<size_t>(g.h);
    g.rx.resize(n), g.ry.resize(n), g.rz.resize(n);
    g.front.assign(n, kMiss);
    const float p0 = v.proj[0], p5 = v.proj[5], p8 = v.proj[8], p9 = v.proj[9];
    for (int j = 0; j < g.h; ++j)
        for (int i = 0; i < g.w; ++i) {
            // The ray through the sample's pixel centre, as sprite.frag makes it from gl_FragCoord.
            const float nx = (static_cast<float>(i * g.step + g.step / 2) + 0.5f) / static_cast<float>(v.width) * 2 - 1;
            const float ny = (static_cast<float>(j * g.step + g.step / 2) + 0.5f) / static_cast<float>(v.height) * 2 - 1;
            const float x = (nx + p8) / p0, y = (ny + p9) / p5, len = std::sqrt(x * x + y * y + 1);
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(g.w) + static_cast<size_t>(i);
            g.rx[k] = x / len, g.ry[k] = y / len, g.rz[k] = -1 / len;
        }
    return g;
}

// Depth (view-space -z) where ray k meets the sphere as sphere_shade.glsl
// draws it (the cut face on the near plane where the section cuts it), or kMiss.
float hit(const Grid& g, size_t k, const Disc& d, float near_nm) {
    const float b = g.rx[k] * d.x + g.ry[k] * d.y + g.rz[k] * d.z;
    const float h = b * b - (d.x * d.x + d.y * d.y + d.z * d.z) + d.r * d.r;
    if (h < 0) return kMiss;
    const float s = std::sqrt(h), depth = (b - s) * -g.rz[k];
    if (depth >= near_nm) return depth;
    return (b + s) * -g.rz[k] < near_nm ? kMiss : near_nm;
}

// Whether the sphere is the front one, or within `slack_nm` of it, at some
// ray it meets; true too when it meets none (it cannot be judged).
bool seen_at_front(const Grid& g, const Disc& d, float near_nm, double slack_nm) {
    const auto slack = static_cast<float>(slack_nm);
    bool met = false;
    for (int y = d.j0; y <= d.j1; ++y)
        for (int x = d.i0; x <= d.i1; ++x) {
            const size_t k = static_cast<size_t>(y) * static_cast<size_t>(g.w) + static_cast<size_t>(x);
            const float z = hit(g, k, d, near_nm);
            if (z == kMiss) continue;
            if (z <= g.front[k] + slack) return true;
            met = true;
        }
    return !met;
}

// The sample box of the sphere's silhouette (template.vert's point_sprite:
// per axis, the tangents from the eye). Keep: not wholly in front of the
// eye, or on screen between the rays (kept, hiding nothing); Off: wholly
// off screen (the GL draws nothing of it).
enum class Box { Rays, Keep, Off };
Box sample_box(const View& v, const Grid& g, Disc& d) {
    const float dist = -d.z;
    float lo[2], hi[2];
    for (int a = 0; a < 2; ++a) {
        const float c = a == 0 ? d.x : d.y, t = std::sqrt(std::max(c * c + dist * dist - d.r * d.r, 0.0f));
        const float den0 = dist * t + d.r * c, den1 = dist * t - d.r * c;
        if (t <= 0 || den0 <= 0 || den1 <= 0) return Box::Keep;
        const float s = a == 0 ? v.proj[0] : v.proj[5], shift = a == 0 ? v.proj[8] : v.proj[9];
        const float size = static_cast<float>(a == 0 ? v.width : v.height);
        const float l = (c * t - d.r * dist) / den0 * s - shift, u = (c * t + d.r * dist) / den1 * s - shift;
        if (u < -1 || l > 1) return Box::Off;
        // To the sample index whose pixel centre i * step + step / 2 + 0.5 lies in [l, u] (in pixels).
        const float off = static_cast<float>(g.step / 2) + 0.5f;
        lo[a] = std::ceil(((l * 0.5f + 0.5f) * size - off) / static_cast<float>(g.step));
        hi[a] = std::floor(((u * 0.5f + 0.5f) * size - off) / static_cast<float>(g.step));
    }
    d.i0 = static_cast<int>(std::max(lo[0], 0.0f)), d.i1 = static_cast<int>(std::min(hi[0], static_cast<float>(g.w - 1)));
    d.j0 = static_cast<int>(std::max(lo[1], 0.0f)), d.j1 = static_cast<int>(std::min(hi[1], static_cast<float>(g.h - 1)));
    return d.i0 <= d.i1 && d.j0 <= d.j1 ? Box::Rays : Box::Keep;
}

// The near fade of impostor.glsl: full size from near_fade[1] on, none nearer than near_fade[0].
float near_fade_scale(const View& v, float dist_to_surface) {
    if (v.near_fade_nm[1] <= 0) return 1;
    const float t = std::clamp((dist_to_surface - v.near_fade_nm[0]) / (v.near_fade_nm[1] - v.near_fade_nm[0]), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

}  // namespace

SeenNow seen_now(const View& v, const std::vector<TemplateItem>& table, uint32_t count, double median_radius_nm,
                 const std::vector<NucleosomeInstance>& instances, const std::vector<uint32_t>& candidates,
                 const ViewSets* sets, const std::vector<int32_t>& view_set, const SeenNowParams& p) {
    SeenNow out;
    count = std::min<uint32_t>({count, static_cast<uint32_t>(table.size()), 65536u});
    if (count == 0 || v.width < 1 || v.height < 1 || p.sample_px < 1) return out;
    Grid g = make_grid(v, p.sample_px);
    const auto near_nm = static_cast<float>(v.near_nm), far_nm = static_cast<float>(v.far_nm);
    // Instances whose median sphere spans enough rays to be judged.
    const double px_per_rad = double{v.proj[5]} * v.height * 0.5;  // pixels per unit of (size / distance)
    std::vector<uint32_t> judged;
    for (uint32_t k : candidates) {
        if (k >= instances.size()) continue;
        const NucleosomeInstance& n = instances[k];
        const double w[3] = {n.pos[0] - v.origin[0], n.pos[1] - v.origin[1], n.pos[2] - v.origin[2]};
        const double dist = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (dist > 0 && 2 * median_radius_nm / dist * px_per_rad >= p.min_samples_across * p.sample_px) judged.push_back(k);
    }
    if (judged.empty()) return out;
    std::sort(judged.begin(), judged.end());
    // Every drawn sphere of the judged instances in view space; those no ray can judge are kept outright.
    std::vector<Disc> discs;
    std::vector<std::vector<uint16_t>> kept(judged.size());
    for (uint32_t j = 0; j < judged.size(); ++j) {
        const NucleosomeInstance& n = instances[judged[j]];
        const float* V = v.view.data();
        const float w[3] = {static_cast<float>(n.pos[0] - v.origin[0]), static_cast<float>(n.pos[1] - v.origin[1]),
                            static_cast<float>(n.pos[2] - v.origin[2])};
        float m[3][3], t[3];
        for (int i = 0; i < 3; ++i) {
            t[i] = V[i] * w[0] + V[4 + i] * w[1] + V[8 + i] * w[2];
            for (int c = 0; c < 3; ++c) m[i][c] = V[i] * n.rot[c] + V[4 + i] * n.rot[3 + c] + V[8 + i] * n.rot[6 + c];
        }
        const int32_t set = sets && judged[j] < view_set.size() ? view_set[judged[j]] : -1;
        const uint32_t size = set >= 0 ? static_cast<uint32_t>(sets->set_size(set)) : count;
        const uint32_t first = set >= 0 ? sets->offsets[static_cast<size_t>(set)] : 0;
        for (uint32_t q = 0; q < size; ++q) {
            const uint32_t item = set >= 0 ? sets->items[first + q] : q;
            if (item >= count) continue;
            const TemplateItem& it = table[item];
            Disc d{};
            d.x = m[0][0] * it.x + m[0][1] * it.y + m[0][2] * it.z + t[0];
            d.y = m[1][0] * it.x + m[1][1] * it.y + m[1][2] * it.z + t[1];
            d.z = m[2][0] * it.x + m[2][1] * it.y + m[2][2] * it.z + t[2];
            const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
            d.r = it.r * near_fade_scale(v, len - it.r);
            // impostor_culled: not drawn at all.
            if (d.r <= 0 || -d.z + d.r < near_nm || -d.z - d.r > far_nm || len <= d.r * 1.001f) continue;
            d.list = j, d.item = static_cast<uint16_t>(item);
            const Box box = sample_box(v, g, d);
            if (box == Box::Rays) discs.push_back(d);
            else if (box == Box::Keep) kept[j].push_back(d.item);
        }
    }
    // The front at every ray (each thread its band of rows), then the
    // spheres at or within the slack of it somewhere (each its share).
    const size_t threads = worker_count(kThreads);
    for_chunks(static_cast<size_t>(g.h), threads, [&](size_t, size_t row0, size_t row1) {
        for (const Disc& d : discs)
            for (int y = std::max(d.j0, static_cast<int>(row0)); y <= std::min(d.j1, static_cast<int>(row1) - 1); ++y)
                for (int x = d.i0; x <= d.i1; ++x) {
                    const size_t k = static_cast<size_t>(y) * static_cast<size_t>(g.w) + static_cast<size_t>(x);
                    g.front[k] = std::min(g.front[k], hit(g, k, d, near_nm));
                }
    });
    const double spacing_per_nm = 2 * v.tan_half_y / v.height * g.step;  // ray spacing (nm) per nm of depth
    std::vector<uint8_t> seen(discs.size(), 0);
    for_chunks(discs.size(), threads, [&](size_t, size_t from, size_t to) {
        for (size_t q = from; q < to; ++q)
            seen[q] = seen_at_front(g, discs[q], near_nm, p.depth_slack_nm + spacing_per_nm * std::max(-discs[q].z, near_nm)) ? 1 : 0;
    });
    for (size_t q = 0; q < discs.size(); ++q)
        if (seen[q]) kept[discs[q].list].push_back(discs[q].item);
    for (uint32_t j = 0; j < judged.size(); ++j) {
        std::sort(kept[j].begin(), kept[j].end());
        out.instance.push_back(judged[j]);
        out.items.insert(out.items.end(), kept[j].begin(), kept[j].end());
        out.offsets.push_back(static_cast<uint32_t>(out.items.size()));
    }
    return out;
}

}  // namespace st::frame
