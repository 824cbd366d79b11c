// generate, info and convert: option parsing and calls into st_core.
#include "commands.hpp"

#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <spdlog/spdlog.h>

#include "core/io/error.hpp"
#include "core/io/formats.hpp"
#include "core/synth/generator.hpp"
#include "builtin.hpp"
#include "summary.hpp"

namespace st::cli {
namespace {

struct GenOpts {
    std::string preset = "human";
    uint64_t seed = 1;
    int threads = 0;
};

void add_gen_options(CLI::App* c, GenOpts& g) {
    std::string presets;
    for (const auto& p : synth::preset_names()) presets += (presets.empty() ? "" : ", ") + p;
    c->add_option("--preset", g.preset, "built-in genome preset: " + presets)->capture_default_str();
    c->add_option("--seed", g.seed, "random seed of the generator")->capture_default_str();
    c->add_option("--threads", g.threads, "generator threads (0: all cores)")->capture_default_str();
}

synth::GeneratorOptions to_generator(const GenOpts& g) {
    synth::GeneratorOptions o;
    if (!synth::apply_preset(g.preset, o)) throw CLI::ValidationError("--preset", "unknown preset '" + g.preset + "'");
    o.seed = g.seed;
    o.threads = g.threads;
    return o;
}

struct LoadOpts {
    std::string from;
    io::LoadOptions load;
};

void add_load_options(CLI::App* c, LoadOpts& l) {
    c->add_option("--from", l.from, "input format: native, gss, 3dg (default: by content and extension)");
    c->add_option("--scale", l.load.import.nm_per_unit, "nanometres per unit of an imported file (default: fit the nucleus)")
        ->check(CLI::PositiveNumber);
    c->add_option("--nucleus-diameter", l.load.import.nucleus_diameter_nm, "nucleus diameter in nm to fit imported files to")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    c->add_option("--assembly", l.load.import.assembly, "genome assembly of an imported file (e.g. hg19)");
    c->add_option("--bin-size", l.load.tdg.bin_size, ".3dg bin size in bp (default: smallest particle spacing)");
}

std::optional<io::Format> parse_format(const std::string& name, const char* option) {
    if (name.empty()) return std::nullopt;
    auto f = io::format_from_name(name);
    if (!f) throw CLI::ValidationError(option, "unknown format '" + name + "' (native, gss, 3dg)");
    return f;
}

void print_notes(const std::vector<std::string>& notes) {
    for (const auto& n : notes) spdlog::info("{}", n);
}

}  // namespace

void add_generate(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("generate", "generate the built-in human genome and write it to a file");
    auto g = std::make_shared<GenOpts>();
    auto out = std::make_shared<std::string>();
    auto to = std::make_shared<std::string>();
    add_gen_options(c, *g);
    c->add_option("-o,--output", *out, "output file (.stg native, .gss, .3dg)")->required();
    c->add_option("--to", *to, "output format: native, gss, 3dg (default: by extension, else native)");
    c->callback([&action, g, out, to] {
        const auto opts = to_generator(*g);
        const auto fmt_out = parse_format(*to, "--to");
        action = [opts, out, fmt_out] {
            const Genome genome = generate_with_progress(opts);
            const io::Format f = fmt_out ? *fmt_out : io::format_from_extension(*out).value_or(io::Format::Native);
            io::save_genome(genome, *out, f);
            std::cout << summary_text(summary_json(genome, *out, {}));
            return 0;
        };
    });
}

void add_info(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("info", "summarise a genome file, or the built-in genome when no file is given");
    auto file = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    auto no_cache = std::make_shared<bool>(false);
    auto g = std::make_shared<GenOpts>();
    auto l = std::make_shared<LoadOpts>();
    c->add_option("FILE", *file, "genome file (.stg, .gss, .3dg); none: the built-in genome");
    c->add_flag("--json", *json, "print JSON for scripts");
    c->add_flag("--no-cache", *no_cache, "built-in genome: generate it even when a cached copy exists");
    add_gen_options(c, *g);
    add_load_options(c, *l);
    c->callback([&action, file, json, no_cache, g, l] {
        const auto from = parse_format(l->from, "--from");
        const auto opts = to_generator(*g);
        action = [=] {
            std::vector<std::string> notes;
            Genome genome;
            std::string source = *file;
            if (file->empty()) {
                source = fmt::format("built-in genome (preset {}, seed {})", g->preset, g->seed);
                if (*no_cache) {
                    genome = generate_with_progress(opts);
                } else {
                    genome = builtin_genome(opts, notes);
                }
            } else {
                io::ImportReport report;
                genome = io::load_genome(*file, from, l->load, report);
                notes = report.notes;
            }
            const auto s = summary_json(genome, source, notes);
            if (*json) {
                std::cout << s.dump(2) << "\n";
            } else {
                print_notes(notes);
                std::cout << summary_text(s);
            }
            return 0;
        };
    });
}

void add_convert(CLI::App& app, Action& action) {
    auto* c = app.add_subcommand("convert", "convert a genome file between formats (native .stg, .gss, .3dg)");
    auto in = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto to = std::make_shared<std::string>();
    auto l = std::make_shared<LoadOpts>();
    c->add_option("IN", *in, "input file")->required();
    c->add_option("OUT", *out, "output file")->required();
    c->add_option("--to", *to, "output format: native, gss, 3dg (default: by extension)");
    add_load_options(c, *l);
    c->callback([&action, in, out, to, l] {
        const auto from = parse_format(l->from, "--from");
        auto fmt_out = parse_format(*to, "--to");
        if (!fmt_out) fmt_out = io::format_from_extension(*out);
        if (!fmt_out) throw CLI::ValidationError("OUT", "cannot tell the output format from '" + *out + "'; use --to");
        action = [=] {
            io::ImportReport report;
            const Genome genome = io::load_genome(*in, from, l->load, report);
            print_notes(report.notes);
            io::save_genome(genome, *out, *fmt_out);
            spdlog::info("wrote {} ({})", *out, io::format_name(*fmt_out));
            return 0;
        };
    });
}

}  // namespace st::cli
