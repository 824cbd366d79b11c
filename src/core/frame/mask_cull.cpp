#include "core/frame/mask_cull.hpp"

#include "core/frame/view_sets.hpp"

namespace st::frame {

bool culls_by_mask(const Layer& l) {
    if (l.masked_by < 0 || l.mask_strength < 1) return false;
    for (const TemplateDraw& d : l.templates)
        if (d.mask == MaskId::Nucleotide && d.tables && !d.visible.empty()) return true;
    return false;
}

uint32_t mask_id_count(const TemplateDraw& d) { return static_cast<uint32_t>(d.fade.scope.size()) * d.parent_items; }

uint64_t keep_shown_by_mask(TemplateDraw& d, const std::vector<uint8_t>& shown) {
    if (d.mask != MaskId::Nucleotide || !d.tables || d.visible.empty()) return 0;
    const std::vector<TemplateItem>& table = d.tables->table(d.atoms, d.coarse);
    const uint32_t nucleotides = d.tables->nucleotide_count;
    // The mask id of item i of the scope's nucleosome `local`, as template.vert writes it.
    auto mask_id = [&](uint32_t local, uint32_t i) -> uint64_t {
        const float n = table[i].nucleotide;
        const uint32_t parent = n < 0 ? nucleotides + static_cast<uint32_t>(-n + 0.5f) - 1 : static_cast<uint32_t>(n + 0.5f);
        return uint64_t{local} * d.parent_items + parent;
    };
    auto is_shown = [&](uint64_t id) { return id < shown.size() && shown[id] != 0; };
    std::vector<int32_t> list_of(d.visible.size(), -1);
    for (size_t j = 0; j < d.seen_instance.size(); ++j) list_of[d.seen_instance[j]] = static_cast<int32_t>(j);
    std::vector<NucleosomeInstance> visible;
    std::vector<float> largest;
    std::vector<int32_t> view_set;
    std::vector<uint32_t> seen_instance, seen_offsets{0};
    std::vector<uint16_t> seen_items, kept;
    uint64_t left_out = 0;
    for (size_t k = 0; k < d.visible.size(); ++k) {
        const uint32_t local = d.visible[k].nucleosome - d.fade.scope.begin;
        kept.clear();
        size_t total = 0;
        auto consider = [&](uint32_t i) {
            ++total;
            if (is_shown(mask_id(local, i))) kept.push_back(static_cast<uint16_t>(i));
        };
        const int32_t set = k < d.view_set.size() && d.view_sets ? d.view_set[k] : -1;
        if (list_of[k] >= 0) {
            const auto j = static_cast<size_t>(list_of[k]);
            for (uint32_t q = d.seen_offsets[j]; q < d.seen_offsets[j + 1]; ++q) consider(d.seen_items[q]);
        } else if (set >= 0) {
            const ViewSets& vs = *d.view_sets;
            for (uint32_t q = vs.offsets[static_cast<size_t>(set)]; q < vs.offsets[static_cast<size_t>(set) + 1]; ++q) consider(vs.items[q]);
        } else {
            for (uint32_t i = 0; i < d.items; ++i) consider(i);
        }
        left_out += total - kept.size();
        if (kept.empty()) continue;
        const auto at = static_cast<uint32_t>(visible.size());
        visible.push_back(d.visible[k]);
        largest.push_back(d.largest_px[k]);
        if (!d.view_set.empty()) view_set.push_back(d.view_set[k]);
        if (kept.size() == total && list_of[k] < 0) continue;  // its view set or every item: as it was
        seen_instance.push_back(at);
        seen_items.insert(seen_items.end(), kept.begin(), kept.end());
        seen_offsets.push_back(static_cast<uint32_t>(seen_items.size()));
    }
    // The occlusion phases index the instances: each end moves down by those left out before it.
    if (!d.occlusion_phases.empty()) {
        std::vector<uint32_t> before(d.visible.size() + 1, 0);  // instances kept among the first k
        size_t v = 0;
        for (size_t k = 0; k < d.visible.size(); ++k) {
            if (v < visible.size() && visible[v].nucleosome == d.visible[k].nucleosome) ++v;
            before[k + 1] = static_cast<uint32_t>(v);
        }
        for (uint32_t& end : d.occlusion_phases) end = before[std::min<size_t>(end, d.visible.size())];
    }
    d.visible = std::move(visible);
    d.largest_px = std::move(largest);
    d.view_set = std::move(view_set);
    d.seen_instance = std::move(seen_instance);
    d.seen_offsets = std::move(seen_offsets);
    d.seen_items = std::move(seen_items);
    return left_out;
}

}  // namespace st::frame
