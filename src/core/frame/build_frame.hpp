// build_frame: render plan + genome + assets + viewport -> Frame. Decides
// culling, colours, masks, the AO target and the molecular data of the focus
// strand; GL-free and testable without a context.
#pragma once

#include <cstddef>
#include <string>

#include "core/frame/cache.hpp"
#include "core/frame/frame.hpp"
#include "core/plan/plan.hpp"
#include "core/scale/params.hpp"

namespace st::molecule {
struct NucleosomeTemplate;
}

namespace st::frame {

// Nucleotide letters of a reference (a FASTA, a 2bit, bytes in memory).
class SequenceSource {
public:
    virtual ~SequenceSource() = default;
    // Bases [begin, end) of a chromosome, upper or lower case; shorter (or
    // empty) where the reference ends or lacks the chromosome.
    virtual std::string fetch(const std::string& chromosome, uint32_t begin, uint32_t end) const = 0;
    virtual std::string id() const = 0;  // names the source in cache keys
};

// What a frame draws besides the genome: the nucleosome template (null: the
// nucleotide and atom layers are skipped, with a note) and the reference.
struct Assets {
    const molecule::NucleosomeTemplate* nucleosome_template = nullptr;
    const SequenceSource* sequence = nullptr;  // null: the template's own sequence
};

Frame build_frame(const Genome& g, const plan::RenderPlan& plan, const scale::ScaleParams& params, const Assets& assets,
                  Viewport viewport, FrameCache& cache);

// The view of a camera for a viewport (any aspect ratio).
View make_view(const plan::Camera& camera, Viewport viewport);

}  // namespace st::frame
