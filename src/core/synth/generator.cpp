// Generator of the built-in genome (see generator.hpp for the model).
#include "core/synth/generator.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/synth/hilbert.hpp"
#include "core/synth/territories.hpp"
#include "core/util/embedded_data.hpp"
#include "core/util/fast_sin.hpp"
#include "core/util/rng.hpp"

namespace st::synth {

std::vector<ChromosomeSpec> hg38_chromosomes() {
    std::map<std::string, double> genes;
    {
        std::istringstream in{std::string(embedded::gene_counts_tsv())};
        std::string name;
        double count;
        while (in >> name >> count) genes[name] = count;
    }
    std::vector<ChromosomeSpec> out;
    std::istringstream in{std::string(embedded::hg38_chrom_sizes())};
    std::string name;
    uint64_t len;
    while (in >> name >> len) {
        const double g = genes.count(name) ? genes[name] : 0.0;
        out.push_back({name, static_cast<uint32_t>(len), g / (static_cast<double>(len) / 1e6)});
    }
    return out;
}

std::vector<std::string> preset_names() {
    return {"human", "human-xy", "haploid", "coarse", "mini", "chr19"};
}

bool apply_preset(const std::string& name, GeneratorOptions& o) {
    if (name == "human") {
        o.karyotype = Karyotype::XX;
    } else if (name == "human-xy") {
        o.karyotype = Karyotype::XY;
    } else if (name == "haploid") {
        o.karyotype = Karyotype::Haploid;
    } else if (name == "coarse") {
        o.finest = LevelId::Fiber;
    } else if (name == "mini") {
        o.length_scale = 0.01;
        o.fibers_per_locus = 10;
        o.nucleus_diameter_nm = 6000 * std::cbrt(0.01);
    } else if (name == "chr19") {
        o.only = {"chr19"};
    } else {
        return false;
    }
    return true;
}

std::string options_key(const GeneratorOptions& o) {
    std::string only;
    for (const auto& s : o.only) only += s + ",";
    // The leading generator version changes whenever the same options make a
    // different genome, so that caches of an older generator are not reused
    // (g2: domain mixing and flattened gene-poor territories; g3: consecutive
    // nucleosomes no further apart than their linker DNA reaches, issue 8;
    // g4: the warp's sine computed by fast_sin, a few positions an ulp apart).
    return fmt::format("g4-k{}-o{}-ls{}-f{}-bp{}-npf{}-fpl{}-d{}-fill{}-r{}-s{}", static_cast<int>(o.karyotype),
                       only, o.length_scale, static_cast<int>(o.finest), o.bp_per_nucleosome,
                       o.nucleosomes_per_fiber, o.fibers_per_locus, o.nucleus_diameter_nm,
                       o.territory_fill, o.nucleosome_radius_nm, o.seed);
}

namespace {

constexpr double kTerritoryMargin = 1.08;

struct Mat3 {
    double m[3][3];
};

// Uniform random rotation (Shoemake's quaternion method).
Mat3 random_rotation(Rng& rng) {
    const double u1 = rng.uniform(), u2 = rng.uniform(0, 2 * M_PI), u3 = rng.uniform(0, 2 * M_PI);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const double w = a * std::sin(u2), x = a * std::cos(u2), y = b * std::sin(u3), z = b * std::cos(u3);
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

// A smooth random displacement of the unit ball (two octaves of sines), so
// that territories are not perfect lattices.
struct Warp {
    double f[6][3], ph[6], amp[6];
    explicit Warp(Rng& rng) {
        for (int k = 0; k < 6; ++k) {
            const double freq = k < 3 ? 2.5 : 6.0;
            for (auto& c : f[k]) c = rng.uniform(-1, 1) * freq;
            ph[k] = rng.uniform(0, 2 * M_PI);
            amp[k] = k < 3 ? 0.07 : 0.025;
        }
    }
    void apply(double& x, double& y, double& z) const {
        double d[3] = {0, 0, 0};
        for (int k = 0; k < 6; ++k) {
            const double s = amp[k] * fast_sin(f[k][0] * x + f[k][1] * y + f[k][2] * z + ph[k]);
            d[k % 3] += s;
        }
        x += d[0];
        y += d[1];
        z += d[2];
    }
};

// Domain mixing along the chain: a random displacement that is a smooth
// function of the position on the chain (random offsets at knots every
// `knot_bp`, smoothstep in between), at two scales: loop/TAD-sized 100 kb
// and compartment-sized 1 Mb. The Hilbert curve alone keeps every run of the
// chain in its own box, so only the surfaces of boxes touch and P(s) falls
// as s^-1.3 at 100 kb resolution; displacing the boxes against each other
// by a fraction of their own size makes them interpenetrate, which brings
// P(s) to the s^-1.1 of Hi-C (Lieberman-Aiden 2009). Consecutive elements
// move together (a knot interval is hundreds of nucleosomes), so the chain
// stays continuous and every run stays compact.
struct ChainNoise {
    struct Octave {
        double per = 1;  // finest elements per knot interval
        std::vector<double> k;  // 3 per knot, ball units
    };
    std::vector<Octave> oct;
    // Octaves of (knot_bp, amplitude relative to the size of a ball of that
    // much chain at the nucleus's density).
    static constexpr double kOctaves[][2] = {{100e3, 0.5}, {1e6, 0.35}};

    ChainNoise(Rng& rng, uint64_t n, double bp_per_elem, double v_elem, double radius) {
        for (const auto& ko : kOctaves) {
            Octave o;
            o.per = ko[0] / bp_per_elem;
            const double amp = ko[1] * std::cbrt(o.per * v_elem) / radius;
            const auto knots = static_cast<size_t>(static_cast<double>(n) / o.per) + 2;
            o.k.resize(3 * knots);
            for (double& v : o.k) v = rng.uniform(-amp, amp);
            oct.push_back(std::move(o));
        }
    }
    void apply(uint64_t i, double& x, double& y, double& z) const {
        for (const Octave& o : oct) {
            const double t = static_cast<double>(i) / o.per;
            const auto k = static_cast<size_t>(t);
            const double f = t - static_cast<double>(k), w = f * f * (3 - 2 * f);
            const double* a = &o.k[3 * k];
            x += a[0] + w * (a[3] - a[0]);
            y += a[1] + w * (a[4] - a[1]);
            z += a[2] + w * (a[5] - a[2]);
        }
    }
};

// Gene-poor territories are flattened against the nuclear periphery (as
// lamina-associated heterochromatin is): the part of the ball facing the
// centre is squeezed toward the outer surface along the radial direction u,
// to depth fraction q of the diameter. The lens stays inside the original
// ball, so no territory overlaps a neighbour it did not overlap before, but
// the territory's chromatin lies farther out: the mean radius of a large
// gene-poor territory pressed on the wall then exceeds that of a smaller
// gene-medium one, which a sphere cannot do (its centre is at most R - r).
constexpr double kFlattenFrom = 0.3;   // radial rank (0 densest .. 1 poorest) where flattening starts
constexpr double kFlattenMin = 0.7;    // q of the most gene-poor territory
double flattening(double radial_rank) {
    return 1 - (1 - kFlattenMin) * std::clamp((radial_rank - kFlattenFrom) / (1 - kFlattenFrom), 0.0, 1.0);
}

// Consecutive nucleosomes are joined by their linker DNA, so their centres
// are no further apart than its contour length: (repeat - core) base pairs
// at 0.34 nm each, 18 nm for a 200 bp repeat. The Hilbert curve, the warp and
// the jitter leave about one step in five longer than that (the steps' median
// is 13 nm, the density's); a few Gauss-Seidel sweeps of a distance
// constraint (each too-long step shortened from both ends, as position-based
// dynamics does) pull those pairs together by a few nm and leave the rest.
// Every move is toward a neighbour, so the chain stays inside the nucleus.
constexpr double kCoreBp = 147;           // DNA wrapped on a histone core (Luger 1997)
constexpr double kBpRiseNm = 0.34;        // B-DNA rise per base pair
constexpr int kLinkerSweeps = 24;         // forward and backward passes, alternating
constexpr double kLinkerSlack = 0.98;     // aim a little short of the contour length

void bound_linker_steps(Vec3* p, uint64_t n, double max_step) {
    const double target = kLinkerSlack * max_step;
    for (int sweep = 0; sweep < kLinkerSweeps; ++sweep) {
        bool moved = false;
        const bool forward = sweep % 2 == 0;
        for (uint64_t k = 0; k + 1 < n; ++k) {
            const uint64_t i = forward ? k : n - 2 - k;
            Vec3& a = p[i];
            Vec3& b = p[i + 1];
            const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
            const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (d <= max_step) continue;
            const double f = 0.5 * (d - target) / d;
            a = {static_cast<float>(a.x + f * dx), static_cast<float>(a.y + f * dy), static_cast<float>(a.z + f * dz)};
            b = {static_cast<float>(b.x - f * dx), static_cast<float>(b.y - f * dy), static_cast<float>(b.z - f * dz)};
            moved = true;
        }
        if (!moved) return;
    }
}

struct ChromPlan {
    ChromosomeSpec spec;
    Copy copy;
    uint16_t copy_index;
    uint32_t length;
    uint64_t count[kLevelCount] = {};   // elements per level
    uint64_t offset[kLevelCount] = {};  // first global index per level
};

}  // namespace

// The job's state: the plan of every chromosome, the territories, the
// genome being filled (generate's locals, shared by its threads).
struct GenerationJob::State {
    GeneratorOptions o;
    Progress progress;
    int finest = 0;
    uint64_t bp[kLevelCount] = {};
    double rn = 0, v_elem = 0;
    std::vector<ChromPlan> plan;
    uint64_t total[kLevelCount] = {};
    std::vector<TerritoryInput> tin;
    std::vector<double> terr_r;
    std::vector<Vec3> centre;
    Genome g;
    std::atomic<uint64_t> done{0};
    std::atomic<size_t> next{0};
    std::vector<size_t> order;
    std::vector<Point3d> scratch;  // step()'s (one thread); generate's threads have their own
    Role role = Role::Genome;
    bool allocated = false;
    std::vector<uint8_t> derived;  // per chromosome of `order`: its levels are complete
    void allocate();
    void place(size_t t, std::vector<Point3d>& pts, Vec3* out, bool report);
    void derive(size_t t);
    void fill(size_t t, std::vector<Point3d>& pts) {
        place(t, pts, &g.levels[finest].pos[plan[order[t]].offset[finest]], true);
        derive(t);
    }
};

GenerationJob::GenerationJob(const GeneratorOptions& opts, Progress prog, Role role) : s_(std::make_unique<State>()) {
    State& S = *s_;
    S.o = opts;
    S.role = role;
    S.progress = std::move(prog);
    const GeneratorOptions& o = S.o;
    if (o.bp_per_nucleosome == 0 || o.nucleosomes_per_fiber == 0 || o.fibers_per_locus == 0)
        throw std::invalid_argument("generator: element sizes must be positive");
    if (!(o.length_scale > 0) || !(o.nucleus_diameter_nm > 0) || !(o.territory_fill > 0))
        throw std::invalid_argument("generator: scale, diameter and fill must be positive");
    const int finest = S.finest = static_cast<int>(o.finest);
    if (finest < 1) throw std::invalid_argument("generator: the finest level must be locus or finer");

    // Base pairs per element of each level.
    uint64_t* bp = S.bp;
    bp[3] = o.bp_per_nucleosome;
    bp[2] = bp[3] * o.nucleosomes_per_fiber;
    bp[1] = bp[2] * o.fibers_per_locus;
    bp[0] = 0;

    // The karyotype, in the order chr1 (maternal, paternal), chr2, ...
    const auto specs = hg38_chromosomes();
    std::vector<ChromPlan> all;
    for (const auto& s : specs) {
        const bool is_x = s.name == "chrX", is_y = s.name == "chrY";
        std::vector<Copy> copies;
        if (o.karyotype == Karyotype::Haploid) {
            if (!is_y) copies = {Copy::Maternal};
        } else if (is_y) {
            if (o.karyotype == Karyotype::XY) copies = {Copy::Paternal};
        } else if (is_x && o.karyotype == Karyotype::XY) {
            copies = {Copy::Maternal};
        } else {
            copies = {Copy::Maternal, Copy::Paternal};
        }
        uint16_t ci = 0;
        for (Copy c : copies) {
            ChromPlan p{s, c, ci++, 0};
            p.length = static_cast<uint32_t>(
                std::max<double>(static_cast<double>(bp[finest]), std::round(s.length * o.length_scale)));
            for (int k = 1; k <= finest; ++k) p.count[k] = (p.length + bp[k] - 1) / bp[k];
            p.count[0] = 1;
            all.push_back(p);
        }
    }
    // Volume per finest element from the whole karyotype, so that a subset
    // (one chromosome) keeps the density of a full nucleus.
    uint64_t total_full = 0;
    for (const auto& p : all) total_full += p.count[finest];
    const double rn = S.rn = 0.5 * o.nucleus_diameter_nm;
    const double v_nucleus = 4.0 / 3.0 * M_PI * rn * rn * rn;
    const double v_elem = S.v_elem = o.territory_fill * v_nucleus / static_cast<double>(total_full);

    std::vector<ChromPlan>& plan = S.plan;
    for (const auto& p : all)
        if (o.only.empty() || std::find(o.only.begin(), o.only.end(), p.spec.name) != o.only.end())
            plan.push_back(p);
    if (plan.empty()) throw std::invalid_argument("generator: no chromosome selected");
    uint64_t* total = S.total;
    for (auto& p : plan)
        for (int k = 0; k <= finest; ++k) {
            p.offset[k] = total[k];
            total[k] += p.count[k];
        }
    if (total[finest] > 0xFFFFFFF0ull) throw std::invalid_argument("generator: too many elements");

    // Territories: radius from volume, depth from gene-density rank.
    std::vector<double> density;
    for (const auto& p : plan) density.push_back(p.spec.gene_density);
    std::vector<double> sorted = density;
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    std::vector<TerritoryInput>& tin = S.tin;
    std::vector<double>& terr_r = S.terr_r;
    for (size_t i = 0; i < plan.size(); ++i) {
        const double r = std::cbrt(3.0 * static_cast<double>(plan[i].count[finest]) * v_elem / (4 * M_PI));
        const auto rank = static_cast<double>(std::lower_bound(sorted.begin(), sorted.end(), density[i],
                                                               std::greater<>()) - sorted.begin());
        // Placed with room for the warp and jitter that roughen its surface.
        tin.push_back({r * kTerritoryMargin, plan.size() > 1 ? rank / static_cast<double>(plan.size() - 1) : 0.0});
        terr_r.push_back(r);
    }
    S.centre = place_territories(tin, rn, o.seed);

    Genome& g = S.g;
    g.assembly = "hg38";
    g.level_count = finest + 1;
    for (int k = 0; k <= finest; ++k) {
        const double m = k == 0 ? 0.0 : static_cast<double>(bp[k] / bp[finest]);
        g.levels[k].uniform_radius = static_cast<float>(0.8 * std::cbrt(3.0 * m * v_elem / (4 * M_PI)));
    }
    if (finest == 3) g.levels[3].uniform_radius = static_cast<float>(o.nucleosome_radius_nm);
    for (const auto& p : plan) g.chromosomes.push_back({p.spec.name, p.copy, p.copy_index, p.length});

    std::vector<size_t>& order = S.order;
    order.resize(plan.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return plan[a].count[finest] > plan[b].count[finest]; });
    S.derived.assign(order.size(), 0);
}

// The genome's arrays: most of its memory, first touched here (in the page,
// the growth of the module's memory costs about as much as placing the
// chromosomes), so a job allocates them when it first needs them.
void GenerationJob::State::allocate() {
    if (allocated) return;
    if (role == Role::Placer) throw std::logic_error("generator: a placer job has no genome");
    allocated = true;
    for (int k = 0; k <= finest; ++k) {
        Level& lv = g.levels[k];
        lv.pos.resize(total[k]);
        lv.start.resize(total[k]);
        if (k > 0) lv.parent.resize(total[k]);
        if (k < finest) lv.radius.resize(total[k]);
    }
    g.levels[0].end.resize(plan.size());
    for (size_t c = 0; c < plan.size(); ++c) {
        g.levels[0].start[c] = 0;
        g.levels[0].end[c] = plan[c].length;
    }
}

// One chromosome of the plan (order[t]): its finest level along the
// fractal globule, written to out (count[finest] positions).
void GenerationJob::State::place(size_t t, std::vector<Point3d>& pts, Vec3* out, bool report) {
    const size_t c = order[t];
    const ChromPlan& p = plan[c];
    Rng rng(o.seed * 0x9E3779B97F4A7C15ull + c * 7919 + 1);
    const float room_radius = g.levels[finest].uniform_radius;
    const Mat3 rot = random_rotation(rng);
    const Warp warp(rng);
    const double radius = terr_r[c];
    const double spacing = std::cbrt(v_elem);
    const double jitter = 0.2 * spacing / radius;
    const uint64_t n = p.count[finest];
    const ChainNoise mix(rng, n, static_cast<double>(bp[finest]), v_elem, radius);
    const double flat = flattening(tin[c].radial_rank);
    double ux = centre[c].x, uy = centre[c].y, uz = centre[c].z;
    if (const double cn = std::sqrt(ux * ux + uy * uy + uz * uz); cn > 0) {
        ux /= cn;
        uy /= cn;
        uz /= cn;
    } else {
        ux = 1;
        uy = uz = 0;
    }
    pts.resize(n);
    hilbert_fill(n, pts.data());
    const uint64_t chunk = 1u << 16;
    for (uint64_t i = 0; i < n; ++i) {
        double x = 2 * pts[i].x - 1, y = 2 * pts[i].y - 1, z = 2 * pts[i].z - 1;
        cube_to_ball(x, y, z);
        warp.apply(x, y, z);
        mix.apply(i, x, y, z);
        x += rng.uniform(-jitter, jitter);
        y += rng.uniform(-jitter, jitter);
        z += rng.uniform(-jitter, jitter);
        double wx = rot.m[0][0] * x + rot.m[0][1] * y + rot.m[0][2] * z;
        double wy = rot.m[1][0] * x + rot.m[1][1] * y + rot.m[1][2] * z;
        double wz = rot.m[2][0] * x + rot.m[2][1] * y + rot.m[2][2] * z;
        // Flatten toward the outer surface: radial coordinate a -> q a + (1 - q).
        const double shift = (1 - flat) * (1 - (wx * ux + wy * uy + wz * uz));
        wx += shift * ux;
        wy += shift * uy;
        wz += shift * uz;
        double px = centre[c].x + radius * wx, py = centre[c].y + radius * wy, pz = centre[c].z + radius * wz;
        // Keep every sphere inside the nucleus.
        const double pr = std::sqrt(px * px + py * py + pz * pz), room = rn - room_radius;
        if (pr > room) {
            px *= room / pr;
            py *= room / pr;
            pz *= room / pr;
        }
        out[i] = {static_cast<float>(px), static_cast<float>(py), static_cast<float>(pz)};
        if (report && (i + 1) % chunk == 0) {
            const uint64_t now = done += chunk;
            if (progress) progress(now, total[finest]);
        }
    }
    if (report) {
        const uint64_t now = done += n % chunk;
        if (progress) progress(now, total[finest]);
    }
    if (finest == static_cast<int>(LevelId::Nucleosome) && static_cast<double>(bp[3]) > kCoreBp)
        bound_linker_steps(out, n, (static_cast<double>(bp[3]) - kCoreBp) * kBpRiseNm);
}

// The coarser levels of chromosome t from its finest positions (in place):
// ranges, parents, centroids.
void GenerationJob::State::derive(size_t t) {
    const size_t c = order[t];
    const ChromPlan& p = plan[c];
    const uint64_t n = p.count[finest];
    Level& fl = g.levels[finest];
    // Ranges and parents of every level of this chromosome.
    for (int k = 1; k <= finest; ++k) {
        Level& lv = g.levels[k];
        for (uint64_t i = 0; i < p.count[k]; ++i) {
            const uint64_t gi = p.offset[k] + i;
            lv.start[gi] = static_cast<uint32_t>(i * bp[k]);
            lv.parent[gi] = static_cast<uint32_t>(
                p.offset[k - 1] + (k == 1 ? 0 : i * bp[k] / bp[k - 1]));
        }
    }
    // Coarser elements: the centroid of the finest elements they cover,
    // and the radius of the ball with their radius of gyration
    // (Rg^2 = 3/5 R^2), at least the size their volume share gives.
    for (int k = finest - 1; k >= 0; --k) {
        Level& lv = g.levels[k];
        const uint64_t per = k == 0 ? n : bp[k] / bp[finest];
        for (uint64_t i = 0; i < p.count[k]; ++i) {
            const uint64_t b = i * per, e = std::min<uint64_t>(n, b + per);
            double sx = 0, sy = 0, sz = 0, s2 = 0;
            for (uint64_t j = b; j < e; ++j) {
                const Vec3 q = fl.pos[p.offset[finest] + j];
                sx += q.x;
                sy += q.y;
                sz += q.z;
                s2 += double{q.x} * q.x + double{q.y} * q.y + double{q.z} * q.z;
            }
            const double inv = 1.0 / static_cast<double>(e - b);
            const double mx = sx * inv, my = sy * inv, mz = sz * inv;
            const double rg2 = std::max(0.0, s2 * inv - (mx * mx + my * my + mz * mz));
            const uint64_t gi = p.offset[k] + i;
            lv.pos[gi] = {static_cast<float>(mx), static_cast<float>(my), static_cast<float>(mz)};
            lv.radius[gi] = static_cast<float>(std::max(std::sqrt(rg2 * 5.0 / 3.0), double{lv.uniform_radius}));
        }
    }
    derived[t] = 1;
}

GenerationJob::~GenerationJob() = default;

size_t GenerationJob::chromosomes() const { return s_->order.size(); }

bool GenerationJob::step() {
    State& S = *s_;
    const size_t t = S.next.fetch_add(1);
    if (t >= S.order.size()) {
        S.scratch = {};
        return false;
    }
    S.allocate();
    S.fill(t, S.scratch);
    return true;
}

size_t GenerationJob::claim() {
    const size_t t = s_->next.fetch_add(1);
    return std::min(t, s_->order.size());
}

std::vector<Vec3> GenerationJob::place(size_t t) const {
    if (t >= s_->order.size()) throw std::out_of_range("generator: no such chromosome");
    std::vector<Point3d> pts;
    std::vector<Vec3> out(static_cast<size_t>(s_->plan[s_->order[t]].count[s_->finest]));
    s_->place(t, pts, out.data(), false);
    return out;
}

std::span<Vec3> GenerationJob::slot(size_t t) {
    State& S = *s_;
    if (t >= S.order.size()) throw std::out_of_range("generator: no such chromosome");
    S.allocate();
    const ChromPlan& p = S.plan[S.order[t]];
    return {&S.g.levels[S.finest].pos[p.offset[S.finest]], static_cast<size_t>(p.count[S.finest])};
}

void GenerationJob::placed(size_t t) {
    State& S = *s_;
    if (t >= S.order.size() || S.derived[t]) throw std::logic_error("generator: chromosome placed twice or unknown");
    S.allocate();
    S.derive(t);
    const uint64_t now = S.done += S.plan[S.order[t]].count[S.finest];
    if (S.progress) S.progress(now, S.total[S.finest]);
}

double GenerationJob::fraction() const {
    const uint64_t all = s_->total[s_->finest];
    return all ? static_cast<double>(s_->done.load()) / static_cast<double>(all) : 1.0;
}

bool GenerationJob::complete() const {
    return std::count(s_->derived.begin(), s_->derived.end(), 0) == 0;
}

Genome GenerationJob::finish() {
    if (!complete())
        throw std::logic_error("generator: finish() before every chromosome was placed");
    Genome& g = s_->g;
    if (auto err = finish_levels(g); !err.empty()) throw std::logic_error("generator: " + err);
    compute_bounds(g);
    return std::move(g);
}

Genome generate(const GeneratorOptions& o, const Progress& progress) {
    GenerationJob job(o, progress);
    GenerationJob::State& S = *job.s_;
    S.allocate();
    auto work = [&] {
        std::vector<Point3d> pts;
        for (size_t t; (t = S.next.fetch_add(1)) < S.order.size();) S.fill(t, pts);
    };
    const int threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();

    return job.finish();
}

}  // namespace st::synth
