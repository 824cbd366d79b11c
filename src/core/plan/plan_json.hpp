// The render plan as JSON, for `scaletrotter plan --json`, scripts and tests.
#pragma once

#include <string>

#include "core/plan/plan.hpp"

namespace st::plan {
std::string to_json(const RenderPlan& plan, const Genome& g);
}
