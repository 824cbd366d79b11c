// load_track: a built-in track by name, or a file by its content.
#include "core/track/track_files.hpp"

#include <filesystem>

#include "core/io/compressed_file.hpp"
#include "core/io/error.hpp"
#include "core/io/text.hpp"
#include "core/track/track_reader.hpp"

namespace st::track {

#ifndef ST_WITH_BIGWIG
Track read_bigwig(const std::string& path) {
    throw io::InputError(path, 0, "a bigWig track, but this build has no libBigWig (apt-get install libbigwig-dev and rebuild)");
}
bool have_bigwig() { return false; }
#endif

const std::vector<std::string>& builtin_track_names() { return builtin_names(); }

Track load_track(const std::string& path_or_name) {
    std::error_code ec;
    if (!std::filesystem::exists(path_or_name, ec))
        if (auto t = builtin_track(path_or_name)) return *t;
    std::string lower = path_or_name;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.ends_with(".bw") || lower.ends_with(".bigwig")) return read_bigwig(path_or_name);  // not read whole first
    const std::string bytes = io::read_maybe_compressed(path_or_name);
    if (detect_track_format(io::as_bytes(bytes), path_or_name) == TrackFormat::BigWig) return read_bigwig(path_or_name);
    return read_track(io::as_bytes(bytes), path_or_name);
}

}  // namespace st::track
