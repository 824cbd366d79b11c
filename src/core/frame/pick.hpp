// Picking: the ids a renderer read back at one pixel (one pair per layer:
// the id the layer wrote, and its mask id) resolved through the frame's pick
// table to what is there: a genome element, or a template nucleotide or atom
// on its nucleosome, or linker DNA, with the genomic position.
#pragma once

#include <array>
#include <vector>

#include "core/frame/frame.hpp"

namespace st::frame {

// Per frame layer, what the pixel holds: {own id, mask id}; kNoId where the
// layer drew nothing there.
using PixelIds = std::vector<std::array<uint32_t, 2>>;

struct PickResult {
    enum class What : uint8_t { None, Element, Nucleotide, Atom, Linker, HistoneCore };
    What what = What::None;
    int layer = -1;
    LevelId level = LevelId::Chromosome;  // level of `element`
    uint32_t element = 0;                 // the genome element (the nucleosome for template items and linkers)
    uint32_t chromosome = 0;
    uint32_t nucleotide = kNoId;          // template nucleotide index
    uint32_t atom = kNoId;                // template atom index
    uint8_t atomic_number = 0;
    bool histone = false;                 // an atom or a chain core of the histone octamer
    int histone_chain = -1;               // its protein chain in the template (1AOI: A-H)
    uint8_t strand = 0;                   // DNA chain of the nucleotide (0 or 1)
    uint32_t bp = 0;                      // genomic position: the base's, or the element's start
    char base = 0;                        // nucleotides, their atoms, linker DNA: A, C, G, T or N as drawn; else 0
    bool hit() const { return what != What::None; }
};

// The topmost layer that shows at the pixel (its mask passes) and is at
// least half opaque, else the topmost that shows at all.
PickResult resolve_pick(const Genome& g, const Frame& f, const PixelIds& ids);

}  // namespace st::frame
