// Per-direction visible sets (core/frame/view_sets.hpp): the orthographic
// visibility of simple scenes, and on the built-in nucleosome's atoms that
// every sphere seen along a direction in a cone (not one of the sampled
// directions) is in that cone's set; the frame gives far, opaque instances
// a set and near or fading ones none.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "core/frame/build_frame.hpp"
#include "core/frame/cache.hpp"
#include "core/frame/view_sets.hpp"
#include "core/molecule/template.hpp"
#include "core/synth/generator.hpp"
#include "../mini_genome.hpp"

using namespace st;

namespace {

frame::TemplateItem sphere(float x, float y, float z, float r) { return {x, y, z, r, 0, 0, 0, 0}; }

double dot(Vec3 a, Vec3 b) { return double{a.x} * b.x + double{a.y} * b.y + double{a.z} * b.z; }

using test::mini;

frame::Frame frame_at(double s, frame::FrameCache& cache, const scale::ScaleParams& p = {}) {
    const frame::Assets assets{&molecule::builtin_template(), nullptr};
    const plan::Focus focus = plan::resolve_focus(mini(), plan::parse_focus("chr7"), p);
    return frame::build_frame(mini(), plan::build_plan(mini(), s, 0, focus, p), p, assets, {320, 180}, cache);
}

const frame::TemplateDraw* atom_draw(const frame::Frame& f) {
    for (const auto& l : f.layers)
        for (const auto& d : l.templates)
            if (d.atoms) return &d;
    return nullptr;
}

}  // namespace

TEST(ViewSets, FibonacciDirectionsAreUnitAndSpreadEvenly) {
    const auto d = frame::fibonacci_directions(400);
    ASSERT_EQ(d.size(), 400u);
    double farthest = 0;  // the largest angle from a random direction to its nearest lattice point
    std::mt19937 rng(7);
    std::normal_distribution<float> g;
    for (int k = 0; k < 2000; ++k) {
        Vec3 x{g(rng), g(rng), g(rng)};
        x = x * static_cast<float>(1 / std::sqrt(dot(x, x)));
        double best = -1;
        for (const Vec3& p : d) best = std::max(best, dot(p, x));
        farthest = std::max(farthest, std::acos(std::min(1.0, best)));
    }
    for (const Vec3& p : d) EXPECT_NEAR(dot(p, p), 1.0, 1e-5);
    // A hexagonal cell of the area per point has a circumradius of 6.3
    // degrees; the sets count on at most 1.25 times that (view_sets.cpp).
    EXPECT_LT(farthest * 180 / M_PI, 7.9);
}

TEST(ViewSets, ASphereBehindALargerOneIsNotSeen) {
    // Along -z... the view looks along +z: z = 0 is in front of z = 1.
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1), sphere(0, 0, 1, 0.5f), sphere(3, 0, 1, 0.5f)};
    const auto seen = frame::seen_along(t, 3, {0, 0, 1}, 0.05, 0);
    EXPECT_EQ(seen, (std::vector<uint8_t>{1, 0, 1}));
    const auto back = frame::seen_along(t, 3, {0, 0, -1}, 0.05, 0);  // from the other side the small one is in front
    EXPECT_EQ(back, (std::vector<uint8_t>{1, 1, 1}));
    // Only the first two: the prefix of the table.
    EXPECT_EQ(frame::seen_along(t, 2, {0, 0, 1}, 0.05, 0), (std::vector<uint8_t>{1, 0}));
}

TEST(ViewSets, TheDepthSlackCountsANearlySeenSphere) {
    // Two equal spheres, the second 0.02 nm behind the first: hidden, but within a slack of 0.05 nm.
    const std::vector<frame::TemplateItem> t{sphere(0, 0, 0, 1), sphere(0, 0, 0.02f, 1)};
    EXPECT_EQ(frame::seen_along(t, 2, {0, 0, 1}, 0.05, 0), (std::vector<uint8_t>{1, 0}));
    EXPECT_EQ(frame::seen_along(t, 2, {0, 0, 1}, 0.05, 0.05), (std::vector<uint8_t>{1, 1}));
}

