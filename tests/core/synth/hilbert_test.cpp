// The generalised Hilbert curve: unit steps on full cubes, compact runs and
// bounded steps for any count.
#include "core/synth/hilbert.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace st::synth;

TEST(Hilbert, FullCubesStepOneCellAtATimeAndVisitEachCellOnce) {
    for (int order = 1; order <= 4; ++order) {
        const size_t n = size_t{1} << (3 * order);
        std::vector<uint32_t> c(3 * n);
        hilbert_cells(order, c.data());
        std::vector<bool> seen(n, false);
        const uint32_t side = 1u << order;
        for (size_t i = 0; i < n; ++i) {
            const size_t key = (c[3 * i] * side + c[3 * i + 1]) * side + c[3 * i + 2];
            ASSERT_FALSE(seen[key]) << "cell visited twice at order " << order;
            seen[key] = true;
            if (i == 0) continue;
            const int d = std::abs(int(c[3 * i]) - int(c[3 * i - 3])) + std::abs(int(c[3 * i + 1]) - int(c[3 * i - 2])) +
                          std::abs(int(c[3 * i + 2]) - int(c[3 * i - 1]));
            ASSERT_EQ(d, 1) << "order " << order << " step " << i;
        }
    }
}

TEST(Hilbert, AnyCountFillsTheCubeWithShortSteps) {
    for (uint64_t n : {1ull, 2ull, 7ull, 100ull, 1000ull, 12345ull}) {
        std::vector<Point3d> p(n);
        hilbert_fill(n, p.data());
        const double spacing = std::cbrt(1.0 / static_cast<double>(n));
        double worst = 0;
        for (uint64_t i = 0; i < n; ++i) {
            ASSERT_GT(p[i].x, 0);
            ASSERT_LT(p[i].x, 1);
            ASSERT_GT(p[i].z, 0);
            ASSERT_LT(p[i].z, 1);
            if (i) {
                const double d = std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y, p[i].z - p[i - 1].z);
                worst = std::max(worst, d / spacing);
            }
        }
        // Balanced splitting keeps every step within a few mean spacings.
        EXPECT_LT(worst, 3.5) << "n = " << n;
    }
}
