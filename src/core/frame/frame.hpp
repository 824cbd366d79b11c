// The frame: plain data saying everything one image draws, decided without
// GL (in the spirit of Dear ImGui's ImDrawData). build_frame turns a render
// plan, the genome and a viewport into a Frame; a renderer (headless CLI,
// desktop window, browser) only executes it. `scaletrotter frame --json`
// prints it.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model/genome.hpp"
#include "core/scale/semantic.hpp"
#include "core/track/aggregate.hpp"

namespace st::frame {

struct Rgb {
    float r = 0, g = 0, b = 0;
};

struct Viewport {
    int width = 0, height = 0;  // pixels
};

// A rectangle of the viewport in pixels: [x0, x1) x [y0, y1), rows counted
// from the top (as images and picks count them).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
};

// Camera-relative view: a world position p (nm) is drawn at
// proj * view * (p - origin). `view` is a rotation only, so single precision
// holds from the whole nucleus down to atoms. Matrices are column-major.
struct View {
    double origin[3] = {0, 0, 0};  // the eye, nm
    std::array<float, 16> view{};
    std::array<float, 16> proj{};
    double near_nm = 1, far_nm = 10;
    double fov_y_deg = 40;
    double tan_half_x = 0, tan_half_y = 0;
    double focus_distance_nm = 0;  // eye to the point looked at
    float near_fade_nm[2] = {0, 0};  // spheres nearer than [0] not drawn; shrunk up to [1]
    int width = 0, height = 0;     // the viewport
};

// One sphere of a genome level (or of the linker DNA), as the renderer
// uploads it: 24 bytes.
struct SphereInstance {
    float x, y, z, r;     // nm
    uint32_t parent;      // the id the next finer layer's mask compares with
    uint32_t colour;      // bits 0-15: palette index, 2 * chromosome (+ 1 on alternate loci when colouring
                          // by loci); bits 16-23: base code of linker DNA (nucleotide colouring)
};
inline constexpr uint32_t kColourBaseShift = 16;
// Bit 24 of a colour (SphereInstance, NucleosomeInstance): a highlighted
// element, drawn in its palette entry (kHighlightIndex) whatever the
// layer's colouring, at every level.
inline constexpr uint32_t kColourHighlight = 1u << 24;
inline constexpr uint32_t kColourIndexMask = 0xFFFFu;
static_assert(sizeof(SphereInstance) == 24);

// Instances of one level over one scope, made once and shared by frames
// (the renderer uploads a block once, keyed by `key`).
struct InstanceBlock {
    uint64_t key = 0;
    LevelId level = LevelId::Chromosome;
    Range range;  // global indices of the level; the sphere ids are range.begin + i
    std::vector<SphereInstance> items;
    size_t bytes() const { return items.size() * sizeof(SphereInstance) + sizeof(*this); }
};

// A nucleosome of a template layer: where the template goes, per frame
// (after culling). 56 bytes.
struct NucleosomeInstance {
    float pos[3];
    float rot[9];         // row-major template-to-world rotation
    uint32_t nucleosome;  // global nucleosome index
    uint32_t colour;      // palette index
};
static_assert(sizeof(NucleosomeInstance) == 56);

// The nucleosome template as tables (from molecule::NucleosomeTemplate).
struct TemplateItem {
    float x, y, z, r;    // nm, template frame
    float colour;        // element colour index (atoms; see Theme::elements)
    float nucleotide;    // its nucleotide; histone protein: -(1 + chain), chain in the template's protein chains
    float base;          // the template's own base code (A0 C1 G2 T3 N4, protein 5)
    float atomic_number; // 0 for nucleotides
};
inline constexpr uint32_t kCoarseStride = 3;  // template nucleotides (linker spheres) per sphere of the coarse table (block)

