// The frame as JSON (`scaletrotter frame --json`): what each layer draws,
// with its runs, colours, mask, AO and pick table, so that a test or a
// script sees exactly what the renderer is given.
#pragma once

#include <string>

#include "core/frame/frame.hpp"

namespace st::frame {

std::string to_json(const Frame& f, const Genome& g);

}  // namespace st::frame
