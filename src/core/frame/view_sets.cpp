#include "core/frame/view_sets.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/model/parallel.hpp"

namespace st::frame {
namespace {

constexpr size_t kThreads = 4;
constexpr uint32_t kMaxSpheres = 65536;  // ViewSets::items are 16-bit  // orthographic views made at once (chosen, not tuned: this VM has 2 cores)

double dot(Vec3 a, Vec3 b) { return double{a.x} * b.x + double{a.y} * b.y + double{a.z} * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 unit(Vec3 a) { return a * static_cast<float>(1 / std::sqrt(dot(a, a))); }

// The farthest any direction lies from its nearest of n lattice points
// (radians): the circumradius of a hexagon of the area per point, with a
// margin for the lattice's irregular cells.
double covering_radius(int n) {
    constexpr double kIrregular = 1.25;
    return kIrregular * std::sqrt(2 * (4 * M_PI / n) / (3 * std::sqrt(3.0)));
}

}  // namespace

std::vector<Vec3> fibonacci_directions(int n) {
    std::vector<Vec3> d;
    d.reserve(static_cast<size_t>(std::max(n, 0)));
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = golden * i;
        d.push_back({static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)), static_cast<float>(z)});
    }
    return d;
}

std::vector<uint8_t> seen_along(const std::vector<TemplateItem>& table, uint32_t count, Vec3 dir, double pixel_nm,
                                double depth_slack_nm, std::vector<uint32_t>* owned) {
    count = std::min<uint32_t>(count, static_cast<uint32_t>(table.size()));
    std::vector<uint8_t> seen(count, 0);
    if (count == 0 || pixel_nm <= 0) return seen;
    const Vec3 d = unit(dir), u = unit(cross(d, std::abs(d.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0})), v = cross(d, u);
    // Each sphere as a disc on the view's grid: its centre in pixels, depth, radius in pixels, the pixel box it covers.
    struct Disc {
        float x, y, w, r;
        int x0, x1, y0, y1;
    };
    std::vector<Disc> discs(count);
    double half = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const Vec3 p{table[i].x, table[i].y, table[i].z};
        half = std::max({half, std::abs(dot(p, u)) + table[i].r, std::abs(dot(p, v)) + table[i].r});
    }
    const int n = std::max(1, static_cast<int>(std::ceil(2 * half / pixel_nm)));
    const double per_px = 1 / pixel_nm;
    for (uint32_t i = 0; i < count; ++i) {
        const Vec3 p{table[i].x, table[i].y, table[i].z};
        Disc& c = discs[i];
        // Pixel k's centre lies at k + 0.5 in these units.
        c.x = static_cast<float>((dot(p, u) + half) * per_px - 0.5), c.y = static_cast<float>((dot(p, v) + half) * per_px - 0.5);
        c.w = static_cast<float>(dot(p, d) * per_px), c.r = static_cast<float>(table[i].r * per_px);
        c.x0 = std::max(0, static_cast<int>(std::ceil(c.x - c.r))), c.x1 = std::min(n - 1, static_cast<int>(std::floor(c.x + c.r)));
        c.y0 = std::max(0, static_cast<int>(std::ceil(c.y - c.r))), c.y1 = std::min(n - 1, static_cast<int>(std::floor(c.y + c.r)));
    }
    // The front depth at every pixel (in pixels along d).
    std::vector<float> front(static_cast<size_t>(n) * n, std::numeric_limits<float>::infinity());
    for (const Disc& c : discs)
        for (int y = c.y0; y <= c.y1; ++y) {
            const float dy = static_cast<float>(y) - c.y, rest = c.r * c.r - dy * dy;
            float* row = front.data() + static_cast<size_t>(y) * n;
            for (int x = c.x0; x <= c.x1; ++x) {
                const float dx = static_cast<float>(x) - c.x, q = rest - dx * dx;
                if (q > 0) row[x] = std::min(row[x], c.w - std::sqrt(q));
            }
        }
    // f(pixel's front, the disc's depth there) over the disc's pixels until it answers true.
    auto any_pixel = [&](const Disc& c, auto&& f) {
        for (int y = c.y0; y <= c.y1; ++y) {
            const float dy = static_cast<float>(y) - c.y, rest = c.r * c.r - dy * dy;
            float* row = front.data() + static_cast<size_t>(y) * n;
            for (int x = c.x0; x <= c.x1; ++x) {
                const float dx = static_cast<float>(x) - c.x, q = rest - dx * dx;
                if (q > 0 && f(row[x], c.w - std::sqrt(q))) return;
            }
        }
    };
    if (owned) {
        owned->assign(count, 0);
        for (uint32_t i = 0; i < count; ++i)
            any_pixel(discs[i], [&](float at, float z) {
                (*owned)[i] += z <= at ? 1 : 0;
                return false;
            });
    }
    // Seen: w - sqrt(q) <= front + slack somewhere, that is sqrt(q) >= t = w - front - slack (no root needed).
    // (With a thousandth of a pixel more, for the rounding of the front's own root.)
    const auto slack = static_cast<float>(depth_slack_nm * per_px) + 1e-3f;
    for (uint32_t i = 0; i < count; ++i) {
        const Disc& c = discs[i];
        for (int y = c.y0; y <= c.y1 && !seen[i]; ++y) {
            const float dy = static_cast<float>(y) - c.y, rest = c.r * c.r - dy * dy;
            const float* row = front.data() + static_cast<size_t>(y) * n;
            for (int x = c.x0; x <= c.x1; ++x) {
                const float dx = static_cast<float>(x) - c.x, q = rest - dx * dx, t = c.w - row[x] - slack;
                if (q > 0 && (t <= 0 || q >= t * t)) {
                    seen[i] = 1;
                    break;
                }
            }
        }
    }
    return seen;
}

