// Whole text files that may be gzip- or bgzip-compressed (a gene GTF.gz, a
// bedGraph.gz): read through htslib's BGZF, which reads plain files as they
// are. st_io_files.
#pragma once

#include <string>

namespace st::io {

// The file's bytes, decompressed when it is gzip or bgzip; throws
// io::InputError when it cannot be opened or decompressed.
std::string read_maybe_compressed(const std::string& path);

}  // namespace st::io
