#include "core/io/fasta.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <htslib/faidx.h>

#include "core/io/error.hpp"

namespace st::io {

struct Fasta::Impl {
    faidx_t* fai = nullptr;
};

Fasta::Fasta(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
    impl_->fai = fai_load(path.c_str());
    if (!impl_->fai) throw InputError(path, 0, "cannot open or index the FASTA file (needs write access for a missing .fai)");
}

Fasta::~Fasta() {
    if (impl_->fai) fai_destroy(impl_->fai);
}

std::string Fasta::fetch(const std::string& chromosome, uint32_t begin, uint32_t end) const {
    std::string name = chromosome;
    if (!faidx_has_seq(impl_->fai, name.c_str())) {
        name = chromosome.rfind("chr", 0) == 0 ? chromosome.substr(3) : "chr" + chromosome;
        if (!faidx_has_seq(impl_->fai, name.c_str()))
            throw InputError(path_, 0, "no sequence named " + chromosome + " (nor " + name + ")");
    }
    if (end <= begin) return {};
    hts_pos_t len = 0;
    char* s = faidx_fetch_seq64(impl_->fai, name.c_str(), begin, static_cast<hts_pos_t>(end) - 1, &len);
    if (!s || len < 0) {
        std::free(s);
        return {};
    }
    std::string out(s, static_cast<size_t>(len));
    std::free(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return out;
}

}  // namespace st::io
