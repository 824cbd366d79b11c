// The uniform-grid spatial index (see spatial_index.hpp).
#include "core/query/spatial_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/parallel.hpp"

namespace st::query {
namespace {

constexpr double kMinExtentNm = 1.0;  // a flat or single-point cloud still gets a box
constexpr size_t kParallelMin = 1 << 20;  // fewer points are sorted on one thread
constexpr size_t kMaxThreads = 8;
constexpr double kMaxCellsPerPoint = 8;  // a given cell size is raised so that cells stay few
constexpr double kMinCellCap = 32768;

int axis_cell(float v, float lo, double cell, int n) {
    const double c = std::floor((double{v} - lo) / cell);
    if (!(c > 0)) return 0;  // also NaN
    return c >= n - 1 ? n - 1 : static_cast<int>(c);
}

}  // namespace

SpatialIndex::SpatialIndex(std::span<const Vec3> points, double cell_nm) {
    n_ = points.size();
    if (n_ == 0) return;
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    lo_ = lo;
    const double ex = std::max(kMinExtentNm, double{hi.x} - lo.x), ey = std::max(kMinExtentNm, double{hi.y} - lo.y),
                 ez = std::max(kMinExtentNm, double{hi.z} - lo.z);
    cell_ = cell_nm > 0 ? cell_nm : std::cbrt(ex * ey * ez * kPointsPerCell / static_cast<double>(n_));
    const double max_cells = std::max(kMaxCellsPerPoint * static_cast<double>(n_), kMinCellCap);
    cell_ = std::max({cell_, ex / kMaxCellsPerAxis, ey / kMaxCellsPerAxis, ez / kMaxCellsPerAxis,
                      std::cbrt(ex * ey * ez / max_cells)});
    nx_ = static_cast<int>(ex / cell_) + 1;
    ny_ = static_cast<int>(ey / cell_) + 1;
    nz_ = static_cast<int>(ez / cell_) + 1;

    // Counting sort by cell, in chunks of points on threads: each chunk
    // counts its cells, the offsets give chunk t of cell c the slots after
    // chunks < t (so slots stay ascending by index within a cell), and each
    // chunk scatters its own points. The cell is computed twice rather
    // than stored (a pass over 4 bytes a point costs more than the arithmetic).
    const size_t cells = static_cast<size_t>(nx_) * ny_ * nz_;
    const size_t chunks = n_ < kParallelMin ? 1 : worker_count(kMaxThreads);
    const size_t per = (n_ + chunks - 1) / chunks;
    std::vector<std::vector<uint32_t>> count(chunks, std::vector<uint32_t>(cells, 0));
    auto id_of = [&](const Vec3& p) {
        const Cell c = cell_of(p);
        return cell_id(c.x, c.y, c.z);
    };
    run_chunks(chunks, [&](size_t t) {
        for (size_t i = t * per; i < std::min(n_, (t + 1) * per); ++i) ++count[t][id_of(points[i])];
    });
    cell_begin_.assign(cells + 1, 0);
    uint32_t at = 0;
    for (size_t c = 0; c < cells; ++c) {
        cell_begin_[c] = at;
        for (size_t t = 0; t < chunks; ++t) {
            const uint32_t k = count[t][c];
            count[t][c] = at;  // now: chunk t's first slot in cell c
            at += k;
        }
    }
    cell_begin_[cells] = at;
    order_.reset(new uint32_t[n_]);
    sorted_.reset(new Pt[n_]);
    run_chunks(chunks, [&](size_t t) {
        std::vector<uint32_t>& fill = count[t];
        for (size_t i = t * per; i < std::min(n_, (t + 1) * per); ++i) {
            const uint32_t k = fill[id_of(points[i])]++;
            order_[k] = static_cast<uint32_t>(i);
            sorted_[k] = {points[i].x, points[i].y, points[i].z};
        }
    });
}

SpatialIndex SpatialIndex::of_level(const Genome& g, LevelId l, double cell_nm) {
    return SpatialIndex(g.has(l) ? g.level(l).pos.span() : std::span<const Vec3>{}, cell_nm);
}

SpatialIndex::Cell SpatialIndex::cell_of(Vec3 p) const {
    return {axis_cell(p.x, lo_.x, cell_, nx_), axis_cell(p.y, lo_.y, cell_, ny_), axis_cell(p.z, lo_.z, cell_, nz_)};
}

Vec3 SpatialIndex::cell_lo(int x, int y, int z) const {
    return {static_cast<float>(lo_.x + x * cell_), static_cast<float>(lo_.y + y * cell_), static_cast<float>(lo_.z + z * cell_)};
}

std::vector<uint32_t> SpatialIndex::within(Vec3 p, double radius) const {
    std::vector<uint32_t> out;
    for_each_within(p, radius, [&](uint32_t i, double) { out.push_back(i); });
    std::sort(out.begin(), out.end());
    return out;
}

SpatialIndex::Hit SpatialIndex::nearest(Vec3 p, double max_distance) const {
    const Hit none{kNone, std::numeric_limits<double>::infinity()};
    if (n_ == 0 || !(max_distance >= 0)) return none;
    const Cell c = cell_of(p);
    const int cc[3] = {c.x, c.y, c.z}, n[3] = {nx_, ny_, nz_};
    const double pp[3] = {p.x, p.y, p.z}, lo[3] = {lo_.x, lo_.y, lo_.z};
    const double max2 = max_distance * max_distance;
    double best2 = max2;  // only points within max_distance count
    uint32_t best = kNone;
    // Squared distance from p to the box of cell (x, y, z).
    auto box2 = [&](int x, int y, int z) {
        const int v[3] = {x, y, z};
        double d2 = 0;
        for (int a = 0; a < 3; ++a) {
            const double b0 = lo[a] + v[a] * cell_, b1 = b0 + cell_;
            const double d = pp[a] < b0 ? b0 - pp[a] : pp[a] > b1 ? pp[a] - b1 : 0;
            d2 += d * d;
        }
        return d2;
    };
    auto visit = [&](int x, int y, int z) {
        if (box2(x, y, z) > best2) return;
        const size_t id = cell_id(x, y, z);
        for (uint32_t s = cell_begin_[id]; s < cell_begin_[id + 1]; ++s) {
            const Pt q = sorted_[s];
            const double dx = double{q.x} - p.x, dy = double{q.y} - p.y, dz = double{q.z} - p.z;
            const double d2 = dx * dx + dy * dy + dz * dz;
            if (d2 < best2 || (d2 == best2 && order_[s] < best)) {
                best2 = d2;
                best = order_[s];
            }
        }
    };
    // Shells of cells at Chebyshev distance k from p's cell (clamped to the
    // grid). Before shell k, every unseen point lies beyond a face of the
    // block of shells 0..k-1 that still has cells behind it: at least the
    // distance from p to the nearest such face.
    for (int k = 0;; ++k) {
        if (k > 0) {
            double lb = std::numeric_limits<double>::infinity();
            for (int a = 0; a < 3; ++a) {
                if (cc[a] + k < n[a]) lb = std::min(lb, lo[a] + (cc[a] + k) * cell_ - pp[a]);
                if (cc[a] - k >= 0) lb = std::min(lb, pp[a] - (lo[a] + (cc[a] - k + 1) * cell_));
            }
            if (!std::isfinite(lb)) break;  // the whole grid is seen
            lb = std::max(0.0, lb);
            if (lb * lb > best2) break;
        }
        for (int z = std::max(0, c.z - k); z <= std::min(nz_ - 1, c.z + k); ++z)
            for (int y = std::max(0, c.y - k); y <= std::min(ny_ - 1, c.y + k); ++y) {
                if (k == 0 || std::abs(z - c.z) == k || std::abs(y - c.y) == k) {
                    for (int x = std::max(0, c.x - k); x <= std::min(nx_ - 1, c.x + k); ++x) visit(x, y, z);
                } else {
                    if (c.x - k >= 0) visit(c.x - k, y, z);
                    if (c.x + k < nx_) visit(c.x + k, y, z);
                }
            }
    }
    if (best == kNone) return none;
    return Hit{best, std::sqrt(best2)};
}

}  // namespace st::query
