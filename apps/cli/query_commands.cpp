// `scaletrotter query ...`. Thin: options in, core/query and core/analysis
// calls, a table, JSON (--json) or a TSV file (-o) out.
#include "query_commands.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/analysis/genome_stats.hpp"
#include "core/app/search.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/png.hpp"
#include "core/plot/plot.hpp"
#include "core/track/aggregate.hpp"
#include "core/track/track_files.hpp"
#include "core/query/query.hpp"
#include "options.hpp"

namespace st::cli {
namespace {

using nlohmann::json;

constexpr int kTextMatrixMax = 24;     // maps up to this many bins are printed whole
constexpr int kRadialBarPx = 28;         // width per copy of the radial bar plot

// --- option parsing (usage errors: exit 2) ---------------------------------------

CLI::Validator length_check() {
    return CLI::Validator(
        [](std::string& v) -> std::string {
            try {
                query::parse_length_nm(v);
            } catch (const std::invalid_argument& e) {
                return e.what();
            }
            return {};
        },
        "", "LENGTH");
}

CLI::Validator bp_check() {
    return CLI::Validator(
        [](std::string& v) -> std::string {
            try {
                const int64_t bp = app::parse_bp(v);
                if (bp <= 0 || bp > 0xFFFFFFFFll) return fmt::format("'{}' must be a positive size in bp (e.g. 100kb)", v);
            } catch (const std::invalid_argument& e) {
                return e.what();
            }
            return {};
        },
        "", "BP");
}

CLI::Validator level_check() {
    return CLI::Validator(
        [](std::string& v) -> std::string {
            return level_from_name(v) ? std::string() : fmt::format("unknown level '{}' (chromosome, locus, fiber, nucleosome)", v);
        },
        "", "LEVEL");
}

bool is_png(const std::string& path) { return path.ends_with(".png"); }

CLI::Validator output_check() {
    return CLI::Validator(
        [](std::string& v) -> std::string {
            return v.ends_with(".tsv") || is_png(v) ? std::string() : fmt::format("'{}': the output is a .tsv table or a .png figure", v);
        },
        "", "FILE");
}

// What every query command takes: the genome, --json.
struct Common {
    GenomeOptions genome;
    bool json = false;
};

void add_common(CLI::App* sub, Common& c) {
    add_genome_options(sub, c.genome, GenomeUse::FileOrBuiltin);
    sub->add_flag("--json", c.json, "print JSON for scripts");
}

LoadedGenome load(const Common& c) {
    LoadedGenome l = load_genome(c.genome);
    for (const auto& n : l.notes) spdlog::info("{}", n);
    return l;
}

// --- JSON and text pieces ----------------------------------------------------------

json region_json(const Genome& g, const query::Region& r, bool point) {
    const Chromosome& c = g.chromosomes[r.chromosome];
    return {{"chromosome", c.name}, {"copy", c.copy_index}, {"begin_bp", r.begin}, {"end_bp", r.end},
            {"label", query::region_label(g, r, point)}};
}

json region_set_json(const query::RegionSet& rs) {
    return {{"text", rs.text}, {"chromosome", rs.chromosome}, {"gene", rs.gene.empty() ? json(nullptr) : json(rs.gene)},
            {"point", rs.point}, {"copies", rs.copies.size()}};
}

json point_json(const query::Point3& p) { return json::array({p.x, p.y, p.z}); }

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string copy_label(const Genome& g, uint32_t chromosome) {
    return fmt::format("{}#{}", g.chromosomes[chromosome].name, g.chromosomes[chromosome].copy_index);
}

void write_file(const std::string& path, const std::string& text) {
    io::AtomicFile f(path);
    f.write(text);
    f.commit();
    spdlog::info("wrote {}", path);
}

void write_figure(const std::string& path, const plot::Image& img) {
    io::write_png(path, img.width, img.height, img.rgba);
    spdlog::info("wrote {} ({} x {})", path, img.width, img.height);
}

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// --- distance -------------------------------------------------------------------------

void add_distance(CLI::App* query, Action& action) {
    auto c = std::make_shared<Common>();
    auto a = std::make_shared<std::string>(), b = std::make_shared<std::string>();
    auto* sub = query->add_subcommand("distance", "distance in nm between two regions, per pair of chromosome copies");
    sub->add_option("A", *a, "region: chr7:55,000,000, chr7:55.0-55.2Mb, chr7#1 (second copy), chr7, a gene (EGFR)")->required();
    sub->add_option("B", *b, "the other region")->required();
    add_common(sub, *c);
    sub->callback([&action, c, a, b] {
        action = [c, a, b] {
            const LoadedGenome l = load(*c);
            const Genome& g = l.genome;
            const auto ra = query::parse_region(*a, g), rb = query::parse_region(*b, g);
            const auto pairs = query::distance(g, ra, rb);
            if (c->json) {
                json out = {{"command", "distance"}, {"genome", l.source}, {"a", region_set_json(ra)}, {"b", region_set_json(rb)}};
                json& js = out["pairs"] = json::array();
                for (const auto& p : pairs)
                    js.push_back({{"a", region_json(g, p.a, ra.point)},
                                  {"b", region_json(g, p.b, rb.point)},
                                  {"level", level_name(p.level)},
                                  {"elements_a", p.elements_a},
                                  {"elements_b", p.elements_b},
                                  {"centroid_a_nm", point_json(p.centroid_a)},
                                  {"centroid_b_nm", point_json(p.centroid_b)},
                                  {"distance_nm", p.distance_nm},
                                  {"same_chromosome", p.same_chromosome},
                                  {"separation_bp", p.same_chromosome ? json(p.separation_bp) : json(nullptr)}});
                std::cout << out.dump(2) << "\n";
                return 0;
            }
            std::cout << fmt::format("{:<34} {:<34} {:<10} {:>12} {:>14}\n", "A", "B", "level", "distance nm", "separation bp");
            for (const auto& p : pairs)
                std::cout << fmt::format("{:<34} {:<34} {:<10} {:>12.1f} {:>14}\n", query::region_label(g, p.a, ra.point),
                                         query::region_label(g, p.b, rb.point), level_name(p.level), p.distance_nm,
                                         p.same_chromosome ? app::with_commas(static_cast<uint64_t>(p.separation_bp)) : "-");
            return 0;
        };
    });
}

// --- neighbours ------------------------------------------------------------------------

void add_neighbours(CLI::App* query, Action& action) {
    auto c = std::make_shared<Common>();
    auto a = std::make_shared<std::string>();
    auto radius = std::make_shared<std::string>("300nm");
    auto level = std::make_shared<std::string>();
    auto limit = std::make_shared<size_t>(20);
    auto* sub = query->add_subcommand("neighbours", "elements within a radius of a region, as runs per chromosome copy with their nearest genes");
    sub->add_option("A", *a, "region: chr7:55,000,000, chr7:55.0-55.2Mb, chr7#1, chr7, a gene (EGFR)")->required();
    add_common(sub, *c);
    sub->add_option("--radius", *radius, "radius: 300nm, 0.3um or 300 (nm)")->capture_default_str()->check(length_check());
    sub->add_option("--level", *level, "level searched: chromosome, locus, fiber, nucleosome")
        ->default_str("the finest")
        ->check(level_check());
    sub->add_option("--limit", *limit, "text output: the nearest runs shown per copy (--json lists all)")->capture_default_str();
    sub->callback([&action, c, a, radius, level, limit] {
        action = [c, a, radius, level, limit] {
            const LoadedGenome l = load(*c);
            const Genome& g = l.genome;
            const LevelId lv = level->empty() ? g.finest() : *level_from_name(*level);
            if (!g.has(lv)) throw std::invalid_argument(fmt::format("this genome has no {} level (finest: {})", level_name(lv), level_name(g.finest())));
            const auto rs = query::parse_region(*a, g);
            query::NeighbourOptions o;
            o.radius_nm = query::parse_length_nm(*radius);
            auto t0 = std::chrono::steady_clock::now();
            const query::SpatialIndex index = query::SpatialIndex::of_level(g, lv);
            const double index_ms = ms_since(t0);
            t0 = std::chrono::steady_clock::now();
            const auto n = query::neighbours(g, index, lv, rs, o);
            const double query_ms = ms_since(t0);
            if (c->json) {
                json out = {{"command", "neighbours"}, {"genome", l.source}, {"region", region_set_json(rs)},
                            {"level", level_name(lv)}, {"radius_nm", o.radius_nm},
                            {"from", rs.point ? "centroid" : "elements"},
                            {"timing_ms", {{"index", index_ms}, {"query", query_ms}}}};
                json& copies = out["copies"] = json::array();
                for (const auto& cp : n.copies) {
                    json runs = json::array();
                    for (const auto& r : cp.runs) {
                        json genes = json::array();
                        for (const auto& ng : r.genes) genes.push_back({{"symbol", ng.gene->symbol}, {"distance_bp", ng.distance_bp}});
                        runs.push_back({{"chromosome", g.chromosomes[r.chromosome].name},
                                        {"copy", g.chromosomes[r.chromosome].copy_index},
                                        {"begin_bp", r.bp.begin},
                                        {"end_bp", r.bp.end},
                                        {"label", query::region_label(g, {r.chromosome, r.bp.begin, r.bp.end})},
                                        {"elements", r.elements.size()},
                                        {"min_distance_nm", r.min_distance_nm},
                                        {"genes", genes}});
                    }
                    copies.push_back({{"region", region_json(g, cp.region, rs.point)},
                                      {"query_elements", cp.query_elements.size()},
                                      {"from", cp.from_centroid ? "centroid" : "elements"},
                                      {"elements", cp.elements},
                                      {"runs", runs}});
                }
                std::cout << out.dump(2) << "\n";
                return 0;
            }
            std::cout << fmt::format("{} within {:.0f} nm of {} at the {} level ({}; index {:.0f} ms, query {:.0f} ms)\n",
                                     "elements", o.radius_nm, rs.text, level_name(lv),
                                     rs.point ? "from the centre of the element covering the point" : "from any element of the region",
                                     index_ms, query_ms);
            for (const auto& cp : n.copies) {
                std::cout << fmt::format("\n{}: {} elements in {} runs\n", query::region_label(g, cp.region, rs.point), cp.elements,
                                         cp.runs.size());
                std::vector<const query::NeighbourRun*> order;
                for (const auto& r : cp.runs) order.push_back(&r);
                std::stable_sort(order.begin(), order.end(), [](auto* x, auto* y) { return x->min_distance_nm < y->min_distance_nm; });
                if (order.size() > *limit) order.resize(*limit);
                std::cout << fmt::format("  {:<36} {:>9} {:>10}  {}\n", "run", "elements", "min nm", "nearest genes");
                for (const auto* r : order) {
                    std::string genes;
                    for (const auto& ng : r->genes) genes += (genes.empty() ? "" : ", ") + ng.gene->symbol;
                    std::cout << fmt::format("  {:<36} {:>9} {:>10.1f}  {}\n", query::region_label(g, {r->chromosome, r->bp.begin, r->bp.end}),
                                             r->elements.size(), r->min_distance_nm, genes);
                }
                if (cp.runs.size() > order.size()) std::cout << fmt::format("  ... {} more runs (--limit, --json)\n", cp.runs.size() - order.size());
            }
            return 0;
        };
    });
}

// --- distance and contact maps ----------------------------------------------------------

// One map per copy as JSON; the matrix is written row by row (large maps
// would cost nlohmann ~100 bytes per cell).
std::string maps_json(json head, const Genome& g, const std::vector<query::CopyMap>& maps,
                      const std::vector<std::vector<float>>& values) {
    std::string out = head.dump(2);
    out.resize(out.rfind('}'));
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    out += ",\n  \"maps\": [";
    for (size_t k = 0; k < maps.size(); ++k) {
        const auto& m = maps[k];
        size_t empty = 0;
        for (uint32_t e : m.elements) empty += e == 0;
        json meta = {{"region", region_json(g, m.region, false)}, {"level", level_name(m.level)}, {"n", m.n},
                     {"first_bin", m.first_bin}, {"axis_begin_bp", m.axis_begin_bp()}, {"axis_end_bp", m.axis_end_bp()},
                     {"empty_bins", empty}};
        std::string s = meta.dump();
        s.pop_back();
        out += (k ? ",\n    " : "\n    ") + s + ", \"values\": [";
        const auto n = static_cast<size_t>(m.n);
        for (size_t i = 0; i < n; ++i) {
            out += i ? ",\n      [" : "\n      [";
            for (size_t j = 0; j < n; ++j) {
                const float v = values[k][i * n + j];
                out += (j ? "," : "") + (std::isnan(v) ? std::string("null") : fmt::format("{:g}", v));
            }
            out += "]";
        }
        out += "]}";
    }
    out += "\n  ]\n}\n";
    return out;
}

std::string maps_tsv(const Genome& g, const std::vector<query::CopyMap>& maps, const std::vector<std::vector<float>>& values,
                     const std::string& what) {
    std::string out = fmt::format("# {} between bin centroids; rows and columns are bins of {} bp, named by their start (bp)\n",
                                  what, maps.empty() ? 0 : maps[0].resolution_bp);
    for (size_t k = 0; k < maps.size(); ++k) {
        const auto& m = maps[k];
        const auto n = static_cast<size_t>(m.n);
        out += "copy\tbin_start_bp";
        for (size_t j = 0; j < n; ++j) out += fmt::format("\t{}", (uint64_t{m.first_bin} + j) * m.resolution_bp);
        out += "\n";
        const std::string copy = copy_label(g, m.region.chromosome);
        for (size_t i = 0; i < n; ++i) {
            out += fmt::format("{}\t{}", copy, (uint64_t{m.first_bin} + i) * m.resolution_bp);
            for (size_t j = 0; j < n; ++j) {
                const float v = values[k][i * n + j];
                out += std::isnan(v) ? std::string("\tnan") : fmt::format("\t{:g}", v);
            }
            out += "\n";
        }
    }
    return out;
}

void print_maps_text(const Genome& g, const std::vector<query::CopyMap>& maps, const std::vector<std::vector<float>>& values,
                     const std::string& what, int precision) {
    for (size_t k = 0; k < maps.size(); ++k) {
        const auto& m = maps[k];
        const auto n = static_cast<size_t>(m.n);
        size_t empty = 0;
        for (uint32_t e : m.elements) empty += e == 0;
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < n * n; ++i)
            if (!std::isnan(values[k][i]) && i % (n + 1) != 0) lo = std::min<double>(lo, values[k][i]), hi = std::max<double>(hi, values[k][i]);
        std::cout << fmt::format("{}: {} x {} bins of {} bp at the {} level, {} empty; {} {:.{}f} to {:.{}f}\n",
                                 query::region_label(g, m.region), n, n, app::with_commas(m.resolution_bp), level_name(m.level), empty,
                                 what, std::isfinite(lo) ? lo : 0, precision, std::isfinite(hi) ? hi : 0, precision);
        if (m.n > kTextMatrixMax) continue;
        std::cout << fmt::format("{:>12}", "bin (kb)");
        for (size_t j = 0; j < n; ++j) std::cout << fmt::format(" {:>7}", (uint64_t{m.first_bin} + j) * m.resolution_bp / 1000);
        std::cout << "\n";
        for (size_t i = 0; i < n; ++i) {
            std::cout << fmt::format("{:>12}", (uint64_t{m.first_bin} + i) * m.resolution_bp / 1000);
            for (size_t j = 0; j < n; ++j) {
                const float v = values[k][i * n + j];
                std::cout << (std::isnan(v) ? fmt::format(" {:>7}", "-") : fmt::format(" {:>7.{}f}", v, precision));
            }
            std::cout << "\n";
        }
    }
}

// The copies' maps side by side, axes in Mb, one colour bar.
plot::Image maps_figure(const Genome& g, const query::RegionSet& rs, const std::vector<query::CopyMap>& maps,
                        const std::vector<std::vector<float>>& values, bool contact, double radius_nm) {
    std::vector<plot::HeatMap> panels;
    for (size_t k = 0; k < maps.size(); ++k) {
        const Chromosome& c = g.chromosomes[maps[k].region.chromosome];
        panels.push_back({fmt::format("{}#{} ({})", c.name, c.copy_index, copy_name(c.copy)), maps[k].n, values[k],
                          maps[k].axis_begin_bp(), maps[k].axis_end_bp()});
    }
    plot::HeatMapStyle style;
    style.title = fmt::format("{} map of {}, {} kb bins ({} level)", contact ? "contact" : "distance", rs.text,
                              maps.empty() ? 0 : maps[0].resolution_bp / 1000, maps.empty() ? "" : level_name(maps[0].level));
    if (contact) {
        style.value_label = fmt::format("contact (< {:g} nm)", radius_nm);
        style.lo = 0;
        style.hi = 1;
    } else {
        style.value_label = "distance (nm)";
        style.reverse = true;  // near is bright
    }
    return plot::heat_maps(panels, style);
}

void add_map(CLI::App* query, Action& action, bool contact) {
    auto c = std::make_shared<Common>();
    auto r = std::make_shared<std::string>();
    auto bin = std::make_shared<std::string>("100kb");
    auto radius = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto* sub = query->add_subcommand(contact ? "contact-map" : "distance-map",
                            contact ? "contact map of a region (bin centroids closer than --radius: 1, else 0), one per copy"
                                    : "distance map of a region (nm between bin centroids), one per copy");
    sub->add_option("REGION", *r, "region: chr1, chr7:50-60Mb, chr7#1, a gene")->required();
    add_common(sub, *c);
    sub->add_option("--bin", *bin, "bin size of the map (100kb, 1Mb, 20000); --resolution is a file's resolution to read")
        ->capture_default_str()
        ->check(bp_check());
    if (contact) sub->add_option("--radius", *radius, "contact radius: 150nm, 0.15um or 150 (nm)")->required()->check(length_check());
    sub->add_option("-o,--output", *out, "write the maps to a .tsv table or a .png figure (copies side by side)")->check(output_check());
    sub->callback([&action, c, r, bin, radius, out, contact] {
        action = [c, r, bin, radius, out, contact] {
            const LoadedGenome l = load(*c);
            const Genome& g = l.genome;
            const auto rs = query::parse_region(*r, g);
            const auto res = static_cast<uint32_t>(app::parse_bp(*bin));
            const auto maps = query::distance_maps(g, rs, res);
            const double radius_nm = contact ? query::parse_length_nm(*radius) : 0;
            std::vector<std::vector<float>> values;
            for (const auto& m : maps) values.push_back(contact ? query::contact_map(m, radius_nm) : m.distance_nm);
            const std::string what = contact ? fmt::format("contact (distance < {:g} nm: 1, else 0)", radius_nm) : "distance (nm)";
            if (is_png(*out)) {
                write_figure(*out, maps_figure(g, rs, maps, values, contact, radius_nm));
            } else if (!out->empty()) {
                write_file(*out, maps_tsv(g, maps, values, what));
            }
            if (c->json) {
                json head = {{"command", contact ? "contact-map" : "distance-map"}, {"genome", l.source},
                             {"region", region_set_json(rs)}, {"resolution_bp", res}, {"value", contact ? "contact" : "distance_nm"}};
                if (contact) head["radius_nm"] = radius_nm;
                std::cout << maps_json(head, g, maps, values);
                return 0;
            }
            print_maps_text(g, maps, values, contact ? "contact" : "distance nm", contact ? 0 : 1);
            return 0;
        };
    });
}

// --- P(s) -------------------------------------------------------------------------------

json bins_json(const std::vector<analysis::ContactBin>& bins) {
    json out = json::array();
    for (const auto& b : bins)
        out.push_back({{"s_bp", b.s_bp}, {"s_min_bp", b.s_min_bp}, {"s_max_bp", b.s_max_bp}, {"pairs", b.pairs},
                       {"contacts", b.contacts}, {"p", b.p()}});
    return out;
}

// Chromosomes drawn besides the genome-wide curve (those the genome has).
constexpr std::array<std::string_view, 4> kPsChromosomes = {"chr1", "chr7", "chr18", "chr19"};

// log-log P(s): genome-wide and a few chromosomes, the genome-wide fit dashed over its range.
plot::Image ps_figure(const analysis::ContactProbability& ps, const analysis::ContactOptions& o) {
    plot::LinePlot lp;
    lp.title = fmt::format("P(s): {} kb beads, contact < {:.0f} nm", o.bead_bp / 1000, ps.contact_radius_nm);
    lp.x_label = "genomic separation s (bp)";
    lp.y_label = "P(s)";
    lp.log_x = lp.log_y = true;
    auto curve = [](const std::string& name, const std::vector<analysis::ContactBin>& bins, plot::Rgb8 colour) {
        plot::Series se;
        se.name = name;
        se.colour = colour;
        for (const auto& b : bins)
            if (b.contacts > 0) se.x.push_back(b.s_bp), se.y.push_back(b.p());
        return se;
    };
    lp.series.push_back(curve("genome-wide", ps.bins, plot::category_colour(0)));
    size_t colour = 1;
    for (const auto& ch : ps.chromosomes)
        if (std::find(kPsChromosomes.begin(), kPsChromosomes.end(), ch.name) != kPsChromosomes.end()) {
            auto se = curve(ch.name, ch.bins, plot::category_colour(colour++));
            se.points = false;
            lp.series.push_back(std::move(se));
        }
    if (std::isfinite(ps.slope)) {
        plot::Series fit;
        fit.name = fmt::format("fit {:g}-{:g} Mb: slope {:.2f}", o.fit_min_bp / 1e6, o.fit_max_bp / 1e6, ps.slope);
        fit.colour = {0, 0, 0};
        fit.points = false;
        fit.dashed = true;
        for (double sx : {o.fit_min_bp, o.fit_max_bp}) {
            fit.x.push_back(sx);
            fit.y.push_back(std::exp(ps.intercept + ps.slope * std::log(sx)));
        }
        lp.series.push_back(std::move(fit));
    }
    return plot::line_plot(lp);
}

void add_ps(CLI::App* query, Action& action) {
    auto c = std::make_shared<Common>();
    auto bin = std::make_shared<std::string>("100kb");
    auto radius = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto* sub = query->add_subcommand("ps", "contact probability P(s) against genomic separation, genome-wide and per chromosome, with the slope over 0.5-7 Mb");
    add_common(sub, *c);
    sub->add_option("--bin", *bin, "bead size: beads are centroids of bins of this size (100kb); --resolution is a file's resolution to read")
        ->capture_default_str()
        ->check(bp_check());
    sub->add_option("--radius", *radius, "contact radius (150nm, 0.15um, 150)")
        ->default_str("twice the median step between consecutive beads")
        ->check(length_check());
    sub->add_option("-o,--output", *out, "write the curves to a .tsv table or a .png figure (log-log, with the fit)")->check(output_check());
    sub->callback([&action, c, bin, radius, out] {
        action = [c, bin, radius, out] {
            const LoadedGenome l = load(*c);
            const Genome& g = l.genome;
            analysis::ContactOptions o;
            o.bead_bp = static_cast<uint32_t>(app::parse_bp(*bin));
            if (!radius->empty()) o.contact_radius_nm = query::parse_length_nm(*radius);
            o.per_chromosome = true;
            const auto ps = analysis::contact_probability(g, o);
            if (is_png(*out)) {
                write_figure(*out, ps_figure(ps, o));
            } else if (!out->empty()) {
                std::string t = fmt::format("# P(s): contact probability of beads of {} bp within {:g} nm, against separation s (bp)\n",
                                            o.bead_bp, ps.contact_radius_nm);
                t += "chromosome\ts_bp\ts_min_bp\ts_max_bp\tpairs\tcontacts\tp\n";
                auto rows = [&](const std::string& name, const std::vector<analysis::ContactBin>& bins) {
                    for (const auto& b : bins)
                        t += fmt::format("{}\t{:.0f}\t{:.0f}\t{:.0f}\t{}\t{}\t{:g}\n", name, b.s_bp, b.s_min_bp, b.s_max_bp, b.pairs, b.contacts, b.p());
                };
                rows("all", ps.bins);
                for (const auto& ch : ps.chromosomes) rows(ch.name, ch.bins);
                write_file(*out, t);
            }
            if (c->json) {
                json j = {{"command", "ps"}, {"genome", l.source}, {"bead_bp", o.bead_bp}, {"level", level_name(ps.level)},
                          {"elements_per_bead", ps.elements_per_bead}, {"beads", ps.beads},
                          {"median_step_nm", ps.median_step_nm}, {"contact_radius_nm", ps.contact_radius_nm},
                          {"fit_min_bp", o.fit_min_bp}, {"fit_max_bp", o.fit_max_bp},
                          {"genome_wide", {{"slope", number_or_null(ps.slope)}, {"fit_bins", ps.fit_bins}, {"anchors", ps.anchors}, {"bins", bins_json(ps.bins)}}}};
                json& chs = j["chromosomes"] = json::array();
                for (const auto& ch : ps.chromosomes)
                    chs.push_back({{"name", ch.name}, {"slope", number_or_null(ch.slope)}, {"fit_bins", ch.fit_bins},
                                   {"anchors", ch.anchors}, {"bins", bins_json(ch.bins)}});
                std::cout << j.dump(2) << "\n";
                return 0;
            }
            std::cout << fmt::format("P(s): beads of {} bp ({} {} elements each), contact radius {:.1f} nm (median step {:.1f} nm)\n",
                                     app::with_commas(o.bead_bp), ps.elements_per_bead, level_name(ps.level), ps.contact_radius_nm,
                                     ps.median_step_nm);
            std::cout << fmt::format("{:>14} {:>12} {:>10}\n", "s (bp)", "P(s)", "pairs");
            for (const auto& b : ps.bins) std::cout << fmt::format("{:>14.0f} {:>12.5f} {:>10}\n", b.s_bp, b.p(), b.pairs);
            std::cout << fmt::format("\nslope over {:g}-{:g} Mb: genome-wide {:.3f} ({} bins)\n", o.fit_min_bp / 1e6, o.fit_max_bp / 1e6,
                                     ps.slope, ps.fit_bins);
            for (const auto& ch : ps.chromosomes) std::cout << fmt::format("  {:<8} {:>7.3f}\n", ch.name, ch.slope);
            return 0;
        };
    });
}

// --- radial -----------------------------------------------------------------------------

constexpr double kTopDecile = 0.1;  // --track: the fraction of the track's strongest elements

void add_radial(CLI::App* query, Action& action) {
    auto c = std::make_shared<Common>();
    auto out = std::make_shared<std::string>();
    auto track_file = std::make_shared<std::string>();
    auto* sub = query->add_subcommand("radial", "mean radial position of each chromosome copy (1: the 99th-percentile distance from the centre) against gene density");
    add_common(sub, *c);
    sub->add_option("-o,--output", *out, "write the table to a .tsv file or a .png bar plot")->check(output_check());
    sub->add_option("--track", *track_file, "also the mean radial position of a track's top decile (a BED, bedGraph or bigWig file, or 'cpg')");
    sub->callback([&action, c, out, track_file] {
        action = [c, out, track_file] {
            const LoadedGenome l = load(*c);
            const Genome& g = l.genome;
            const auto ro = analysis::radial_order(g, analysis::genes_per_mb(g, query::gene_counts(app::GeneTable::builtin())));
            std::optional<analysis::RadialOfValues> top;
            std::string track_name;
            if (!track_file->empty()) {
                const track::Track t = track::load_track(*track_file);
                track_name = t.name.empty() ? *track_file : t.name;
                top = analysis::radial_of_top(g, ro.level, track::level_means(g, ro.level, t), ro.scale_nm, kTopDecile);
            }
            if (is_png(*out)) {
                plot::BarPlot bp;
                bp.title = fmt::format("radial position per copy (1 = {:.0f} nm), rho {:.2f}", ro.scale_nm, ro.rho);
                bp.y_label = "mean distance from centre (rel.)";
                for (const auto& cr : ro.copies) {
                    bp.labels.push_back(copy_label(g, cr.chromosome));
                    bp.values.push_back(cr.mean_radius);
                    bp.colours.push_back(plot::category_colour(g.chromosomes[cr.chromosome].copy_index));
                }
                for (uint16_t k = 0; k < 2; ++k)
                    for (const auto& cr : ro.copies)
                        if (g.chromosomes[cr.chromosome].copy_index == k) {
                            const Copy cp = g.chromosomes[cr.chromosome].copy;
                            bp.legend.push_back({fmt::format("#{}{}", k, cp == Copy::Unknown ? "" : fmt::format(" ({})", copy_name(cp))), {}, {},
                                                 plot::category_colour(k)});
                            break;
                        }
                if (top) {
                    const plot::Rgb8 tc = plot::category_colour(2), ac = plot::category_colour(3);
                    bp.labels.push_back("top 10%");
                    bp.values.push_back(top->top_mean);
                    bp.colours.push_back(tc);
                    bp.labels.push_back("all");
                    bp.values.push_back(top->all_mean);
                    bp.colours.push_back(ac);
                    bp.legend.push_back({fmt::format("{}: top decile", track_name), {}, {}, tc});
                    bp.legend.push_back({fmt::format("{}: all with a value", track_name), {}, {}, ac});
                }
                bp.width = std::max(bp.width, static_cast<int>(ro.copies.size()) * kRadialBarPx);
                write_figure(*out, plot::bar_plot(bp));
            } else if (!out->empty()) {
                std::string t = fmt::format("# mean distance from the nucleus centre per copy, over the {} level: relative to {:.1f} nm (99th percentile) and in nm; gene density in genes per Mb\n",
                                            level_name(ro.level), ro.scale_nm);
                if (top)
                    t += fmt::format("# {}: top decile (value >= {:g}, {} elements) mean_radius {:.4f}; every element with a value ({}) {:.4f}\n",
                                     track_name, top->threshold, top->top, top->top_mean, top->with_value, top->all_mean);
                t += "chromosome\tcopy\tmean_radius\tmean_radius_nm\tgenes_per_mb\n";
                for (const auto& cr : ro.copies)
                    t += fmt::format("{}\t{}\t{:.4f}\t{:.1f}\t{:.2f}\n", g.chromosomes[cr.chromosome].name, g.chromosomes[cr.chromosome].copy_index,
                                     cr.mean_radius, cr.mean_radius * ro.scale_nm, cr.gene_density);
                write_file(*out, t);
            }
            if (c->json) {
                json j = {{"command", "radial"}, {"genome", l.source}, {"level", level_name(ro.level)}, {"scale_nm", ro.scale_nm},
                          {"rho", number_or_null(ro.rho)}};
                json& cs = j["copies"] = json::array();
                for (const auto& cr : ro.copies)
                    cs.push_back({{"chromosome", g.chromosomes[cr.chromosome].name}, {"copy", g.chromosomes[cr.chromosome].copy_index},
                                  {"mean_radius", cr.mean_radius}, {"mean_radius_nm", cr.mean_radius * ro.scale_nm},
                                  {"genes_per_mb", cr.gene_density}});
                if (top)
                    j["track"] = {{"name", track_name}, {"top_fraction", kTopDecile}, {"threshold", top->threshold},
                                  {"top_mean_radius", top->top_mean}, {"all_mean_radius", top->all_mean},
                                  {"top_elements", top->top}, {"elements_with_value", top->with_value}};
                std::cout << j.dump(2) << "\n";
                return 0;
            }
            std::cout << fmt::format("mean radial position over the {} level (1 = {:.0f} nm, the 99th percentile)\n", level_name(ro.level), ro.scale_nm);
            std::cout << fmt::format("{:<10} {:>6} {:>8} {:>10}\n", "copy", "r", "r nm", "genes/Mb");
            for (const auto& cr : ro.copies)
                std::cout << fmt::format("{:<10} {:>6.3f} {:>8.0f} {:>10.1f}\n", copy_label(g, cr.chromosome), cr.mean_radius,
                                         cr.mean_radius * ro.scale_nm, cr.gene_density);
            std::cout << fmt::format("Spearman rho (gene density against centrality): {:.3f}\n", ro.rho);
            if (top)
                std::cout << fmt::format("{}: top decile (>= {:g}, {} elements) at r {:.3f}; every element with a value ({}) at r {:.3f}\n",
                                         track_name, top->threshold, top->top, top->top_mean, top->with_value, top->all_mean);
            return 0;
        };
    });
}

}  // namespace

void add_query(CLI::App& app, Action& action) {
    auto* q = app.add_subcommand("query", "spatial queries on a genome: distance, neighbours, distance-map, contact-map, ps, radial");
    q->require_subcommand(1);
    add_distance(q, action);
    add_neighbours(q, action);
    add_map(q, action, false);
    add_map(q, action, true);
    add_ps(q, action);
    add_radial(q, action);
}

}  // namespace st::cli
