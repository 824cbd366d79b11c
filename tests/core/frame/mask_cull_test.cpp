// The spheres of a whole-masked layer that can show (core/frame/mask_cull.hpp):
// which layers cull by their mask, and which spheres of a draw are kept for
// a given set of mask ids shown, at the nucleotides-to-atoms transition of
// the mini genome.
#include <algorithm>
#include <gtest/gtest.h>
#include <set>
#include <vector>

#include "core/frame/build_frame.hpp"
#include "core/frame/cache.hpp"
#include "core/frame/mask_cull.hpp"
#include "core/frame/view_sets.hpp"
#include "core/molecule/template.hpp"
#include "../mini_genome.hpp"

using namespace st;

namespace {

frame::Frame at_scale(frame::FrameCache& cache, double s) {
    scale::ScaleParams p;
    const frame::Assets assets{&molecule::builtin_template(), nullptr};
    const plan::Focus focus = plan::resolve_focus(test::mini(), plan::parse_focus("chr7"), p);
    return frame::build_frame(test::mini(), plan::build_plan(test::mini(), s, 0, focus, p), p, assets, {320, 180}, cache);
}

const frame::TemplateDraw* atom_draw(const frame::Layer& l) {
    for (const auto& d : l.templates)
        if (d.atoms) return &d;
    return nullptr;
}

// The mask id of item i of instance k, as template.vert writes it.
uint64_t mask_id(const frame::TemplateDraw& d, size_t k, uint32_t i) {
    const frame::TemplateItem& t = d.tables->table(d.atoms, d.coarse)[i];
    const uint32_t local = d.visible[k].nucleosome - d.fade.scope.begin;
    const uint32_t parent = t.nucleotide < 0 ? d.tables->nucleotide_count + static_cast<uint32_t>(-t.nucleotide + 0.5f) - 1
                                             : static_cast<uint32_t>(t.nucleotide + 0.5f);
    return uint64_t{local} * d.parent_items + parent;
}

// The items drawn of instance k: its list, its view set's, or all.
std::vector<uint16_t> drawn_items(const frame::TemplateDraw& d, size_t k) {
    for (size_t j = 0; j < d.seen_instance.size(); ++j)
        if (d.seen_instance[j] == k) return {d.seen_items.begin() + d.seen_offsets[j], d.seen_items.begin() + d.seen_offsets[j + 1]};
    std::vector<uint16_t> out;
    const int32_t set = k < d.view_set.size() && d.view_sets ? d.view_set[k] : -1;
    if (set >= 0)
        for (uint32_t q = d.view_sets->offsets[static_cast<size_t>(set)]; q < d.view_sets->offsets[static_cast<size_t>(set) + 1]; ++q)
            out.push_back(d.view_sets->items[q]);
    else
        for (uint32_t i = 0; i < d.items; ++i) out.push_back(static_cast<uint16_t>(i));
    return out;
}

}  // namespace

TEST(MaskCull, OnlyALayerInsideAWholeMaskCullsByIt) {
    frame::FrameCache cache;
    // 5.5: the atoms fade in inside the nucleotides, the mask whole.
    const frame::Frame mid = at_scale(cache, 5.5);
    ASSERT_EQ(mid.layers.size(), 2u);
    EXPECT_FALSE(mid.layers[0].mask_cull) << "the nucleotides are masked by nothing";
    EXPECT_TRUE(mid.layers[1].mask_cull);
    EXPECT_EQ(mid.layers[1].masked_by, 0);
    // 5.9: the nucleotides fade out and the mask with them: atoms show outside it too.
    const frame::Frame late = at_scale(cache, 5.9);
    for (const auto& l : late.layers) {
        if (l.masked_by >= 0) {
            EXPECT_LT(l.mask_strength, 1.0f);
        }
        EXPECT_FALSE(l.mask_cull);
    }
    for (const auto& l : at_scale(cache, 7.0).layers) EXPECT_FALSE(l.mask_cull) << "the atoms alone";
}

