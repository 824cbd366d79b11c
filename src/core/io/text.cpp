#include "core/io/text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>

#include "core/io/error.hpp"

namespace st::io {

std::string read_file(const std::string& path) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    std::string data;
    char buf[1 << 16];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
    const bool err = std::ferror(f);
    std::fclose(f);
    if (err) throw InputError(path, 0, "read error");
    return data;
}

std::string quote(std::string_view s, size_t max) {
    std::string out = "'";
    for (size_t i = 0; i < s.size() && i < max; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x20 || c >= 0x7f) out += fmt::format("\\x{:02x}", c);
        else out += static_cast<char>(c);
    }
    if (s.size() > max) out += "...";
    return out + "'";
}

}  // namespace st::io
