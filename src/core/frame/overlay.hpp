// What a frame draws over the genome's own colours: a track (each element
// in the colour of its mean value, or of its track colour) and highlighted
// regions (in one bright colour at every level). Given to build_frame in
// Assets; the renderer sees only palette indices.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/frame/frame.hpp"
#include "core/track/track.hpp"

namespace st::frame {

struct HighlightRegion {
    std::string chromosome;  // a genome chromosome's name
    int copy = -1;           // its copy_index, or -1: every copy
    uint32_t begin = 0, end = 0;
    std::string label;       // what the user typed resolved, e.g. "EGFR, chr7:55,019,017-55,211,628"
};

struct Overlay {
    const track::Track* track = nullptr;  // null: no track
    track::ScaleSpec scale;               // percentiles of each level's values, or absolute values
    std::string colour_map;               // its name (for frame --json and the legend)
    std::vector<Rgb> map;                 // the colour map sampled at kTrackBins steps, low to high
    std::vector<HighlightRegion> highlights;
    Rgb highlight_colour{1.0f, 0.0f, 1.0f};  // magenta: in no chromosome palette
    bool active() const { return track != nullptr || !highlights.empty(); }
    // A hash of everything that changes the colours of instances.
    uint64_t key() const;
    uint64_t scale_key() const;  // a hash of the scale alone (with the track's identity: a level's bins)
};

}  // namespace st::frame
