// A track over the elements of a genome level: the mean value over each
// element's genomic range (base-pair weighted over the bases the track
// covers; NaN where it covers none), or for a colour track the colour that
// covers most of it; percentiles; and the bins of a colour scale. Prefix
// sums over each chromosome's intervals and two binary searches per
// element: a level of 30 M nucleosomes takes a fraction of a second.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/model/genome.hpp"
#include "core/track/track.hpp"

namespace st::track {

inline constexpr uint32_t kNoColour = 0xFF000000u;  // a colour track covers none of the element

// The mean of a track over every element of level l (NaN: not covered).
std::vector<float> level_means(const Genome& g, LevelId l, const Track& t);
// The colour covering most base pairs of every element of level l (kNoColour: none).
std::vector<uint32_t> level_colours(const Genome& g, LevelId l, const Track& t);
// A colour track's distinct colours, the `limit` that cover most base
// pairs, in increasing 0xRRGGBB order (the bins of every level).
std::vector<uint32_t> track_colours(const Track& t, uint32_t limit);
// The p-th percentile (0..100, linear between order statistics) of the
// finite values; NaN when there is none.
double percentile(std::span<const float> values, double p);
// What of a track a genome does not have: "" when every chromosome of the
// track is in it, else a note naming how many intervals on how many
// chromosomes were skipped (and the first few names).
std::string unmatched_note(const Genome& g, const Track& t);

// How values map onto the colour scale: the values at two percentiles of
// the level's element values (default 2 and 98; from an even stride sample
// of at most 2 M of them), or two absolute values.
struct ScaleSpec {
    bool absolute = false;
    double lo = 2, hi = 98;
};

inline constexpr uint8_t kMissingBin = 0xFF;

// A level's elements as bins of a colour scale (values tracks: bins equal
// steps from lo to hi, values outside clipped; colour tracks: the distinct
// colours by the base pairs they cover, the rest to the nearest of them).
struct LevelBins {
    LevelId level = LevelId::Chromosome;
    std::vector<uint8_t> bin;      // per element; kMissingBin: not covered
    double lo = 0, hi = 0;         // values tracks: the values of the scale's ends
    uint32_t bins = 0;
    std::vector<uint32_t> colours; // colour tracks: 0xRRGGBB per bin
    size_t covered = 0;            // elements with a value
    size_t bytes() const { return bin.size() + colours.size() * 4 + sizeof(*this); }
};
// bins <= 255.
LevelBins bin_level(const Genome& g, LevelId l, const Track& t, const ScaleSpec& s, uint32_t bins);

}  // namespace st::track