// The built-in nucleosome's atoms, histones shown: for directions that are
// none of the sampled ones, each sphere that owns a pixel of a fine
// orthographic view along any direction of a cone is in the cone's set.
TEST(ViewSets, EverySphereSeenInACone) {
    frame::FrameCache cache;
    const frame::Frame f = frame_at(7, cache);
    const frame::TemplateDraw* d = atom_draw(f);
    ASSERT_NE(d, nullptr);
    const auto& table = d->tables->atoms;
    const frame::ViewSetParams p;
    const frame::ViewSets vs = frame::make_view_sets(table, d->items, p, 1);
    ASSERT_FALSE(vs.empty());
    ASSERT_EQ(vs.cone_rads.size(), p.cone_deg.size()) << "every cone size pays";
    ASSERT_EQ(vs.offsets.size(), vs.cone_rads.size() * vs.directions.size() + 1);
    const size_t narrow = vs.offsets[vs.directions.size()];
    const double share = static_cast<double>(narrow) / (static_cast<double>(vs.directions.size()) * d->items);
    EXPECT_LT(share, 0.6) << "a narrow cone's set holds most of the atoms";
    EXPECT_GT(share, 0.2) << "a set is smaller than what one view sees";
    std::mt19937 rng(11);
    std::normal_distribution<float> g;
    // A nucleosome 6 nm in radius 86, 40 and 27 nm away.
    const double spreads[3] = {4 * M_PI / 180, 9 * M_PI / 180, 13 * M_PI / 180};
    size_t missed = 0, checked = 0;
    uint64_t missed_px = 0, all_px = 0;  // pixels they own
    for (int trial = 0; trial < 18; ++trial) {
        Vec3 x{g(rng), g(rng), g(rng)};
        x = x * static_cast<float>(1 / std::sqrt(dot(x, x)));
        const double spread = spreads[trial % 3];
        const int k = vs.find(x, spread);
        ASSERT_GE(k, 0);
        // The narrowest cone that holds it.
        const size_t size = static_cast<size_t>(k) / vs.directions.size(), centre = static_cast<size_t>(k) % vs.directions.size();
        const double need = std::acos(std::min(1.0, dot(x, vs.directions[centre]))) + spread;
        EXPECT_LE(need, vs.cone_rads[size] + 1e-9);
        if (size > 0) {
            EXPECT_GT(need, vs.cone_rads[size - 1]);
        }
        std::vector<uint8_t> in(d->items, 0);
        for (uint32_t i = vs.offsets[static_cast<size_t>(k)]; i < vs.offsets[static_cast<size_t>(k) + 1]; ++i) in[vs.items[i]] = 1;
        // A ray at the cone's edge: tilted by `spread` from x, off the lattice.
        Vec3 side{g(rng), g(rng), g(rng)};
        const double along = dot(side, x);
        side = side - x * static_cast<float>(along);
        side = side * static_cast<float>(1 / std::sqrt(dot(side, side)));
        const Vec3 ray = x * static_cast<float>(std::cos(spread)) + side * static_cast<float>(std::sin(spread));
        for (const Vec3& dir : {x, ray}) {
            std::vector<uint32_t> owned;
            const auto seen = frame::seen_along(table, d->items, dir, 0.02, 0, &owned);
            for (uint32_t i = 0; i < d->items; ++i)
                if (seen[i]) {
                    ++checked;
                    all_px += owned[i];
                    if (!in[i]) ++missed, missed_px += owned[i];
                }
        }
    }
    EXPECT_GT(checked, 36u * 1000);
    // What it leaves out are slivers between the sampled directions, a
    // pixel or two of 0.02 nm each (0.08% of the pixels of 30 such views
    // when written, 1.3% of the spheres seen).
    EXPECT_LT(static_cast<double>(missed_px), 1.5e-3 * static_cast<double>(all_px))
        << missed << " of " << checked << " spheres seen are not in their set; they own " << missed_px << " of " << all_px << " pixels";
    EXPECT_LT(static_cast<double>(missed), 0.03 * static_cast<double>(checked));
}

TEST(ViewSets, FindRefusesASpreadWiderThanTheCone) {
    frame::ViewSets vs;
    vs.cone_rads = {0.2, 0.4};
    vs.directions = frame::fibonacci_directions(400);
    vs.offsets.assign(801, 0);
    const Vec3 d = vs.directions[17];
    EXPECT_EQ(vs.find(d, 0.1), 17);
    EXPECT_EQ(vs.find(d, 0.19), 17);
    EXPECT_EQ(vs.find(d, 0.21), 400 + 17) << "the wider cone";
    EXPECT_EQ(vs.find(d, 0.41), -1);
}

// At the atoms level the nucleosomes far from the eye are drawn from view
// sets; the nearest (the rays to it spread too widely) and those in the
// strand's end fade are not; with histones half faded, none.
TEST(ViewSets, FarOpaqueInstancesGetASet) {
    frame::FrameCache cache;
    const frame::Frame f = frame_at(6, cache);
    const frame::TemplateDraw* d = atom_draw(f);
    ASSERT_NE(d, nullptr);
    ASSERT_NE(d->view_sets, nullptr);
    ASSERT_EQ(d->view_set.size(), d->visible.size());
    size_t with = 0;
    for (size_t k = 0; k < d->visible.size(); ++k) {
        const auto& n = d->visible[k];
        const double dx = n.pos[0] - f.view.origin[0], dy = n.pos[1] - f.view.origin[1], dz = n.pos[2] - f.view.origin[2];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double spread = std::asin(d->tables->radius / dist);
        if (spread >= d->view_sets->cone_rads.back()) {
            EXPECT_EQ(d->view_set[k], -1) << "instance " << k << " at " << dist << " nm";
        }
        if (d->view_set[k] >= 0) ++with;
        const uint32_t from_start = n.nucleosome - d->fade.scope.begin, to_end = d->fade.scope.end - 1 - n.nucleosome;
        if (d->fade.ends > 0 && std::min(from_start, to_end) < d->fade.ends) {
            EXPECT_EQ(d->view_set[k], -1);
        }
    }
    EXPECT_GT(with, 0u);
    EXPECT_EQ(d->view_set.front(), -1) << "the nearest instance";

    scale::ScaleParams half;
    half.histones = 0.5;
    frame::FrameCache c2;
    const frame::Frame fh = frame_at(6, c2, half);
    const frame::TemplateDraw* h = atom_draw(fh);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(h->view_sets, nullptr);
    EXPECT_TRUE(h->view_set.empty());
}

