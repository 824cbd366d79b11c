// Colour themes as data: one colour per chromosome name (the copies share
// its hue, the second darker), the nucleus, bases, elements.
#pragma once

#include <string>

#include "core/frame/frame.hpp"
#include "core/frame/overlay.hpp"

namespace st::frame {

Rgb chromosome_colour(const std::string& name, uint16_t copy_index);
Rgb nucleus_colour();
// The theme of a genome: two palette entries per chromosome index (its
// colour, and the shade of alternate loci when colouring by loci).
Theme make_theme(const Genome& g);
// The theme under an overlay (null or inactive: make_theme(g)): the palette
// of kPaletteSize entries as overlay.hpp lays it out.
Theme make_theme(const Genome& g, const Overlay* o);

// The highlighted ranges of each chromosome index of a genome.
struct HighlightIndex {
    std::vector<std::vector<Range>> by_chrom;
    bool empty() const { return by_chrom.empty(); }
    bool covers(uint32_t chrom, Range r) const;
};
HighlightIndex highlight_index(const Genome& g, const Overlay* o);

// The colour (SphereInstance::colour, NucleosomeInstance::colour) of
// element i of level l: its track bin (kMissingIndex where the track has no
// value) when `bins` is given, else its chromosome's entry (wrapped below
// kTrackBins under an overlay); kHighlightIndex | kColourHighlight when
// highlighted.
struct ElementColour {
    const Genome& g;
    LevelId level;
    bool by_loci = false;
    bool overlay = false;
    const track::LevelBins* bins = nullptr;
    const HighlightIndex* highlights = nullptr;
    uint32_t operator()(uint32_t i) const;
};
// Palette index of element i of level l: its chromosome's, shaded on odd
// loci when colouring by loci.
uint32_t palette_index(const Genome& g, LevelId l, uint32_t i, bool by_loci);
// Index into Theme::elements for an atomic number (C, N, O, P, S, other).
uint8_t element_colour_index(uint8_t atomic_number);

// The overlay's colour map by name (plot::colour_map_names()), sampled at
// kTrackBins steps into o.map; throws std::invalid_argument for an unknown name.
void set_colour_map(Overlay& o, const std::string& name);

}  // namespace st::frame
