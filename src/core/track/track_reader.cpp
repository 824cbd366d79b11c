// BED and bedGraph readers, and the format detection of tracks. Lines
// starting with "track", "browser" or '#' are not data; a track line's
// name=, description=, unit= and itemRgb= are read.
#include "core/track/track_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "core/io/error.hpp"
#include "core/io/text.hpp"
#include "core/util/embedded_data.hpp"

namespace st::track {
namespace {

constexpr size_t kMaxBedFields = 9;  // chrom .. itemRgb; more are ignored

struct TrackLine {
    std::map<std::string, std::string> keys;  // lower-case keys
};

bool is_header(std::string_view line) {
    return line.empty() || line.front() == '#' || line.starts_with("track") || line.starts_with("browser");
}

// key=value pairs of a track line; values may be in double quotes.
TrackLine parse_track_line(std::string_view line) {
    TrackLine t;
    line.remove_prefix(std::min<size_t>(5, line.size()));
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const size_t eq = line.find('=', i);
        if (eq == std::string_view::npos) break;
        std::string key(io::trim(line.substr(i, eq - i)));
        for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        size_t j = eq + 1;
        std::string value;
        if (j < line.size() && line[j] == '"') {
            const size_t close = line.find('"', j + 1);
            value = std::string(line.substr(j + 1, (close == std::string_view::npos ? line.size() : close) - j - 1));
            j = close == std::string_view::npos ? line.size() : close + 1;
        } else {
            const size_t end = line.find_first_of(" \t", j);
            value = std::string(line.substr(j, (end == std::string_view::npos ? line.size() : end) - j));
            j = end == std::string_view::npos ? line.size() : end;
        }
        t.keys[key] = value;
        i = j;
    }
    return t;
}

std::string stem(const std::string& name) {
    const size_t slash = name.find_last_of('/');
    std::string s = slash == std::string::npos ? name : name.substr(slash + 1);
    const size_t dot = s.find('.');
    return dot == std::string::npos || dot == 0 ? s : s.substr(0, dot);
}

void apply_track_line(Track& t, const TrackLine& tl) {
    if (auto it = tl.keys.find("name"); it != tl.keys.end() && !it->second.empty()) t.name = it->second;
    if (auto it = tl.keys.find("description"); it != tl.keys.end()) t.description = it->second;
    if (auto it = tl.keys.find("unit"); it != tl.keys.end()) t.unit = it->second;
}

// Fields split on tabs (BED's separator), or on spaces when a line has no tab.
size_t split(std::string_view line, std::string_view* out, size_t max) {
    if (line.find('\t') == std::string_view::npos) return io::split_fields(line, out, max);
    size_t n = 0;
    while (n < max) {
        const size_t tab = line.find('\t');
        out[n++] = io::trim(line.substr(0, tab));
        if (tab == std::string_view::npos) break;
        line.remove_prefix(tab + 1);
    }
    return n;
}

struct Collector {
    std::map<std::string, std::vector<RawInterval>, std::less<>> by_chrom;
    uint64_t order = 0;
    void add(std::string_view chrom, RawInterval iv) {
        iv.order = order++;
        auto it = by_chrom.find(chrom);
        if (it == by_chrom.end()) it = by_chrom.emplace(std::string(chrom), std::vector<RawInterval>{}).first;
        it->second.push_back(iv);
    }
    void finish(Track& t) {
        std::vector<std::pair<std::string, std::vector<RawInterval>>> v;
        for (auto& [k, ivs] : by_chrom) v.emplace_back(k, std::move(ivs));
        finish_track(t, std::move(v));
    }
};

// start and end of a row (fields 1 and 2); throws naming the line.
std::pair<uint32_t, uint32_t> parse_span(const std::string& file, size_t line_no, std::string_view s, std::string_view e) {
    const auto a = io::parse_uint(s), b = io::parse_uint(e);
    if (!a || *a > 0xFFFFFFFFu) throw io::InputError(file, line_no, fmt::format("start {} is not a position", io::quote(s)));
    if (!b || *b > 0xFFFFFFFFu) throw io::InputError(file, line_no, fmt::format("end {} is not a position", io::quote(e)));
    if (*b < *a) throw io::InputError(file, line_no, fmt::format("end {} is before start {}", *b, *a));
    return {static_cast<uint32_t>(*a), static_cast<uint32_t>(*b)};
}

float parse_value(const std::string& file, size_t line_no, std::string_view s, const char* what) {
    const auto v = io::parse_double(s);
    if (!v || !std::isfinite(*v)) throw io::InputError(file, line_no, fmt::format("{} {} is not a number", what, io::quote(s)));
    return static_cast<float>(*v);
}

uint32_t parse_rgb(const std::string& file, size_t line_no, std::string_view s) {
    if (s == "0" || s == ".") return 0;
    std::array<uint64_t, 3> c{};
    size_t k = 0;
    while (k < 3) {
        const size_t comma = s.find(',');
        const auto v = io::parse_uint(s.substr(0, comma));
        if (!v || *v > 255) break;
        c[k++] = *v;
        if (comma == std::string_view::npos) break;
        s.remove_prefix(comma + 1);
    }
    if (k != 3) throw io::InputError(file, line_no, fmt::format("itemRgb {} is not r,g,b (0-255 each)", io::quote(s)));
    return static_cast<uint32_t>(c[0] << 16 | c[1] << 8 | c[2]);
}

bool no_score(std::string_view s) { return s == "." || s == "0"; }

}  // namespace