uint64_t view_sets_key(const std::vector<TemplateItem>& table, uint32_t count, const ViewSetParams& p) {
    // FNV-1a over the bits of each sphere's centre and radius.
    count = std::min<uint32_t>(count, static_cast<uint32_t>(table.size()));
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) h = (h ^ ((v >> (8 * i)) & 0xFF)) * 1099511628211ull;
    };
    auto mix_double = [&](double d) {
        uint64_t b;
        std::memcpy(&b, &d, sizeof(b));
        mix(static_cast<uint32_t>(b)), mix(static_cast<uint32_t>(b >> 32));
    };
    mix(static_cast<uint32_t>(kViewSetsVersion));
    mix(count);
    mix(static_cast<uint32_t>(p.directions)), mix(static_cast<uint32_t>(p.samples));
    for (const double d : p.cone_deg) mix_double(d);
    for (const double d : {p.pixel_nm, p.depth_slack_nm, p.max_share}) mix_double(d);
    for (uint32_t i = 0; i < count; ++i)
        for (const float f : {table[i].x, table[i].y, table[i].z, table[i].r}) {
            uint32_t b;
            std::memcpy(&b, &f, sizeof(b));
            mix(b);
        }
    return h;
}

ViewSets make_view_sets(const std::vector<TemplateItem>& table, uint32_t count, const ViewSetParams& p, uint64_t key) {
    count = std::min<uint32_t>(count, static_cast<uint32_t>(table.size()));
    ViewSets vs;
    vs.key = key;
    vs.spheres = count;
    if (count == 0 || count > kMaxSpheres || p.directions < 1 || p.samples < 1) return vs;
    // One bit per sphere and sample direction.
    const size_t words = (count + 63) / 64;
    const std::vector<Vec3> samples = fibonacci_directions(p.samples);
    std::vector<uint64_t> seen(samples.size() * words, 0);
    for_chunks(samples.size(), worker_count(kThreads), [&](size_t, size_t b, size_t e) {
        for (size_t s = b; s < e; ++s) {
            const auto flags = seen_along(table, count, samples[s], p.pixel_nm, p.depth_slack_nm);
            for (uint32_t i = 0; i < count; ++i)
                if (flags[i]) seen[s * words + i / 64] |= uint64_t{1} << (i % 64);
        }
    });
    vs.directions = fibonacci_directions(p.directions);
    vs.offsets.push_back(0);
    std::vector<uint64_t> any(words);
    for (const double deg : p.cone_deg) {
        // Every sample within the cone, and those up to the samples' covering
        // radius beyond it: each direction in the cone has one at most that far.
        const double rad = deg * M_PI / 180, reach = std::cos(std::min(M_PI, rad + covering_radius(p.samples)));
        const size_t from = vs.items.size(), offsets_from = vs.offsets.size();
        for (const Vec3& c : vs.directions) {
            std::fill(any.begin(), any.end(), 0);
            for (size_t s = 0; s < samples.size(); ++s)
                if (dot(c, samples[s]) >= reach)
                    for (size_t w = 0; w < words; ++w) any[w] |= seen[s * words + w];
            for (uint32_t i = 0; i < count; ++i)
                if ((any[i / 64] >> (i % 64)) & 1) vs.items.push_back(static_cast<uint16_t>(i));
            vs.offsets.push_back(static_cast<uint32_t>(vs.items.size()));
        }
        // Wider cones only hold more: stop at the first size not worth its draws.
        if (static_cast<double>(vs.items.size() - from) > p.max_share * count * static_cast<double>(vs.directions.size())) {
            vs.items.resize(from);
            vs.offsets.resize(offsets_from);
            break;
        }
        vs.cone_rads.push_back(rad);
    }
    if (vs.cone_rads.empty()) vs.directions.clear(), vs.offsets.clear();
    return vs;
}

