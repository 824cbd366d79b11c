#include "view_options.hpp"

#include <cstdio>
#include <fmt/format.h>

#include "core/io/files.hpp"
#include "core/io/text.hpp"
#include "core/scale/semantic.hpp"

namespace st::cli {

// overlay_options.cpp
void add_overlay_options(CLI::App* c, ViewOpts& v);
void check_overlay_options(const ViewOpts& v);

void add_view_options(CLI::App* c, ViewOpts& v) {
    add_genome_options(c, v.source, GenomeUse::FileOrBuiltin);
    c->add_option("--template", v.template_file, "nucleosome structure (PDB or mmCIF) placed at every nucleosome; default: PDB 1AOI");
    c->add_option("--fasta", v.fasta_file, "reference FASTA (indexed with faidx) for the nucleotide letters; default: the template's sequence");
    c->add_option("--focus", v.focus, "focus chromosome or position: chr7, chr7:55000000, chr7#1 (second copy)");
    c->add_option("--offset", v.offset, "scale offset: changes the representation, not the size on screen")
        ->capture_default_str();
    c->add_option("--params", v.params_file,
                  "scale parameters from a preset: a JSON file (as the viewer saves them) or a built-in one (teaching, expert); "
                  "parameters given one by one win");
    c->add_flag("--caption,!--no-caption", v.caption,
                "a line along the bottom of a still, a tour frame or a screenshot that shows generated detail, saying so")
        ->default_str("on");
    add_overlay_options(c, v);
    for (const auto& spec : scale::param_specs())
        c->add_option("--" + scale::option_name(spec), v.params.*(spec.field), spec.help)
            ->capture_default_str()
            ->check(CLI::Range(spec.min, spec.max));
}

void resolve_params(CLI::App* c, ViewOpts& v) {
    if (!v.params_file.empty()) {
        scale::ScaleParams preset;
        try {
            bool builtin = false;
            for (const auto& n : scale::builtin_preset_names()) builtin |= n == v.params_file;
            preset = builtin ? scale::builtin_preset(v.params_file)
                             : scale::params_from_json(io::read_file(v.params_file), v.params_file);
        } catch (const std::exception& e) {
            throw CLI::ValidationError("--params", e.what());
        }
        for (const auto& spec : scale::param_specs())
            if (c->count("--" + scale::option_name(spec)) == 0) v.params.*(spec.field) = preset.*(spec.field);
    }
    if (auto err = scale::check(v.params); !err.empty()) throw CLI::ValidationError("parameters", err);
    check_overlay_options(v);
}

double parse_scale(const std::string& text) {
    if (auto s = scale::semantic_from_name(text)) return static_cast<double>(*s);
    try {
        size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && v >= 0 && v <= scale::kSemanticCount - 1) return v;
    } catch (const std::exception&) {
    }
    std::string names;
    for (const auto& r : scale::semantic_table()) names += std::string(names.empty() ? "" : ", ") + std::string(r.name);
    throw CLI::ValidationError("scale", fmt::format("'{}' is neither a number from 0 to 7 nor a level ({})", text, names));
}

void parse_size(const std::string& s, int& w, int& h) {
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, e.g. 1280x720 (16 to 8192)");
}

plan::Focus focus_for(const Genome& g, const ViewOpts& v) {
    try {
        return plan::resolve_focus(g, v.focus.empty() ? plan::FocusSpec{} : plan::parse_focus(v.focus), v.params);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("--focus: ") + e.what());
    }
}

}  // namespace st::cli
