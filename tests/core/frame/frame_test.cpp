// The frame layer without GL: culling against each plane of the view, runs
// split by the view, colours per level and copy, mask targets, the pick
// table at all eight levels, the cache's byte limit, and resizes.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

#include "core/frame/build_frame.hpp"
#include "core/frame/caption.hpp"
#include "core/frame/colours.hpp"
#include "core/frame/culler.hpp"
#include "core/frame/frame_json.hpp"
#include "core/frame/pick.hpp"
#include "core/io/native.hpp"
#include "core/molecule/template.hpp"
#include "core/synth/generator.hpp"
#include "../mini_genome.hpp"

using namespace st;
using frame::MaskId;
using frame::PickResult;

namespace {

using test::mini;

// A camera at the origin looking down -z with a 90 degree field of view:
// the side planes are |x| = z and |y| = z (square viewport).
frame::View simple_view(int w = 100, int h = 100) {
    plan::Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.up = {0, 1, 0};
    c.fov_deg = 90;
    c.near_nm = 10;
    c.far_nm = 1000;
    c.distance_nm = 100;
    return frame::make_view(c, {w, h});
}

// One chromosome, three loci far apart (at x = -3000 and 3000 nm on the x
// axis, the middle one 2000 nm above it), two fibers each.
Genome row_of_loci() {
    Genome g;
    g.level_count = 3;
    g.chromosomes = {{"chr1", Copy::Maternal, 0, 6000}};
    Level& c = g.levels[0];
    c.pos = {{0, 0, -500}};
    c.radius = {4000};
    c.start = {0};
    Level& l = g.levels[1];
    l.pos = {{-3000, 0, -500}, {0, 2000, -500}, {3000, 0, -500}};
    l.uniform_radius = 100;
    l.start = {0, 2000, 4000};
    l.parent = {0, 0, 0};
    Level& f = g.levels[2];
    f.pos = {{-3050, 0, -500}, {-2950, 0, -500}, {-50, 2000, -500}, {50, 2000, -500}, {2950, 0, -500}, {3050, 0, -500}};
    f.uniform_radius = 50;
    f.start = {0, 1000, 2000, 3000, 4000, 5000};
    f.parent = {0, 0, 1, 1, 2, 2};
    EXPECT_EQ(finish_levels(g), "");
    compute_bounds(g);
    return g;
}

struct Journey {
    scale::ScaleParams p;
    plan::Focus focus = plan::resolve_focus(mini(), plan::parse_focus("chr7"), p);
    frame::FrameCache cache;
    frame::Assets assets{&molecule::builtin_template(), nullptr};
    frame::Frame at(double s, frame::Viewport vp = {320, 180}) {
        return frame::build_frame(mini(), plan::build_plan(mini(), s, 0, focus, p), p, assets, vp, cache);
    }
};

// The pixel ids a layer would have written for one of its instances.
frame::PixelIds ids_for(const frame::Frame& f, size_t layer, uint32_t own, uint32_t mask) {
    frame::PixelIds ids(f.layers.size(), {frame::kNoId, frame::kNoId});
    ids[layer] = {own, mask};
    return ids;
}

}  // namespace

TEST(Culler, SphereJustInsideOrOutsideEachPlane) {
    const frame::Frustum f(simple_view());
    const double r = 5, z = -500;  // side planes at |x| = |y| = 500 here
    const double in = 500 + r * std::sqrt(2.0) - 0.5, out = 500 + r * std::sqrt(2.0) + 0.5;
    for (int axis = 0; axis < 2; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            Vec3 a{0, 0, static_cast<float>(z)}, b = a;
            (axis == 0 ? a.x : a.y) = static_cast<float>(sign * in);
            (axis == 0 ? b.x : b.y) = static_cast<float>(sign * out);
            EXPECT_TRUE(f.intersects(a, r)) << "axis " << axis << " sign " << sign;
            EXPECT_FALSE(f.intersects(b, r)) << "axis " << axis << " sign " << sign;
        }
    EXPECT_TRUE(f.intersects({0, 0, -(10 - 4.5f)}, r));    // reaches past the near plane
    EXPECT_FALSE(f.intersects({0, 0, -(10 - 5.5f)}, r));   // wholly in front of it
    EXPECT_TRUE(f.intersects({0, 0, -(1000 + 4.5f)}, r));  // reaches before the far plane
    EXPECT_FALSE(f.intersects({0, 0, -(1000 + 5.5f)}, r)); // wholly behind it
    EXPECT_FALSE(f.intersects({0, 0, 100}, r));            // behind the camera
}

TEST(Culler, LargestOnScreenBoundsEverySphereInside) {
    // 100x100 pixels, 90 degrees: a unit of tan(angle) is 50 pixels. The
    // bound holds for a sphere anywhere inside the bounding sphere, and is
    // not wildly loose: a 1 nm sphere 100 nm ahead is 1 pixel across on the
    // axis; the bound takes the view's corner (three times as wide at 54.7
    // degrees off axis), doubles it for a sprite grown at the edge and adds
    // the sprite's 2-pixel margin: 8.1.
    const frame::Frustum f(simple_view());
    const double bound = 10, sphere = 1;
    const Vec3 centre{30, -20, -100};
    const double px = f.largest_px(centre, bound, sphere);
    for (int k = 0; k < 200; ++k) {
        const double a = k * 2.399963, b = std::acos(1 - 2 * (k + 0.5) / 200);  // Fibonacci sphere
        const Vec3 p{centre.x + static_cast<float>((bound - sphere) * std::sin(b) * std::cos(a)),
                     centre.y + static_cast<float>((bound - sphere) * std::sin(b) * std::sin(a)),
                     centre.z + static_cast<float>((bound - sphere) * std::cos(b))};
        // Exact extent of the silhouette along x and y (tangents from the eye).
        for (int axis = 0; axis < 2; ++axis) {
            const double u = axis == 0 ? p.x : p.y, d = -p.z, t = std::sqrt(u * u + d * d - sphere * sphere);
            const double ext = (u * t + sphere * d) / (d * t - sphere * u) - (u * t - sphere * d) / (d * t + sphere * u);
            EXPECT_LE(ext * 50, px);
        }
    }
    EXPECT_LT(f.largest_px({0, 0, -100}, 0, 1), 8.5);
    EXPECT_GT(f.largest_px({0, 0, -100}, 0, 1), 1.0);
    EXPECT_TRUE(std::isinf(f.largest_px({0, 0, -5}, 6, 1)));  // may reach the eye
}

