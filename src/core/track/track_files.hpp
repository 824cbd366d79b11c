// Tracks from a path (st_io_files): BED and bedGraph (plain or gzip/bgzip,
// through read_maybe_compressed), bigWig through libBigWig, by content;
// and the built-in tracks by name ("cpg").
#pragma once

#include <string>
#include <vector>

#include "core/track/track.hpp"

namespace st::track {

// A file (any track format), or a built-in track's name. Throws
// io::InputError naming the file (and line) on bad input, or for a bigWig
// when the build has no libBigWig.
Track load_track(const std::string& path_or_name);
// bigWig through libBigWig: every interval of every chromosome.
Track read_bigwig(const std::string& path);
// The built-in tracks' names ("cpg": CpG density per 1 Mb, data/tracks).
const std::vector<std::string>& builtin_track_names();
bool have_bigwig();

}  // namespace st::track
