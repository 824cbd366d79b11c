// Territory placement by relaxation: spheres start at their target depth in
// random directions, then overlaps are pushed apart, the nucleus wall holds
// them in, and a weak spring pulls each toward its target depth.
#include "core/synth/territories.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/rng.hpp"

namespace st::synth {

std::vector<Vec3> place_territories(const std::vector<TerritoryInput>& in, double nucleus_radius,
                                    uint64_t seed) {
    const size_t n = in.size();
    struct D3 { double x, y, z; };
    std::vector<D3> c(n);
    std::vector<double> target(n);
    Rng rng(seed ^ 0x7e771704ull);
    for (size_t i = 0; i < n; ++i) {
        const double room = std::max(0.0, nucleus_radius - in[i].radius);
        target[i] = room * (0.1 + 0.85 * in[i].radial_rank);
        // Uniform random direction.
        const double u = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * M_PI);
        const double s = std::sqrt(1 - u * u);
        c[i] = {target[i] * s * std::cos(phi), target[i] * s * std::sin(phi), target[i] * u};
    }
    const int iterations = 3000;
    for (int it = 0; it < iterations; ++it) {
        const double spring = it < iterations - 500 ? 0.06 : 0.0;  // the last rounds only separate
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j) {
                const double dx = c[j].x - c[i].x, dy = c[j].y - c[i].y, dz = c[j].z - c[i].z;
                const double d = std::sqrt(dx * dx + dy * dy + dz * dz) + 1e-9;
                const double overlap = in[i].radius + in[j].radius - d;
                if (overlap <= 0) continue;
                // Lighter (smaller) spheres move more.
                const double vi = std::pow(in[i].radius, 3), vj = std::pow(in[j].radius, 3);
                const double wi = vj / (vi + vj), wj = vi / (vi + vj);
                const double k = 0.5 * overlap / d;
                c[i] = {c[i].x - dx * k * wi * 2, c[i].y - dy * k * wi * 2, c[i].z - dz * k * wi * 2};
                c[j] = {c[j].x + dx * k * wj * 2, c[j].y + dy * k * wj * 2, c[j].z + dz * k * wj * 2};
            }
        for (size_t i = 0; i < n; ++i) {
            double r = std::sqrt(c[i].x * c[i].x + c[i].y * c[i].y + c[i].z * c[i].z) + 1e-9;
            const double want = r + spring * (target[i] - r);
            const double room = std::max(0.0, nucleus_radius - in[i].radius);
            const double r2 = std::min(want, room);
            const double f = r2 / r;
            c[i] = {c[i].x * f, c[i].y * f, c[i].z * f};
        }
    }
    std::vector<Vec3> out(n);
    for (size_t i = 0; i < n; ++i)
        out[i] = {static_cast<float>(c[i].x), static_cast<float>(c[i].y), static_cast<float>(c[i].z)};
    return out;
}

}  // namespace st::synth
