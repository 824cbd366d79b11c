// Reference sequence from an indexed FASTA file (htslib faidx; the index is
// built next to the file when it is missing).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace st::io {

class Fasta {
public:
    explicit Fasta(const std::string& path);  // throws InputError
    ~Fasta();
    Fasta(const Fasta&) = delete;
    Fasta& operator=(const Fasta&) = delete;
    // Bases [begin, end) of a chromosome ("chr7" also finds "7" and back),
    // upper case; shorter at the sequence's end; throws InputError for an
    // unknown name.
    std::string fetch(const std::string& chromosome, uint32_t begin, uint32_t end) const;
    const std::string& path() const { return path_; }

private:
    std::string path_;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace st::io
