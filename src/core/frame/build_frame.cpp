// build_frame: what each layer of a plan draws in a viewport. Sphere layers
// become culled runs of cached instance blocks; template layers become the
// visible nucleosomes of the focus strand with its cached molecular data.
#include "core/frame/build_frame.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstring>
#include <limits>
#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/frame/colours.hpp"
#include "core/frame/culler.hpp"
#include "core/frame/mask_cull.hpp"
#include "core/frame/occlusion.hpp"
#include "core/frame/seen_now.hpp"
#include "core/frame/view_sets.hpp"
#include "core/molecule/template.hpp"

namespace st::frame {
namespace {

// Elements of at least this radius on screen (px) take the quarter-resolution
// AO target: their occlusion is smooth, and it costs a quarter.
constexpr double kQuarterAoElementPx = 16;

uint64_t bits(float f) {
    uint32_t u = 0;
    std::memcpy(&u, &f, 4);
    return u;
}

// Identity of a genome's content for cache keys (a new genome at the same
// address must not hit the old genome's entries).
uint64_t genome_key(const Genome& g) {
    uint64_t k = cache_key({reinterpret_cast<uintptr_t>(&g), g.chromosomes.size(), static_cast<uint64_t>(g.level_count)});
    for (int l = 0; l < g.level_count; ++l) {
        const Level& lv = g.levels[l];
        const Vec3 a = lv.pos.empty() ? Vec3{} : lv.pos.front(), b = lv.pos.empty() ? Vec3{} : lv.pos.back();
        k = cache_key({k, lv.size(), bits(a.x), bits(a.y), bits(a.z), bits(b.x), bits(b.y), bits(b.z)});
    }
    return k;
}

uint64_t template_key(const molecule::NucleosomeTemplate& t) {
    const Vec3 a = t.dna_atoms.empty() ? Vec3{} : t.dna_atoms.front().pos;
    return cache_key({reinterpret_cast<uintptr_t>(&t), t.nucleotides.size(), t.dna_atoms.size(), t.protein_atoms.size(),
                      bits(a.x), bits(a.y), bits(a.z), bits(t.radius)});
}

// How this frame colours instances: the chromosomes' entries, or the
// overlay's track bins per level (made on demand and cached) and highlights.
struct Colours {
    const Genome& g;
    FrameCache& cache;
    uint64_t gk = 0;
    bool by_loci = false;
    const Overlay* overlay = nullptr;  // null when inactive
    uint64_t overlay_key = 0;
    HighlightIndex highlights;
    mutable std::array<std::shared_ptr<const track::LevelBins>, kLevelCount> bins;

