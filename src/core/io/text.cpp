#include "core/io/text.hpp"

#include <fmt/format.h>

namespace st::io {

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