TEST(Culler, EachRunsSizeBoundHoldsForEverySphereInIt) {
    // The renderer draws a run as point sprites when its bound fits one: the
    // bound (from the parents' bounding spheres) must hold for each sphere.
    const Genome& g = mini();
    const plan::Focus focus = plan::resolve_focus(g, plan::parse_focus("chr7"), {});
    for (double s : {1.0, 2.0, 3.0, 4.0}) {
        const auto p = plan::build_plan(g, s, 0, focus, {});
        const frame::Frustum f(frame::make_view(p.camera, {320, 180}));
        const LevelId l = s < 3 ? LevelId::Fiber : LevelId::Nucleosome;
        const Range scope{0, static_cast<uint32_t>(g.level(l).size())};
        std::vector<float> bound;
        const auto runs = frame::visible_runs(g, l, scope, f, &bound);
        ASSERT_EQ(runs.size(), bound.size());
        ASSERT_FALSE(runs.empty());
        size_t small = 0;
        for (size_t k = 0; k < runs.size(); ++k) {
            for (uint32_t i = runs[k].begin; i < runs[k].end; i += 7) {
                const double r = g.level(l).radius_of(i);
                EXPECT_LE(f.largest_px(g.level(l).pos[i], r, r), bound[k] * (1 + 1e-6)) << "scale " << s << " run " << k;
            }
            small += bound[k] < 128;
        }
        EXPECT_GT(small, 0u) << "scale " << s;  // not every bound infinite: most runs can be sprites
    }
    EXPECT_TRUE(frame::visible_runs(g, LevelId::Fiber, {0, 0}, frame::Frustum(simple_view()), nullptr).empty());
}

TEST(Culler, FlatArraysGiveTheSameAnswers) {
    const frame::Frustum f(simple_view());
    const std::vector<Vec3> c = {{0, 0, -100}, {0, 0, 100}, {400, 0, -500}, {600, 0, -500}};
    std::vector<uint8_t> out;
    f.test(c.data(), nullptr, 5.0f, c.size(), out);
    EXPECT_EQ(out, (std::vector<uint8_t>{1, 0, 1, 0}));
}

TEST(Culler, RunsAreSplitByTheView) {
    const Genome g = row_of_loci();
    auto camera = [](double y, double fov) {
        plan::Camera c;
        c.eye = {0, y, 5000};
        c.target = {0, y, -500};
        c.up = {0, 1, 0};
        c.fov_deg = fov;
        c.near_nm = 10;
        c.far_nm = 20000;
        c.distance_nm = 5500;
        return c;
    };
    auto runs = [&](const plan::Camera& c, frame::Viewport vp) {
        return frame::visible_runs(g, LevelId::Fiber, {0, 6}, frame::Frustum(frame::make_view(c, vp)));
    };
    // Wide view: all six fibers in one run.
    const auto all = runs(camera(1000, 90), {100, 100});
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].begin, 0u);
    EXPECT_EQ(all[0].end, 6u);
    // Narrow view on the middle locus: its two fibers only.
    const auto mid = runs(camera(2000, 5), {100, 100});
    ASSERT_EQ(mid.size(), 1u);
    EXPECT_EQ(mid[0].begin, 2u);
    EXPECT_EQ(mid[0].end, 4u);
    // A wide strip through the outer loci, below the middle one: two runs, split by the view.
    const auto split = runs(camera(0, 5), {400, 20});
    ASSERT_EQ(split.size(), 2u);
    EXPECT_EQ(split[0].begin, 0u);
    EXPECT_EQ(split[0].end, 2u);
    EXPECT_EQ(split[1].begin, 4u);
    EXPECT_EQ(split[1].end, 6u);
}

TEST(Frame, ColoursPerLevelAndCopy) {
    Journey j;
    const frame::Frame nucleus = j.at(0);
    ASSERT_EQ(nucleus.layers.size(), 1u);
    EXPECT_EQ(nucleus.layers[0].colouring, frame::Colouring::Single);
    EXPECT_TRUE(nucleus.layers[0].outline);
    const frame::Frame loci = j.at(1);
    EXPECT_EQ(loci.layers[0].colouring, frame::Colouring::Chromosome);
    // The palette follows the chromosome index: copies share the hue, the second is darker.
    const Genome& g = mini();
    ASSERT_EQ(loci.theme.palette.size(), 2 * g.chromosomes.size());
    const auto a = find_chromosome(g, "chr7", 0), b = find_chromosome(g, "chr7", 1);
    ASSERT_TRUE(a && b);
    const frame::Rgb ca = loci.theme.palette[2 * *a], cb = loci.theme.palette[2 * *b];
    EXPECT_NEAR(cb.r / ca.r, 0.82, 1e-4);
    EXPECT_NEAR(cb.g / ca.g, 0.82, 1e-4);
    EXPECT_NE(loci.theme.palette[2 * *find_chromosome(g, "chr1")].g, ca.g);
    // Each instance carries its chromosome's palette index.
    const auto& d = loci.layers[0].spheres.at(0);
    for (uint32_t i = d.block->range.begin; i < d.block->range.end; i += 97)
        EXPECT_EQ(d.block->items[i - d.block->range.begin].colour, 2 * chromosome_of(g, LevelId::Locus, i));
    // Nucleotide colours from the nucleotides level, element colours at the atoms.
    EXPECT_EQ(j.at(5).layers[0].colouring, frame::Colouring::Nucleotide);
    EXPECT_EQ(j.at(7).layers[0].colouring, frame::Colouring::Element);
    const frame::Frame mid = j.at(6.55);
    EXPECT_EQ(mid.layers[0].colouring_to, frame::Colouring::Element);
    EXPECT_GT(mid.layers[0].colour_mix, 0.0f);
    // The highlight of the next focus: the focus chromosome's loci at the chromosome level.
    const Range chr7 = descendants(g, LevelId::Chromosome, j.focus.chromosome, LevelId::Locus);
    EXPECT_EQ(loci.layers[0].highlight.begin, chr7.begin);
    EXPECT_EQ(loci.layers[0].highlight.end, chr7.end);
}

TEST(Frame, ColourByLociShadesAlternateLoci) {
    Journey j;
    const Genome& g = mini();
    j.p.loci_colouring = 1;
    for (double s : {1.0, 3.0}) {
        const frame::Frame f = j.at(s);
        const auto& d = f.layers[0].spheres.at(0);
        const LevelId l = d.block->level;
        size_t shaded = 0;
        for (uint32_t i = d.block->range.begin; i < d.block->range.end; i += 7) {
            const uint32_t locus = ancestor(g, l, i, LevelId::Locus);
            const uint32_t c = d.block->items[i - d.block->range.begin].colour;
            EXPECT_EQ(c / 2, chromosome_of(g, l, i));
            EXPECT_EQ(c % 2, locus % 2);
            shaded += c % 2;
        }
        EXPECT_GT(shaded, 0u);
        // The two shades of a chromosome differ but keep its hue's order of channels.
        const frame::Rgb a = f.theme.palette[0], b = f.theme.palette[1];
        EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.05f);
        EXPECT_EQ(a.r > a.g, b.r > b.g);
    }
    // Off by default: one colour per chromosome.
    Journey k;
    const frame::Frame plain = k.at(1);
    for (const auto& it : plain.layers[0].spheres.at(0).block->items) EXPECT_EQ(it.colour % 2, 0u);
}

