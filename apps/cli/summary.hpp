// The summary of a genome that `scaletrotter info` prints, as text or JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/model/genome.hpp"

namespace st::cli {

nlohmann::json summary_json(const Genome& g, const std::string& source, const std::vector<std::string>& notes);
std::string summary_text(const nlohmann::json& s);

}  // namespace st::cli
