// Parameter presets as JSON (data/presets holds the shipped ones).
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/scale/params.hpp"
#include "core/util/embedded_data.hpp"

namespace st::scale {

std::string params_to_json(const ScaleParams& p, const std::string& preset_name) {
    nlohmann::ordered_json j;
    if (!preset_name.empty()) j["name"] = preset_name;
    j["params"] = nlohmann::ordered_json::object();
    for (const auto& s : param_specs()) j["params"][s.name] = p.*(s.field);
    return j.dump(2) + "\n";
}

ScaleParams params_from_json(std::string_view text, const std::string& source, const ScaleParams& base) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::invalid_argument(fmt::format("{}: not JSON ({})", source, e.what()));
    }
    if (!j.is_object() || !j.contains("params") || !j["params"].is_object())
        throw std::invalid_argument(fmt::format("{}: expected {{\"params\": {{\"name\": value, ...}}}}", source));
    ScaleParams p = base;
    for (const auto& [key, value] : j["params"].items()) {
        const ParamSpec* spec = nullptr;
        for (const auto& s : param_specs())
            if (key == s.name) spec = &s;
        if (!spec) throw std::invalid_argument(fmt::format("{}: unknown parameter '{}'", source, key));
        if (!value.is_number()) throw std::invalid_argument(fmt::format("{}: {} must be a number", source, key));
        const double v = value.get<double>();
        if (!(v >= spec->min && v <= spec->max))
            throw std::invalid_argument(fmt::format("{}: {} = {} is outside [{}, {}]", source, key, v, spec->min, spec->max));
        p.*(spec->field) = v;
    }
    if (const std::string err = check(p); !err.empty()) throw std::invalid_argument(fmt::format("{}: {}", source, err));
    return p;
}

std::vector<std::string> builtin_preset_names() { return {"teaching", "expert"}; }

ScaleParams builtin_preset(const std::string& name) {
    if (name == "teaching") return params_from_json(embedded::preset_teaching(), "data/presets/teaching.json");
    if (name == "expert") return params_from_json(embedded::preset_expert(), "data/presets/expert.json");
    throw std::invalid_argument(fmt::format("unknown parameter preset '{}' (teaching, expert)", name));
}

}  // namespace st::scale