TEST(MaskCull, EveryIdShownKeepsTheDrawAndNoneShownEmptiesIt) {
    frame::FrameCache cache;
    const frame::Frame f = at_scale(cache, 5.5);
    const frame::TemplateDraw* d = atom_draw(f.layers[1]);
    ASSERT_NE(d, nullptr);
    ASSERT_FALSE(d->visible.empty());
    frame::TemplateDraw all = *d;
    EXPECT_EQ(frame::keep_shown_by_mask(all, std::vector<uint8_t>(frame::mask_id_count(*d), 1)), 0u);
    ASSERT_EQ(all.visible.size(), d->visible.size());
    for (size_t k = 0; k < d->visible.size(); ++k) EXPECT_EQ(drawn_items(all, k), drawn_items(*d, k));
    frame::TemplateDraw none = *d;
    EXPECT_GT(frame::keep_shown_by_mask(none, {}), 0u);
    EXPECT_TRUE(none.visible.empty());
    EXPECT_TRUE(none.largest_px.empty());
}

TEST(MaskCull, TheSpheresKeptAreThoseOfTheIdsShown) {
    frame::FrameCache cache;
    const frame::Frame f = at_scale(cache, 5.5);
    const frame::TemplateDraw* d = atom_draw(f.layers[1]);
    ASSERT_NE(d, nullptr);
    ASSERT_GE(d->visible.size(), 2u);
    // Shown: one nucleotide of the first instance, its first histone chain
    // core, and every third nucleotide of the last.
    const uint32_t count = frame::mask_id_count(*d);
    std::vector<uint8_t> shown(count, 0);
    const size_t last = d->visible.size() - 1;
    const uint32_t first_local = d->visible[0].nucleosome - d->fade.scope.begin, last_local = d->visible[last].nucleosome - d->fade.scope.begin;
    shown[uint64_t{first_local} * d->parent_items + 10] = 1;
    shown[uint64_t{first_local} * d->parent_items + d->tables->nucleotide_count] = 1;
    for (uint32_t n = 0; n < d->tables->nucleotide_count; n += 3) shown[uint64_t{last_local} * d->parent_items + n] = 1;
    frame::TemplateDraw kept = *d;
    const uint64_t left_out = frame::keep_shown_by_mask(kept, shown);
    ASSERT_EQ(kept.visible.size(), 2u) << "the instances with nothing shown leave the draw";
    EXPECT_EQ(kept.visible[0].nucleosome, d->visible[0].nucleosome);
    EXPECT_EQ(kept.visible[1].nucleosome, d->visible[last].nucleosome);
    EXPECT_EQ(kept.largest_px[0], d->largest_px[0]);
    EXPECT_EQ(kept.largest_px[1], d->largest_px[last]);
    // Instance by instance: exactly the items drawn before whose mask id is shown.
    uint64_t before = 0, after = 0;
    for (size_t k = 0; k < d->visible.size(); ++k) before += drawn_items(*d, k).size();
    for (auto [from, to] : {std::pair<size_t, size_t>{0, 0}, {last, 1}}) {
        std::vector<uint16_t> expected;
        for (uint16_t i : drawn_items(*d, from))
            if (shown[mask_id(*d, from, i)]) expected.push_back(i);
        ASSERT_FALSE(expected.empty());
        EXPECT_EQ(drawn_items(kept, to), expected);
        after += expected.size();
    }
    EXPECT_EQ(left_out, before - after);
    // The histone chain core shown keeps that chain's atoms (with the histones shown, the default).
    bool protein = false;
    for (uint16_t i : drawn_items(kept, 0)) protein = protein || kept.tables->atoms[i].nucleotide < 0;
    EXPECT_TRUE(protein);
}

TEST(MaskCull, OcclusionPhasesFollowTheInstancesLeft) {
    // A draw in phases (ends over its instances): ends move down by the instances left out before them.
    frame::FrameCache cache;
    const frame::Frame f = at_scale(cache, 5.5);
    const frame::TemplateDraw* d = atom_draw(f.layers[1]);
    ASSERT_NE(d, nullptr);
    ASSERT_GE(d->visible.size(), 4u);
    frame::TemplateDraw phased = *d;
    const auto n = static_cast<uint32_t>(d->visible.size());
    phased.occlusion_phases = {1, 3, n};
    std::vector<uint8_t> shown(frame::mask_id_count(*d), 0);
    for (size_t k : {size_t{0}, size_t{2}, size_t{n - 1}}) {  // instances 0, 2 and the last keep a nucleotide
        const uint32_t local = d->visible[k].nucleosome - d->fade.scope.begin;
        shown[uint64_t{local} * d->parent_items + 5] = 1;
    }
    frame::keep_shown_by_mask(phased, shown);
    ASSERT_EQ(phased.visible.size(), 3u);
    EXPECT_EQ(phased.occlusion_phases, (std::vector<uint32_t>{1, 2, 3}));
}