    std::shared_ptr<const track::LevelBins> bins_of(LevelId l) const {
        if (!overlay || !overlay->track || !g.has(l)) return nullptr;
        auto& b = bins[static_cast<size_t>(l)];
        if (!b) {
            const uint64_t key = cache_key({gk, static_cast<uint64_t>(l), overlay->track->identity, overlay->scale_key(), 0x42494e53ull});  // "BINS"
            b = cache.get<track::LevelBins>(key, [&] { return track::bin_level(g, l, *overlay->track, overlay->scale, kTrackBins); });
        }
        return b;
    }
    ElementColour of(LevelId l) const {
        return {g, l, by_loci, overlay != nullptr, bins_of(l).get(), highlights.empty() ? nullptr : &highlights};
    }
};

InstanceBlock make_block(const Genome& g, LevelId l, Range r, const ElementColour& colour, uint64_t key) {
    InstanceBlock b;
    b.key = key;
    b.level = l;
    b.range = r;
    const Level& lv = g.level(l);
    b.items.resize(r.size());
    for (uint32_t i = r.begin; i < r.end; ++i) {
        const Vec3 p = lv.pos[i];
        b.items[i - r.begin] = {p.x, p.y, p.z, lv.radius_of(i), l == LevelId::Chromosome ? i : lv.parent[i], colour(i)};
    }
    return b;
}

// One sphere per histone chain: at its atoms' centroid, of the chain's
// volume (kHeavyAtomVolumeNm3 per heavy atom), so the eight spheres make a
// core of the octamer's size, not of its tails' reach.
constexpr double kHeavyAtomVolumeNm3 = 0.018;
std::vector<TemplateItem> histone_cores(const molecule::NucleosomeTemplate& t) {
    struct Sum {
        double x = 0, y = 0, z = 0;
        size_t n = 0;
    };
    std::vector<Sum> sums;
    for (const auto& a : t.protein_atoms) {
        if (a.chain >= sums.size()) sums.resize(a.chain + 1u);
        Sum& s = sums[a.chain];
        s.x += a.pos.x, s.y += a.pos.y, s.z += a.pos.z;
        ++s.n;
    }
    std::vector<TemplateItem> out;
    for (size_t k = 0; k < sums.size(); ++k) {
        const Sum& s = sums[k];
        if (s.n == 0) continue;
        const double n = static_cast<double>(s.n);
        const double r = std::cbrt(3 * n * kHeavyAtomVolumeNm3 / (4 * M_PI));
        out.push_back({static_cast<float>(s.x / n), static_cast<float>(s.y / n), static_cast<float>(s.z / n), static_cast<float>(r), 0.f,
                       -1.f - static_cast<float>(k), 5.f, 0.f});
    }
    return out;
}

// The coarse table of tt's nucleotides (its coarse_count set): of each
// strand, the middle nucleotide of every kCoarseStride, its radius grown to
// their volume; then the histone cores as they are.
std::vector<TemplateItem> coarse_nucleotides(TemplateTables& tt) {
    std::vector<TemplateItem> out;
    const float grow = std::cbrt(static_cast<float>(kCoarseStride));
    for (const auto& [begin, end] : {std::pair{0u, tt.first_strand}, std::pair{tt.first_strand, tt.nucleotide_count}})
        for (uint32_t i = begin; i < end; i += kCoarseStride) {
            TemplateItem n = tt.nucleotides[std::min(end - 1, i + kCoarseStride / 2)];
            n.r *= grow;
            out.push_back(n);
        }
    tt.coarse_count = static_cast<uint32_t>(out.size());
    out.insert(out.end(), tt.nucleotides.begin() + tt.nucleotide_count, tt.nucleotides.end());
    return out;
}

TemplateTables make_tables(const molecule::NucleosomeTemplate& t, uint64_t key) {
    TemplateTables tt;
    tt.key = key;
    tt.radius = t.radius;
    auto code = [](char b) { return static_cast<float>(molecule::base_code(b)); };
    for (size_t i = 0; i < t.nucleotides.size(); ++i) {
        const auto& n = t.nucleotides[i];
        tt.nucleotides.push_back({n.pos.x, n.pos.y, n.pos.z, n.radius, static_cast<float>(kDnaMeanColour), static_cast<float>(i), code(n.base), 0.f});
        tt.nucleotide_strand.push_back(n.strand);
        if (n.strand == 0) tt.first_strand = static_cast<uint32_t>(i + 1);
    }
    tt.nucleotide_count = static_cast<uint32_t>(tt.nucleotides.size());
    for (const TemplateItem& core : histone_cores(t)) tt.nucleotides.push_back(core);
    tt.cores = static_cast<uint32_t>(tt.nucleotides.size()) - tt.nucleotide_count;
    for (const auto& a : t.dna_atoms)
        tt.atoms.push_back({a.pos.x, a.pos.y, a.pos.z, a.radius, static_cast<float>(element_colour_index(a.element)),
                            static_cast<float>(a.nucleotide), code(t.nucleotides[a.nucleotide].base), static_cast<float>(a.element)});
    tt.dna_atoms = static_cast<uint32_t>(tt.atoms.size());
    for (const auto& a : t.protein_atoms)
        tt.atoms.push_back({a.pos.x, a.pos.y, a.pos.z, a.radius, static_cast<float>(element_colour_index(a.element)),
                            -1.f - static_cast<float>(a.chain), 5.f, static_cast<float>(a.element)});
    tt.coarse = coarse_nucleotides(tt);
    for (const auto& n : tt.nucleotides) tt.largest_nucleotide = std::max(tt.largest_nucleotide, n.r);
    for (const auto& n : tt.coarse) tt.largest_coarse = std::max(tt.largest_coarse, n.r);
    for (const auto& a : tt.atoms) tt.largest_atom = std::max(tt.largest_atom, a.r);
    auto median_radius = [](const std::vector<TemplateItem>& items) {
        std::vector<float> r;
        for (const auto& it : items) r.push_back(it.r);
        if (r.empty()) return 0.f;
        std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
        return r[r.size() / 2];
    };
    tt.median_nucleotide = median_radius(tt.nucleotides);
    tt.median_atom = median_radius(tt.atoms);
    tt.median_coarse = median_radius(tt.coarse);
    // Each run's bounding sphere: about its atoms' mean centre.
    for (size_t b = 0; b < tt.atoms.size(); b += TemplateTables::kClusterItems) {
        const size_t e = std::min(tt.atoms.size(), b + TemplateTables::kClusterItems);
        double m[3] = {0, 0, 0};
        for (size_t i = b; i < e; ++i) m[0] += tt.atoms[i].x, m[1] += tt.atoms[i].y, m[2] += tt.atoms[i].z;
        for (double& c : m) c /= static_cast<double>(e - b);
        double r = 0;
        for (size_t i = b; i < e; ++i) {
            const double d[3] = {tt.atoms[i].x - m[0], tt.atoms[i].y - m[1], tt.atoms[i].z - m[2]};
            r = std::max(r, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + tt.atoms[i].r);
        }
        tt.atom_clusters.push_back({static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2]), static_cast<float>(r * 1.0001)});
    }
    return tt;
}

StrandData make_strand(const Genome& g, Range r, const molecule::NucleosomeTemplate& t, const SequenceSource* seq,
                       const ElementColour& colour, uint64_t key) {
    StrandData s;
    s.key = key;
    s.nucleosomes = r;
    const auto frames = molecule::nucleosome_frames(g, r, t);
    s.rotations.reserve(frames.size());
    for (const auto& f : frames) {
        std::array<float, 9> m{};
        std::copy(std::begin(f.m), std::end(f.m), m.begin());
        s.rotations.push_back(m);
    }
    s.bases = molecule::strand_bases(g, r, t, seq);
    s.links.key = cache_key({key, 0x4c494e4bull});  // "LINK"
    s.links.level = LevelId::Nucleosome;
    for (const auto& l : molecule::linker_dna(g, r, frames, t, seq))
        s.links.items.push_back({l.pos.x, l.pos.y, l.pos.z, l.radius, l.nucleosome,
                                 colour(l.nucleosome) | (uint32_t{l.base} << kColourBaseShift)});
    s.links.range = {0, static_cast<uint32_t>(s.links.items.size())};
    // The coarse block keeps the radius: the spheres are 0.34 nm apart and
    // 1 nm in radius, so every third still overlaps its neighbours.
    s.coarse_links.key = cache_key({key, 0x434c4e4bull});  // "CLNK"
    s.coarse_links.level = LevelId::Nucleosome;
    const auto n = static_cast<uint32_t>(s.links.items.size());
    for (uint32_t i = 0; i < n; i += kCoarseStride) s.coarse_links.items.push_back(s.links.items[std::min(n - 1, i + 1)]);
    s.coarse_links.range = {0, static_cast<uint32_t>(s.coarse_links.items.size())};
    return s;
}

