// The spheres of a masked template layer that can show: while the mask is
// whole (Layer::mask_strength 1: the nucleotides hold the atoms appearing
// in them), the composite keeps a pixel of an atom only where the mask
// layer shows that atom's own nucleotide (or histone chain core). An atom
// whose nucleotide owns no pixel of the mask layer shows nowhere; its
// fragments are shaded for nothing (llvmpipe shades every impostor before
// its depth test). The renderer reads back which ids the mask layer drew
// and leaves those atoms out. No GL (tests/core/frame/mask_cull_test.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/frame/frame.hpp"

namespace st::frame {

// Whether layer l's template draws may be cut down to what its mask layer
// shows (mask_cull): masked, with the mask whole, and a draw masked by nucleotide.
bool culls_by_mask(const Layer& l);

// The size of the mask-id space of a draw of a layer that culls_by_mask:
// the ids its spheres compare with the mask layer's (its scope's nucleosomes
// times the mask layer's spheres per nucleosome).
uint32_t mask_id_count(const TemplateDraw& d);

// Keeps, of every instance of d (its per-frame list, else its view set,
// else all its items), the spheres whose mask id is marked in `shown`
// (index: mask id; ids past its end count as not shown); an instance left
// with none leaves the draw, one with some hidden gets a per-frame list
// (TemplateDraw::seen_instance). Returns the spheres left out.
uint64_t keep_shown_by_mask(TemplateDraw& d, const std::vector<uint8_t>& shown);

}  // namespace st::frame
