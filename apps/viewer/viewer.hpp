// `scaletrotter view`: the interactive viewer (a GLFW window with Dear ImGui
// panels) on the same plan, frame layer and renderer as the CLI.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "view_options.hpp"

namespace st::viewer {

struct ViewerOptions {
    cli::ViewOpts view;
    double start_scale = 0;
    int width = 1280, height = 720;  // window size (screen coordinates)
    std::string script;              // --script: replay these input events, then quit
    bool adapt = true;               // lower quality while the camera moves
};

// Registers the `view` subcommand.
void add_view(CLI::App& app, std::function<int()>& action);
// Opens the window and runs until it is closed (or the script ends):
// 0, or 1 when the window cannot be opened or a script expectation fails.
int run_viewer(const ViewerOptions& o);

}  // namespace st::viewer
