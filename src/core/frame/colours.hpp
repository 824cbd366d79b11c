// Colour themes as data: one colour per chromosome name (the copies share
// its hue, the second darker), the nucleus, bases, elements.
#pragma once

#include <string>

#include "core/frame/frame.hpp"

namespace st::frame {

Rgb chromosome_colour(const std::string& name, uint16_t copy_index);
Rgb nucleus_colour();
// The theme of a genome: two palette entries per chromosome index (its
// colour, and the shade of alternate loci when colouring by loci).
Theme make_theme(const Genome& g);
// Palette index of element i of level l: its chromosome's, shaded on odd
// loci when colouring by loci.
uint32_t palette_index(const Genome& g, LevelId l, uint32_t i, bool by_loci);
// Index into Theme::elements for an atomic number (C, N, O, P, S, other).
uint8_t element_colour_index(uint8_t atomic_number);

}  // namespace st::frame