struct TemplateTables {
    uint64_t key = 0;
    // The template's nucleotides, then one sphere per histone chain (its
    // core: centroid, radius of the sphere of equal gyration), drawn with
    // the nucleotides while histones are shown.
    std::vector<TemplateItem> nucleotides;
    uint32_t nucleotide_count = 0;    // of the template (the cores follow)
    uint32_t cores = 0;
    std::vector<TemplateItem> atoms;  // the DNA's atoms first, then the histones'
    // A level of detail of the nucleotide table (motion frames' far
    // nucleosomes, --nucleotide-lod): every kCoarseStride-th nucleotide of
    // each strand, of the volume of the kCoarseStride it stands for, then
    // the histone cores; `nucleotide` still names the template's nucleotide.
    std::vector<TemplateItem> coarse;
    uint32_t coarse_count = 0;        // coarse nucleotides (the cores follow)
    std::vector<uint8_t> nucleotide_strand;  // 0 or 1 per nucleotide
    uint32_t dna_atoms = 0;
    uint32_t first_strand = 0;  // nucleotides of the first DNA chain
    float radius = 0;           // of the sphere enclosing every atom
    float largest_nucleotide = 0, largest_atom = 0;  // radii of the largest sphere of each table, nm
    float median_nucleotide = 0, median_atom = 0;    // and of the median one
    float largest_coarse = 0, median_coarse = 0;
    // The atom table in runs of kClusterItems (the template's order keeps a
    // run together: a stretch of one strand or chain), each with the sphere
    // that holds its atoms (template frame): a renderer may leave out a run
    // hidden behind what it has drawn.
    struct Cluster {
        float x = 0, y = 0, z = 0, r = 0;  // nm
    };
    static constexpr uint32_t kClusterItems = 128;
    std::vector<Cluster> atom_clusters;  // cluster k: atoms [k * kClusterItems, (k + 1) * kClusterItems)
    const std::vector<TemplateItem>& table(bool atom_table, bool coarse_table) const {
        return atom_table ? atoms : coarse_table ? coarse : nucleotides;
    }
    size_t bytes() const {
        return (nucleotides.size() + atoms.size() + coarse.size()) * sizeof(TemplateItem) + nucleotide_strand.size() +
               atom_clusters.size() * sizeof(Cluster) + sizeof(*this);
    }
};

// The molecular data of one focus strand, made once and kept in the cache.
struct StrandData {
    uint64_t key = 0;
    Range nucleosomes;
    std::vector<std::array<float, 9>> rotations;  // per nucleosome, row-major
    std::vector<uint8_t> bases;  // base code per (nucleosome, template nucleotide)
    InstanceBlock links;         // linker DNA spheres; parent = the nucleosome it leaves
    // Every kCoarseStride-th of them (sphere k: links' k * kCoarseStride + 1,
    // the middle of its group), for linker DNA under --nucleotide-lod pixels.
    InstanceBlock coarse_links;
    size_t bytes() const {
        return rotations.size() * sizeof(rotations[0]) + bases.size() + links.bytes() + coarse_links.bytes() + sizeof(*this);
    }
};

// How a draw's fragments pick the id that the mask of the layer above
// compares with.
enum class MaskId : uint8_t { Self, Parent, Nucleosome, Nucleotide };

// The end fade of a strand: ids within `ends` of either end of `scope` fade out.
struct Fade {
    Range scope;
    float ends = 0;
};

// A run of sphere instances of one block: ids [run.begin, run.end).
struct SphereDraw {
    std::shared_ptr<const InstanceBlock> block;
    std::vector<Range> runs;  // global ids, inside block->range, after culling
    std::vector<float> run_largest_px;  // per run: a bound on its spheres' size on screen (pixels); empty: unknown
    uint32_t id_base = 0;     // id written for block item 0 (block->range.begin for genome levels)
    MaskId mask = MaskId::Parent;
    Fade fade;                // in the block's index space
    float alpha = 1;          // coverage of the whole draw (linker DNA fades out with its level)
    bool fade_by_parent = false;  // the end fade counts parents (linker DNA: the strand's nucleosomes)
    bool by_base = false;     // nucleotide colouring reads the base code in SphereInstance::colour
    // After occlusion culling (occlusion.hpp), the runs are replaced by two
    // lists of block indices (ascending) of the spheres not hidden behind
    // others: `visible`, each certain to be a point sprite of at most
    // occlusion_max_px, and `visible_large`, those too large (or at the
    // viewport's edge) for that. A renderer that can draw sprites that
    // large draws these lists (else every run).
    bool occlusion_culled = false;
    float occlusion_max_px = 0;
    std::vector<uint32_t> visible, visible_large;
};

// Every template sphere (nucleotides or atoms) at each visible nucleosome.
inline constexpr int kDnaMeanColour = 6;  // Theme::elements index of the nucleotides' averaged atom colour

struct ViewSets;  // view_sets.hpp