int ViewSets::find(Vec3 dir, double spread) const {
    int best = -1;
    double best_dot = -2;
    for (size_t k = 0; k < directions.size(); ++k)
        if (const double c = dot(dir, directions[k]); c > best_dot) best_dot = c, best = static_cast<int>(k);
    if (best < 0) return -1;
    const double need = std::acos(std::clamp(best_dot, -1.0, 1.0)) + spread;
    for (size_t size = 0; size < cone_rads.size(); ++size)
        if (need <= cone_rads[size]) return static_cast<int>(size * directions.size()) + best;
    return -1;
}

namespace {

constexpr char kMagic[8] = {'S', 'T', 'V', 'S', 'E', 'T', 'S', '1'};

template <class T>
void put(std::string& out, const T* data, size_t n) {
    out.append(reinterpret_cast<const char*>(data), n * sizeof(T));
}

// Reads n values from the front of `in`; false when it holds fewer.
template <class T>
bool take(std::string_view& in, T* data, size_t n) {
    if (n > in.size() / sizeof(T)) return false;
    if (n == 0) return true;  // data may be null
    std::memcpy(data, in.data(), n * sizeof(T));
    in.remove_prefix(n * sizeof(T));
    return true;
}

}  // namespace

// Little-endian, as the machine lays them out: magic, key, spheres, then
// the counts of cone sizes, directions and items, then the arrays.
std::string encode(const ViewSets& vs) {
    std::string out(kMagic, sizeof(kMagic));
    const uint64_t head[5] = {vs.key, vs.spheres, vs.cone_rads.size(), vs.directions.size(), vs.items.size()};
    put(out, head, 5);
    put(out, vs.cone_rads.data(), vs.cone_rads.size());
    put(out, vs.directions.data(), vs.directions.size());
    put(out, vs.offsets.data(), vs.offsets.size());
    put(out, vs.items.data(), vs.items.size());
    return out;
}

std::optional<ViewSets> decode_view_sets(std::string_view in, uint64_t key) {
    char magic[sizeof(kMagic)];
    uint64_t head[5];
    if (!take(in, magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0 || !take(in, head, 5)) return std::nullopt;
    constexpr uint64_t kMost = uint64_t{1} << 32;
    if (head[0] != key || head[1] > kMaxSpheres || head[2] > 64 || head[3] > kMost || head[4] > kMost) return std::nullopt;
    // The arrays must fill the rest exactly: checked before anything is allocated.
    const uint64_t offsets = head[2] == 0 ? 0 : head[2] * head[3] + 1;
    if (head[2] * sizeof(double) + head[3] * sizeof(Vec3) + offsets * sizeof(uint32_t) + head[4] * sizeof(uint16_t) != in.size())
        return std::nullopt;
    ViewSets vs;
    vs.key = head[0];
    vs.spheres = static_cast<uint32_t>(head[1]);
    vs.cone_rads.resize(head[2]);
    vs.directions.resize(head[3]);
    vs.offsets.resize(offsets);
    vs.items.resize(head[4]);
    if (!take(in, vs.cone_rads.data(), vs.cone_rads.size()) || !take(in, vs.directions.data(), vs.directions.size()) ||
        !take(in, vs.offsets.data(), vs.offsets.size()) || !take(in, vs.items.data(), vs.items.size()) || !in.empty())
        return std::nullopt;
    // Consistent: offsets ascending from 0 to the items, items in range.
    if (!vs.offsets.empty() && (vs.offsets.front() != 0 || vs.offsets.back() != vs.items.size())) return std::nullopt;
    if (!std::is_sorted(vs.offsets.begin(), vs.offsets.end())) return std::nullopt;
    for (const uint16_t i : vs.items)
        if (i >= vs.spheres) return std::nullopt;
    return vs;
}

}  // namespace st::frame