TEST(Frame, MaskTargetsAreExplicitLayerIndices) {
    Journey j;
    const frame::Frame emb = j.at(0.5);
    ASSERT_EQ(emb.layers.size(), 2u);
    EXPECT_EQ(emb.layers[0].masked_by, -1);
    EXPECT_EQ(emb.layers[1].masked_by, 0);
    EXPECT_EQ(emb.layers[1].spheres[0].mask, MaskId::Parent);
    const frame::Frame to_template = j.at(3.5);
    ASSERT_EQ(to_template.layers.size(), 2u);
    EXPECT_TRUE(to_template.layers[1].is_template);
    EXPECT_EQ(to_template.layers[1].masked_by, 0);
    EXPECT_EQ(to_template.layers[1].templates[0].mask, MaskId::Nucleosome);
    const frame::Frame to_atoms = j.at(5.5);
    ASSERT_EQ(to_atoms.layers.size(), 2u);
    EXPECT_EQ(to_atoms.layers[1].templates[0].mask, MaskId::Nucleotide);
    EXPECT_TRUE(to_atoms.layers[1].templates[0].atoms);
    // Without a template the molecular layers are left out, with a note,
    // and nothing is masked by a layer that is not there.
    j.assets.nucleosome_template = nullptr;
    const frame::Frame none = j.at(3.5);
    ASSERT_EQ(none.layers.size(), 1u);
    EXPECT_FALSE(none.notes.empty());
    const frame::Frame atoms = j.at(5.5);
    EXPECT_TRUE(atoms.layers.empty());
}

TEST(Frame, DepthFlattensWithTheColours) {
    // A layer's depth flattens as its shading does (frame::Layer::
    // depth_flatten = flatten): a level by itself keeps the spheres' depth,
    // the parent of every transition, wholly flat there, is drawn as discs
    // at their centres' depth, and mid-flattening is in between.
    Journey j;
    for (double s : {0.0, 1.0, 3.0, 5.0, 7.0}) {
        const frame::Frame f = j.at(s);
        for (const auto& l : f.layers) EXPECT_EQ(l.depth_flatten, 0.f) << s;
    }
    for (double s : {0.5, 1.5, 2.5, 3.5, 5.5}) {
        const frame::Frame f = j.at(s);
        ASSERT_EQ(f.layers.size(), 2u) << s;
        EXPECT_EQ(f.layers[0].depth_flatten, 1.f) << s;
        EXPECT_EQ(f.layers[1].depth_flatten, 0.f) << s;
    }
    const frame::Frame mid = j.at(0.5 * (j.p.flatten_begin + j.p.flatten_end));
    ASSERT_FALSE(mid.layers.empty());
    EXPECT_GT(mid.layers[0].depth_flatten, 0.f);
    EXPECT_LT(mid.layers[0].depth_flatten, 1.f);
    EXPECT_EQ(mid.layers[0].depth_flatten, mid.layers[0].flatten);
    EXPECT_NE(frame::to_json(j.at(0.5), mini()).find("\"depth_flatten\": 1.0"), std::string::npos);
}

TEST(Frame, HistonesAndAoFollowTheLevel) {
    Journey j;
    const auto& t = molecule::builtin_template();
    const frame::Frame atoms = j.at(7);
    EXPECT_EQ(atoms.layers[0].templates[0].items, t.dna_atoms.size() + t.protein_atoms.size());
    j.p.histones = 0;
    EXPECT_EQ(j.at(7).layers[0].templates[0].items, t.dna_atoms.size());
    EXPECT_EQ(j.at(6).layers[0].templates[0].items, t.dna_atoms.size());
    EXPECT_EQ(j.at(4).layers[0].templates[0].items, t.nucleotides.size());
    // With the histones on (the default), the nucleotide levels draw one
    // core per histone chain after the nucleotides, the atom levels every
    // histone atom from nucleotides-detail on (no pop halfway to the atoms).
    Journey h;
    const frame::Frame f4 = h.at(4);
    const frame::TemplateDraw& n4 = f4.layers[0].templates[0];
    ASSERT_EQ(n4.tables->cores, 8u);  // 1AOI: chains A-H
    EXPECT_EQ(n4.items, t.nucleotides.size() + 8u);
    EXPECT_EQ(n4.histone_alpha, 1.0f);
    for (uint32_t k = 0; k < 8; ++k) {
        const frame::TemplateItem& c = n4.tables->nucleotides[n4.tables->nucleotide_count + k];
        EXPECT_EQ(c.nucleotide, -1.0f - static_cast<float>(k));
        EXPECT_GT(c.r, 1.0f);  // a chain of 100-135 residues: a sphere of about 1.5 nm
        EXPECT_LT(c.r, 2.5f);
        EXPECT_LT(std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z), 4.0f);  // inside the DNA's superhelix
    }
    EXPECT_EQ(h.at(6).layers[0].templates[0].items, t.dna_atoms.size() + t.protein_atoms.size());
    EXPECT_EQ(h.at(6).layers[0].templates[0].parent_items, t.nucleotides.size() + 8u);
    h.p.histones = 0.5;  // a fading option
    EXPECT_EQ(h.at(5).layers[0].templates[0].histone_alpha, 0.5f);
    // A flat layer has no AO; the AO radius is in nm.
    Journey k;
    const frame::Frame flat = k.at(0.9);
    EXPECT_FALSE(flat.layers[0].ao.enabled);
    EXPECT_TRUE(flat.layers[1].ao.enabled);
    EXPECT_GT(flat.layers[1].ao.radius_nm, 0.0f);
}

