// Colour themes as data: one colour per chromosome name (the copies share
// its hue, the second darker), the nucleus, bases, elements.
#pragma once

#include <string>

#include "core/frame/frame.hpp"

namespace st::frame {

Rgb chromosome_colour(const std::string& name, uint16_t copy_index);
Rgb nucleus_colour();
// The theme of a genome: its palette indexed by chromosome index.
Theme make_theme(const Genome& g);
// Index into Theme::elements for an atomic number (C, N, O, P, S, other).
uint8_t element_colour_index(uint8_t atomic_number);

}  // namespace st::frame