std::string_view format_name(TrackFormat f) {
    switch (f) {
        case TrackFormat::Bed: return "BED";
        case TrackFormat::BedGraph: return "bedGraph";
        case TrackFormat::BigWig: return "bigWig";
    }
    return "?";
}

TrackFormat detect_track_format(std::span<const uint8_t> bytes, std::string_view name) {
    if (bytes.size() >= 4) {
        const uint32_t le = uint32_t{bytes[0]} | uint32_t{bytes[1]} << 8 | uint32_t{bytes[2]} << 16 | uint32_t{bytes[3]} << 24;
        const uint32_t be = uint32_t{bytes[3]} | uint32_t{bytes[2]} << 8 | uint32_t{bytes[1]} << 16 | uint32_t{bytes[0]} << 24;
        if (le == kBigWigMagic || be == kBigWigMagic) return TrackFormat::BigWig;
    }
    std::string_view text = io::as_text(bytes), line;
    std::string_view first_row;
    while (io::next_line(text, line)) {
        line = io::trim(line);
        if (line.starts_with("track")) {
            const auto tl = parse_track_line(line);
            if (auto it = tl.keys.find("type"); it != tl.keys.end()) {
                if (it->second == "bedGraph") return TrackFormat::BedGraph;
                if (it->second == "bigWig") return TrackFormat::BigWig;
            }
        }
        if (!is_header(line)) {
            first_row = line;
            break;
        }
    }
    std::string lower(name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.ends_with(".bw") || lower.ends_with(".bigwig")) return TrackFormat::BigWig;
    if (lower.ends_with(".bedgraph") || lower.ends_with(".bdg") || lower.ends_with(".bg")) return TrackFormat::BedGraph;
    if (lower.ends_with(".bed")) return TrackFormat::Bed;
    std::array<std::string_view, 5> f{};
    if (split(first_row, f.data(), f.size()) == 4 && io::parse_double(f[3])) return TrackFormat::BedGraph;
    return TrackFormat::Bed;
}

Track read_bedgraph(std::string_view text, const std::string& name) {
    Track t;
    t.source = name;
    t.name = stem(name);
    t.kind = TrackKind::Values;
    Collector col;
    std::string_view line;
    size_t line_no = 0;
    while (io::next_line(text, line)) {
        ++line_no;
        line = io::trim(line);
        if (line.starts_with("track")) apply_track_line(t, parse_track_line(line));
        if (is_header(line)) continue;
        std::array<std::string_view, 4> f{};
        if (split(line, f.data(), f.size()) < 4)
            throw io::InputError(name, line_no, "expected chrom, start, end, value (bedGraph)");
        const auto [s, e] = parse_span(name, line_no, f[1], f[2]);
        col.add(f[0], {s, e, parse_value(name, line_no, f[3], "value"), 0, 0});
    }
    col.finish(t);
    return t;
}

Track read_bed(std::string_view text, const std::string& name) {
    Track t;
    t.source = name;
    t.name = stem(name);
    Collector col;
    bool item_rgb_on = false, any_rgb = false, any_score = false;
    std::string_view line;
    size_t line_no = 0;
    while (io::next_line(text, line)) {
        ++line_no;
        line = io::trim(line);
        if (line.starts_with("track")) {
            const auto tl = parse_track_line(line);
            apply_track_line(t, tl);
            if (auto it = tl.keys.find("itemrgb"); it != tl.keys.end()) {
                std::string v = it->second;
                for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                item_rgb_on = v == "on";
            }
        }
        if (is_header(line)) continue;
        std::array<std::string_view, kMaxBedFields> f{};
        const size_t n = split(line, f.data(), f.size());
        if (n < 3) throw io::InputError(name, line_no, "expected at least chrom, start, end (BED)");
        const auto [s, e] = parse_span(name, line_no, f[1], f[2]);
        RawInterval iv{s, e, 1.0f, 0, 0};
        if (n >= 5 && f[4] != ".") iv.value = parse_value(name, line_no, f[4], "score");
        if (n >= 5 && !no_score(f[4])) any_score = true;
        for (size_t k : {size_t{6}, size_t{7}})
            if (n > k && !io::parse_uint(f[k]))
                throw io::InputError(name, line_no, fmt::format("{} {} is not a position", k == 6 ? "thickStart" : "thickEnd", io::quote(f[k])));
        if (n >= 9) {
            iv.rgb = parse_rgb(name, line_no, f[8]);
            any_rgb = true;
        }
        col.add(f[0], iv);
    }
    t.kind = item_rgb_on || (any_rgb && !any_score) ? TrackKind::Colours : TrackKind::Values;
    col.finish(t);
    return t;
}

Track read_track(std::span<const uint8_t> bytes, const std::string& name) {
    const TrackFormat f = detect_track_format(bytes, name);
    if (f == TrackFormat::BigWig) throw io::InputError(name, 0, "a bigWig track is read from a file (libBigWig), not from memory");
    if (const size_t bad = io::find_binary_byte(io::as_text(bytes)); bad != std::string_view::npos)
        throw io::InputError::at_byte(name, bad, "not a text track (BED or bedGraph): a binary byte");
    return f == TrackFormat::BedGraph ? read_bedgraph(io::as_text(bytes), name) : read_bed(io::as_text(bytes), name);
}

const std::vector<std::string>& builtin_names() {
    static const std::vector<std::string> names{"cpg"};
    return names;
}

std::optional<Track> builtin_track(std::string_view name) {
    if (name != "cpg") return std::nullopt;
    Track t = read_bedgraph(embedded::cpg_density_bedgraph(), "cpg (built in: data/tracks/hg38.cpg_density_1mb.bedGraph)");
    return t;
}

}  // namespace st::track
