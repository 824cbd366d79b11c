// Per-frame visible items of the nearest instances (core/frame/seen_now.hpp):
// simple scenes seen from a camera at the origin looking along -z, and the
// frame's lists at the atom level of the mini genome.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <vector>

#include "core/frame/build_frame.hpp"
#include "core/frame/cache.hpp"
#include "core/frame/seen_now.hpp"
#include "core/molecule/template.hpp"
#include "../mini_genome.hpp"

using namespace st;

namespace {

frame::TemplateItem sphere(float x, float y, float z, float r) { return {x, y, z, r, 0, 0, 0, 0}; }

// 320x180, 40 degrees high, near 0.5 nm, far 1000 nm; eye at the origin looking along -z.
frame::View view() {
    frame::View v;
    v.width = 320, v.height = 180;
    v.near_nm = 0.5, v.far_nm = 1000;
    v.tan_half_y = std::tan(20 * M_PI / 180), v.tan_half_x = v.tan_half_y * 320 / 180;
    for (int k = 0; k < 16; ++k) v.view[static_cast<size_t>(k)] = k % 5 == 0 ? 1.0f : 0.0f;
    const double f = 1 / v.tan_half_y, n = v.near_nm, fa = v.far_nm;
    v.proj = {};
    v.proj[0] = static_cast<float>(f * 180 / 320), v.proj[5] = static_cast<float>(f);
    v.proj[10] = static_cast<float>((fa + n) / (n - fa)), v.proj[11] = -1, v.proj[14] = static_cast<float>(2 * fa * n / (n - fa));
    return v;
}

frame::NucleosomeInstance at(float x, float y, float z) {
    frame::NucleosomeInstance n{};
    n.pos[0] = x, n.pos[1] = y, n.pos[2] = z;
    n.rot[0] = n.rot[4] = n.rot[8] = 1;
    return n;
}

std::vector<uint16_t> list_of(const frame::SeenNow& s, uint32_t instance) {
    for (size_t j = 0; j < s.instance.size(); ++j)
        if (s.instance[j] == instance) return {s.items.begin() + s.offsets[j], s.items.begin() + s.offsets[j + 1]};
    ADD_FAILURE() << "instance " << instance << " not judged";
    return {};
}

frame::SeenNow judge(const frame::View& v, const std::vector<frame::TemplateItem>& t, const std::vector<frame::NucleosomeInstance>& inst,
                     double median = 0.5) {
    std::vector<uint32_t> all(inst.size());
    for (uint32_t k = 0; k < all.size(); ++k) all[k] = k;
    return frame::seen_now(v, t, static_cast<uint32_t>(t.size()), median, inst, all, nullptr, {});
}

// The mini genome's atom level, focus chr7, in a viewport of that size.
frame::Frame atom_level(frame::FrameCache& cache, frame::Viewport vp) {
    scale::ScaleParams p;
    const frame::Assets assets{&molecule::builtin_template(), nullptr};
    const plan::Focus focus = plan::resolve_focus(test::mini(), plan::parse_focus("chr7"), p);
    return frame::build_frame(test::mini(), plan::build_plan(test::mini(), 7.0, 0, focus, p), p, assets, vp, cache);
}

}  // namespace

TEST(SeenNow, ASphereBehindALargerOneIsLeftOutAndOneBesideItKept) {
    // 10 nm ahead: a sphere of 1 nm, one of 0.5 nm 2 nm behind it, one beside it, one far off screen.
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1), sphere(0, 0, -2, 0.5f), sphere(3, 0, 0, 0.5f), sphere(100, 0, 0, 0.5f)};
    const auto s = judge(view(), t, {at(0, 0, -10)});
    EXPECT_EQ(list_of(s, 0), (std::vector<uint16_t>{0, 2}));
}

TEST(SeenNow, AnInstanceWhollyBehindANearerOneKeepsNothing) {
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1)};
    const auto s = judge(view(), t, {at(0, 0, -10), at(0, 0, -14), at(4, 0, -14)});
    EXPECT_EQ(list_of(s, 0), (std::vector<uint16_t>{0}));
    EXPECT_TRUE(list_of(s, 1).empty());
    EXPECT_EQ(list_of(s, 2), (std::vector<uint16_t>{0}));  // beside it: seen
}

TEST(SeenNow, TheNearFadeUncoversWhatItShrinksAway) {
    // A sphere 9 nm away hides one behind it; with spheres nearer than
    // 9.5 nm faded away it is not drawn, and the one behind is seen.
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 1, 1), sphere(0, 0, -1, 0.5f)};
    frame::View v = view();
    EXPECT_EQ(list_of(judge(v, t, {at(0, 0, -10)}), 0), (std::vector<uint16_t>{0}));
    v.near_fade_nm[0] = 9.5f, v.near_fade_nm[1] = 10.0f;
    EXPECT_EQ(list_of(judge(v, t, {at(0, 0, -10)}), 0), (std::vector<uint16_t>{1}));
}

