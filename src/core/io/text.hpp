// Helpers shared by the text readers: line splitting, number parsing
// (fast_float, std::from_chars) and the text/binary check. Whole-file
// reading is in core/io/files.hpp (st_io_files).
#pragma once

#include <charconv>
#include <cstdint>
#include <fast_float/fast_float.h>
#include <optional>
#include <cctype>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include "core/io/files.hpp"  // read_file (st_io_files), for the callers that found it here

namespace st::io {

// Bytes in memory as text (no copy).
inline std::string_view as_text(std::span<const uint8_t> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}
inline std::span<const uint8_t> as_bytes(std::string_view text) {
    return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

inline std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// Splits off the next line (without its '\n'); false at the end.
inline bool next_line(std::string_view& text, std::string_view& line) {
    if (text.empty()) return false;
    const size_t nl = text.find('\n');
    line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    return true;
}

// First byte that cannot appear in a text file (NUL or a control character
// other than tab, CR, LF), or npos.
inline size_t find_binary_byte(std::string_view s) {
    for (size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x20 && c != '\t' && c != '\r' && c != '\n') return i;
        if (c == 0x7f) return i;
    }
    return std::string_view::npos;
}

inline std::optional<double> parse_double(std::string_view s) {
    double v = 0;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    const auto r = fast_float::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

inline std::optional<uint64_t> parse_uint(std::string_view s) {
    uint64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

// Splits on runs of spaces and tabs; returns the number of fields written
// (at most max); *more is set when there were more fields than max.
// A number with an optional unit suffix ("55.2Mb", "300nm"): the number
// times the first suffix of `units` that the text ends with (1 when none
// does). Case-insensitive, spaces around ignored, and the characters in
// `ignore` (e.g. "," in "55,000,000") skipped. nullopt when no number is left.
struct UnitSuffix {
    std::string_view suffix;  // lower case
    double multiplier;
};
inline std::optional<double> parse_with_unit(std::string_view text, std::initializer_list<UnitSuffix> units,
                                             std::string_view ignore = {}) {
    std::string t;
    for (char c : trim(text))
        if (ignore.find(c) == std::string_view::npos) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    double mult = 1;
    for (const UnitSuffix& u : units)
        if (t.size() > u.suffix.size() && std::string_view(t).ends_with(u.suffix)) {
            t.resize(t.size() - u.suffix.size());
            mult = u.multiplier;
            break;
        }
    const auto v = parse_double(trim(t));
    if (!v) return std::nullopt;
    return *v * mult;
}

inline size_t split_fields(std::string_view s, std::string_view* out, size_t max, bool* more = nullptr) {
    size_t n = 0;
    size_t i = 0;
    if (more) *more = false;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        if (i >= s.size()) break;
        size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
        if (n == max) {
            if (more) *more = true;
            break;
        }
        out[n++] = s.substr(i, j - i);
        i = j;
    }
    return n;
}

// A short, printable quote of a piece of input for error messages.
std::string quote(std::string_view s, size_t max = 40);

}  // namespace st::io