Ao choose_ao(const plan::Layer& l, const scale::ScaleParams& p, const View& v) {
    Ao ao;
    ao.enabled = l.flatten < 1.0f && p.ssao_strength > 0;
    ao.radius_nm = l.ssao_radius_nm;
    ao.samples = static_cast<int>(p.ssao_samples);
    ao.strength = static_cast<float>(std::min(1.0, p.ssao_strength));
    const double view_height_nm = 2 * v.focus_distance_nm * v.tan_half_y;
    const double element_nm = l.ssao_radius_nm / std::max(p.ssao_radius, 1e-3);
    const double element_px = view_height_nm > 0 ? element_nm / view_height_nm * v.height : 0;
    ao.divisor = element_px >= kQuarterAoElementPx ? 4 : 2;
    return ao;
}

Layer base_layer(const plan::Layer& pl, const scale::ScaleParams& p, const View& v, bool track) {
    Layer l;
    l.semantic = pl.semantic;
    l.level = pl.instances;
    l.is_template = pl.needs_template;
    l.colouring = static_cast<Colouring>(pl.colouring);
    l.colouring_to = static_cast<Colouring>(pl.colouring_to);
    l.colour_mix = pl.colour_mix;
    // A track colours what the chromosomes' colours would.
    if (track && l.colouring == Colouring::Chromosome) l.colouring = Colouring::Track;
    if (track && l.colouring_to == Colouring::Chromosome) l.colouring_to = Colouring::Track;
    if (!pl.highlight.empty()) l.highlight = pl.highlight.front();
    l.highlight_amount = pl.highlight_amount;
    l.opacity = pl.opacity;
    l.mask_strength = pl.mask_strength;
    l.flatten = pl.flatten;
    l.depth_flatten = pl.flatten;
    l.outline = pl.outline;
    l.ao = choose_ao(pl, p, v);
    return l;
}

void add_sphere_layer(const Genome& g, const plan::Layer& pl, const Colours& colours, const Frustum& fr, uint64_t gk, FrameCache& cache,
                      Layer& l, std::vector<PickEntry>& picks) {
    PixelRect screen;
    for (const Range& scope : pl.ranges) {
        if (scope.size() == 0) continue;
        const uint64_t key = cache_key({gk, static_cast<uint64_t>(pl.instances), scope.begin, scope.end, colours.by_loci ? 1u : 0u,
                                        colours.overlay_key});
        SphereDraw d;
        d.block = cache.get<InstanceBlock>(key, [&] { return make_block(g, pl.instances, scope, colours.of(pl.instances), key); });
        d.runs = visible_runs(g, pl.instances, scope, fr, &d.run_largest_px, &screen);
        d.id_base = scope.begin;
        d.mask = pl.mask_by_parent ? MaskId::Parent : MaskId::Self;
        d.fade = {scope, static_cast<float>(pl.fade_ends)};
        PickEntry e;
        e.kind = PickEntry::Kind::Element;
        e.first_id = scope.begin;
        e.count = scope.size();
        e.level = pl.instances;
        e.element_base = scope.begin;
        picks.push_back(e);
        l.spheres.push_back(std::move(d));
    }
    l.screen = screen;
}

std::shared_ptr<const TemplateTables> tables_for(const Assets& a, FrameCache& cache) {
    const molecule::NucleosomeTemplate& t = *a.nucleosome_template;
    const uint64_t tk = template_key(t);
    return cache.get<TemplateTables>(tk, [&] { return make_tables(t, tk); });
}

// The molecular data of the strand of nucleosomes r, made once and cached.
std::shared_ptr<const StrandData> strand_for(const Genome& g, Range r, const Colours& colours, const Assets& a, uint64_t gk,
                                             FrameCache& cache) {
    const molecule::NucleosomeTemplate& t = *a.nucleosome_template;
    const uint64_t seq_key = a.sequence ? cache_key({std::hash<std::string>{}(a.sequence->id())}) : 0;
    const uint64_t sk = cache_key({gk, template_key(t), seq_key, r.begin, r.end, colours.by_loci ? 1u : 0u, colours.overlay_key});
    return cache.get<StrandData>(sk, [&] { return make_strand(g, r, t, a.sequence, colours.of(LevelId::Nucleosome), sk); });
}

