// A spatial index over points (one level's element centres): a uniform grid
// of cubic cells over the points' bounding box, stored as cell lists in flat
// arrays made by a counting sort (cell_begin / order, like a CSR matrix).
//
// Why a grid and not a k-d tree (nanoflann): the points are nearly uniform
// in density (chromatin fills its territories), so a grid with a few points
// per cell answers a radius query by visiting only the cells that meet the
// sphere, with no tree descent, and its cells give the bounds a query over
// a whole region needs (query/neighbours.cpp); it is built in two linear
// passes of a counting sort (a k-d tree sorts its points log n times: 30
// million nucleosomes take 1.6 s of CPU here), on up to 8 threads with the
// same result; it takes 16 bytes a point (the index and a copy of the
// position in cell order, so a cell's points are contiguous) plus 4 a
// cell; and it needs no dependency. The cell size is chosen from the
// density (kPointsPerCell on average over the box) and does not limit the
// radius; a given cell size is raised where it would make more than 8
// cells a point.
// GL-free, no I/O.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/model/genome.hpp"

namespace st::query {

class SpatialIndex {
public:
    static constexpr double kPointsPerCell = 8;  // mean over the bounding box, when the cell size is chosen
    static constexpr int kMaxCellsPerAxis = 1024;

    SpatialIndex() = default;
    // Over points (their positions are copied in cell order); cell_nm <= 0:
    // chosen from the density.
    explicit SpatialIndex(std::span<const Vec3> points, double cell_nm = 0);
    // Over the element centres of level l of g (indices are the level's).
    static SpatialIndex of_level(const Genome& g, LevelId l, double cell_nm = 0);

    size_t size() const { return n_; }
    double cell_nm() const { return cell_; }

    // Calls f(index, squared distance) for every point within radius of p
    // (distance <= radius), cell by cell.
    template <class F>
    void for_each_within(Vec3 p, double radius, F&& f) const;
    // The indices within radius of p, ascending.
    std::vector<uint32_t> within(Vec3 p, double radius) const;
    // The nearest point within max_distance of p: its index and distance;
    // {kNone, inf} when there is none.
    static constexpr uint32_t kNone = 0xFFFFFFFFu;
    struct Hit {
        uint32_t index = kNone;
        double distance = 0;
    };
    Hit nearest(Vec3 p, double max_distance) const;

    // The cells of the grid (for callers that walk cells): cell coordinates
    // of a point (clamped to the grid) and the points of a cell.
    struct Cell {
        int x = 0, y = 0, z = 0;
    };
    Cell cell_of(Vec3 p) const;
    int cells_x() const { return nx_; }
    int cells_y() const { return ny_; }
    int cells_z() const { return nz_; }
    size_t cell_id(int x, int y, int z) const { return (static_cast<size_t>(z) * ny_ + y) * nx_ + x; }
    // Points of cell id: slots [cell_begin()[id], cell_begin()[id + 1]) of
    // order() (the point indices, ascending within a cell) and position(slot).
    const std::vector<uint32_t>& cell_begin() const { return cell_begin_; }
    const uint32_t* order() const { return order_.get(); }
    Vec3 position(size_t slot) const { return {sorted_[slot].x, sorted_[slot].y, sorted_[slot].z}; }
    // Lower corner of cell (x, y, z) in nm.
    Vec3 cell_lo(int x, int y, int z) const;

private:
    struct Pt {  // no initialisers: the buffers are filled once, not zeroed first
        float x, y, z;
    };
    size_t n_ = 0;
    Vec3 lo_{};
    double cell_ = 1;
    int nx_ = 0, ny_ = 0, nz_ = 0;
    std::vector<uint32_t> cell_begin_;  // cells + 1 offsets into order_
    std::unique_ptr<uint32_t[]> order_;  // point indices, by cell, ascending within a cell
    std::unique_ptr<Pt[]> sorted_;       // their positions, in the same order (contiguous per cell)
};

// --- inline -----------------------------------------------------------------

template <class F>
void SpatialIndex::for_each_within(Vec3 p, double radius, F&& f) const {
    if (n_ == 0 || !(radius >= 0)) return;
    const Cell a = cell_of(Vec3{p.x - static_cast<float>(radius), p.y - static_cast<float>(radius), p.z - static_cast<float>(radius)});
    const Cell b = cell_of(Vec3{p.x + static_cast<float>(radius), p.y + static_cast<float>(radius), p.z + static_cast<float>(radius)});
    const double r2 = radius * radius;
    for (int z = a.z; z <= b.z; ++z)
        for (int y = a.y; y <= b.y; ++y)
            for (int x = a.x; x <= b.x; ++x) {
                const size_t id = cell_id(x, y, z);
                for (uint32_t k = cell_begin_[id]; k < cell_begin_[id + 1]; ++k) {
                    const Pt q = sorted_[k];
                    const double dx = double{q.x} - p.x, dy = double{q.y} - p.y, dz = double{q.z} - p.z;
                    const double d2 = dx * dx + dy * dy + dz * dz;
                    if (d2 <= r2) f(order_[k], d2);
                }
            }
}

}  // namespace st::query
