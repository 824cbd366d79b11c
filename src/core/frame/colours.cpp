#include "core/frame/colours.hpp"

#include <algorithm>
#include <cstring>
#include <functional>

#include "core/frame/cache.hpp"
#include "core/plot/colour_map.hpp"

namespace st::frame {

Rgb chromosome_colour(const std::string& name, uint16_t copy_index) {
    // One distinguishable, illustration-friendly colour per chromosome name
    // (chr1..chr22, X, Y); the second copy is a little darker.
    static constexpr uint8_t kPalette[24][3] = {
        {230, 120, 100}, {240, 170, 80},  {230, 210, 100}, {160, 200, 90},  {90, 180, 110},  {80, 180, 170},
        {90, 160, 220},  {110, 120, 210}, {160, 110, 200}, {210, 110, 180}, {200, 90, 110},  {180, 140, 100},
        {120, 150, 80},  {70, 140, 140},  {100, 110, 160}, {150, 90, 140},  {230, 150, 150}, {170, 200, 170},
        {250, 200, 150}, {140, 190, 230}, {190, 170, 230}, {210, 190, 120}, {240, 130, 60},  {120, 120, 120}};
    constexpr float kSecondCopyDim = 0.82f;
    std::string s = name.rfind("chr", 0) == 0 ? name.substr(3) : name;
    size_t k = 0;
    if (s == "X") k = 22;
    else if (s == "Y") k = 23;
    else if (!s.empty() && s.size() <= 2 && std::all_of(s.begin(), s.end(), ::isdigit)) k = static_cast<size_t>(std::stoi(s) + 21) % 22;
    else for (char c : s) k = (k * 31 + static_cast<unsigned char>(c)) % 24;
    const float dim = copy_index % 2 ? kSecondCopyDim : 1.0f;
    return {kPalette[k][0] / 255.f * dim, kPalette[k][1] / 255.f * dim, kPalette[k][2] / 255.f * dim};
}

Rgb nucleus_colour() { return {0.78f, 0.74f, 0.86f}; }

namespace {
// Alternate loci: the hue kept, the colour moved a quarter of the way to white
// (dark colours) or darkened by a fifth (light ones), so neighbours part.
constexpr float kLocusLighten = 0.25f, kLocusDarken = 0.8f, kLightLuminance = 0.6f;
Rgb locus_shade(Rgb c) {
    const float lum = 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
    if (lum > kLightLuminance) return {c.r * kLocusDarken, c.g * kLocusDarken, c.b * kLocusDarken};
    return {c.r + (1 - c.r) * kLocusLighten, c.g + (1 - c.g) * kLocusLighten, c.b + (1 - c.b) * kLocusLighten};
}
}  // namespace

uint32_t palette_index(const Genome& g, LevelId l, uint32_t i, bool by_loci) {
    const uint32_t c = chromosome_of(g, l, i);
    const bool shade = by_loci && l >= LevelId::Locus && (ancestor(g, l, i, LevelId::Locus) & 1u);
    return 2 * c + (shade ? 1 : 0);
}

namespace {
uint64_t double_bits(double d) {
    uint64_t u = 0;
    std::memcpy(&u, &d, sizeof u);
    return u;
}
uint64_t float_bits(float f) {
    uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
}  // namespace

uint64_t Overlay::key() const {
    if (!active()) return 0;
    uint64_t k = cache_key({track ? track->identity : 0, scale_key(), float_bits(highlight_colour.r), float_bits(highlight_colour.g),
                            float_bits(highlight_colour.b)});
    for (const Rgb& c : map) k = cache_key({k, float_bits(c.r), float_bits(c.g), float_bits(c.b)});
    for (const auto& h : highlights)
        k = cache_key({k, std::hash<std::string>{}(h.chromosome), static_cast<uint64_t>(h.copy + 1), h.begin, h.end});
    return k;
}

uint64_t Overlay::scale_key() const { return cache_key({scale.absolute ? 1u : 0u, double_bits(scale.lo), double_bits(scale.hi)}); }

bool HighlightIndex::covers(uint32_t chrom, Range r) const {
    if (chrom >= by_chrom.size()) return false;
    for (const Range& h : by_chrom[chrom])
        if (h.begin < r.end && r.begin < h.end) return true;
    return false;
}

HighlightIndex highlight_index(const Genome& g, const Overlay* o) {
    HighlightIndex hi;
    if (!o || o->highlights.empty()) return hi;
    hi.by_chrom.resize(g.chromosomes.size());
    for (const auto& h : o->highlights)
        for (uint32_t c = 0; c < g.chromosomes.size(); ++c)
            if (g.chromosomes[c].name == h.chromosome && (h.copy < 0 || g.chromosomes[c].copy_index == h.copy))
                hi.by_chrom[c].push_back({h.begin, std::max(h.end, h.begin + 1)});
    return hi;
}

uint32_t ElementColour::operator()(uint32_t i) const {
    if (highlights && !highlights->empty() && highlights->covers(chromosome_of(g, level, i), genomic_range(g, level, i)))
        return kHighlightIndex | kColourHighlight;
    if (bins) return bins->bin[i] == track::kMissingBin ? kMissingIndex : bins->bin[i];
    const uint32_t c = palette_index(g, level, i, by_loci);
    return overlay ? c % kTrackBins : c;
}

Theme make_theme(const Genome& g, const Overlay* o) {
    Theme t = make_theme(g);
    if (!o || !o->active()) return t;
    std::vector<Rgb> p(kPaletteSize, kMissingColour);
    if (o->track && o->track->kind == track::TrackKind::Colours) {
        const auto colours = track::track_colours(*o->track, kTrackBins);
        for (size_t k = 0; k < colours.size(); ++k)
            p[k] = {static_cast<float>((colours[k] >> 16) & 255u) / 255.f, static_cast<float>((colours[k] >> 8) & 255u) / 255.f,
                    static_cast<float>(colours[k] & 255u) / 255.f};
    } else if (o->track) {
        for (size_t k = 0; k < kTrackBins && k < o->map.size(); ++k) p[k] = o->map[k];
    } else {
        // Highlights alone: the chromosome entries, wrapped below kTrackBins as palette indices are.
        for (size_t k = 0; k < t.palette.size(); ++k) p[k % kTrackBins] = t.palette[k];
    }
    p[kMissingIndex] = kMissingColour;
    p[kHighlightIndex] = o->highlight_colour;
    t.palette = std::move(p);
    return t;
}

uint8_t element_colour_index(uint8_t z) {
    switch (z) {
        case 6: return 0;
        case 7: return 1;
        case 8: return 2;
        case 15: return 3;
        case 16: return 4;
        default: return 5;
    }
}

Theme make_theme(const Genome& g) {
    Theme t;
    t.single = nucleus_colour();
    t.palette.reserve(2 * g.chromosomes.size());
    for (const auto& c : g.chromosomes) {
        const Rgb base = chromosome_colour(c.name, c.copy_index);
        t.palette.push_back(base);
        t.palette.push_back(locus_shade(base));
    }
    if (t.palette.empty()) t.palette = {{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}};
    t.bases = {{{0.36f, 0.72f, 0.36f},    // A
                {0.33f, 0.52f, 0.85f},    // C
                {0.95f, 0.70f, 0.25f},    // G
                {0.86f, 0.33f, 0.30f},    // T
                {0.62f, 0.62f, 0.62f},    // N: not in the reference
                {0.72f, 0.68f, 0.80f}}};  // histone protein
    t.elements = {{{0.56f, 0.56f, 0.56f},    // C
                   {0.19f, 0.31f, 0.97f},    // N
                   {1.00f, 0.05f, 0.05f},    // O
                   {1.00f, 0.50f, 0.00f},    // P
                   {1.00f, 0.78f, 0.19f},    // S
                   {0.90f, 0.40f, 0.70f},    // other
                   {0.56f, 0.56f, 0.56f}}};  // the DNA atoms averaged: set from the template by build_frame
    // Muted, so that the protein reads apart from the DNA's element colours.
    t.histones = {{{0.62f, 0.66f, 0.78f},    // H3
                   {0.64f, 0.74f, 0.64f},    // H4
                   {0.80f, 0.72f, 0.60f},    // H2A
                   {0.78f, 0.64f, 0.68f}}};  // H2B
    t.outline = {0.25f, 0.22f, 0.30f};
    return t;
}

void set_colour_map(Overlay& o, const std::string& name) {
    const plot::ColourMap& map = plot::colour_map(name);
    o.colour_map = name;
    o.map.clear();
    for (uint32_t k = 0; k < kTrackBins; ++k) {
        const plot::Rgb8 c = map.at(static_cast<double>(k) / (kTrackBins - 1));
        o.map.push_back({c.r / 255.f, c.g / 255.f, c.b / 255.f});
    }
}

}  // namespace st::frame