// The camera moved sideways onto the focus nucleosome's frontmost nucleotide
// (seen along the focus's line of sight), by the plan's onto_nucleotide.
plan::Camera onto_nucleotide(const Genome& g, const plan::RenderPlan& plan, const Colours& colours, const Assets& a,
                             uint64_t gk, FrameCache& cache) {
    plan::Camera cam = plan.camera;
    const plan::Focus& f = plan.focus;
    if (cam.onto_nucleotide <= 0 || !f.nucleosome || !a.nucleosome_template) return cam;
    const plan::Layer* tl = nullptr;
    for (const auto& l : plan.layers)
        if (l.needs_template && !l.ranges.empty() && *f.nucleosome >= l.ranges[0].begin && *f.nucleosome < l.ranges[0].end) tl = &l;
    if (!tl) return cam;
    const auto tables = tables_for(a, cache);
    const auto strand = strand_for(g, tl->ranges[0], colours, a, gk, cache);
    const auto& m = strand->rotations[*f.nucleosome - strand->nucleosomes.begin];
    // Frontmost as the camera looks (its direction is fixed from the
    // nucleosomes level on, for a given azimuth and elevation). Only the
    // template's nucleotides: the histone cores follow them in the table.
    const glm::dvec3 c(f.nucleosome_point.x, f.nucleosome_point.y, f.nucleosome_point.z);
    const glm::dvec3 view(cam.eye.x - cam.target.x, cam.eye.y - cam.target.y, cam.eye.z - cam.target.z);
    if (glm::length(view) <= 0) return cam;
    const glm::dvec3 u = glm::normalize(view);
    const glm::dmat3 rot = glm::transpose(glm::dmat3(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]));  // m is row-major
    double best = -std::numeric_limits<double>::infinity();
    glm::dvec3 d(0);
    for (uint32_t i = 0; i < tables->nucleotide_count; ++i) {
        const TemplateItem& n = tables->nucleotides[i];
        const glm::dvec3 off = rot * glm::dvec3(n.x, n.y, n.z);
        if (glm::dot(off, u) > best) best = glm::dot(off, u), d = off;
    }
    // Only the part across the line of sight: the distance stays the scale's.
    const glm::dvec3 shift = (d - glm::dot(d, u) * u) * static_cast<double>(cam.onto_nucleotide);
    cam.target = {cam.target.x + shift.x, cam.target.y + shift.y, cam.target.z + shift.z};
    cam.eye = {cam.eye.x + shift.x, cam.eye.y + shift.y, cam.eye.z + shift.z};
    return cam;
}

// The runs of linker spheres in view, each with a bound on its spheres'
// size on screen (so that the renderer draws them as point sprites, one
// vertex each, where they fit one), and the screen rectangle extended.
// With `far`: only sphere k whose far[k / group] is `want`.
std::vector<Range> linker_runs(const InstanceBlock& links, const Frustum& fr, std::vector<float>& largest_px, PixelRect& screen,
                               const std::vector<uint8_t>* far = nullptr, uint32_t group = 1, uint8_t want = 0) {
    std::vector<Range> runs;
    for (uint32_t k = 0; k < links.items.size(); ++k) {
        if (far && (*far)[k / group] != want) continue;
        const SphereInstance& s = links.items[k];
        if (!fr.intersects({s.x, s.y, s.z}, s.r)) continue;
        fr.extend(screen, {s.x, s.y, s.z}, s.r);
        const auto px = static_cast<float>(std::min(1e30, fr.largest_px({s.x, s.y, s.z}, s.r, s.r)));
        const uint32_t id = links.range.begin + k;
        if (!runs.empty() && runs.back().end == id) {
            runs.back().end = id + 1;
            largest_px.back() = std::max(largest_px.back(), px);
        } else {
            runs.push_back({id, id + 1});
            largest_px.push_back(px);
        }
    }
    return runs;
}

// The occlusion phases of a template draw (TemplateDraw::occlusion_phases):
// the first holds the nearest instances until their silhouettes' boxes add
// up to the screen rectangle they span together; each later phase is
// kOcclusionPhaseGrowth times as many instances as all before it, so that
// each is tested against a depth that covers more. None for a draw under
// kOcclusionMinSpheres (frame.hpp).
constexpr double kOcclusionPhaseGrowth = 3;

std::vector<uint32_t> occlusion_phases(const TemplateDraw& d, const Frustum& fr, const Array<Vec3>& pos, double radius) {
    const auto n = static_cast<uint32_t>(d.visible.size());
    if (uint64_t{d.items} * n < kOcclusionMinSpheres || n < 2) return {};
    PixelRect all;
    std::vector<long long> area(n);
    for (uint32_t k = 0; k < n; ++k) {
        PixelRect box;
        fr.extend(box, pos[d.visible[k].nucleosome], radius);
        fr.extend(all, pos[d.visible[k].nucleosome], radius);
        area[k] = box.area();
    }
    uint32_t first = 0;
    for (long long sum = 0; first < n && sum < all.area();) sum += area[first++];
    if (first >= n) return {};
    std::vector<uint32_t> ends{first};
    while (ends.back() < n)
        ends.push_back(std::min<uint32_t>(n, std::max(ends.back() + 1, static_cast<uint32_t>(ends.back() * kOcclusionPhaseGrowth))));
    return ends;
}

// Tags that make a view set's cache key from its table's (TemplateDraw::view_sets).
constexpr uint64_t kViewSetTag[3] = {0x56534e55ull, 0x5653434full, 0x5653414dull};  // "VSNU", "VSCO", "VSAM"

