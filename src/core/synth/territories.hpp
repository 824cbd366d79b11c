// Places chromosome territories as non-overlapping spheres in the nucleus,
// each at a radial depth that follows its gene density.
#pragma once

#include <cstdint>
#include <vector>

#include "core/model/genome.hpp"

namespace st::synth {

struct TerritoryInput {
    double radius;        // nm
    double radial_rank;   // 0 = innermost (most gene-dense), 1 = outermost
};

// Returns territory centres (nm, nucleus centre at the origin).
std::vector<Vec3> place_territories(const std::vector<TerritoryInput>& in, double nucleus_radius,
                                    uint64_t seed);

}  // namespace st::synth
