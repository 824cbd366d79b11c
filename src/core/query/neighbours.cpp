// The elements near a region (see query.hpp). Per copy of the region: the
// cells of the level's grid that can hold a neighbour (the cells of the
// query's elements, dilated by the radius), then, for each element in them,
// its nearest query element through a small grid over the query's elements.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "core/query/query.hpp"

namespace st::query {
namespace {

constexpr double kSlackNm = 1e-3;

// Cells of the level's grid within `reach` cells (per axis) of a query element.
struct CellBox {
    int x0 = 0, y0 = 0, z0 = 0, nx = 0, ny = 0, nz = 0;
    std::vector<uint8_t> mark;  // nx * ny * nz
    size_t at(int x, int y, int z) const { return (static_cast<size_t>(z) * ny + y) * nx + x; }
};

// Marks every cell within `reach` of a marked one along one axis (stride
// between neighbours on that axis, `len` cells per line), in place.
void dilate_lines(std::vector<uint8_t>& m, size_t lines_outer, size_t lines_inner, size_t stride_outer, size_t stride,
                  int len, int reach, std::vector<int>& prefix) {
    prefix.assign(static_cast<size_t>(len) + 1, 0);
    for (size_t o = 0; o < lines_outer; ++o)
        for (size_t in = 0; in < lines_inner; ++in) {
            const size_t base = o * stride_outer + in;
            for (int i = 0; i < len; ++i) prefix[i + 1] = prefix[i] + (m[base + i * stride] != 0);
            for (int i = 0; i < len; ++i) {
                const int lo = std::max(0, i - reach), hi = std::min(len, i + reach + 1);
                m[base + i * stride] = prefix[hi] - prefix[lo] > 0;
            }
        }
}

CellBox candidate_cells(const SpatialIndex& index, const std::vector<Vec3>& query, double radius) {
    const int reach = static_cast<int>(std::ceil(radius / index.cell_nm()));
    CellBox b;
    int lo[3] = {index.cells_x(), index.cells_y(), index.cells_z()}, hi[3] = {-1, -1, -1};
    const int n[3] = {index.cells_x(), index.cells_y(), index.cells_z()};
    for (const Vec3& q : query) {
        const auto c = index.cell_of(q);
        const int v[3] = {c.x, c.y, c.z};
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v[a]);
            hi[a] = std::max(hi[a], v[a]);
        }
    }
    for (int a = 0; a < 3; ++a) {
        lo[a] = std::max(0, lo[a] - reach);
        hi[a] = std::min(n[a] - 1, hi[a] + reach);
    }
    b.x0 = lo[0], b.y0 = lo[1], b.z0 = lo[2];
    b.nx = hi[0] - lo[0] + 1, b.ny = hi[1] - lo[1] + 1, b.nz = hi[2] - lo[2] + 1;
    b.mark.assign(static_cast<size_t>(b.nx) * b.ny * b.nz, 0);
    for (const Vec3& q : query) {
        const auto c = index.cell_of(q);
        b.mark[b.at(c.x - b.x0, c.y - b.y0, c.z - b.z0)] = 1;
    }
    // A cube dilation is separable: one pass per axis.
    std::vector<int> prefix;
    const size_t nx = b.nx, ny = b.ny, nz = b.nz;
    dilate_lines(b.mark, nz * ny, 1, nx, 1, b.nx, reach, prefix);     // along x
    dilate_lines(b.mark, nz, nx, nx * ny, nx, b.ny, reach, prefix);   // along y
    dilate_lines(b.mark, 1, nx * ny, 0, nx * ny, b.nz, reach, prefix);  // along z
    return b;
}

// A grid over the query's elements fine enough that a nearest search
// within the radius visits few cells.
SpatialIndex query_grid(const std::vector<Vec3>& query, double radius) {
    SpatialIndex q(query);
    if (q.cell_nm() > radius / 2) q = SpatialIndex(query, radius / 2);
    return q;
}

// An element within the radius: its distance to the query, exact or (for an
// element of a cell wholly inside the radius) a lower bound, made exact
// only where it could be its run's minimum.
struct Found {
    uint32_t element;
    float distance;
    bool exact;
};

// Makes exact the bounds that are below their run's best exact distance
// (the runs are the stretches of consecutive elements of one chromosome).
void settle_minima(const Genome& g, LevelId level, const SpatialIndex& qgrid, double radius, std::vector<Found>& found) {
    const auto& pos = g.level(level).pos;
    size_t a = 0;
    while (a < found.size()) {
        size_t b = a + 1;
        while (b < found.size() && found[b].element == found[b - 1].element + 1 &&
               chromosome_of(g, level, found[b].element) == chromosome_of(g, level, found[a].element))
            ++b;
        float best = std::numeric_limits<float>::infinity();
        for (size_t i = a; i < b; ++i)
            if (found[i].exact) best = std::min(best, found[i].distance);
        std::vector<size_t> open;
        for (size_t i = a; i < b; ++i)
            if (!found[i].exact && found[i].distance < best) open.push_back(i);
        std::sort(open.begin(), open.end(), [&](size_t x, size_t y) { return found[x].distance < found[y].distance; });
        for (size_t i : open) {
            if (found[i].distance >= best) break;
            // Only a distance below the best found so far matters.
            const auto hit = qgrid.nearest(pos[found[i].element], std::min<double>(best, radius));
            if (hit.index != SpatialIndex::kNone) {
                found[i] = {found[i].element, static_cast<float>(hit.distance), true};
                best = std::min(best, found[i].distance);
            }
        }
        a = b;
    }
}

