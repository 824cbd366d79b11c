// build_frame: render plan + genome + assets + viewport -> Frame. Decides
// culling, colours, masks, the AO target and the molecular data of the focus
// strand; GL-free and testable without a context.
#pragma once

#include <cstddef>
#include <string>

#include "core/frame/cache.hpp"
#include "core/frame/frame.hpp"
#include "core/frame/overlay.hpp"
#include "core/plan/plan.hpp"
#include "core/scale/params.hpp"

#include "core/molecule/template.hpp"

namespace st::frame {

// Nucleotide letters of a reference (molecule::SequenceSource).
using SequenceSource = molecule::SequenceSource;

// What a frame draws besides the genome: the nucleosome template (null: the
// nucleotide and atom layers are skipped, with a note) and the reference.
struct Assets {
    const molecule::NucleosomeTemplate* nucleosome_template = nullptr;
    const SequenceSource* sequence = nullptr;  // null: the template's own sequence
    const Overlay* overlay = nullptr;          // a track and highlights over the genome's colours; null: none
};

Frame build_frame(const Genome& g, const plan::RenderPlan& plan, const scale::ScaleParams& params, const Assets& assets,
                  Viewport viewport, FrameCache& cache);

// A layer's highlight (Layer::highlight, elements or nucleosomes) as the
// ids its draws write (Layer::highlight_ids), at most kMaxHighlightRanges.
void set_highlight_ids(Layer& l);
// The highlight of `plan` (the frame's plan with another highlight: the
// same camera and layers) put into the frame, without building it again.
void set_highlight(Frame& f, const plan::RenderPlan& plan);

// The view of a camera for a viewport (any aspect ratio).
View make_view(const plan::Camera& camera, Viewport viewport);

}  // namespace st::frame