// Whether an instance lies in its strand's faded ends (dithered: what lies
// behind it shows through).
bool in_end_fade(const TemplateDraw& d, const NucleosomeInstance& n) {
    if (d.fade.ends <= 0) return false;
    const double from_start = static_cast<double>(n.nucleosome) - d.fade.scope.begin, to_end = static_cast<double>(d.fade.scope.end) - 1 - n.nucleosome;
    return std::min(from_start, to_end) < d.fade.ends;
}

// The view sets of a template draw: each instance seen whole and opaque
// (not in the end fade, no histones half faded, not near the eye) whose
// every ray from the eye lies in one set's cone is drawn from that set.
void assign_view_sets(TemplateDraw& d, const View& v, FrameCache& cache) {
    if (d.visible.empty() || (d.histone_alpha > 0 && d.histone_alpha < 1)) return;
    const TemplateTables& tt = *d.tables;
    const uint64_t key = cache_key({tt.key, kViewSetTag[d.atoms ? 2 : d.coarse ? 1 : 0], d.items});
    // Made once per machine where the cache has a store (0.6 s for the atoms on this project's VM), else once per run;
    // stored under the hash of the spheres they are of.
    auto sets = cache.get<ViewSets>(key, [&] {
        const auto& table = tt.table(d.atoms, d.coarse);
        const uint64_t content = view_sets_key(table, d.items);
        const std::string name = fmt::format("viewsets-{:016x}.bin", content);
        PersistentStore* store = cache.store();
        if (store)
            if (auto bytes = store->load(name))
                if (auto stored = decode_view_sets(*bytes, content)) return std::move(*stored);
        ViewSets made = make_view_sets(table, d.items, ViewSetParams{}, content);
        if (store) store->save(name, encode(made));
        return made;
    });
    if (sets->empty()) return;
    d.view_set.assign(d.visible.size(), -1);
    bool any = false;
    const double clear_nm = std::max(v.near_nm, double{v.near_fade_nm[1]});  // nearer, spheres are cut or shrunk
    for (size_t k = 0; k < d.visible.size(); ++k) {
        const NucleosomeInstance& n = d.visible[k];
        if (in_end_fade(d, n)) continue;
        const double w[3] = {n.pos[0] - v.origin[0], n.pos[1] - v.origin[1], n.pos[2] - v.origin[2]};
        const double dist = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (dist - tt.radius <= clear_nm) continue;
        // Into the template's frame: the transpose of the row-major template-to-world rotation.
        Vec3 dir;
        float* t = &dir.x;
        for (int j = 0; j < 3; ++j)
            t[j] = static_cast<float>((n.rot[j] * w[0] + n.rot[3 + j] * w[1] + n.rot[6 + j] * w[2]) / dist);
        d.view_set[k] = sets->find(dir, std::asin(tt.radius / dist));
        any = any || d.view_set[k] >= 0;
    }
    if (any) d.view_sets = sets;
    else d.view_set.clear();
}

// The per-frame visible items of the opaque instances nearest the eye
// (TemplateDraw::seen_instance): those whose spheres are large on screen.
void assign_seen_now(TemplateDraw& d, const View& v) {
    if (!d.atoms || d.visible.empty() || (d.histone_alpha > 0 && d.histone_alpha < 1)) return;
    std::vector<uint32_t> candidates;
    for (uint32_t k = 0; k < d.visible.size(); ++k)
        if (!in_end_fade(d, d.visible[k])) candidates.push_back(k);
    const TemplateTables& tt = *d.tables;
    SeenNow s = seen_now(v, tt.table(d.atoms, d.coarse), d.items, tt.median_atom, d.visible, candidates, d.view_sets.get(), d.view_set);
    d.seen_instance = std::move(s.instance);
    d.seen_offsets = std::move(s.offsets);
    d.seen_items = std::move(s.items);
    if (d.seen_instance.empty()) d.seen_offsets.clear();
}

