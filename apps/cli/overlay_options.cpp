// The overlay options of the commands that show the genome: --track,
// --colour-map, --track-range, --track-values, --highlight,
// --highlight-colour, --genes; loading them, and the colour bar legend.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/app/search.hpp"
#include "core/frame/colours.hpp"
#include "core/io/compressed_file.hpp"
#include "core/io/text.hpp"
#include "core/plot/colour_map.hpp"
#include "core/plot/plot.hpp"
#include "core/track/track_files.hpp"
#include "core/track/track_reader.hpp"
#include "view_options.hpp"

namespace st::cli {
namespace {

std::string colour_map_list() {
    std::string s;
    for (const auto& n : plot::colour_map_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
}

bool known_colour_map(const std::string& name) {
    for (const auto& n : plot::colour_map_names())
        if (n == name) return true;
    return false;
}

// "magenta", "#ff00ff" or "255,0,255".
std::optional<frame::Rgb> parse_colour(const std::string& s) {
    struct Named {
        const char* name;
        uint8_t r, g, b;
    };
    static constexpr Named kNamed[] = {{"magenta", 255, 0, 255}, {"cyan", 0, 255, 255}, {"yellow", 255, 255, 0}, {"red", 255, 0, 0},
                                       {"lime", 0, 255, 0},      {"orange", 255, 140, 0}, {"white", 255, 255, 255}, {"black", 0, 0, 0}};
    for (const auto& n : kNamed)
        if (s == n.name) return frame::Rgb{n.r / 255.f, n.g / 255.f, n.b / 255.f};
    unsigned r = 0, g = 0, b = 0;
    char tail = 0;
    auto rgb = [&] { return frame::Rgb{static_cast<float>(r) / 255.f, static_cast<float>(g) / 255.f, static_cast<float>(b) / 255.f}; };
    if (s.size() == 7 && std::sscanf(s.c_str(), "#%2x%2x%2x%c", &r, &g, &b, &tail) == 3) return rgb();
    if (std::sscanf(s.c_str(), "%u,%u,%u%c", &r, &g, &b, &tail) == 3 && r < 256 && g < 256 && b < 256) return rgb();
    return std::nullopt;
}

}  // namespace

void add_overlay_options(CLI::App* c, ViewOpts& v) {
    std::string builtin;
    for (const auto& n : track::builtin_names()) builtin += (builtin.empty() ? "" : ", ") + n;
    c->add_option("--track", v.track,
                  fmt::format("a genomic track coloured at every level: BED, bedGraph or bigWig (by content), or a built-in one ({}: "
                              "CpG density per 1 Mb of hg38); each element takes the mean over its range",
                              builtin));
    v.colour_map = std::string(plot::kDefaultColourMap);
    c->add_option("--colour-map", v.colour_map, fmt::format("the track's colour map: {}", colour_map_list()))->capture_default_str();
    auto* range = c->add_option("--track-range", v.track_range,
                                "LO,HI: the percentiles of each level's values at the colour map's ends (default 2,98)")
                      ->expected(2)
                      ->delimiter(',');
    c->add_option("--track-values", v.track_values, "A,B: the values at the colour map's ends (instead of percentiles)")
        ->expected(2)
        ->delimiter(',')
        ->excludes(range);
    c->add_option("--highlight", v.highlight,
                  "a region drawn in the highlight colour at every level (repeatable): chr7:55,000,000-55,200,000, chr7#1:..., chr7, "
                  "or a gene symbol");
    c->add_option("--highlight-colour", v.highlight_colour, "the highlight colour: a name (magenta, cyan, yellow, red, lime, orange, "
                                                            "white, black), #rrggbb or r,g,b")
        ->capture_default_str();
    c->add_option("--genes", v.genes_file,
                  "a gene table (GTF with gene_name/gene_id, or BED with a name column; plain or gzip/bgzip) for search, tooltips "
                  "and --highlight instead of the built-in GRCh38 one");
}

void check_overlay_options(const ViewOpts& v) {
    if (!known_colour_map(v.colour_map))
        throw CLI::ValidationError("--colour-map", fmt::format("unknown colour map '{}'; the colour maps are {}", v.colour_map, colour_map_list()));
    if (v.track_range.size() == 2 && !(v.track_range[0] >= 0 && v.track_range[0] < v.track_range[1] && v.track_range[1] <= 100))
        throw CLI::ValidationError("--track-range", "expected LO,HI percentiles with 0 <= LO < HI <= 100, e.g. 2,98");
    if (v.track_values.size() == 2 && !(v.track_values[0] < v.track_values[1]))
        throw CLI::ValidationError("--track-values", "expected A,B with A < B");
    if (!parse_colour(v.highlight_colour))
        throw CLI::ValidationError("--highlight-colour", fmt::format("'{}' is not a colour (magenta, #ff00ff or 255,0,255)", v.highlight_colour));
}

std::unique_ptr<ViewExtras> load_extras(const ViewOpts& v) {
    auto e = std::make_unique<ViewExtras>();
    if (!v.genes_file.empty()) {
        e->own_genes = std::make_unique<app::GeneTable>(app::GeneTable::parse_user(io::read_maybe_compressed(v.genes_file), v.genes_file));
        e->genes = e->own_genes.get();
        spdlog::info("genes: {} from {}", e->genes->size(), v.genes_file);
    }
    frame::Overlay& o = e->overlay;
    o.highlight_colour = *parse_colour(v.highlight_colour);
    if (v.track.empty()) return e;
    e->track = std::make_unique<track::Track>(track::load_track(v.track));
    o.track = e->track.get();
    if (v.track_values.size() == 2) o.scale = {true, v.track_values[0], v.track_values[1]};
    else if (v.track_range.size() == 2) o.scale = {false, v.track_range[0], v.track_range[1]};
    frame::set_colour_map(o, v.colour_map);
    spdlog::info("track {}: {} intervals on {} chromosomes ({})", e->track->name, e->track->interval_count(), e->track->chroms.size(),
                 e->track->kind == track::TrackKind::Colours ? "colours" : "values");
    return e;
}

void resolve_highlights(const Genome& g, const ViewOpts& v, ViewExtras& e) {
    e.overlay.highlights.clear();
    for (const auto& text : v.highlight) {
        try {
            const app::Region r = app::find_region(text, g, *e.genes);
            e.overlay.highlights.push_back({r.chromosome, r.copy, r.begin, r.end, r.label});
        } catch (const std::invalid_argument& err) {
            throw std::runtime_error(fmt::format("--highlight {}: {}", text, err.what()));
        }
    }
}

std::unique_ptr<ViewExtras> load_extras(const Genome& g, const ViewOpts& v) {
    auto e = load_extras(v);
    resolve_highlights(g, v, *e);
    return e;
}

void burn_legend(std::vector<uint8_t>& rgba, int width, int height, const frame::Frame& f) {
    if (!f.track || f.track->colours || !std::isfinite(f.track->lo) || !std::isfinite(f.track->hi)) return;
    const auto& t = *f.track;
    const std::string label = t.unit.empty() ? t.name : fmt::format("{} ({})", t.name, t.unit);
    plot::burn_colour_bar(rgba, width, height, plot::colour_map(t.colour_map), t.lo, t.hi, label);
}

}  // namespace st::cli
