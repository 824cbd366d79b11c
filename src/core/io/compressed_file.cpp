// read_maybe_compressed: htslib's BGZF reader (plain, gzip and bgzip alike).
#include "core/io/compressed_file.hpp"

#include <htslib/bgzf.h>

#include "core/io/error.hpp"

namespace st::io {

std::string read_maybe_compressed(const std::string& path) {
    constexpr size_t kChunk = size_t{1} << 20;
    BGZF* f = bgzf_open(path.c_str(), "r");
    if (!f) throw InputError(path, 0, "cannot open the file");
    std::string out;
    for (;;) {
        const size_t at = out.size();
        out.resize(at + kChunk);
        const ssize_t n = bgzf_read(f, out.data() + at, kChunk);
        if (n < 0) {
            bgzf_close(f);
            throw InputError(path, 0, "cannot decompress the file (a damaged gzip or bgzip file)");
        }
        out.resize(at + static_cast<size_t>(n));
        if (n == 0) break;
    }
    bgzf_close(f);
    return out;
}

}  // namespace st::io
