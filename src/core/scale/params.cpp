#include "core/scale/params.hpp"

#include <fmt/format.h>

namespace st::scale {

std::string option_name(const ParamSpec& spec) {
    const std::string name = spec.name;
    return name == "highlight" ? "next-highlight" : name;
}

const std::vector<ParamSpec>& param_specs() {
    static const std::vector<ParamSpec> specs = {
        {"flatten-begin", "embedding: where S(N) starts to flatten", &ScaleParams::flatten_begin, 0, 1},
        {"flatten-end", "embedding: where S(N) is flat", &ScaleParams::flatten_end, 0, 1},
        {"fade-in-begin", "embedding: where S(N+1) starts to appear", &ScaleParams::fade_in_begin, 0, 1},
        {"fade-in-end", "embedding: where S(N+1) is opaque", &ScaleParams::fade_in_end, 0, 1},
        {"fade-out-begin", "embedding: where S(N) starts to fade out", &ScaleParams::fade_out_begin, 0, 1},
        {"fade-out-end", "embedding: where S(N) is gone", &ScaleParams::fade_out_end, 0, 1},
        {"colour-begin", "colour change: where the new colours start", &ScaleParams::colour_begin, 0, 1},
        {"colour-end", "colour change: where the new colours are complete", &ScaleParams::colour_end, 0, 1},
        {"highlight", "lightening of what will be in focus next", &ScaleParams::highlight, 0, 1},
        {"strand-fade", "part of the focus strand faded at each end", &ScaleParams::strand_fade, 0, 0.5},
        {"strand-fibers", "fibers in the focus strand", &ScaleParams::strand_fibers, 1, 51},
        {"ssao-radius", "SSAO radius in element radii", &ScaleParams::ssao_radius, 0.1, 20},
        {"ssao-samples", "SSAO samples per pixel", &ScaleParams::ssao_samples, 1, 64},
        {"ssao-strength", "SSAO darkening", &ScaleParams::ssao_strength, 0, 4},
        {"histones", "show the histone octamer at the atoms level (1) or not (0)", &ScaleParams::histones, 0, 1},
        {"loci-colouring", "colour by loci: alternate loci in two shades of their chromosome's colour (1) or not (0)",
         &ScaleParams::loci_colouring, 0, 1},
        {"near-fade", "nothing nearer the camera than this fraction of the focus distance; grows back over half as much again",
         &ScaleParams::near_fade, 0, 0.6},
        {"atom-lod", "atoms smaller than this on screen (pixels) are drawn as their nucleotides (0: always atoms)", &ScaleParams::atom_lod_px,
         0, 32},
        {"nucleotide-lod", "nucleotides and linker DNA smaller than this on screen (pixels): drawn with one sphere for three (0: every nucleotide)",
         &ScaleParams::nucleotide_lod_px, 0, 32},
        {"fov", "vertical field of view, degrees", &ScaleParams::fov_deg, 5, 120},
        {"azimuth", "orbit around the focus about the vertical, degrees (0: the clear line of sight)", &ScaleParams::azimuth_deg, -360, 360},
        {"elevation", "orbit around the focus upward, degrees", &ScaleParams::elevation_deg, -89, 89},
    };
    return specs;
}

std::string check(const ScaleParams& p) {
    for (const auto& s : param_specs()) {
        const double v = p.*(s.field);
        if (!(v >= s.min && v <= s.max)) return fmt::format("{} = {} is outside [{}, {}]", s.name, v, s.min, s.max);
    }
    if (p.flatten_begin > p.flatten_end || p.fade_in_begin > p.fade_in_end || p.fade_out_begin > p.fade_out_end ||
        p.colour_begin > p.colour_end)
        return "each phase must begin before it ends";
    return {};
}

}  // namespace st::scale