// A template layer; coarse_ok: its nucleotides may be drawn from the coarse
// table (no layer's atoms are masked by them).
void add_template_layer(const Genome& g, const plan::Layer& pl, const scale::ScaleParams& p, const Colours& colours, const Assets& a,
                        const View& view, const Frustum& fr, uint64_t gk, FrameCache& cache, bool coarse_ok, Layer& l, std::vector<PickEntry>& picks) {
    if (pl.ranges.empty() || pl.ranges[0].size() == 0) return;
    const Range r = pl.ranges[0];
    const ElementColour colour = colours.of(LevelId::Nucleosome);
    auto tables = tables_for(a, cache);
    auto strand = strand_for(g, r, colours, a, gk, cache);

    TemplateDraw d;
    d.tables = tables;
    d.strand = strand;
    d.atoms = pl.source == scale::DataSource::Atom;
    // The histones: a fading option at every template level (their chain
    // cores with the nucleotides, their atoms with the DNA's).
    const bool histones = p.histones > 0;
    d.histone_alpha = static_cast<float>(p.histones);
    const uint32_t nucleotide_items = tables->nucleotide_count + (histones ? tables->cores : 0);
    d.items = d.atoms ? (histones ? static_cast<uint32_t>(tables->atoms.size()) : tables->dna_atoms) : nucleotide_items;
    d.parent_items = nucleotide_items;
    d.mask = d.atoms && pl.mask_layer >= 0 ? MaskId::Nucleotide : MaskId::Nucleosome;
    d.fade = {r, static_cast<float>(pl.fade_ends)};
    const auto& pos = g.level(LevelId::Nucleosome).pos;
    // Nearest first (largest on screen), so that the renderer's quads for
    // spheres too large for a point sprite take a prefix of the instances,
    // and its quads for spheres too small for sprites to pay a suffix.
    struct Seen {
        float typical;  // the median atom's (or nucleotide's) size on screen
        uint32_t i;
    };
    std::vector<Seen> seen;
    const double median = d.atoms ? tables->median_atom : tables->median_nucleotide;
    PixelRect screen;
    for (uint32_t i = r.begin; i < r.end; ++i)
        if (fr.intersects(pos[i], tables->radius)) {
            seen.push_back({static_cast<float>(std::min(1e30, fr.axis_px(pos[i], median))), i});
            fr.extend(screen, pos[i], tables->radius);
        }
    std::stable_sort(seen.begin(), seen.end(), [](const Seen& x, const Seen& y) { return x.typical > y.typical; });
    // Atoms under --atom-lod pixels on screen: their nucleosome is drawn from
    // the nucleotide table instead (one sphere per nucleotide, in the DNA's
    // averaged element colour; 300 spheres for 12,000), the suffix of the list.
    // Nucleotides under --nucleotide-lod pixels: from the coarse table (a
    // third of the spheres), the suffix of that.
    auto first_under = [&](size_t from, double radius, double px) {
        const double per_typical = radius / median;  // sizes on screen scale with the radius
        return static_cast<size_t>(std::find_if(seen.begin() + static_cast<long>(from), seen.end(),
                                                [&](const Seen& v) { return v.typical * per_typical < px; }) - seen.begin());
    };
    const size_t atoms_end = d.atoms ? first_under(0, tables->median_atom, p.atom_lod_px) : 0;
    const size_t coarse_from = coarse_ok && p.nucleotide_lod_px > 0
                                   ? first_under(atoms_end, tables->median_nucleotide, p.nucleotide_lod_px)
                                   : seen.size();
    auto fill = [&](TemplateDraw& t, size_t from, size_t to) {
        const double largest = t.atoms ? tables->largest_atom : t.coarse ? tables->largest_coarse : tables->largest_nucleotide;
        for (size_t k = from; k < to; ++k) {
            const uint32_t i = seen[k].i;
            NucleosomeInstance n{};
            n.pos[0] = pos[i].x, n.pos[1] = pos[i].y, n.pos[2] = pos[i].z;
            std::copy(strand->rotations[i - r.begin].begin(), strand->rotations[i - r.begin].end(), n.rot);
            n.nucleosome = i;
            n.colour = colour(i);
            t.visible.push_back(n);
            t.largest_px.push_back(static_cast<float>(std::min(1e30, fr.largest_px(pos[i], tables->radius, largest))));
        }
        // Rounding must not undo the order the renderer's spans rely on: raise
        // a bound to the one after it where needed (still a bound).
        for (size_t k = t.largest_px.size(); k-- > 1;) t.largest_px[k - 1] = std::max(t.largest_px[k - 1], t.largest_px[k]);
    };
    const TemplateDraw proto = d;  // before d's instances: the same tables, strand, mask and fade
    fill(d, 0, d.atoms ? atoms_end : coarse_from);
    d.occlusion_phases = occlusion_phases(d, fr, pos, tables->radius);
    PickEntry e;
    e.kind = PickEntry::Kind::TemplateItem;
    e.first_id = 0;
    e.count = r.size() * d.items;
    e.level = LevelId::Nucleosome;
    e.nucleosomes = r;
    e.items = d.items;
    e.atoms = d.atoms;
    e.tables = tables;
    e.strand = strand;
    picks.push_back(e);
    const uint32_t links_first = e.count;
    l.templates.push_back(std::move(d));
    uint32_t next_id = links_first + (pl.links ? static_cast<uint32_t>(strand->links.items.size()) : 0u);
    // The stand-ins: ids after the first draw's and the linkers', picked as nucleotides.
    auto add_stand_in = [&](bool coarse, size_t from, size_t to) {
        if (from >= to) return;
        TemplateDraw s = proto;
        s.atoms = false;
        s.coarse = coarse;
        s.items = coarse ? static_cast<uint32_t>(tables->coarse_count + (histones ? tables->cores : 0)) : nucleotide_items;
        s.id_base = next_id;
        fill(s, from, to);
        PickEntry se = e;
        se.first_id = next_id;
        se.items = s.items;
        se.count = r.size() * s.items;
        se.atoms = false;
        se.coarse = coarse;
        picks.push_back(se);
        next_id += se.count;
        l.templates.push_back(std::move(s));
    };
    if (proto.atoms) add_stand_in(false, atoms_end, coarse_from);
    add_stand_in(true, coarse_from, seen.size());
    if (pl.links && !strand->links.items.empty()) {
        // Linker DNA under --nucleotide-lod pixels: every kCoarseStride-th
        // sphere (coarse_links), a draw of its own with ids after the
        // stand-ins'; the groups of three at or over it as they are.
        const InstanceBlock& coarse = strand->coarse_links;
        std::vector<uint8_t> far;  // per group of three: under the size
        const bool split = coarse_ok && p.nucleotide_lod_px > 0 && !coarse.items.empty();
        if (split)
            for (const SphereInstance& c : coarse.items) far.push_back(fr.axis_px({c.x, c.y, c.z}, c.r) < p.nucleotide_lod_px ? 1 : 0);
        // Linker DNA: spheres after the template's ids, masked by the nucleosome they leave.
        auto add_links = [&](const InstanceBlock& block, bool is_coarse, uint32_t first_id) {
            SphereDraw s;
            s.block = std::shared_ptr<const InstanceBlock>(strand, &block);
            s.runs = linker_runs(block, fr, s.run_largest_px, screen, split ? &far : nullptr, is_coarse ? 1 : kCoarseStride, is_coarse ? 1 : 0);
            s.id_base = first_id;
            s.mask = MaskId::Parent;
            s.alpha = pl.links_opacity;
            s.by_base = true;
            s.fade = {r, static_cast<float>(pl.fade_ends)};  // with the strand's ends
            s.fade_by_parent = true;
            PickEntry le;
            le.kind = PickEntry::Kind::Linker;
            le.first_id = first_id;
            le.count = block.range.size();
            le.level = LevelId::Nucleosome;
            le.coarse = is_coarse;
            le.strand = strand;
            le.tables = tables;
            picks.push_back(le);
            l.spheres.push_back(std::move(s));
        };
        add_links(strand->links, false, links_first);
        if (split) add_links(coarse, true, next_id);
    }
    for (TemplateDraw& t : l.templates) {
        assign_view_sets(t, view, cache);
        assign_seen_now(t, view);
    }
    l.screen = screen;
}

