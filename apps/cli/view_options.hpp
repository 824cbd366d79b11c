// The options of the commands that show the genome (plan, frame, render,
// tour, view): the genome source, the template and the reference, the
// focus, the scale offset and every scale parameter (from param_specs, so
// the CLI and the viewer's panel never drift apart), or a preset of them.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "core/app/genes.hpp"
#include "core/frame/overlay.hpp"
#include "core/track/track.hpp"

#include "core/plan/plan.hpp"
#include "core/scale/params.hpp"
#include "options.hpp"

namespace st::cli {

struct ViewOpts {
    GenomeOptions source;  // the genome to show: a file, or the built-in genome (cached)
    std::string template_file;
    std::string fasta_file;
    std::string focus;
    double offset = 0;
    std::string params_file;  // --params: a preset (JSON) or a built-in preset's name
    scale::ScaleParams params;
    bool caption = true;  // stills, tours, screenshots: a line on the picture when it shows generated detail
    // A track, highlights and a gene table (overlay_options.cpp).
    std::string track;                 // --track: a file or a built-in track's name (cpg)
    std::string colour_map;            // --colour-map (default: st::plot::kDefaultColourMap)
    std::vector<double> track_range;   // --track-range LO,HI: percentiles of each level's values
    std::vector<double> track_values;  // --track-values A,B: absolute values
    std::vector<std::string> highlight;  // --highlight REGION (repeatable)
    std::string highlight_colour = "magenta";
    std::string genes_file;            // --genes: GTF or BED (plain or gzip/bgzip)
};

// What the overlay options load: the track, the gene table, and the
// overlay the frame layer draws (its highlights resolved on a genome).
struct ViewExtras {
    std::unique_ptr<track::Track> track;
    std::unique_ptr<app::GeneTable> own_genes;
    const app::GeneTable* genes = &app::GeneTable::builtin();
    frame::Overlay overlay;
};

void add_view_options(CLI::App* c, ViewOpts& v);
// After parsing: the preset of --params under the parameters given one by
// one; then every parameter checked. Throws CLI::ValidationError.
void resolve_params(CLI::App* c, ViewOpts& v);
// A scale given as a number (0..7) or a level name; throws CLI::ValidationError.
double parse_scale(const std::string& text);
void parse_size(const std::string& s, int& w, int& h);
plan::Focus focus_for(const Genome& g, const ViewOpts& v);

// Loads --track and --genes (io::InputError for a bad file: exit 1); the
// highlights are resolved later, on the genome (resolve_highlights).
std::unique_ptr<ViewExtras> load_extras(const ViewOpts& v);
// --highlight on a genome, through the search box's parser and the gene
// table; throws std::runtime_error naming the option.
void resolve_highlights(const Genome& g, const ViewOpts& v, ViewExtras& e);
// Both, for the commands that have the genome at hand.
std::unique_ptr<ViewExtras> load_extras(const Genome& g, const ViewOpts& v);
// The colour bar of the frame's track over a still or a tour frame (unless
// the frame shows no track or is a colour track).
void burn_legend(std::vector<uint8_t>& rgba, int width, int height, const frame::Frame& f);

}  // namespace st::cli
