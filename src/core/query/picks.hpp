// The viewer's tools on picked elements (GL-free): the measure tool (the 3D
// distance between two picked elements' centres and their genomic
// separation on one chromosome copy) and the neighbours tool (the elements
// within a radius of one picked element, as the frame overlay's highlight
// regions and as rows of a list). The viewer draws; this computes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/frame/overlay.hpp"
#include "core/frame/pick.hpp"
#include "core/plan/plan.hpp"
#include "core/query/query.hpp"

namespace st::query {

// A genome element a click resolved to (a nucleotide or an atom resolves to
// its nucleosome, as the pick does).
struct PickedElement {
    LevelId level = LevelId::Chromosome;
    uint32_t element = 0;
    uint32_t chromosome = 0;
};

// nullopt for a miss.
std::optional<PickedElement> picked_element(const frame::PickResult& hit);

struct Measurement {
    PickedElement a, b;
    Point3 pa, pb;             // the elements' centres, nm
    double distance_nm = 0;    // |pb - pa|
    bool same_copy = false;    // the same chromosome copy
    int64_t separation_bp = 0; // |midpoint b - midpoint a| of the genomic ranges, when same_copy
};

Measurement measure(const Genome& g, const PickedElement& a, const PickedElement& b);
// "412 nm; 1.2 Mb apart on chr7 (maternal)" or "412 nm; different chromosomes".
std::string measurement_label(const Genome& g, const Measurement& m);

// Where a world point (nm) falls in a window width x height (pixels, y
// down) under the frame's view; nullopt behind the eye.
struct ScreenPoint {
    double x = 0, y = 0;
};
std::optional<ScreenPoint> project(const frame::View& v, Point3 p, double width, double height);

// The picked element's genomic range on its copy, as a region for neighbours().
RegionSet element_region(const Genome& g, const PickedElement& e);

// One row of the neighbours list.
struct NeighbourRow {
    std::string copy;        // "maternal", "paternal", or "#1" when unknown (the range names the chromosome)
    std::string range;       // "chr7:1,000,001-1,200,000"
    double distance_nm = 0;  // nearest element of the run
    std::string genes;       // "EGFR, SEC61G" (may be empty)
    plan::FocusSpec focus;   // where a click on the row flies: the run's nearest element
};

// The runs of n, one row each (n has one copy: element_region's).
std::vector<NeighbourRow> neighbour_rows(const Genome& g, const Neighbours& n);
// The runs as highlight regions of the frame overlay (labelled "neighbour").
std::vector<frame::HighlightRegion> neighbour_highlights(const Genome& g, const Neighbours& n);

// --- the distance-map panel --------------------------------------------------

// A bin size of the map of a chromosome of length_bp with about `bins`
// bins, rounded up to a whole kb.
uint32_t coarse_resolution(uint32_t length_bp, int bins);
// The map's bin holding bp, -1 outside the map.
int map_bin_of(const CopyMap& m, uint32_t bp);
// Bin k of the map as a highlight region of its copy (clipped to the chromosome).
frame::HighlightRegion map_bin_highlight(const Genome& g, const CopyMap& m, int k);

}  // namespace st::query
