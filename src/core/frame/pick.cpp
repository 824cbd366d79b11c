#include "core/frame/pick.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace st::frame {
namespace {

constexpr float kPickOpacity = 0.5f;
constexpr char kBaseLetters[] = "ACGTN";

char base_letter(uint32_t code) { return kBaseLetters[std::min<uint32_t>(code, 4)]; }

bool shows(const Frame& f, const PixelIds& ids, size_t li) {
    if (li >= ids.size() || ids[li][0] == kNoId) return false;
    const int m = f.layers[li].masked_by;
    if (m < 0 || f.layers[li].mask_strength < kPickOpacity) return true;
    return static_cast<size_t>(m) < ids.size() && ids[static_cast<size_t>(m)][0] == ids[li][1];
}

PickResult resolve_entry(const Genome& g, const PickEntry& e, uint32_t id, int layer) {
    PickResult r;
    r.layer = layer;
    const uint32_t local = id - e.first_id;
    switch (e.kind) {
        case PickEntry::Kind::Element:
            r.what = PickResult::What::Element;
            r.level = e.level;
            r.element = e.element_base + local;
            r.bp = genomic_range(g, r.level, r.element).begin;
            break;
        case PickEntry::Kind::Linker: {
            r.what = PickResult::What::Linker;
            r.level = LevelId::Nucleosome;
            const SphereInstance& s = (e.coarse ? e.strand->coarse_links : e.strand->links).items[local];
            r.element = s.parent;
            r.bp = genomic_range(g, r.level, r.element).end;
            r.base = base_letter((s.colour >> kColourBaseShift) & 0xFFu);
            break;
        }
        case PickEntry::Kind::TemplateItem: {
            r.level = LevelId::Nucleosome;
            r.element = e.nucleosomes.begin + local / e.items;
            const uint32_t item = local % e.items;
            const TemplateTables& t = *e.tables;
            const TemplateItem& it = t.table(e.atoms, e.coarse)[item];
            r.what = e.atoms ? PickResult::What::Atom : PickResult::What::Nucleotide;
            if (e.atoms) {
                r.atom = item;
                r.atomic_number = static_cast<uint8_t>(it.atomic_number);
            }
            if (it.nucleotide < 0) {
                r.histone = true;
                r.histone_chain = static_cast<int>(std::lround(-it.nucleotide)) - 1;
                if (!e.atoms) r.what = PickResult::What::HistoneCore;
            }
            const uint32_t start = genomic_range(g, r.level, r.element).begin;
            r.bp = start;
            if (it.nucleotide >= 0) {
                r.nucleotide = static_cast<uint32_t>(it.nucleotide);
                r.strand = t.nucleotide_strand[r.nucleotide];
                // The first chain runs from the nucleosome's start; the second pairs antiparallel with it.
                const uint32_t first = t.first_strand;
                const uint32_t k = r.nucleotide;
                r.bp = start + (k < first ? k : first - 1 - std::min(first - 1, k - first));
                const size_t n = t.nucleotide_count;
                const size_t at = e.strand && r.element >= e.strand->nucleosomes.begin
                                      ? static_cast<size_t>(r.element - e.strand->nucleosomes.begin) * n + k
                                      : SIZE_MAX;
                if (k < n && at < e.strand->bases.size())
                    r.base = base_letter(e.strand->bases[at]);
                else
                    r.base = base_letter(static_cast<uint32_t>(std::lround(t.nucleotides[k].base)));
            }
            break;
        }
    }
    r.chromosome = chromosome_of(g, r.level, r.element);
    return r;
}

}  // namespace

PickResult resolve_pick(const Genome& g, const Frame& f, const PixelIds& ids) {
    int chosen = -1;
    for (int li = static_cast<int>(f.layers.size()) - 1; li >= 0; --li) {
        if (!shows(f, ids, static_cast<size_t>(li))) continue;
        if (chosen < 0) chosen = li;
        if (f.layers[static_cast<size_t>(li)].opacity >= kPickOpacity) {
            chosen = li;
            break;
        }
    }
    if (chosen < 0) return {};
    const uint32_t id = ids[static_cast<size_t>(chosen)][0];
    for (const PickEntry& e : f.pick_table[static_cast<size_t>(chosen)])
        if (id >= e.first_id && id - e.first_id < e.count) return resolve_entry(g, e, id, chosen);
    return {};
}

}  // namespace st::frame