TEST(Frame, PickTableAtAllEightLevels) {
    Journey j;
    const Genome& g = mini();
    const auto& t = molecule::builtin_template();
    const LevelId sphere_level[4] = {LevelId::Chromosome, LevelId::Locus, LevelId::Fiber, LevelId::Nucleosome};
    for (int s = 0; s < 8; ++s) {
        SCOPED_TRACE(s);
        const frame::Frame f = j.at(s);
        ASSERT_EQ(f.layers.size(), 1u);
        const frame::Layer& l = f.layers[0];
        if (s < 4) {
            const auto& d = l.spheres.at(0);
            ASSERT_FALSE(d.runs.empty());
            const uint32_t e = d.runs.back().end - 1;
            const PickResult r = frame::resolve_pick(g, f, ids_for(f, 0, d.id_base + (e - d.block->range.begin), 0));
            EXPECT_EQ(r.what, PickResult::What::Element);
            EXPECT_EQ(r.level, sphere_level[s]);
            EXPECT_EQ(r.element, e);
            EXPECT_EQ(r.chromosome, chromosome_of(g, sphere_level[s], e));
            EXPECT_EQ(r.bp, genomic_range(g, sphere_level[s], e).begin);
            continue;
        }
        const auto& d = l.templates.at(0);
        ASSERT_FALSE(d.visible.empty());
        const uint32_t nuc = d.visible.back().nucleosome;
        const uint32_t local = nuc - d.strand->nucleosomes.begin;
        // The last nucleotide or DNA atom of the template at that nucleosome
        // (the histones' spheres follow, tested below).
        const uint32_t item = (s < 6 ? d.tables->nucleotide_count : d.tables->dna_atoms) - 1;
        const PickResult r = frame::resolve_pick(g, f, ids_for(f, 0, local * d.items + item, nuc));
        EXPECT_EQ(r.level, LevelId::Nucleosome);
        EXPECT_EQ(r.element, nuc);
        EXPECT_EQ(r.chromosome, chromosome_of(g, LevelId::Nucleosome, nuc));
        const uint32_t start = genomic_range(g, LevelId::Nucleosome, nuc).begin;
        if (s < 6) {
            EXPECT_EQ(r.what, PickResult::What::Nucleotide);
            EXPECT_EQ(r.nucleotide, item);
            EXPECT_EQ(r.strand, t.nucleotides[item].strand);
            // The last nucleotide of the second chain pairs with the first chain's first base.
            EXPECT_EQ(r.bp, start);
        } else {
            EXPECT_EQ(r.what, PickResult::What::Atom);
            EXPECT_FALSE(r.histone);
            EXPECT_EQ(r.atom, item);
            EXPECT_EQ(r.nucleotide, t.dna_atoms[item].nucleotide);
            EXPECT_EQ(r.atomic_number, t.dna_atoms[item].element);
        }
        // The last sphere: the last histone chain's core at the nucleotide
        // levels, its last atom at the atom levels (histones are on by default).
        const PickResult h = frame::resolve_pick(g, f, ids_for(f, 0, local * d.items + d.items - 1, nuc));
        EXPECT_TRUE(h.histone);
        EXPECT_EQ(h.what, s < 6 ? PickResult::What::HistoneCore : PickResult::What::Atom);
        EXPECT_EQ(h.histone_chain, 7);  // 1AOI: eight histone chains, A-H
        EXPECT_EQ(h.nucleotide, frame::kNoId);
        EXPECT_EQ(h.bp, start);
        EXPECT_EQ(d.items, s < 6 ? d.tables->nucleotide_count + d.tables->cores : static_cast<uint32_t>(d.tables->atoms.size()));
        // The first nucleotide of the first chain is at the nucleosome's start.
        if (s == 5) {
            const PickResult first = frame::resolve_pick(g, f, ids_for(f, 0, local * d.items, nuc));
            EXPECT_EQ(first.bp, start);
            EXPECT_EQ(first.strand, 0);
            const PickResult tenth = frame::resolve_pick(g, f, ids_for(f, 0, local * d.items + 10, nuc));
            EXPECT_EQ(tenth.bp, start + 10);
        }
    }
    // Linker DNA at the nucleosomes level resolves to the nucleosome it leaves.
    const frame::Frame f = j.at(4);
    ASSERT_EQ(f.layers[0].spheres.size(), 1u);
    const auto& links = f.layers[0].spheres[0];
    // Its ends fade with the strand's: counted in nucleosomes, its parents.
    EXPECT_TRUE(links.fade_by_parent);
    EXPECT_GT(links.fade.ends, 0.0f);
    EXPECT_EQ(links.fade.ends, f.layers[0].templates[0].fade.ends);
    EXPECT_EQ(links.fade.scope.begin, f.layers[0].templates[0].strand->nucleosomes.begin);
    const auto& first_link = links.block->items[0];
    const PickResult r = frame::resolve_pick(g, f, ids_for(f, 0, links.id_base, first_link.parent));
    EXPECT_EQ(r.what, PickResult::What::Linker);
    EXPECT_EQ(r.element, first_link.parent);
    EXPECT_FALSE(frame::resolve_pick(g, f, ids_for(f, 0, frame::kNoId, 0)).hit());
}

TEST(Frame, PickChoosesTheLayerThatShows) {
    Journey j;
    const Genome& g = mini();
    const frame::Frame f = j.at(0.5);  // loci (layer 1) fading in over the flat nucleus (layer 0)
    ASSERT_EQ(f.layers.size(), 2u);
    const auto& loci = f.layers[1].spheres[0];
    const uint32_t locus = loci.runs.at(0).begin;
    const uint32_t chrom = chromosome_of(g, LevelId::Locus, locus);
    frame::PixelIds ids = {{chrom, chrom}, {locus, chrom}};
    // The loci are at opacity 0.5 here: at least half opaque, so the locus is picked.
    ASSERT_GE(f.layers[1].opacity, 0.5f);
    PickResult r = frame::resolve_pick(g, f, ids);
    EXPECT_EQ(r.layer, 1);
    EXPECT_EQ(r.level, LevelId::Locus);
    EXPECT_EQ(r.element, locus);
    // Over another chromosome of the nucleus the mask hides the locus: the chromosome is picked.
    ids[0] = {chrom + 1, chrom + 1};
    r = frame::resolve_pick(g, f, ids);
    EXPECT_EQ(r.layer, 0);
    EXPECT_EQ(r.element, chrom + 1);
    // Early in the fade-in the nucleus is what one sees.
    const frame::Frame early = j.at(0.35);
    ASSERT_EQ(early.layers.size(), 2u);
    ASSERT_LT(early.layers[1].opacity, 0.5f);
    r = frame::resolve_pick(g, early, {{chrom, chrom}, {locus, chrom}});
    EXPECT_EQ(r.layer, 0);
    EXPECT_EQ(r.level, LevelId::Chromosome);
}