struct TemplateDraw {
    std::shared_ptr<const TemplateTables> tables;
    std::shared_ptr<const StrandData> strand;
    bool atoms = false;  // the atom table; false: the nucleotide table (a nucleotide layer, or an atom layer's far
                         // nucleosomes, whose atoms would be sub-pixel: their nucleotides stand in, in element colours)
    bool coarse = false;  // with !atoms: the coarse nucleotide table (nucleotides under --nucleotide-lod pixels)
    uint32_t id_base = 0;  // id of item 0 of the scope's first nucleosome
    uint32_t items = 0;  // spheres per nucleosome (nucleotides [and cores], DNA atoms [and histone atoms])
    uint32_t parent_items = 0;  // atoms: spheres per nucleosome of the nucleotide layer they are masked by
    float histone_alpha = 0;    // coverage of the histone spheres (--histones; 0: not drawn)
    std::vector<NucleosomeInstance> visible;  // largest on screen first
    std::vector<float> largest_px;  // per visible instance: bound on its spheres' size on screen (pixels), descending
    MaskId mask = MaskId::Nucleosome;  // or Nucleotide (atoms over nucleotides)
    Fade fade;                         // in nucleosome indices
    // Occlusion in phases (a large draw only; empty: none): the ends of the
    // phases over `visible`, ascending, the last its size. The first phase
    // is drawn as it is; every sphere of a later one is tested against the
    // depth of all drawn before it (a max-depth pyramid, in the vertex
    // stage), and one whose nearest point lies behind every pixel it could
    // cover is left out. The pixels drawn are the same: such a sphere would
    // fail every depth test.
    std::vector<uint32_t> occlusion_phases;
    // Per-direction visible sets (view_sets.hpp): view_set[k] is the set
    // of view_sets that visible[k] is drawn from, -1 every item; both empty
    // when no instance uses one. The ids and the picture are the same: the
    // items left out would be hidden behind the instance's own.
    std::shared_ptr<const ViewSets> view_sets;
    std::vector<int32_t> view_set;
    // Per-frame visible items (seen_now.hpp) of the instances nearest the
    // eye: visible[seen_instance[j]] is drawn from items [seen_offsets[j],
    // seen_offsets[j + 1]) of seen_items only (its view set, if any, not
    // used). Same ids and picture, up to the rays' sampling.
    std::vector<uint32_t> seen_instance, seen_offsets;
    std::vector<uint16_t> seen_items;
};

// The smallest template draw drawn in occlusion phases (spheres): each phase
// waits for the one before it and builds a pyramid, which the nucleotide
// levels' draws (up to 150,000 spheres) do not win back: level 4 was 41%
// slower with phases from 50,000 on; the atom levels 32-61% faster
// (docs/BENCHMARKS.md).
inline constexpr uint64_t kOcclusionMinSpheres = 500000;

// The palette as the shaders hold it (kPaletteSize entries). Without an
// overlay it is the chromosomes' (2 per chromosome index). With a track,
// [0, kTrackBins) are the colour map's bins (or a colour track's colours),
// kMissingIndex the colour of elements the track does not cover; with
// highlights, kHighlightIndex is the highlight colour (chromosome entries
// then wrap at kTrackBins).
inline constexpr uint32_t kPaletteSize = 128;
inline constexpr uint32_t kTrackBins = 126;
inline constexpr uint32_t kMissingIndex = 126;
inline constexpr uint32_t kHighlightIndex = 127;
inline constexpr Rgb kMissingColour{190 / 255.f, 190 / 255.f, 190 / 255.f};

// What the frame shows of the track: at the level the point of the journey
// shows (the legend's range).
struct TrackShown {
    std::string name, unit, source, colour_map;
    bool colours = false;      // a colour track (itemRgb): no colour scale
    LevelId level = LevelId::Chromosome;
    double lo = 0, hi = 0;     // values at the colour map's ends
    track::ScaleSpec scale;
    size_t covered = 0, elements = 0;
};

// Colours as data (Mol*'s colour themes): the shaders index these tables.
// Track: the palette as Chromosome, holding the colour map's bins.
enum class Colouring : uint8_t { Single, Chromosome, Nucleotide, Element, Track };
struct Theme {
    Rgb single;                      // the nucleus
    std::vector<Rgb> palette;        // 2 per chromosome index c (copies resolved): 2c its colour, 2c+1 its
                                     // alternate-locus shade (colour by loci); with an overlay, kPaletteSize
                                     // entries as overlay.hpp lays them out
    std::array<Rgb, 6> bases{};      // A, C, G, T, N, histone protein
    std::array<Rgb, 7> elements{};   // C, N, O, P, S, other; [kDnaMeanColour]: the template's DNA atoms averaged
                                     // (a nucleotide standing in for its sub-pixel atoms)
    std::array<Rgb, 4> histones{};   // protein chains by index mod 4 (1AOI: H3, H4, H2A, H2B), muted
    Rgb outline;
    Rgb background{1, 1, 1};
};