TEST(SeenNow, TheSectionsCutFaceHidesWhatLiesBehindIt) {
    // A sphere cut by the near plane shows its cut face there (sphere_shade.glsl), which hides a small one behind it.
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1), sphere(0, 0, -2, 0.3f)};
    frame::View v = view();
    EXPECT_EQ(list_of(judge(v, t, {at(0, 0, -1.2f)}), 0), (std::vector<uint16_t>{0}));
    // A sphere wholly in front of the near plane is not drawn: the one behind is seen.
    v.near_nm = 2.3;
    EXPECT_EQ(list_of(judge(v, t, {at(0, 0, -1.2f)}), 0), (std::vector<uint16_t>{1}));
}

TEST(SeenNow, ASphereNoRayMeetsIsKept) {
    // 0.002 nm at 10 nm is a twentieth of a pixel, between the rays: it cannot be judged.
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1), sphere(0, 2, 0, 0.002f), sphere(0, 0, -3, 0.002f)};
    EXPECT_EQ(list_of(judge(view(), t, {at(0, 0, -10)}), 0), (std::vector<uint16_t>{0, 1, 2}));
}

TEST(SeenNow, InstancesTooSmallForTheRaysOrNotCandidatesAreNotJudged) {
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1), sphere(0, 0, -2, 0.5f)};
    // The median sphere 1 nm across at 200 nm spans 1.2 pixels: fewer rays than SeenNowParams::min_samples_across.
    EXPECT_TRUE(judge(view(), t, {at(0, 0, -200)}).empty());
    const auto none = frame::seen_now(view(), t, 2, 0.5, {at(0, 0, -10)}, {}, nullptr, {});
    EXPECT_TRUE(none.empty());
}

TEST(SeenNow, TheFrameListsTheNearestOpaqueInstancesAtTheAtomLevel) {
    frame::FrameCache cache;
    const frame::Frame f = atom_level(cache, {1280, 720});
    const frame::TemplateDraw* d = nullptr;
    for (const auto& l : f.layers)
        for (const auto& t : l.templates)
            if (t.atoms) d = &t;
    ASSERT_NE(d, nullptr);
    ASSERT_FALSE(d->seen_instance.empty()) << "the nearest nucleosomes at the atom level get per-frame lists";
    ASSERT_EQ(d->seen_offsets.size(), d->seen_instance.size() + 1);
    uint64_t listed = 0;
    for (size_t j = 0; j < d->seen_instance.size(); ++j) {
        const uint32_t k = d->seen_instance[j];
        ASSERT_LT(k, d->visible.size());
        if (j > 0) {
            EXPECT_GT(k, d->seen_instance[j - 1]);
        }
        const auto& n = d->visible[k];
        // Opaque: not in the strand's faded ends.
        EXPECT_GE(std::min<double>(n.nucleosome - d->fade.scope.begin, d->fade.scope.end - 1.0 - n.nucleosome), d->fade.ends);
        const auto first = d->seen_items.begin() + d->seen_offsets[j], last = d->seen_items.begin() + d->seen_offsets[j + 1];
        EXPECT_TRUE(std::is_sorted(first, last));
        EXPECT_TRUE(std::all_of(first, last, [&](uint16_t i) { return i < d->items; }));
        listed += static_cast<uint64_t>(last - first);
    }
    // The nearest one fills much of the screen: most of its atoms lie behind its front.
    EXPECT_LT(listed, uint64_t{d->items} * d->seen_instance.size() / 2);
    // A small viewport: the same nucleosomes' atoms span too few rays to be judged.
    const frame::Frame small = atom_level(cache, {64, 36});
    for (const auto& l : small.layers)
        for (const auto& t : l.templates) EXPECT_TRUE(t.seen_instance.empty());
}

TEST(SeenNow, EachRunOfTheAtomTableLiesInItsClustersSphere) {
    // TemplateTables::atom_clusters, which the renderer tests against the
    // depth drawn (a run hidden behind it is left out): every atom of run
    // k lies inside cluster k's sphere, and the spheres are small against
    // the nucleosome's (else they would hide nothing the whole one does not).
    frame::FrameCache cache;
    const frame::Frame f = atom_level(cache, {320, 180});
    std::shared_ptr<const frame::TemplateTables> tt;
    for (const auto& l : f.layers)
        for (const auto& t : l.templates) tt = t.tables;
    ASSERT_TRUE(tt);
    constexpr uint32_t kPer = frame::TemplateTables::kClusterItems;
    ASSERT_EQ(tt->atom_clusters.size(), (tt->atoms.size() + kPer - 1) / kPer);
    double mean_r = 0;
    for (size_t i = 0; i < tt->atoms.size(); ++i) {
        const auto& a = tt->atoms[i];
        const auto& c = tt->atom_clusters[i / kPer];
        const double d = std::sqrt(double(a.x - c.x) * (a.x - c.x) + double(a.y - c.y) * (a.y - c.y) + double(a.z - c.z) * (a.z - c.z));
        ASSERT_LE(d + a.r, c.r) << "atom " << i;
    }
    for (const auto& c : tt->atom_clusters) mean_r += c.r / static_cast<double>(tt->atom_clusters.size());
    EXPECT_LT(mean_r, 0.4 * tt->radius);
}
