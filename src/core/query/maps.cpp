// Distance and contact maps of a region (see query.hpp).
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "core/analysis/genome_stats.hpp"
#include "core/app/search.hpp"
#include "core/query/query.hpp"

namespace st::query {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The finest level whose elements are at most resolution_bp long and has elements in r.
LevelId map_level(const Genome& g, const Region& r, uint32_t resolution_bp) {
    for (int k = g.level_count - 1; k >= 1; --k) {
        const auto l = static_cast<LevelId>(k);
        const double len = analysis::typical_length(g, l);
        if (len > 0 && len <= resolution_bp && elements_in(g, l, r).size() > 0) return l;
    }
    throw std::invalid_argument(fmt::format("{}: no level has elements of at most {} bp there; use a coarser resolution",
                                            region_label(g, r), app::with_commas(resolution_bp)));
}

}  // namespace

CopyMap distance_map(const Genome& g, const Region& r, uint32_t resolution_bp) {
    if (resolution_bp == 0) throw std::invalid_argument("a map's resolution must be positive");
    CopyMap m;
    m.region = r;
    m.resolution_bp = resolution_bp;
    m.first_bin = r.begin / resolution_bp;
    const uint64_t last = (uint64_t{r.end} + resolution_bp - 1) / resolution_bp;
    if (last - m.first_bin > static_cast<uint64_t>(kMaxMapBins))
        throw std::invalid_argument(fmt::format("{} at {} bp is {} bins, more than {}; use a coarser resolution", region_label(g, r),
                                                app::with_commas(resolution_bp), last - m.first_bin, kMaxMapBins));
    m.n = static_cast<int>(last - m.first_bin);
    m.level = map_level(g, r, resolution_bp);
    const auto n = static_cast<size_t>(m.n);

    // Centroid per bin of max(start, region begin) / resolution.
    std::vector<double> sum(3 * n, 0.0);
    m.elements.assign(n, 0);
    const Level& lv = g.level(m.level);
    const Range e = elements_in(g, m.level, r);
    for (uint32_t i = e.begin; i < e.end; ++i) {
        const size_t k = std::max(lv.start[i], r.begin) / resolution_bp - m.first_bin;
        sum[3 * k] += lv.pos[i].x;
        sum[3 * k + 1] += lv.pos[i].y;
        sum[3 * k + 2] += lv.pos[i].z;
        ++m.elements[k];
    }
    for (size_t k = 0; k < n; ++k)
        if (m.elements[k])
            for (int a = 0; a < 3; ++a) sum[3 * k + a] /= m.elements[k];

    // Row by row (contiguous writes); (x_j - x_i)^2 = (x_i - x_j)^2, so the map is exactly symmetric.
    m.distance_nm.assign(n * n, kNaN);
    for (size_t i = 0; i < n; ++i) {
        if (!m.elements[i]) continue;
        float* row = m.distance_nm.data() + i * n;
        const double x = sum[3 * i], y = sum[3 * i + 1], z = sum[3 * i + 2];
        for (size_t j = 0; j < n; ++j) {
            if (!m.elements[j]) continue;
            const double dx = sum[3 * j] - x, dy = sum[3 * j + 1] - y, dz = sum[3 * j + 2] - z;
            row[j] = static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz));
        }
    }
    return m;
}

std::vector<CopyMap> distance_maps(const Genome& g, const RegionSet& r, uint32_t resolution_bp) {
    std::vector<CopyMap> out;
    for (const Region& c : r.copies) out.push_back(distance_map(g, c, resolution_bp));
    return out;
}

std::vector<float> contact_map(const CopyMap& m, double radius_nm) {
    std::vector<float> out(m.distance_nm.size());
    for (size_t i = 0; i < out.size(); ++i) {
        const float d = m.distance_nm[i];
        out[i] = std::isnan(d) ? kNaN : (d < radius_nm ? 1.0f : 0.0f);
    }
    return out;
}

}  // namespace st::query