// The track as the legend shows it: at the level of the layer this point
// of the journey shows, else of the last layer coloured by the track;
// nullopt when no layer is.
std::optional<TrackShown> track_shown(const Frame& f, const plan::RenderPlan& plan, const Overlay& o, const Colours& colours) {
    const Layer* chosen = nullptr;
    for (const Layer& l : f.layers)
        if ((l.colouring == Colouring::Track || l.colouring_to == Colouring::Track) && (!chosen || chosen->semantic != plan.level))
            chosen = &l;
    if (!chosen) return std::nullopt;
    TrackShown t;
    t.name = o.track->name;
    t.unit = o.track->unit;
    t.source = o.track->source;
    t.colour_map = o.colour_map;
    t.colours = o.track->kind == track::TrackKind::Colours;
    t.scale = o.scale;
    t.level = chosen->level;
    if (auto b = colours.bins_of(chosen->level)) {
        t.lo = b->lo, t.hi = b->hi;
        t.covered = b->covered;
        t.elements = b->bin.size();
    }
    return t;
}

// No later layer's atoms are masked by plan layer i's nucleotides (their mask
// ids are those of the full nucleotide table).
bool masks_no_atoms(const plan::RenderPlan& plan, size_t i) {
    for (const plan::Layer& l : plan.layers)
        if (l.mask_layer == static_cast<int>(i) && l.needs_template && l.source == scale::DataSource::Atom) return false;
    return true;
}

}  // namespace

uint64_t Layer::instances() const {
    uint64_t n = 0;
    for (const auto& s : spheres)
        for (const Range& r : s.runs) n += r.size();
    for (const auto& t : templates) n += uint64_t{t.items} * t.visible.size();
    return n;
}

uint64_t Frame::instances() const {
    uint64_t n = 0;
    for (const auto& l : layers) n += l.instances();
    return n;
}

View make_view(const plan::Camera& cam, Viewport vp) {
    if (vp.width < 1 || vp.height < 1) throw std::invalid_argument("viewport of zero size");
    View v;
    v.origin[0] = cam.eye.x, v.origin[1] = cam.eye.y, v.origin[2] = cam.eye.z;
    const glm::dvec3 eye(cam.eye.x, cam.eye.y, cam.eye.z), target(cam.target.x, cam.target.y, cam.target.z),
        up(cam.up.x, cam.up.y, cam.up.z);
    const glm::mat4 view(glm::lookAt(glm::dvec3(0), target - eye, up));
    const double aspect = static_cast<double>(vp.width) / vp.height;
    const glm::mat4 proj = glm::perspective(glm::radians(static_cast<float>(cam.fov_deg)), static_cast<float>(aspect),
                                            static_cast<float>(cam.near_nm), static_cast<float>(cam.far_nm));
    std::memcpy(v.view.data(), &view[0][0], sizeof(float) * 16);
    std::memcpy(v.proj.data(), &proj[0][0], sizeof(float) * 16);
    v.near_nm = cam.near_nm;
    v.far_nm = cam.far_nm;
    v.fov_y_deg = cam.fov_deg;
    v.tan_half_y = std::tan(glm::radians(cam.fov_deg) / 2);
    v.tan_half_x = v.tan_half_y * aspect;
    v.focus_distance_nm = cam.distance_nm;
    v.near_fade_nm[0] = static_cast<float>(cam.near_fade_nm[0]);
    v.near_fade_nm[1] = static_cast<float>(cam.near_fade_nm[1]);
    v.width = vp.width;
    v.height = vp.height;
    return v;
}