TEST(FrameCache, EvictsLeastRecentlyUsedBeyondItsLimit) {
    struct Blob {
        size_t n;
        size_t bytes() const { return n; }
    };
    frame::FrameCache c(1000);
    auto a = c.get<Blob>(1, [] { return Blob{400}; });
    auto b = c.get<Blob>(2, [] { return Blob{400}; });
    EXPECT_EQ(c.bytes(), 800u);
    c.get<Blob>(1, [] { return Blob{0}; });  // a hit: 1 becomes the most recent
    EXPECT_EQ(c.hits(), 1u);
    c.get<Blob>(3, [] { return Blob{400}; });  // evicts 2, the least recent
    EXPECT_TRUE(c.contains(1));
    EXPECT_FALSE(c.contains(2));
    EXPECT_TRUE(c.contains(3));
    EXPECT_LE(c.bytes(), 1000u);
    auto big = c.get<Blob>(4, [] { return Blob{5000}; });  // larger than the limit: returned, not kept
    EXPECT_EQ(big->n, 5000u);
    EXPECT_FALSE(c.contains(4));
    EXPECT_EQ(b->n, 400u);  // an evicted entry lives on while a frame holds it
}

TEST(FrameCache, MovingTheFocusKeepsMemoryBounded) {
    // Strands all along chr7 at the atoms level: the cache never passes its limit.
    const Genome& g = mini();
    scale::ScaleParams p;
    frame::FrameCache cache(size_t{4} << 20);
    frame::Assets assets{&molecule::builtin_template(), nullptr};
    const auto c = *find_chromosome(g, "chr7");
    const Range r = genomic_range(g, LevelId::Chromosome, c);
    size_t peak = 0;
    for (int k = 0; k < 40; ++k) {
        plan::FocusSpec spec{"chr7", 0, static_cast<int64_t>(r.begin + (r.end - r.begin) * (k + 0.5) / 40)};
        const auto focus = plan::resolve_focus(g, spec, p);
        const frame::Frame f = frame::build_frame(g, plan::build_plan(g, 7, 0, focus, p), p, assets, {320, 180}, cache);
        ASSERT_EQ(f.layers.size(), 1u);
        peak = std::max(peak, cache.bytes());
    }
    EXPECT_LE(peak, cache.max_bytes());
    EXPECT_GT(cache.misses(), 20u);
}

// Drawing a genome loaded from a mapped native file reads its arrays where
// they lie: no frame of the journey copies one (st::Array's copy on write).
TEST(Frame, AMappedGenomeIsNeverCopied) {
    const std::string path = ::testing::TempDir() + "/frame_mapped.stg";
    io::write_native(mini(), path);
    const Genome g = io::read_native(path);
    ASSERT_TRUE(g.levels[3].pos.is_view());
    scale::ScaleParams p;
    const plan::Focus focus = plan::resolve_focus(g, plan::parse_focus("chr7"), p);
    frame::FrameCache cache;
    const frame::Assets assets{&molecule::builtin_template(), nullptr};
    const auto copies = detail::array_view_copies().load();
    size_t spheres = 0;
    for (double s = 0; s <= 7.0; s += 0.25) {
        const frame::Frame f = frame::build_frame(g, plan::build_plan(g, s, 0, focus, p), p, assets, {320, 180}, cache);
        for (const auto& l : f.layers) spheres += l.instances();
    }
    EXPECT_GT(spheres, 0u);
    EXPECT_EQ(detail::array_view_copies().load(), copies);
}

TEST(Frame, ResizeWithANewAspectRatio) {
    Journey j;
    const frame::Frame wide = j.at(2, {1280, 720});
    const frame::Frame tall = j.at(2, {720, 1280});
    EXPECT_EQ(wide.view.width, 1280);
    EXPECT_EQ(tall.view.height, 1280);
    EXPECT_NEAR(wide.view.tan_half_x / wide.view.tan_half_y, 1280.0 / 720.0, 1e-9);
    EXPECT_NEAR(tall.view.tan_half_x / tall.view.tan_half_y, 720.0 / 1280.0, 1e-9);
    EXPECT_NEAR(wide.view.proj[5], tall.view.proj[5], 1e-6);  // same vertical field of view
    EXPECT_NEAR(wide.view.proj[0] / tall.view.proj[0], (720.0 / 1280.0) / (1280.0 / 720.0), 1e-5);
    // A narrower view sees fewer fibers.
    EXPECT_LT(tall.instances(), wide.instances());
    EXPECT_THROW(j.at(2, {0, 10}), std::invalid_argument);
}

TEST(Frame, JsonSaysWhatIsDrawn) {
    Journey j;
    const frame::Frame f = j.at(4.0);
    const std::string s = frame::to_json(f, mini());
    EXPECT_NE(s.find("\"visible_nucleosomes\""), std::string::npos);
    EXPECT_NE(s.find("\"pick_table\""), std::string::npos);
    EXPECT_NE(s.find("\"masked_by\""), std::string::npos);
    EXPECT_NE(s.find("\"linker\""), std::string::npos);
}

TEST(Frame, FarNucleosomesOfTheAtomLayerAreDrawnAsTheirNucleotides) {
    // Atoms under --atom-lod pixels: the nucleosome is drawn from the
    // nucleotide table (its ids after the atom draw's, picked as
    // nucleotides), in the DNA's averaged element colour; the near ones keep
    // their atoms. At the default half pixel none of the mini genome's at
    // 1280x720; at the viewer's motion setting (3 px at 213x120) most.
    Journey j;
    const Genome& g = mini();
    const frame::Frame big = j.at(7.0, {1280, 720});
    ASSERT_EQ(big.layers.back().templates.size(), 1u);
    j.p.atom_lod_px = 3;
    const frame::Frame f = j.at(7.0, {213, 120});
    const frame::Layer& l = f.layers.back();
    ASSERT_EQ(l.templates.size(), 2u);
    const frame::TemplateDraw &atoms = l.templates[0], &lod = l.templates[1];
    EXPECT_TRUE(atoms.atoms);
    EXPECT_FALSE(lod.atoms);
    ASSERT_FALSE(atoms.visible.empty());  // the focus nucleosome keeps its atoms
    ASSERT_FALSE(lod.visible.empty());
    EXPECT_GT(lod.visible.size(), atoms.visible.size());
    EXPECT_EQ(big.layers.back().templates[0].visible.size(), atoms.visible.size() + lod.visible.size());
    const frame::Frustum fr(f.view);
    const float median_atom = atoms.tables->median_atom;
    for (const auto& n : atoms.visible) EXPECT_GE(fr.axis_px({n.pos[0], n.pos[1], n.pos[2]}, median_atom), 3 * (1 - 1e-6));
    for (const auto& n : lod.visible) EXPECT_LT(fr.axis_px({n.pos[0], n.pos[1], n.pos[2]}, median_atom), 3);
    EXPECT_EQ(lod.items, atoms.tables->nucleotide_count + atoms.tables->cores);
    EXPECT_GE(lod.id_base, atoms.id_base + atoms.fade.scope.size() * atoms.items);
    EXPECT_EQ(lod.mask, atoms.mask);
    EXPECT_TRUE(std::is_sorted(lod.largest_px.rbegin(), lod.largest_px.rend()));
    // A LOD id resolves to a nucleotide of its nucleosome.
    const uint32_t nuc = lod.visible.front().nucleosome;
    const uint32_t id = lod.id_base + (nuc - lod.fade.scope.begin) * lod.items + 3;
    const PickResult p = frame::resolve_pick(g, f, ids_for(f, f.layers.size() - 1, id, 0));
    EXPECT_EQ(p.what, PickResult::What::Nucleotide);
    EXPECT_EQ(p.element, nuc);
    EXPECT_EQ(p.nucleotide, 3u);
    // The stand-in colour is the DNA atoms' average: between the element colours.
    const frame::Rgb m = f.theme.elements[frame::kDnaMeanColour];
    EXPECT_GT(m.r, 0.4f);
    EXPECT_LT(m.b, 0.6f);
    EXPECT_GT(m.b, 0.1f);
}

