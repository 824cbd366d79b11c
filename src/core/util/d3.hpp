// Double-precision 3-vectors for geometry that fits frames to atoms
// (the template reader, nucleosome frames). Header-only, C++17.
#pragma once

#include <cmath>

namespace st::util {

struct D3 {
    double x = 0, y = 0, z = 0;
};
inline D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
// a / |a|; the x axis for a zero vector.
inline double norm(D3 a) { return std::sqrt(dot(a, a)); }
inline D3 unit(D3 a) {
    const double n = std::sqrt(dot(a, a));
    return n > 0 ? a * (1 / n) : D3{1, 0, 0};
}

}  // namespace st::util
