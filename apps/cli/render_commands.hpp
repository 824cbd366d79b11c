// plan, frame, render and tour: the scale model and the headless renderer from the
// command line.
#pragma once

#include "commands.hpp"

namespace st::cli {
void add_plan(CLI::App& app, Action& action);
void add_render(CLI::App& app, Action& action);
void add_tour(CLI::App& app, Action& action);
void add_frame(CLI::App& app, Action& action);
}  // namespace st::cli
