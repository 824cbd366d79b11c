// GSS writer: a <gs> block with one unit per chromosome, then per chromosome
// a <cs> block of loci, each locus followed by nothing; then its <ls> blocks
// (one per locus with fibers), each holding <fs> blocks (one per fiber with
// nucleosomes). Coordinates in nm, ranges 0-based half-open.
#include <fmt/format.h>

#include "core/io/gss.hpp"

namespace st::io {
namespace {

constexpr const char* kScaleTag[4] = {"gs", "cs", "ls", "fs"};

std::string ensembl_name(const std::string& name) {
    return name.rfind("chr", 0) == 0 ? name.substr(3) : name;
}

class Writer {
public:
    Writer(const Genome& g, const ByteSink& sink) : g_(g), sink_(sink) {}

    void run() {
        if (!g_.assembly.empty()) put(fmt::format("<sp>{}</sp>\n", g_.assembly));
        const Level& cl = g_.levels[0];
        put("<gs>1\n");
        put(fmt::format("<lt>{}</lt>\n", cl.size()));
        for (uint32_t c = 0; c < cl.size(); ++c) {
            const Range r = genomic_range(g_, LevelId::Chromosome, c);
            unit(cl, c, r, fmt::format("<ens-chr>{}</ens-chr><lc-seq>unknown</lc-seq>", ensembl_name(g_.chromosomes[c].name)));
        }
        put("</gs>\n");
        if (g_.level_count > 1)
            for (uint32_t c = 0; c < cl.size(); ++c) {
                put(fmt::format("<ens-chr>{}</ens-chr>\n<lc-seq>unknown</lc-seq>\n", ensembl_name(g_.chromosomes[c].name)));
                block(1, c, c + 1);
            }
        flush();
    }

private:
    // Block of scale sc holding the children (level sc) of element parent (level sc-1).
    void block(int sc, uint32_t parent, uint64_t number) {
        const Range kids = children(g_, static_cast<LevelId>(sc - 1), parent);
        put(fmt::format("<{}>{}\n<lt>{}</lt>\n", kScaleTag[sc], number, kids.size()));
        const Level& lv = g_.levels[sc];
        for (uint32_t i = kids.begin; i < kids.end; ++i) unit(lv, i, genomic_range(g_, static_cast<LevelId>(sc), i));
        if (sc + 1 < g_.level_count)
            for (uint32_t i = kids.begin; i < kids.end; ++i) block(sc + 1, i, i + 1);
        put(fmt::format("</{}>\n", kScaleTag[sc]));
    }

    void unit(const Level& lv, uint32_t i, Range r, std::string_view extra = {}) {
        const Vec3 p = lv.pos[i];
        fmt::format_to(std::back_inserter(buf_), "<un {}>{:.3f} {:.3f} {:.3f} {:.4f}</un><seq>{} {}</seq>{}\n", ++id_,
                       p.x, p.y, p.z, lv.radius_of(i), r.begin, r.end, extra);
        if (buf_.size() > (1u << 20)) flush();
    }

    void put(std::string_view s) {
        buf_ += s;
        if (buf_.size() > (1u << 20)) flush();
    }
    void flush() {
        if (!buf_.empty()) sink_(buf_.data(), buf_.size());
        buf_.clear();
    }

    const Genome& g_;
    const ByteSink& sink_;
    std::string buf_;
    uint64_t id_ = 0;
};

}  // namespace

void write_gss(const Genome& g, const ByteSink& sink) { Writer(g, sink).run(); }

std::string gss_text(const Genome& g) {
    std::string out;
    write_gss(g, [&out](const void* d, size_t n) { out.append(static_cast<const char*>(d), n); });
    return out;
}

}  // namespace st::io
