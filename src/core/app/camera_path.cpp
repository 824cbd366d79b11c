#include "core/app/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace st::app {
namespace {

using plan::Vec3d;

double smoothstep01(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}
Vec3d lerp(Vec3d a, Vec3d b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t}; }
Vec3d unit(Vec3d a) {
    const double l = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    return l > 0 ? Vec3d{a.x / l, a.y / l, a.z / l} : Vec3d{0, 0, 1};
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
    const double e = smoothstep01(f);
    plan::RenderPlan out = f < 0.5 ? std::move(pa) : std::move(pb);
    const plan::Camera &ca = f < 0.5 ? out.camera : pa.camera, &cb = f < 0.5 ? pb.camera : out.camera;
    plan::Camera c = cb;
    c.target = lerp(ca.target, cb.target, e);
    const Vec3d da = unit({ca.eye.x - ca.target.x, ca.eye.y - ca.target.y, ca.eye.z - ca.target.z});
    const Vec3d db = unit({cb.eye.x - cb.target.x, cb.eye.y - cb.target.y, cb.eye.z - cb.target.z});
    const Vec3d d = unit(lerp(da, db, e));
    c.distance_nm = std::exp(std::log(std::max(ca.distance_nm, 1e-6)) * (1 - e) + std::log(std::max(cb.distance_nm, 1e-6)) * e);
    c.eye = {c.target.x + d.x * c.distance_nm, c.target.y + d.y * c.distance_nm, c.target.z + d.z * c.distance_nm};
    c.onto_nucleotide = static_cast<float>(ca.onto_nucleotide + (cb.onto_nucleotide - ca.onto_nucleotide) * e);
    for (int k = 0; k < 2; ++k) c.near_fade_nm[k] = ca.near_fade_nm[k] + (cb.near_fade_nm[k] - ca.near_fade_nm[k]) * e;
    plan::fit_clip_planes(c, out.genome_frame);
    out.camera = c;
    return out;
}

}  // namespace st::app
