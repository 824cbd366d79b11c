// The tunable parameters of the scale model, each declared once with its
// default and range; the CLI (and later the viewer's UI) list them from
// param_specs(), so a new parameter appears everywhere by being added here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace st::scale {

struct ScaleParams {
    // Visual scale embedding S(N) -> S(N+1), as fractions of the transition:
    double flatten_begin = 0.00, flatten_end = 0.35;    // S(N) goes from SSAO-shaded to flat
    double fade_in_begin = 0.30, fade_in_end = 0.70;    // S(N+1) appears inside its parents
    double fade_out_begin = 0.65, fade_out_end = 1.00;  // S(N) disappears
    // Colour-change transitions (nucleosomes -> nucleotides, detail -> atoms):
    double colour_begin = 0.35, colour_end = 0.75;
    // Lightening of what will be in focus next (0: off).
    double highlight = 0.22;
    // Part of the focus strand over which each of its ends fades out.
    double strand_fade = 0.15;
    // Fibers in the focus strand (the paper: the focus fiber and two on each side).
    double strand_fibers = 5;
    // SSAO: radius in units of the layer's element radius, sample count, strength.
    double ssao_radius = 2.5, ssao_samples = 16, ssao_strength = 1.0;
    // The histone octamer at the atoms level (1: shown, 0: off).
    double histones = 1;
    // Colour by loci (the paper's expert variant): 1 shades alternate loci
    // within their chromosome's hue, 0 gives one colour per chromosome.
    double loci_colouring = 0;
    // What lies nearer the camera than this fraction of its distance to the
    // focus is not drawn; it grows back to full size over the next half of
    // that distance (from the chromosome level on).
    // Depth cues only, not a section: the focus and what surrounds it stay.
    double near_fade = 0.4;
    // Level of detail at the atom levels: a nucleosome whose median atom is
    // smaller than this on screen (pixels) is drawn as its nucleotides in
    // the DNA's averaged element colour (its atoms would be sub-pixel).
    double atom_lod_px = 0.5;
    // And at the nucleotide levels: a nucleosome whose median nucleotide is
    // smaller than this (pixels) is drawn with a third of them, each of the
    // volume of three (the viewers' motion frames; 0: every nucleotide).
    double nucleotide_lod_px = 0;
    // Camera: vertical field of view; an orbit around the focus from its
    // clear line of sight (degrees about the vertical, and up).
    double fov_deg = 40, azimuth_deg = 0, elevation_deg = 0;
};

struct ParamSpec {
    const char* name;
    const char* help;
    double ScaleParams::*field;
    double min, max;
};

const std::vector<ParamSpec>& param_specs();
// The command-line option of a parameter, without "--": its name, but
// "next-highlight" for "highlight" (--highlight names regions to highlight).
std::string option_name(const ParamSpec& spec);
// Checks every parameter against its range and the phase order; "" or the problem.
std::string check(const ScaleParams& p);

}  // namespace st::scale

namespace st::scale {

// Parameter presets as JSON: {"name": "teaching", "params": {"highlight": 0.3, ...}}
// with the CLI's option names (param_specs). Reading starts from `base` and
// sets the parameters the file names; an unknown name, a value that is not
// a number, or one outside its range throws std::invalid_argument naming `source`.
std::string params_to_json(const ScaleParams& p, const std::string& preset_name = "");
ScaleParams params_from_json(std::string_view text, const std::string& source, const ScaleParams& base = {});
// The presets shipped in data/presets (built in): "teaching", "expert".
std::vector<std::string> builtin_preset_names();
ScaleParams builtin_preset(const std::string& name);  // throws std::invalid_argument for an unknown name

}  // namespace st::scale
