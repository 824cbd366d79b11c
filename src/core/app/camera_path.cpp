#include "core/app/camera_path.hpp"

#include "core/app/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace st::app {
namespace {

double smoothstep01(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}

}  // namespace

std::vector<PathKey> parse_path(std::string_view text, const std::string& source) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::invalid_argument(fmt::format("{}: not JSON ({})", source, e.what()));
    }
    if (!j.is_object() || !j.contains("keyframes") || !j["keyframes"].is_array() || j["keyframes"].empty())
        throw std::invalid_argument(fmt::format("{}: expected {{\"keyframes\": [{{\"scale\": ..., \"focus\": ...}}, ...]}}", source));
    std::vector<PathKey> keys;
    for (size_t i = 0; i < j["keyframes"].size(); ++i) {
        const auto& k = j["keyframes"][i];
        const std::string where = fmt::format("{}: keyframe {}", source, i + 1);
        if (!k.is_object()) throw std::invalid_argument(where + ": not an object");
        auto num = [&](const char* name, double def) {
            if (!k.contains(name)) return def;
            if (!k[name].is_number()) throw std::invalid_argument(fmt::format("{}: {} must be a number", where, name));
            return k[name].get<double>();
        };
        PathKey p;
        p.scale = num("scale", 0);
        p.offset = num("offset", 0);
        p.azimuth_deg = num("azimuth", 0);
        p.elevation_deg = num("elevation", 0);
        p.seconds = num("seconds", -1);
        if (p.scale < 0 || p.scale > scale::kSemanticCount - 1) throw std::invalid_argument(fmt::format("{}: scale {} is outside [0, 7]", where, p.scale));
        if (k.contains("seconds") && !(p.seconds >= 0)) throw std::invalid_argument(fmt::format("{}: seconds must be 0 or more", where));
        if (k.contains("focus")) {
            if (!k["focus"].is_string()) throw std::invalid_argument(where + ": focus must be a string such as \"chr7#0:55000000\"");
            try {
                p.focus = plan::parse_focus(k["focus"].get<std::string>());
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(fmt::format("{}: focus: {}", where, e.what()));
            }
        }
        keys.push_back(std::move(p));
    }
    return keys;
}

std::string path_to_json(const std::vector<PathKey>& keys) {
    nlohmann::ordered_json j;
    j["keyframes"] = nlohmann::ordered_json::array();
    for (const auto& k : keys) {
        nlohmann::ordered_json e = {{"scale", k.scale}, {"offset", k.offset}, {"azimuth", k.azimuth_deg}, {"elevation", k.elevation_deg}};
        if (!k.focus.chromosome.empty())
            e["focus"] = k.focus.bp >= 0 ? fmt::format("{}#{}:{}", k.focus.chromosome, k.focus.copy_index, k.focus.bp)
                                         : fmt::format("{}#{}", k.focus.chromosome, k.focus.copy_index);
        if (k.seconds >= 0) e["seconds"] = k.seconds;
        j["keyframes"].push_back(e);
    }
    return j.dump(2) + "\n";
}

CameraPath::CameraPath(const Genome& g, std::vector<PathKey> keys, const scale::ScaleParams& p) : g_(g), keys_(std::move(keys)), params_(p) {
    if (keys_.empty()) throw std::invalid_argument("a camera path needs at least one keyframe");
    for (size_t i = 0; i < keys_.size(); ++i) {
        try {
            foci_.push_back(plan::resolve_focus(g, keys_[i].focus, p));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(fmt::format("keyframe {}: {}", i + 1, e.what()));
        }
    }
    // Segment i runs from key i to key i+1; its weight is key i+1's seconds.
    bool timed = false;
    for (size_t i = 1; i < keys_.size(); ++i) timed |= keys_[i].seconds >= 0;
    times_.assign(keys_.size(), 0);
    double total = 0;
    for (size_t i = 1; i < keys_.size(); ++i) {
        total += timed ? std::max(0.0, keys_[i].seconds) : 1.0;
        times_[i] = total;
    }
    for (double& t : times_) t = total > 0 ? t / total : 0;
}

plan::RenderPlan CameraPath::plan_at(double u) const {
    u = std::clamp(u, 0.0, 1.0);
    size_t i = 0;
    while (i + 2 < keys_.size() && u > times_[i + 1]) ++i;
    const size_t j = std::min(i + 1, keys_.size() - 1);
    const double span = times_[j] - times_[i];
    const double f = span > 0 ? std::clamp((u - times_[i]) / span, 0.0, 1.0) : 1.0;
    const PathKey &a = keys_[i], &b = keys_[j];
    auto at = [&](const plan::Focus& focus) {
        scale::ScaleParams q = params_;
        q.azimuth_deg = a.azimuth_deg + (b.azimuth_deg - a.azimuth_deg) * f;
        q.elevation_deg = a.elevation_deg + (b.elevation_deg - a.elevation_deg) * f;
        return plan::build_plan(g_, a.scale + (b.scale - a.scale) * f, a.offset + (b.offset - a.offset) * f, focus, q);
    };
    const bool same = foci_[i].chromosome == foci_[j].chromosome && foci_[i].element == foci_[j].element &&
                      foci_[i].nucleosome == foci_[j].nucleosome;
    if (same) return at(foci_[i]);
    // A new focus: the layers of the nearer keyframe, the camera eased
    // between the two foci's cameras.
    plan::RenderPlan pa = at(foci_[i]), pb = at(foci_[j]);
    plan::RenderPlan& out = f < 0.5 ? pa : pb;
    out.camera = blend_cameras(pa.camera, pb.camera, smoothstep01(f), out.genome_frame);
    return std::move(out);
}

}  // namespace st::app