TEST(Frame, FarNucleosomesUnderTheNucleotideLodUseTheCoarseTable) {
    // Nucleotides under --nucleotide-lod pixels (the viewers' motion frames):
    // the nucleosome is drawn from the coarse table, a third of the
    // nucleotides of each strand grown to their volume, then the histone
    // cores; ids after the full draw's and the linkers', picked as the
    // template nucleotide each stands for. Off by default: a full frame is
    // unchanged.
    Journey j;
    const Genome& g = mini();
    const frame::Frame full = j.at(4.0, {213, 120});
    ASSERT_EQ(full.layers.back().templates.size(), 1u);
    j.p.nucleotide_lod_px = 2;
    const frame::Frame f = j.at(4.0, {213, 120});
    const frame::Layer& l = f.layers.back();
    ASSERT_EQ(l.templates.size(), 2u);
    const frame::TemplateDraw &near = l.templates[0], &coarse = l.templates[1];
    EXPECT_FALSE(near.coarse);
    EXPECT_TRUE(coarse.coarse);
    EXPECT_FALSE(coarse.atoms);
    ASSERT_FALSE(coarse.visible.empty());
    EXPECT_EQ(full.layers.back().templates[0].visible.size(), near.visible.size() + coarse.visible.size());
    const auto& t = *coarse.tables;
    EXPECT_EQ(t.coarse_count, (t.first_strand + 2) / 3 + (t.nucleotide_count - t.first_strand + 2) / 3);
    EXPECT_EQ(coarse.items, t.coarse_count + t.cores);
    EXPECT_LT(coarse.items * 2, near.items);
    EXPECT_NEAR(t.median_coarse, t.median_nucleotide * std::cbrt(3.0), 0.05);
    const frame::Frustum fr(f.view);
    for (const auto& n : coarse.visible) EXPECT_LT(fr.axis_px({n.pos[0], n.pos[1], n.pos[2]}, t.median_nucleotide), 2);
    for (const auto& n : near.visible) EXPECT_GE(fr.axis_px({n.pos[0], n.pos[1], n.pos[2]}, t.median_nucleotide), 2 * (1 - 1e-6));
    EXPECT_GE(coarse.id_base, near.id_base + near.fade.scope.size() * near.items);
    // Coarse item 4 of the first strand stands for its nucleotide 13 (the middle of 12-14).
    const uint32_t nuc = coarse.visible.front().nucleosome;
    const uint32_t id = coarse.id_base + (nuc - coarse.fade.scope.begin) * coarse.items + 4;
    const PickResult p = frame::resolve_pick(g, f, ids_for(f, f.layers.size() - 1, id, 0));
    EXPECT_EQ(p.what, PickResult::What::Nucleotide);
    EXPECT_EQ(p.element, nuc);
    EXPECT_EQ(p.nucleotide, 13u);
    // Its last items are the histone cores.
    const PickResult core = frame::resolve_pick(g, f, ids_for(f, f.layers.size() - 1, id - 4 + t.coarse_count, 0));
    EXPECT_EQ(core.what, PickResult::What::HistoneCore);
    // An atom layer masked by a nucleotide layer keeps that layer's full
    // table (the atoms' mask ids are its nucleotides').
    size_t masked = 0;
    for (double s = 5.0; s <= 7.0; s += 0.1) {
        const frame::Frame fs = j.at(s, {213, 120});
        for (const frame::Layer& a : fs.layers)
            if (!a.templates.empty() && a.templates[0].atoms && a.masked_by >= 0) {
                ++masked;
                for (const auto& d : fs.layers[static_cast<size_t>(a.masked_by)].templates) EXPECT_FALSE(d.coarse) << s;
            }
    }
    EXPECT_GT(masked, 0u) << "some transition has atoms masked by nucleotides";
}

TEST(Frame, LinkerSpheresInViewAsRunsWithTheirSizeOnScreen) {
    // Linker DNA: only the runs in view, each with a bound on its spheres'
    // size on screen, so that the renderer draws them as point sprites.
    Journey j;
    const frame::Frame f = j.at(4.0, {320, 180});
    const frame::SphereDraw* links = nullptr;
    for (const auto& d : f.layers.back().spheres)
        if (d.mask == frame::MaskId::Parent) links = &d;
    ASSERT_NE(links, nullptr);
    ASSERT_FALSE(links->runs.empty());
    ASSERT_EQ(links->run_largest_px.size(), links->runs.size());
    const frame::Frustum fr(f.view);
    size_t in_view = 0;
    for (const auto& s : links->block->items) in_view += fr.intersects({s.x, s.y, s.z}, s.r) ? 1 : 0;
    size_t drawn = 0;
    for (size_t k = 0; k < links->runs.size(); ++k)
        for (uint32_t i = links->runs[k].begin; i < links->runs[k].end; ++i) {
            const auto& s = links->block->items[i - links->block->range.begin];
            EXPECT_TRUE(fr.intersects({s.x, s.y, s.z}, s.r));
            EXPECT_LE(fr.largest_px({s.x, s.y, s.z}, s.r, s.r), links->run_largest_px[k] * 1.0001);
            ++drawn;
        }
    EXPECT_EQ(drawn, in_view);
    EXPECT_LT(drawn, links->block->items.size()) << "some linkers of the strand are out of view";
}

