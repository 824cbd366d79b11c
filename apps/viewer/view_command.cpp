// The `view` subcommand: the options of render and tour (the one vocabulary
// of view_options), a start scale, the window size and a script.
#include <memory>

#include "viewer.hpp"

namespace st::viewer {

void add_view(CLI::App& app, std::function<int()>& action) {
    auto* c = app.add_subcommand("view", "open the interactive viewer: zoom with the mouse from the nucleus to the atoms (F1: the controls)");
    auto o = std::make_shared<ViewerOptions>();
    auto scale_text = std::make_shared<std::string>("nucleus");
    auto size = std::make_shared<std::string>("1280x720");
    auto no_adapt = std::make_shared<bool>(false);
    cli::add_view_options(c, o->view);
    c->add_option("--scale", *scale_text, "start scale: 0..7 or a level name")->capture_default_str();
    c->add_option("--size", *size, "window size WIDTHxHEIGHT")->capture_default_str();
    c->add_option("--script", o->script, "replay the input events of a file (wheel, drag, click, key, search, screenshot, expect ...), then quit");
    c->add_flag("--full-quality", *no_adapt, "draw at full quality while the camera moves too (default: lower resolution and no SSAO until it stops)");
    c->callback([&action, c, o, scale_text, size, no_adapt] {
        cli::resolve_params(c, o->view);
        o->start_scale = cli::parse_scale(*scale_text);
        cli::parse_size(*size, o->width, o->height);
        o->adapt = !*no_adapt;
        action = [o] { return run_viewer(*o); };
    });
}

}  // namespace st::viewer