// The sets as a store keeps them: the same back; any cut, a flipped byte
// in the header, another key or an item out of range is refused.
TEST(ViewSets, StoredBytesComeBackOrAreRefused) {
    std::vector<frame::TemplateItem> t;
    for (int i = 0; i < 40; ++i) t.push_back(sphere(static_cast<float>(i % 4), static_cast<float>(i / 4 % 3), static_cast<float>(i / 12), 0.6f));
    frame::ViewSetParams p;
    p.directions = 20;
    p.samples = 60;
    p.max_share = 1;
    const uint64_t key = frame::view_sets_key(t, 40);
    const frame::ViewSets vs = frame::make_view_sets(t, 40, p, key);
    ASSERT_FALSE(vs.empty());
    const std::string bytes = frame::encode(vs);
    // The seed of fuzz_view_sets: these bytes.
    const std::string fixture = std::string(ST_TEST_DATA) + "/view_sets/small.bin";
    if (std::getenv("ST_WRITE_FIXTURES")) std::ofstream(fixture, std::ios::binary) << bytes;  // regenerate after a change
    std::ifstream in(fixture, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), bytes)
        << "tests/data/view_sets/small.bin is not what encode writes; regenerate it with ST_WRITE_FIXTURES=1";
    const auto back = frame::decode_view_sets(bytes, key);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->spheres, vs.spheres);
    EXPECT_EQ(back->cone_rads, vs.cone_rads);
    EXPECT_EQ(back->offsets, vs.offsets);
    EXPECT_EQ(back->items, vs.items);
    ASSERT_EQ(back->directions.size(), vs.directions.size());
    EXPECT_EQ(back->directions[3].z, vs.directions[3].z);
    EXPECT_FALSE(frame::decode_view_sets(bytes, key + 1).has_value());
    for (size_t cut : {size_t{0}, size_t{7}, size_t{30}, bytes.size() / 2, bytes.size() - 1})
        EXPECT_FALSE(frame::decode_view_sets(std::string_view(bytes).substr(0, cut), key).has_value()) << cut;
    EXPECT_FALSE(frame::decode_view_sets(bytes + "x", key).has_value());
    std::string bad = bytes;
    bad[2] ^= 1;  // the magic
    EXPECT_FALSE(frame::decode_view_sets(bad, key).has_value());
    bad = bytes;
    bad[bad.size() - 1] = static_cast<char>(0xFF);  // the last item's high byte: far beyond 40 spheres
    EXPECT_FALSE(frame::decode_view_sets(bad, key).has_value());
    // The key follows the spheres and the making's parameters, and no run's addresses.
    EXPECT_EQ(frame::view_sets_key(t, 40), key);
    EXPECT_NE(frame::view_sets_key(t, 40, p), key);
    frame::ViewSetParams wider;
    wider.cone_deg.push_back(48);
    EXPECT_NE(frame::view_sets_key(t, 40, wider), key) << "sets stored with other cones are not read";
    t[5].r = 0.61f;
    EXPECT_NE(frame::view_sets_key(t, 40), key);
}

// With a store the sets are made once: a second cache reads them back.
TEST(ViewSets, AStoreKeepsTheSetsBetweenRuns) {
    struct Memory : frame::PersistentStore {
        std::map<std::string, std::string> files;
        int loads = 0, saves = 0;
        std::optional<std::string> load(const std::string& name) override {
            ++loads;
            auto it = files.find(name);
            return it == files.end() ? std::nullopt : std::optional<std::string>(it->second);
        }
        void save(const std::string& name, std::string_view bytes) override { ++saves, files[name] = std::string(bytes); }
    };
    auto store = std::make_shared<Memory>();
    frame::FrameCache first, second;
    first.set_store(store);
    second.set_store(store);
    const frame::Frame fa = frame_at(6, first);
    const frame::TemplateDraw* a = atom_draw(fa);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(a->view_sets, nullptr);
    EXPECT_EQ(store->saves, 1);
    const frame::Frame again = frame_at(6, second);
    const frame::TemplateDraw* b = atom_draw(again);
    ASSERT_NE(b, nullptr);
    ASSERT_NE(b->view_sets, nullptr);
    EXPECT_EQ(store->saves, 1) << "read back, not made again";
    EXPECT_EQ(b->view_sets->items, a->view_sets->items);
    EXPECT_EQ(b->view_set, a->view_set);
    // A damaged file is made again and replaced.
    for (auto& [name, bytes] : store->files) bytes.resize(bytes.size() / 2);
    frame::FrameCache third;
    third.set_store(store);
    const frame::Frame fc = frame_at(6, third);
    const frame::TemplateDraw* c = atom_draw(fc);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(store->saves, 2);
    EXPECT_EQ(c->view_sets->items, a->view_sets->items);
}
