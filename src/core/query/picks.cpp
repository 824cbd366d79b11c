// The measure and neighbours tools of the viewer on picked elements.
#include "core/query/picks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>

#include "core/app/describe.hpp"

namespace st::query {
namespace {

Point3 centre(const Genome& g, const PickedElement& e) {
    const Vec3 p = g.level(e.level).pos[e.element];
    return {p.x, p.y, p.z};
}

int64_t midpoint(const Genome& g, const PickedElement& e) {
    const Range r = genomic_range(g, e.level, e.element);
    return static_cast<int64_t>(r.begin) + (static_cast<int64_t>(r.end) - r.begin) / 2;
}

}  // namespace

std::optional<PickedElement> picked_element(const frame::PickResult& hit) {
    if (!hit.hit()) return std::nullopt;
    return PickedElement{hit.level, hit.element, hit.chromosome};
}

Measurement measure(const Genome& g, const PickedElement& a, const PickedElement& b) {
    Measurement m;
    m.a = a;
    m.b = b;
    m.pa = centre(g, a);
    m.pb = centre(g, b);
    const double dx = m.pb.x - m.pa.x, dy = m.pb.y - m.pa.y, dz = m.pb.z - m.pa.z;
    m.distance_nm = std::sqrt(dx * dx + dy * dy + dz * dz);
    m.same_copy = a.chromosome == b.chromosome;
    if (m.same_copy) m.separation_bp = std::llabs(midpoint(g, b) - midpoint(g, a));
    return m;
}

std::string measurement_label(const Genome& g, const Measurement& m) {
    const std::string nm = fmt::format("{:.0f} nm", m.distance_nm);
    if (!m.same_copy) return nm + "; different chromosomes";
    return fmt::format("{}; {} apart on {}", nm, app::distance_label(static_cast<uint64_t>(m.separation_bp)), app::copy_label(g, m.a.chromosome));
}

std::optional<ScreenPoint> project(const frame::View& v, Point3 p, double width, double height) {
    const double rel[4] = {p.x - v.origin[0], p.y - v.origin[1], p.z - v.origin[2], 1};
    double eye[4] = {}, clip[4] = {};
    // Column-major: element (row r, column c) is m[4 * c + r].
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) eye[r] += double{v.view[4 * c + r]} * rel[c];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) clip[r] += double{v.proj[4 * c + r]} * eye[c];
    if (!(clip[3] > 0)) return std::nullopt;
    return ScreenPoint{(clip[0] / clip[3] + 1) * 0.5 * width, (1 - clip[1] / clip[3]) * 0.5 * height};
}

RegionSet element_region(const Genome& g, const PickedElement& e) {
    const Range r = genomic_range(g, e.level, e.element);
    RegionSet s;
    s.chromosome = g.chromosomes[e.chromosome].name;
    s.every_copy = false;
    s.copies.push_back({e.chromosome, r.begin, std::max(r.end, r.begin + 1)});
    s.text = region_label(g, s.copies.front());
    return s;
}

std::vector<NeighbourRow> neighbour_rows(const Genome& g, const Neighbours& n) {
    std::vector<NeighbourRow> rows;
    for (const auto& c : n.copies)
        for (const auto& run : c.runs) {
            const auto& ch = g.chromosomes[run.chromosome];
            NeighbourRow r;
            r.copy = ch.copy != Copy::Unknown ? std::string(copy_name(ch.copy)) : fmt::format("#{}", ch.copy_index);
            r.range = app::range_label(ch.name, run.bp);
            r.distance_nm = run.min_distance_nm;
            for (const auto& ng : run.genes)
                if (ng.gene) r.genes += (r.genes.empty() ? "" : ", ") + ng.gene->symbol;
            const Range nb = genomic_range(g, n.level, run.nearest);
            r.focus = {ch.name, ch.copy_index, static_cast<int64_t>(nb.begin + (nb.end - nb.begin) / 2)};
            rows.push_back(std::move(r));
        }
    return rows;
}

std::vector<frame::HighlightRegion> neighbour_highlights(const Genome& g, const Neighbours& n) {
    std::vector<frame::HighlightRegion> h;
    for (const auto& c : n.copies)
        for (const auto& run : c.runs) {
            const auto& ch = g.chromosomes[run.chromosome];
            h.push_back({ch.name, ch.copy_index, run.bp.begin, run.bp.end, "neighbour " + app::range_label(ch.name, run.bp)});
        }
    return h;
}

uint32_t coarse_resolution(uint32_t length_bp, int bins) {
    constexpr uint32_t kRoundBp = 1000;
    const uint64_t per = (uint64_t{length_bp} + static_cast<uint64_t>(std::max(bins, 1)) - 1) / static_cast<uint64_t>(std::max(bins, 1));
    return static_cast<uint32_t>(std::max<uint64_t>(kRoundBp, (per + kRoundBp - 1) / kRoundBp * kRoundBp));
}

int map_bin_of(const CopyMap& m, uint32_t bp) {
    if (m.resolution_bp == 0) return -1;
    const int64_t k = static_cast<int64_t>(bp / m.resolution_bp) - m.first_bin;
    return k >= 0 && k < m.n ? static_cast<int>(k) : -1;
}

frame::HighlightRegion map_bin_highlight(const Genome& g, const CopyMap& m, int k) {
    const auto& ch = g.chromosomes[m.region.chromosome];
    const uint64_t b = (uint64_t{m.first_bin} + static_cast<uint64_t>(k)) * m.resolution_bp;
    const auto begin = static_cast<uint32_t>(std::min<uint64_t>(b, ch.length));
    const auto end = static_cast<uint32_t>(std::min<uint64_t>(b + m.resolution_bp, ch.length));
    return {ch.name, ch.copy_index, begin, end, "map bin " + app::range_label(ch.name, {begin, end})};
}

}  // namespace st::query