TEST(Frame, FarLinkerDnaUnderTheNucleotideLodUsesEveryThirdSphere) {
    // Linker DNA under --nucleotide-lod pixels (the viewers' motion frames):
    // a draw of every kCoarseStride-th sphere (their radius kept: 0.34 nm
    // apart, 1 nm in radius, they still overlap), its ids after the
    // stand-ins', picked as the linker sphere it is; each group of three at
    // or over the size stays whole in the full draw.
    Journey j;
    const Genome& g = mini();
    auto linker_draws = [](const frame::Frame& f) {
        std::vector<const frame::SphereDraw*> out;
        for (const auto& d : f.layers.back().spheres)
            if (d.fade_by_parent) out.push_back(&d);
        return out;
    };
    auto drawn = [](const frame::SphereDraw& d) {
        std::vector<uint32_t> ids;
        for (const Range& r : d.runs)
            for (uint32_t i = r.begin; i < r.end; ++i) ids.push_back(i);
        return ids;
    };
    const frame::Frame full = j.at(4.0, {213, 120});
    ASSERT_EQ(linker_draws(full).size(), 1u);
    const size_t full_count = drawn(*linker_draws(full)[0]).size();
    // The LOD: the median size of the linker spheres in view, so that some are over it and some under.
    const frame::Frustum fr(full.view);
    std::vector<double> sizes;
    for (uint32_t i : drawn(*linker_draws(full)[0])) {
        const auto& s = linker_draws(full)[0]->block->items[i];
        sizes.push_back(fr.axis_px({s.x, s.y, s.z}, s.r));
    }
    ASSERT_FALSE(sizes.empty());
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2), sizes.end());
    const double lod = sizes[sizes.size() / 2];
    j.p.nucleotide_lod_px = lod;
    const frame::Frame f = j.at(4.0, {213, 120});
    const auto draws = linker_draws(f);
    ASSERT_EQ(draws.size(), 2u);
    const frame::SphereDraw &near = *draws[0], &coarse = *draws[1];
    const frame::StrandData& strand = *f.layers.back().templates.at(0).strand;
    ASSERT_EQ(coarse.block.get(), &strand.coarse_links);
    ASSERT_EQ(near.block.get(), &strand.links);
    const auto n = static_cast<uint32_t>(strand.links.items.size());
    ASSERT_EQ(strand.coarse_links.items.size(), (n + 2) / 3);
    for (uint32_t k = 0; k < strand.coarse_links.items.size(); ++k) {
        const auto &c = strand.coarse_links.items[k], &s = strand.links.items[std::min(n - 1, 3 * k + 1)];
        ASSERT_EQ(c.x, s.x);
        ASSERT_EQ(c.r, s.r);
        ASSERT_EQ(c.parent, s.parent);
    }
    const auto far_ids = drawn(coarse), near_ids = drawn(near);
    ASSERT_FALSE(far_ids.empty());
    ASSERT_FALSE(near_ids.empty()) << "the nearest linker DNA stays whole";
    std::vector<uint8_t> group_far(strand.coarse_links.items.size());
    for (uint32_t k : far_ids) {
        const auto& c = strand.coarse_links.items[k];
        EXPECT_LT(fr.axis_px({c.x, c.y, c.z}, c.r), lod);
        group_far[k] = 1;
    }
    for (uint32_t i : near_ids) EXPECT_FALSE(group_far[i / 3]) << "a sphere drawn twice, whole and coarse: " << i;
    EXPECT_LT(far_ids.size() + near_ids.size(), full_count * 4 / 5) << "fewer spheres";
    // The ids: after the coarse nucleosomes', each picked as its own sphere.
    uint32_t last_template_id = 0;
    for (const auto& t : f.layers.back().templates) last_template_id = std::max(last_template_id, t.id_base + t.fade.scope.size() * t.items);
    EXPECT_GE(coarse.id_base, last_template_id);
    EXPECT_GE(coarse.id_base, near.id_base + n);
    const uint32_t k = far_ids[far_ids.size() / 2];
    const auto& c = strand.coarse_links.items[k];
    const PickResult r = frame::resolve_pick(g, f, ids_for(f, f.layers.size() - 1, coarse.id_base + k, c.parent));
    EXPECT_EQ(r.what, PickResult::What::Linker);
    EXPECT_EQ(r.element, c.parent);
    const char letters[] = "ACGTN";
    EXPECT_EQ(r.base, letters[std::min(4u, (c.colour >> frame::kColourBaseShift) & 0xFFu)]);
    const PickResult whole = frame::resolve_pick(g, f, ids_for(f, f.layers.size() - 1, near.id_base + near_ids[0],
                                                                strand.links.items[near_ids[0]].parent));
    EXPECT_EQ(whole.what, PickResult::What::Linker);
    EXPECT_EQ(whole.element, strand.links.items[near_ids[0]].parent);
}

TEST(Frame, TemplateInstancesLargestOnScreenFirst) {
    // The renderer draws point sprites for spheres under its point-size limit
    // and quads for the rest, from a prefix of the instances: the frame lists
    // them with a bound on their spheres' size on screen, largest first.
    Journey j;
    for (double s : {4.0, 6.0, 7.0}) {
        const frame::Frame f = j.at(s, {640, 360});
        const frame::TemplateDraw& d = f.layers.back().templates.at(0);
        ASSERT_EQ(d.largest_px.size(), d.visible.size());
        ASSERT_GT(d.visible.size(), 5u);
        EXPECT_TRUE(std::is_sorted(d.largest_px.rbegin(), d.largest_px.rend())) << s;
        const frame::Frustum fr(f.view);
        const auto& t = *d.tables;
        const float largest = d.atoms ? t.largest_atom : t.largest_nucleotide;
        EXPECT_GT(largest, 0.1f);
        for (size_t k = 0; k < d.visible.size(); ++k) {
            const auto& n = d.visible[k];
            const auto bound = static_cast<float>(std::min(1e30, fr.largest_px({n.pos[0], n.pos[1], n.pos[2]}, t.radius, largest)));
            EXPECT_GE(d.largest_px[k], bound);  // raised to the next one's where rounding broke the order
            EXPECT_LE(d.largest_px[k], bound * 1.0001f);
        }
        // Most instances are small enough for sprites at these levels.
        const auto small = std::count_if(d.largest_px.begin(), d.largest_px.end(), [](float px) { return px < 127; });
        EXPECT_GT(small, static_cast<long>(d.visible.size() / 2)) << s;
    }
}

