// The render plan: plain data saying what one frame draws. The scale model
// makes it (build_plan), the renderer only reads it, and `scaletrotter plan
// --json` prints it. Nothing here knows about GL.
#pragma once

#include <string>
#include <vector>

#include "core/model/genome.hpp"
#include "core/scale/params.hpp"
#include "core/scale/semantic.hpp"

namespace st::plan {

struct Vec3d {
    double x = 0, y = 0, z = 0;
};

// What the user points at: a chromosome (copy), optionally a position on it.
struct FocusSpec {
    std::string chromosome;  // "" : the first chromosome
    uint16_t copy_index = 0;
    int64_t bp = -1;  // -1: the median fiber of the chromosome
};

struct Focus {
    uint32_t chromosome = 0;       // index of the focus chromosome
    LevelId strand_level = LevelId::Fiber;  // level of the strand (fiber, or the finest below it)
    uint32_t element = 0;          // focus fiber (at strand_level)
    Range strand;                  // the focus strand of consecutive fibers
    Vec3d point;                   // nm: where the camera looks
};

struct Camera {
    Vec3d eye, target, up;
    double fov_deg = 40;
    double near_nm = 1, far_nm = 10000;
    double distance_nm = 0;
    double move_speed_nm_s = 0;  // for interactive navigation: covers the view in ~2 s
};

struct Layer {
    scale::Semantic semantic;       // the level this layer represents
    scale::DataSource source;       // what it draws
    LevelId instances;              // genome level whose elements are drawn (or carry the template)
    std::vector<Range> ranges;      // index ranges of that level (the scope)
    scale::Colouring colouring;
    scale::Colouring colouring_to;  // colour-change transitions blend toward this
    float colour_mix = 0;           // 0: colouring, 1: colouring_to
    float opacity = 1;
    float flatten = 0;              // 0: 3D with SSAO, 1: flat canvas
    int mask_layer = -1;            // draw only over pixels where this earlier layer shows
    bool mask_by_parent = true;     // ... the element's parent (else the element itself)
    bool outline = false;           // one outline around the layer's whole shape
    bool links = false;             // linker DNA between nucleosomes
    uint32_t fade_ends = 0;         // elements at each end of the scope that fade out
    std::vector<Range> highlight;   // drawn lighter: what will be in focus next
    float highlight_amount = 0;
    float ssao_radius_nm = 0;
    bool needs_template = false;    // nucleotide/atom layers: drawn from the nucleosome template
};

struct RenderPlan {
    double scale = 0;          // representation scale (camera scale + offset), 0..7
    double camera_scale = 0;   // scale the camera distance stands for
    double offset = 0;
    scale::Semantic level;     // floor(scale)
    double t = 0;              // progress to the next level, 0..1
    scale::Transition transition = scale::Transition::None;
    Focus focus;
    Camera camera;
    std::vector<Layer> layers;      // drawn in order: coarse canvas first
    std::vector<std::string> notes; // what could not be drawn, and why
};

// Resolves a focus on a genome; throws std::invalid_argument with a message
// for an unknown chromosome or a position outside it.
Focus resolve_focus(const Genome& g, const FocusSpec& spec, const scale::ScaleParams& p);
// Parses "chr7", "chr7:55000000", "chr7#1:1000" (copy 1); throws std::invalid_argument.
FocusSpec parse_focus(const std::string& text);

// The plan of one frame at camera scale s (0..7) with the user's scale offset.
RenderPlan build_plan(const Genome& g, double s, double offset, const Focus& focus, const scale::ScaleParams& p);

}  // namespace st::plan
