// The subcommands of `scaletrotter`; each registers its options on the app.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace st::cli {

using Action = std::function<int()>;
void add_generate(CLI::App& app, Action& action);
void add_info(CLI::App& app, Action& action);
void add_convert(CLI::App& app, Action& action);

}  // namespace st::cli
