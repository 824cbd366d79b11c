// `scaletrotter query ...`: spatial queries on a genome (core/query and
// core/analysis): distance, neighbours, distance-map, contact-map, ps, radial.
#pragma once

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace st::cli {

void add_query(CLI::App& app, Action& action);

}  // namespace st::cli
