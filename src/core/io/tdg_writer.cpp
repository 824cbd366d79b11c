// .3dg writer: Dip-C style lines "1(mat)\t<start>\tx\ty\tz", coordinates in nm.
#include <fmt/format.h>

#include "core/io/tdg.hpp"

namespace st::io {

void write_3dg(const Genome& g, const ByteSink& sink, LevelId level) {
    if (!g.has(level)) level = g.finest();
    std::string buf;
    const Level& lv = g.level(level);
    for (uint32_t i = 0; i < lv.size(); ++i) {
        const Chromosome& c = g.chromosomes[chromosome_of(g, level, i)];
        const std::string name = c.name.rfind("chr", 0) == 0 ? c.name.substr(3) : c.name;
        const char* hap = c.copy == Copy::Paternal ? "pat" : (c.copy == Copy::Maternal || c.copy_index == 0 ? "mat" : "pat");
        const Vec3 p = lv.pos[i];
        fmt::format_to(std::back_inserter(buf), "{}({})\t{}\t{:.3f}\t{:.3f}\t{:.3f}\n", name, hap, lv.start[i], p.x, p.y, p.z);
        if (buf.size() > (1u << 20)) {
            sink(buf.data(), buf.size());
            buf.clear();
        }
    }
    if (!buf.empty()) sink(buf.data(), buf.size());
}

std::string tdg_text(const Genome& g, LevelId level) {
    std::string out;
    write_3dg(g, [&out](const void* d, size_t n) { out.append(static_cast<const char*>(d), n); }, level);
    return out;
}

}  // namespace st::io
