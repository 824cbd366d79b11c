#include "core/frame/frame_json.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/frame/overlay.hpp"
#include "core/frame/view_sets.hpp"

namespace st::frame {
namespace {

using nlohmann::json;

json rgb(Rgb c) { return {c.r, c.g, c.b}; }
json range(Range r) { return {r.begin, r.end}; }
const char* name(Colouring c) {
    static const char* n[] = {"single", "chromosome", "nucleotide", "element", "track"};
    return n[static_cast<int>(c)];
}
const char* name(MaskId m) {
    static const char* n[] = {"self", "parent", "nucleosome", "nucleotide"};
    return n[static_cast<int>(m)];
}
const char* name(PickEntry::Kind k) {
    static const char* n[] = {"element", "template-item", "linker"};
    return n[static_cast<int>(k)];
}

json sphere_draw(const SphereDraw& d) {
    json runs = json::array();
    uint64_t n = 0;
    for (const Range& r : d.runs) {
        runs.push_back(range(r));
        n += r.size();
    }
    return {{"level", std::string(level_name(d.block->level))}, {"block", range(d.block->range)}, {"id_base", d.id_base},
            {"mask_id", name(d.mask)}, {"fade", {{"scope", range(d.fade.scope)}, {"ends", d.fade.ends}}},
            {"runs", runs}, {"instances", n},
            {"not_occluded", d.occlusion_culled ? json(d.visible.size() + d.visible_large.size()) : json(nullptr)},
            {"occlusion_max_px", d.occlusion_culled ? json(d.occlusion_max_px) : json(nullptr)}};
}

json template_draw(const TemplateDraw& d) {
    json nucs = json::array();
    for (const auto& v : d.visible) nucs.push_back(v.nucleosome);
    // The spheres the view sets leave (every item of an instance without one).
    auto from_set = [&](size_t k) -> uint64_t { return d.view_set.empty() || d.view_set[k] < 0 ? d.items : d.view_sets->set_size(d.view_set[k]); };
    uint64_t drawn = 0;
    for (size_t k = 0; k < d.visible.size(); ++k) drawn += from_set(k);
    json sets = json::array();
    for (const int32_t s : d.view_set) sets.push_back(s);
    // The nearest instances' per-frame lists replace their set (or every item).
    json seen = json::array();
    uint64_t drawn_now = drawn;
    for (size_t j = 0; j < d.seen_instance.size(); ++j) {
        const uint32_t k = d.seen_instance[j], size = d.seen_offsets[j + 1] - d.seen_offsets[j];
        drawn_now = drawn_now - from_set(k) + size;
        seen.push_back({{"instance", k}, {"items", size}});
    }
    return {{"items", d.atoms ? "atoms" : d.coarse ? "coarse nucleotides" : "nucleotides"}, {"spheres_per_nucleosome", d.items},
            {"strand", range(d.strand->nucleosomes)}, {"mask_id", name(d.mask)},
            {"fade", {{"scope", range(d.fade.scope)}, {"ends", d.fade.ends}}},
            {"visible_nucleosomes", nucs}, {"instances", uint64_t{d.items} * d.visible.size()},
            {"occlusion_phases", d.occlusion_phases}, {"view_sets", sets}, {"instances_after_view_sets", drawn},
            {"seen_now", seen}, {"instances_after_seen_now", drawn_now}};
}

}  // namespace

std::string to_json(const Frame& f, const Genome& g) {
    json j;
    const View& v = f.view;
    j["view"] = {{"origin_nm", {v.origin[0], v.origin[1], v.origin[2]}}, {"view", v.view}, {"proj", v.proj},
                 {"near_nm", v.near_nm}, {"far_nm", v.far_nm}, {"fov_y_deg", v.fov_y_deg},
                 {"viewport", {v.width, v.height}}, {"focus_distance_nm", v.focus_distance_nm}};
    json palette = json::array();
    const bool overlay = f.track || !f.highlights.empty();
    const size_t chromosome_entries = f.track ? 0 : overlay ? std::min<size_t>(kTrackBins, 2 * g.chromosomes.size()) : f.theme.palette.size();
    for (size_t i = 0; i + 1 < chromosome_entries; i += 2) {
        const size_t c = i / 2;
        palette.push_back({{"chromosome", c < g.chromosomes.size() ? g.chromosomes[c].name : ""},
                           {"copy_index", c < g.chromosomes.size() ? g.chromosomes[c].copy_index : 0},
                           {"rgb", rgb(f.theme.palette[i])},
                           {"alternate_locus_rgb", rgb(f.theme.palette[i + 1])}});
    }
    json bases = json::array(), elements = json::array();
    for (const Rgb& c : f.theme.bases) bases.push_back(rgb(c));
    for (const Rgb& c : f.theme.elements) elements.push_back(rgb(c));
    j["theme"] = {{"single", rgb(f.theme.single)}, {"palette", palette}, {"bases_ACGTN_protein", bases},
                  {"elements_CNOPS_other", elements}, {"outline", rgb(f.theme.outline)}, {"background", rgb(f.theme.background)}};
    if (f.track) {
        const TrackShown& t = *f.track;
        json map = json::array();
        for (size_t k = 0; k < kTrackBins && k < f.theme.palette.size(); ++k) map.push_back(rgb(f.theme.palette[k]));
        j["track"] = {{"name", t.name}, {"unit", t.unit}, {"source", t.source}, {"kind", t.colours ? "colours" : "values"},
                      {"colour_map", t.colours ? json(nullptr) : json(t.colour_map)}, {"level", std::string(level_name(t.level))},
                      {"range", {t.lo, t.hi}},
                      {"scale", {{t.scale.absolute ? "values" : "percentiles", {t.scale.lo, t.scale.hi}}}},
                      {"covered_elements", t.covered}, {"elements", t.elements},
                      {"palette", map}, {"missing_rgb", rgb(f.theme.palette[kMissingIndex])}};
    } else {
        j["track"] = nullptr;
    }
    j["highlights"] = f.highlights;
    if (overlay && f.theme.palette.size() > kHighlightIndex) j["highlight_rgb"] = rgb(f.theme.palette[kHighlightIndex]);
    j["layers"] = json::array();
    for (size_t i = 0; i < f.layers.size(); ++i) {
        const Layer& l = f.layers[i];
        json spheres = json::array(), templates = json::array(), picks = json::array();
        for (const auto& d : l.spheres) spheres.push_back(sphere_draw(d));
        for (const auto& d : l.templates) templates.push_back(template_draw(d));
        for (const auto& e : f.pick_table[i])
            picks.push_back({{"kind", name(e.kind)}, {"first_id", e.first_id}, {"count", e.count},
                             {"level", std::string(level_name(e.level))}});
        j["layers"].push_back({{"semantic", std::string(scale::info(l.semantic).name)},
                               {"level", std::string(level_name(l.level))},
                               {"template", l.is_template},
                               {"colouring", name(l.colouring)},
                               {"colouring_to", name(l.colouring_to)},
                               {"colour_mix", l.colour_mix},
                               {"track_range", l.colouring == Colouring::Track || l.colouring_to == Colouring::Track
                                                   ? json{l.track_lo, l.track_hi} : json(nullptr)},
                               {"highlight", range(l.highlight)},
                               {"highlight_amount", l.highlight_amount},
                               {"opacity", l.opacity},
                               {"flatten", l.flatten},
                               {"depth_flatten", l.depth_flatten},
                               {"mask_strength", l.mask_strength},
                               {"masked_by", l.masked_by},
                               {"mask_cull", l.mask_cull},
                               {"outline", l.outline},
                               {"screen", l.screen ? json{l.screen->x0, l.screen->y0, l.screen->x1, l.screen->y1} : json(nullptr)},
                               {"ao", {{"enabled", l.ao.enabled}, {"radius_nm", l.ao.radius_nm}, {"divisor", l.ao.divisor},
                                       {"samples", l.ao.samples}, {"strength", l.ao.strength}}},
                               {"spheres", spheres},
                               {"templates", templates},
                               {"pick_table", picks},
                               {"instances", l.instances()}});
    }
    j["instances"] = f.instances();
    j["notes"] = f.notes;
    j["generated_detail"] = f.generated.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.generated);
    return j.dump(2);
}

}  // namespace st::frame
