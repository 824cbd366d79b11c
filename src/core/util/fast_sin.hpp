// A sine for the generator's smooth warp: plain arithmetic (a reduction by
// pi and an odd Taylor polynomial to x^19), about four times cheaper than
// libm's sin and the same on every compiler and in WebAssembly. Absolute
// error a few units in the last place for |x| up to 1e4 (the warp's
// arguments stay under 30); tested against std::sin.
#pragma once

#include <cmath>
#include <cstdint>

namespace st {

inline double fast_sin(double x) {
    constexpr double kInvPi = 0.31830988618379067154;
    // pi in three parts of 26 significant bits at most (Cody and Waite), so
    // that k times the first two is exact for |k| < 2^26.
    constexpr double kPi1 = 3.1415926218032837, kPi2 = 3.1786509424591713e-08, kPi3 = 1.2246467991473532e-16;
    const double k = std::floor(x * kInvPi + 0.5);
    const double r = ((x - k * kPi1) - k * kPi2) - k * kPi3;  // in [-pi/2, pi/2]
    const double r2 = r * r;
    // sin r = r - r^3/3! + r^5/5! - ... ; the first term left out, r^21/21!,
    // is under 3e-16 at pi/2.
    // 1/n! for the odd powers 19, 17, ..., 3, alternating in sign.
    constexpr double kCoeff[] = {-1.0 / 121645100408832000, 1.0 / 355687428096000, -1.0 / 1307674368000,
                                 1.0 / 6227020800,          -1.0 / 39916800,       1.0 / 362880,
                                 -1.0 / 5040,               1.0 / 120,             -1.0 / 6};
    double p = 0;
    for (double c : kCoeff) p = p * r2 + c;
    p = p * r2 + 1;
    const double s = r * p;
    return (static_cast<int64_t>(k) & 1) ? -s : s;  // sin(r + k pi) = (-1)^k sin r
}

}  // namespace st
