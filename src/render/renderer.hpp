// The renderer draws render plans, nothing else: it uploads the genome's
// level arrays as instance buffers (once per level and scope, reused every
// frame) and runs, per layer, the sphere-impostor pass, SSAO and the
// composite that does flattening, masks, fades and the outline.
// This header includes no GL, so apps can use it without GL headers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/model/genome.hpp"
#include "core/plan/plan.hpp"
#include "core/scale/params.hpp"

namespace st::molecule {
struct NucleosomeTemplate;
}
namespace st::io {
class Fasta;
}

namespace st::render {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // top row first
};

struct FrameStats {
    uint64_t spheres = 0;   // instances submitted after culling
    int layers = 0;
    int draws = 0;          // instanced draw calls
    std::vector<std::string> skipped;  // layers not drawn, and why
};

class Renderer {
public:
    // Creates its own headless context when `headless` (the CLI, tests);
    // otherwise uses the caller's current context (a viewer).
    Renderer(int width, int height, bool headless = true);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void set_genome(const Genome* g);  // the genome stays owned by the caller
    // The nucleosome template drawn at the nucleotide and atom levels (caller-owned;
    // null: those layers are skipped and reported in FrameStats::skipped).
    void set_template(const molecule::NucleosomeTemplate* t);
    // Nucleotide letters from a reference (caller-owned); null: the template's own sequence.
    void set_sequence(const io::Fasta* fasta);
    // Draws one frame into the renderer's framebuffer; throws GlError on any GL error.
    FrameStats draw(const plan::RenderPlan& plan, const scale::ScaleParams& params);
    Image read_image();
    // Element under a pixel in the last frame's finest drawn layer (level, index), or none.
    struct Pick {
        bool hit = false;
        LevelId level = LevelId::Chromosome;
        uint32_t index = 0;
    };
    Pick pick(int x, int y);
    std::string gl_description() const;
    int width() const;
    int height() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Colours, shared with the legend and tests: one per chromosome name (the
// copies share it), and the nucleus colour.
std::array<float, 3> chromosome_colour(const std::string& name, uint16_t copy_index);
std::array<float, 3> nucleus_colour();

}  // namespace st::render
