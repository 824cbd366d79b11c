// .3dg writer: Dip-C style lines "1(mat)\t<start>\tx\ty\tz", coordinates in nm.
#include <fmt/format.h>

#include "core/io/atomic_file.hpp"
#include "core/io/tdg.hpp"

namespace st::io {

void write_3dg(const Genome& g, const std::string& path, LevelId level) {
    if (!g.has(level)) level = g.finest();
    AtomicFile f(path);
    std::string buf;
    const Level& lv = g.level(level);
    for (uint32_t i = 0; i < lv.size(); ++i) {
        const Chromosome& c = g.chromosomes[chromosome_of(g, level, i)];
        const std::string name = c.name.rfind("chr", 0) == 0 ? c.name.substr(3) : c.name;
        const char* hap = c.copy == Copy::Paternal ? "pat" : (c.copy == Copy::Maternal || c.copy_index == 0 ? "mat" : "pat");
        const Vec3 p = lv.pos[i];
        fmt::format_to(std::back_inserter(buf), "{}({})\t{}\t{:.3f}\t{:.3f}\t{:.3f}\n", name, hap, lv.start[i], p.x, p.y, p.z);
        if (buf.size() > (1u << 20)) {
            f.write(buf);
            buf.clear();
        }
    }
    f.write(buf);
    f.commit();
}

}  // namespace st::io