struct Ao {
    bool enabled = false;
    float radius_nm = 0;
    int divisor = 2;    // AO target at 1/2 or 1/4 of the viewport
    int samples = 16;
    float strength = 1;
};

struct Layer {
    scale::Semantic semantic = scale::Semantic::Nucleus;
    LevelId level = LevelId::Chromosome;  // genome level of its instances (nucleosomes for templates)
    bool is_template = false;
    std::vector<SphereDraw> spheres;       // genome elements, or linker DNA of a template layer
    std::vector<TemplateDraw> templates;
    Colouring colouring = Colouring::Single, colouring_to = Colouring::Single;
    float colour_mix = 0;
    Range highlight;            // elements drawn lighter (the next focus): of `level` (nucleosomes for templates)
    float highlight_amount = 0;
    // The same as the ids this layer writes (set_highlight): the composite
    // lightens them, so a new highlight needs no new geometry (Renderer::recomposite).
    std::vector<Range> highlight_ids;
    int plan_layer = -1;        // the render plan's layer it was made from
    double track_lo = 0, track_hi = 0;  // Track colouring: the values of the colour map's ends at this level
    float opacity = 1;
    float flatten = 0;
    // How flat the layer's depth is, as its colours are by `flatten` (the
    // same value): 0, each sphere's surface; 1, each sphere a disc at the
    // depth of its centre (the flattened layer's 2D picture, the overlaps
    // decided disc by disc). In between the depth is mixed, so that the
    // picture changes continuously. At 1 the renderer writes no depth per
    // fragment, which lets the GL test depth before it shades.
    float depth_flatten = 0;
    int masked_by = -1;         // index of an earlier layer; draw only over its matching ids
    float mask_strength = 1;    // 1: hidden where the mask fails; less: that much transparent there
    // With the mask whole: the renderer draws only the spheres whose own
    // nucleotide the mask layer shows this frame (mask_cull.hpp), the rest
    // could show nowhere.
    bool mask_cull = false;
    bool outline = false;
    Ao ao;
    // Where on screen the layer can draw anything: the union of its visible
    // bounding spheres' silhouettes, with a margin (Frustum::kScreenMarginPx);
    // nullopt: anywhere. The renderer clears, shades and composites the
    // layer only there (a whole-screen pass costs ~8 ms at 1280x720 on
    // llvmpipe, drawn or not).
    std::optional<PixelRect> screen;
    uint64_t instances() const;  // spheres submitted
};

// Maps the ids a layer writes back to what they are.
struct PickEntry {
    enum class Kind : uint8_t { Element, TemplateItem, Linker };
    Kind kind = Kind::Element;
    uint32_t first_id = 0, count = 0;
    LevelId level = LevelId::Chromosome;
    uint32_t element_base = 0;   // Element: element = element_base + (id - first_id)
    Range nucleosomes;           // TemplateItem: id = (nucleosome - begin) * items + item
    uint32_t items = 0;
    bool atoms = false;
    bool coarse = false;  // items index the coarse nucleotide table (Linker: strand->coarse_links)
    std::shared_ptr<const TemplateTables> tables;
    std::shared_ptr<const StrandData> strand;  // Linker: id - first_id indexes strand->links
};

struct Frame {
    View view;
    Theme theme;
    std::vector<Layer> layers;             // drawn in order
    std::vector<std::vector<PickEntry>> pick_table;  // per layer
    std::vector<std::string> notes;        // what is not drawn, and why
    std::string generated;                 // the picture shows generated detail: what (a caption line), or ""
    std::optional<TrackShown> track;       // the track shown, at the level of this point of the journey
    std::vector<std::string> highlights;   // the regions drawn in the highlight colour
    uint64_t instances() const;
};

inline constexpr uint32_t kNoId = 0xFFFFFFFFu;
inline constexpr size_t kMaxHighlightRanges = 16;  // of a layer's highlight_ids (the composite's uniform array)

}  // namespace st::frame