std::vector<NeighbourRun> runs_of(const Genome& g, LevelId level, const std::vector<Found>& found) {
    std::vector<NeighbourRun> runs;
    for (const Found& f : found) {
        const uint32_t chrom = chromosome_of(g, level, f.element);
        if (runs.empty() || runs.back().chromosome != chrom || runs.back().elements.end != f.element) {
            NeighbourRun r;
            r.chromosome = chrom;
            r.elements = {f.element, f.element + 1};
            r.min_distance_nm = f.exact ? f.distance : std::numeric_limits<double>::infinity();
            r.nearest = f.element;
            runs.push_back(r);
            continue;
        }
        NeighbourRun& r = runs.back();
        r.elements.end = f.element + 1;
        if (f.exact && f.distance < r.min_distance_nm) {
            r.min_distance_nm = f.distance;
            r.nearest = f.element;
        }
    }
    for (NeighbourRun& r : runs)
        r.bp = {genomic_range(g, level, r.elements.begin).begin, genomic_range(g, level, r.elements.end - 1).end};
    return runs;
}

CopyNeighbours one_copy(const Genome& g, const SpatialIndex& index, LevelId level, const RegionSet& a, const Region& r,
                        const NeighbourOptions& o, const app::GeneTable* genes) {
    CopyNeighbours out;
    out.region = r;
    out.query_elements = elements_in(g, level, r);
    if (out.query_elements.size() == 0)
        throw std::invalid_argument(fmt::format("'{}': {} has no {} elements", a.text, region_label(g, r, a.point), level_name(level)));
    const Level& lv = g.level(level);
    out.from_centroid = a.point;
    std::vector<Vec3> query(lv.pos.begin() + out.query_elements.begin, lv.pos.begin() + out.query_elements.end);
    const double radius = o.radius_nm;
    const CellBox box = candidate_cells(index, query, radius);
    const SpatialIndex qgrid = query_grid(query, radius);

    // Per cell of the level's grid, the query's nearest element to the
    // cell's centre bounds every point of the cell to within half a
    // diagonal: a cell wholly outside the radius is skipped, one wholly
    // inside is taken without a search per element.
    std::vector<Found> found;
    const auto& begin = index.cell_begin();
    // Half a diagonal, and a little for the rounding of float positions at a cell's faces.
    const double half_diagonal = index.cell_nm() * std::sqrt(3.0) / 2 + kSlackNm;
    for (int z = 0; z < box.nz; ++z)
        for (int y = 0; y < box.ny; ++y)
            for (int x = 0; x < box.nx; ++x) {
                if (!box.mark[box.at(x, y, z)]) continue;
                const size_t id = index.cell_id(x + box.x0, y + box.y0, z + box.z0);
                if (begin[id] == begin[id + 1]) continue;
                const Vec3 lo = index.cell_lo(x + box.x0, y + box.y0, z + box.z0);
                const auto h = static_cast<float>(index.cell_nm() / 2);
                const auto centre = qgrid.nearest(lo + Vec3{h, h, h}, radius + half_diagonal);
                if (centre.index == SpatialIndex::kNone) continue;
                const bool inside = centre.distance + half_diagonal <= radius;
                const auto bound = static_cast<float>(std::max(0.0, centre.distance - half_diagonal));
                for (uint32_t s = begin[id]; s < begin[id + 1]; ++s) {
                    const uint32_t e = index.order()[s];
                    if (e >= out.query_elements.begin && e < out.query_elements.end) continue;
                    if (inside) {
                        found.push_back({e, bound, false});
                        continue;
                    }
                    // The element's own bounds first: within the radius of the
                    // centre's nearest, or too far from it for any to be.
                    const Vec3 p = index.position(s);
                    const double to_centre = st::distance(p, lo + Vec3{h, h, h});
                    if (centre.distance - to_centre - kSlackNm > radius) continue;
                    if (st::distance(p, query[centre.index]) + kSlackNm <= radius) {
                        found.push_back({e, static_cast<float>(std::max(0.0, centre.distance - to_centre - kSlackNm)), false});
                        continue;
                    }
                    const auto hit = qgrid.nearest(p, radius);
                    if (hit.index != SpatialIndex::kNone) found.push_back({e, static_cast<float>(hit.distance), true});
                }
            }
    std::sort(found.begin(), found.end(), [](const Found& p, const Found& q) { return p.element < q.element; });
    settle_minima(g, level, qgrid, radius, found);
    out.elements = found.size();
    out.runs = runs_of(g, level, found);
    if (genes && app::is_grch38(g.assembly) && o.genes_per_run > 0)
        for (NeighbourRun& run : out.runs)
            run.genes = genes->nearest(g.chromosomes[run.chromosome].name, run.bp.begin, run.bp.end, o.genes_per_run);
    return out;
}

}  // namespace

Neighbours neighbours(const Genome& g, const SpatialIndex& index, LevelId level, const RegionSet& a,
                      const NeighbourOptions& o, const app::GeneTable* genes) {
    if (!g.has(level)) throw std::invalid_argument(fmt::format("this genome has no {} level", level_name(level)));
    if (index.size() != g.level(level).size())
        throw std::logic_error("neighbours: the index is not of the " + std::string(level_name(level)) + " level");
    if (!(o.radius_nm > 0)) throw std::invalid_argument("the radius must be positive");
    Neighbours out;
    out.level = level;
    out.radius_nm = o.radius_nm;
    for (const Region& r : a.copies) out.copies.push_back(one_copy(g, index, level, a, r, o, genes));
    return out;
}

}  // namespace st::query