TEST(Frame, LargeTemplateDrawsAreDrawnInOcclusionPhases) {
    // The atom levels' draws come in phases over their instances (nearest
    // first): the first holds the fewest whose silhouettes' boxes add up to
    // the screen they span, each later one three times all before it, the
    // last ends at the instance count. Draws under kOcclusionMinSpheres
    // (the nucleotide levels') have none.
    Journey j;
    size_t phased = 0;
    for (double s : {5.5, 6.0, 6.55, 7.0}) {
        SCOPED_TRACE(s);
        const frame::Frame f = j.at(s, {640, 360});
        const frame::Frustum fr(f.view);
        for (const frame::Layer& l : f.layers)
            for (const frame::TemplateDraw& d : l.templates) {
                const auto& ph = d.occlusion_phases;
                if (uint64_t{d.items} * d.visible.size() < frame::kOcclusionMinSpheres) {
                    EXPECT_TRUE(ph.empty());
                    continue;
                }
                if (ph.empty()) continue;
                ++phased;
                EXPECT_EQ(ph.back(), d.visible.size());
                EXPECT_TRUE(std::is_sorted(ph.begin(), ph.end()));
                EXPECT_EQ(std::adjacent_find(ph.begin(), ph.end()), ph.end()) << "no empty phase";
                for (size_t k = 1; k + 1 < ph.size(); ++k) EXPECT_EQ(ph[k], std::max(ph[k - 1] + 1, ph[k - 1] * 3));
                frame::PixelRect all;
                std::vector<long long> area;
                for (const auto& n : d.visible) {
                    frame::PixelRect box;
                    fr.extend(box, {n.pos[0], n.pos[1], n.pos[2]}, d.tables->radius);
                    fr.extend(all, {n.pos[0], n.pos[1], n.pos[2]}, d.tables->radius);
                    area.push_back(box.area());
                }
                long long first = 0;
                for (uint32_t k = 0; k < ph[0]; ++k) first += area[k];
                EXPECT_GE(first, all.area());
                EXPECT_LT(first - area[ph[0] - 1], all.area());
            }
    }
    EXPECT_GT(phased, 0u) << "some atom draw of the mini genome is drawn in phases";
    const frame::Frame few = j.at(4.0, {640, 360});
    for (const frame::TemplateDraw& d : few.layers.back().templates) {
        if (uint64_t{d.items} * d.visible.size() < frame::kOcclusionMinSpheres) {
            EXPECT_TRUE(d.occlusion_phases.empty());
        }
    }
}

TEST(Caption, ALineAlongTheBottomWrappedToThePicture) {
    // White text on a darkened band at the bottom left; the rest untouched.
    const int w = 320, h = 180;
    std::vector<uint8_t> img(static_cast<size_t>(w) * h * 4, 200);
    const std::string text = "fiber and nucleosome levels generated, not measured (fractal-globule fill v1, seed 1)";
    ASSERT_GT(frame::caption_width(text, 1), w);  // too long for one line here
    frame::burn_caption(img, w, h, text);
    auto px = [&](int x, int y) { return img[(static_cast<size_t>(y) * w + x) * 4]; };
    EXPECT_EQ(px(w / 2, 10), 200);  // above the band
    int band_top = h;
    while (band_top > 0 && (px(1, band_top - 1) < 200)) --band_top;
    EXPECT_GE(h - band_top, 2 * 12);  // two lines of 12 font pixels
    EXPECT_LT(h - band_top, h / 3);
    int white = 0;
    for (int y = band_top; y < h; ++y)
        for (int x = 0; x < w; ++x) white += px(x, y) == 255;
    EXPECT_GT(white, 200);  // glyphs
    std::vector<uint8_t> none(static_cast<size_t>(w) * h * 4, 200);
    frame::burn_caption(none, w, h, "");
    EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](uint8_t v) { return v == 200; }));
}

namespace {

bool same_ranges(const std::vector<Range>& a, const std::vector<Range>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](Range x, Range y) { return x.begin == y.begin && x.end == y.end; });
}

bool in_ranges(const std::vector<Range>& rs, uint32_t id) {
    for (const Range& r : rs)
        if (id >= r.begin && id < r.end) return true;
    return false;
}

}  // namespace

TEST(Frame, HighlightIdsAreTheIdsTheHighlightedElementsWrite) {
    // At every level and at transitions: the ids a layer's draws write for
    // its highlighted elements (nucleosomes for templates and their linker
    // DNA) are in Layer::highlight_ids, and no other id is; set_highlight
    // on a frame built without it gives the same as building with it.
    Journey j;
    for (double s : {0.0, 1.0, 1.5, 2.0, 3.0, 4.0, 4.55, 5.0, 5.5, 6.0, 7.0}) {
        SCOPED_TRACE(s);
        plan::RenderPlan rp = plan::build_plan(mini(), s, 0, j.focus, j.p);
        for (auto& pl : rp.layers) {
            pl.highlight.clear();
            pl.highlight_amount = 0;
        }
        const frame::Frame plain = frame::build_frame(mini(), rp, j.p, j.assets, {320, 180}, j.cache);
        size_t checked = 0;
        for (auto& pl : rp.layers) {
            if (pl.ranges.empty() || pl.ranges[0].size() < 3) continue;
            const Range r = pl.ranges[0];
            pl.highlight = {{r.begin + r.size() / 3, r.begin + 2 * r.size() / 3}};
            pl.highlight_amount = 0.3f;
        }
        const frame::Frame f = frame::build_frame(mini(), rp, j.p, j.assets, {320, 180}, j.cache);
        frame::Frame later = plain;
        frame::set_highlight(later, rp);
        ASSERT_EQ(later.layers.size(), f.layers.size());
        for (size_t li = 0; li < f.layers.size(); ++li) {
            const frame::Layer& l = f.layers[li];
            EXPECT_TRUE(same_ranges(later.layers[li].highlight_ids, l.highlight_ids));
            EXPECT_TRUE(plain.layers[li].highlight_ids.empty());
            const Range h = l.highlight;
            for (const auto& d : l.spheres) {
                const auto& b = *d.block;
                for (uint32_t k = 0; k < b.items.size(); ++k) {
                    const uint32_t element = d.fade_by_parent ? b.items[k].parent : b.range.begin + k;
                    const bool lit = element >= h.begin && element < h.end;
                    EXPECT_EQ(in_ranges(l.highlight_ids, d.id_base + k), lit) << "layer " << li << " sphere " << k;
                    checked += lit;
                }
            }
            for (const auto& d : l.templates) {
                const Range scope = d.strand->nucleosomes;
                for (const auto& n : d.visible)
                    for (uint32_t item : {0u, d.items / 2, d.items - 1}) {
                        const bool lit = n.nucleosome >= h.begin && n.nucleosome < h.end;
                        EXPECT_EQ(in_ranges(l.highlight_ids, d.id_base + (n.nucleosome - scope.begin) * d.items + item), lit)
                            << "layer " << li << " nucleosome " << n.nucleosome;
                        checked += lit;
                    }
            }
        }
        EXPECT_GT(checked, 0u) << "something highlighted is drawn";
    }
}
