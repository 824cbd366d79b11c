// The distance between two regions, per pair of copies (see query.hpp).
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <stdexcept>

#include "core/query/query.hpp"

namespace st::query {
namespace {

CopyDistance one_pair(const Genome& g, const RegionSet& sa, const Region& a, const RegionSet& sb, const Region& b) {
    for (int k = g.level_count - 1; k >= 0; --k) {
        const auto l = static_cast<LevelId>(k);
        const Range ea = elements_in(g, l, a), eb = elements_in(g, l, b);
        if (ea.size() == 0 || eb.size() == 0) continue;
        CopyDistance d;
        d.a = a;
        d.b = b;
        d.level = l;
        d.elements_a = ea.size();
        d.elements_b = eb.size();
        d.centroid_a = centroid(g, l, ea);
        d.centroid_b = centroid(g, l, eb);
        d.distance_nm = std::hypot(d.centroid_a.x - d.centroid_b.x, d.centroid_a.y - d.centroid_b.y, d.centroid_a.z - d.centroid_b.z);
        d.same_chromosome = g.chromosomes[a.chromosome].name == g.chromosomes[b.chromosome].name;
        if (d.same_chromosome) d.separation_bp = std::llabs(int64_t{b.mid()} - int64_t{a.mid()});
        return d;
    }
    throw std::invalid_argument(fmt::format("'{}' and '{}': no level has elements in both {} and {}", sa.text, sb.text,
                                            region_label(g, a, sa.point), region_label(g, b, sb.point)));
}

}  // namespace

Point3 centroid(const Genome& g, LevelId l, Range r) {
    const auto& pos = g.level(l).pos;
    Point3 c;
    for (uint32_t i = r.begin; i < r.end; ++i) {
        c.x += pos[i].x;
        c.y += pos[i].y;
        c.z += pos[i].z;
    }
    const double n = r.size() ? r.size() : 1;
    return {c.x / n, c.y / n, c.z / n};
}

std::vector<CopyDistance> distance(const Genome& g, const RegionSet& a, const RegionSet& b) {
    std::vector<CopyDistance> out;
    if (a.chromosome == b.chromosome && a.every_copy && b.every_copy && a.copies.size() == b.copies.size()) {
        for (size_t i = 0; i < a.copies.size(); ++i) out.push_back(one_pair(g, a, a.copies[i], b, b.copies[i]));
        return out;
    }
    for (const Region& ra : a.copies)
        for (const Region& rb : b.copies) out.push_back(one_pair(g, a, ra, b, rb));
    return out;
}

std::map<std::string, double> gene_counts(const app::GeneTable& genes) {
    std::map<std::string, double> out;
    for (const app::Gene& gene : genes.genes()) out[gene.chrom] += 1;
    return out;
}

}  // namespace st::query