Frame build_frame(const Genome& g, const plan::RenderPlan& plan, const scale::ScaleParams& params, const Assets& assets,
                  Viewport viewport, FrameCache& cache) {
    Frame f;
    const uint64_t gk = genome_key(g);
    const Overlay* overlay = assets.overlay && assets.overlay->active() ? assets.overlay : nullptr;
    Colours colours{g, cache, gk, params.loci_colouring > 0.5, overlay, overlay ? overlay->key() : 0, highlight_index(g, overlay), {}};
    f.view = make_view(onto_nucleotide(g, plan, colours, assets, gk, cache), viewport);
    f.theme = make_theme(g, overlay);
    if (assets.nucleosome_template) {
        // What a nucleotide standing in for its sub-pixel atoms looks like: its atoms' colours averaged.
        const auto tables = tables_for(assets, cache);
        Rgb sum;
        for (uint32_t k = 0; k < tables->dna_atoms; ++k) {
            const Rgb& c = f.theme.elements[static_cast<size_t>(tables->atoms[k].colour)];
            sum.r += c.r, sum.g += c.g, sum.b += c.b;
        }
        if (tables->dna_atoms > 0) {
            const auto n = static_cast<float>(tables->dna_atoms);
            f.theme.elements[kDnaMeanColour] = {sum.r / n, sum.g / n, sum.b / n};
        }
    }
    f.notes = plan.notes;
    f.generated = plan.generated;
    const bool track = overlay && overlay->track;
    if (track)
        if (auto note = track::unmatched_note(g, *overlay->track); !note.empty()) f.notes.push_back(note);
    if (overlay)
        for (const auto& h : overlay->highlights) f.highlights.push_back(h.label);
    const Frustum frustum(f.view);
    std::vector<int> index_of(plan.layers.size(), -1);  // plan layer -> frame layer
    for (size_t i = 0; i < plan.layers.size(); ++i) {
        const plan::Layer& pl = plan.layers[i];
        if (pl.needs_template && !assets.nucleosome_template) {
            f.notes.push_back(fmt::format("{}: not drawn, needs the nucleosome template", scale::info(pl.semantic).name));
            continue;
        }
        Layer l = base_layer(pl, params, f.view, track);
        if (l.colouring == Colouring::Track || l.colouring_to == Colouring::Track)
            if (auto b = colours.bins_of(l.level)) l.track_lo = b->lo, l.track_hi = b->hi;
        if (pl.mask_layer >= 0 && pl.mask_layer < static_cast<int>(i)) l.masked_by = index_of[static_cast<size_t>(pl.mask_layer)];
        std::vector<PickEntry> picks;
        if (pl.needs_template) add_template_layer(g, pl, params, colours, assets, f.view, frustum, gk, cache, masks_no_atoms(plan, i), l, picks);
        else {
            add_sphere_layer(g, pl, colours, frustum, gk, cache, l, picks);
            cull_occluded(f.view, l);
        }
        l.mask_cull = culls_by_mask(l);
        l.plan_layer = static_cast<int>(i);
        set_highlight_ids(l);
        index_of[i] = static_cast<int>(f.layers.size());
        f.layers.push_back(std::move(l));
        f.pick_table.push_back(std::move(picks));
    }
    if (track) f.track = track_shown(f, plan, *overlay, colours);
    return f;
}

void set_highlight_ids(Layer& l) {
    l.highlight_ids.clear();
    const Range h = l.highlight;
    if (h.size() == 0 || l.highlight_amount <= 0) return;
    auto add = [&](uint32_t begin, uint32_t end) {
        if (begin >= end) return;
        if (!l.highlight_ids.empty() && l.highlight_ids.back().end == begin) l.highlight_ids.back().end = end;
        else if (l.highlight_ids.size() < kMaxHighlightRanges) l.highlight_ids.push_back({begin, end});
    };
    for (const TemplateDraw& d : l.templates) {
        // Item k of the scope's nucleosome n writes id_base + (n - scope.begin) * items + k.
        const Range scope = d.strand->nucleosomes;
        const uint32_t b = std::max(h.begin, scope.begin), e = std::min(h.end, scope.end);
        if (b < e) add(d.id_base + (b - scope.begin) * d.items, d.id_base + (e - scope.begin) * d.items);
    }
    for (const SphereDraw& d : l.spheres) {
        const InstanceBlock& block = *d.block;
        if (d.fade_by_parent) {
            // Linker DNA: highlighted with the nucleosome it leaves (its parent).
            for (uint32_t k = 0; k < block.items.size(); ++k) {
                const uint32_t n = block.items[k].parent;
                if (n < h.begin || n >= h.end) continue;
                uint32_t e = k + 1;
                while (e < block.items.size() && block.items[e].parent >= h.begin && block.items[e].parent < h.end) ++e;
                add(d.id_base + k, d.id_base + e);
                k = e;
            }
            continue;
        }
        // A genome level: item i of the block is element block.range.begin + i, id id_base + i.
        const uint32_t b = std::max(h.begin, block.range.begin), e = std::min(h.end, block.range.end);
        if (b < e) add(d.id_base + (b - block.range.begin), d.id_base + (e - block.range.begin));
    }
}

void set_highlight(Frame& f, const plan::RenderPlan& plan) {
    for (Layer& l : f.layers) {
        if (l.plan_layer < 0 || static_cast<size_t>(l.plan_layer) >= plan.layers.size()) continue;
        const plan::Layer& pl = plan.layers[static_cast<size_t>(l.plan_layer)];
        l.highlight = pl.highlight.empty() ? Range{} : pl.highlight.front();
        l.highlight_amount = pl.highlight_amount;
        set_highlight_ids(l);
    }
}

}  // namespace st::frame
