// bigWig tracks through libBigWig (compiled where the build found it:
// ST_WITH_BIGWIG). Local files only: no remote URLs, so curl's types are
// not needed (NOCURL keeps the library's structs as they are: a union of
// pointers).
#define NOCURL
extern "C" {
#include <bigWig.h>
}

#include <fmt/format.h>
#include <mutex>

#include "core/io/error.hpp"
#include "core/track/track_files.hpp"

namespace st::track {
namespace {

constexpr size_t kBigWigBufferBytes = size_t{1} << 17;  // libBigWig's read buffer

std::string stem(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = s.find('.');
    return dot == std::string::npos || dot == 0 ? s : s.substr(0, dot);
}

}  // namespace

Track read_bigwig(const std::string& path) {
    static std::once_flag init;
    std::call_once(init, [] { bwInit(kBigWigBufferBytes); });
    char mode[] = "r";
    bigWigFile_t* bw = bwOpen(path.c_str(), nullptr, mode);
    if (!bw) throw io::InputError(path, 0, "cannot open as a bigWig file (libBigWig could not read its header)");
    Track t;
    t.source = path;
    t.name = stem(path);
    t.kind = TrackKind::Values;
    std::vector<std::pair<std::string, std::vector<RawInterval>>> by_chrom;
    uint64_t order = 0;
    for (int64_t c = 0; c < bw->cl->nKeys; ++c) {
        const char* name = bw->cl->chrom[c];
        const uint32_t len = bw->cl->len[c];
        bwOverlappingIntervals_t* o = bwGetOverlappingIntervals(bw, name, 0, len);
        if (!o) {
            bwClose(bw);
            throw io::InputError(path, 0, fmt::format("cannot read the intervals of {} (a damaged bigWig file)", name));
        }
        std::vector<RawInterval> ivs;
        ivs.reserve(o->l);
        for (uint32_t k = 0; k < o->l; ++k) ivs.push_back({o->start[k], o->end[k], o->value[k], 0, order++});
        bwDestroyOverlappingIntervals(o);
        if (!ivs.empty()) by_chrom.emplace_back(name, std::move(ivs));
    }
    bwClose(bw);
    finish_track(t, std::move(by_chrom));
    return t;
}

bool have_bigwig() { return true; }

}  // namespace st::track
