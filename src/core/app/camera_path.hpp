// A camera path: the viewer's keyframes (key K), saved as JSON and rendered
// by `scaletrotter tour --path FILE`. GL-free.
//
//   {"keyframes": [{"scale": 0, "offset": 0, "azimuth": 0, "elevation": 0,
//                   "focus": "chr7#0:55000000", "seconds": 4}, ...]}
//
// "seconds" (optional) is the time from the previous keyframe; without it
// every segment takes the same share of the tour.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/plan/plan.hpp"

namespace st::app {

struct PathKey {
    double scale = 0, offset = 0;
    double azimuth_deg = 0, elevation_deg = 0;  // the whole orbit (parameters' and the viewer's)
    plan::FocusSpec focus;
    double seconds = -1;  // from the previous keyframe; -1: an equal share
};

// Throws std::invalid_argument naming `source` (and the keyframe) on bad input.
std::vector<PathKey> parse_path(std::string_view json, const std::string& source);
std::string path_to_json(const std::vector<PathKey>& keys);

class CameraPath {
public:
    // Resolves every keyframe's focus on g (throws std::invalid_argument).
    CameraPath(const Genome& g, std::vector<PathKey> keys, const scale::ScaleParams& p);
    // The plan at u in [0, 1] of the path: scale, offset and orbit
    // interpolated linearly in time, the camera eased from one focus to the
    // next where the focus changes.
    plan::RenderPlan plan_at(double u) const;
    size_t size() const { return keys_.size(); }

private:
    const Genome& g_;
    std::vector<PathKey> keys_;
    std::vector<plan::Focus> foci_;
    std::vector<double> times_;  // cumulative, 0..1
    scale::ScaleParams params_;
};

}  // namespace st::app
