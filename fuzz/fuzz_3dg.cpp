// libFuzzer target: the .3dg reader must either parse or throw InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/error.hpp"
#include "core/io/tdg.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        st::io::ImportReport report;
        const st::Genome g = st::io::parse_3dg(text, "fuzz.3dg", {}, {}, report);
        if (!st::validate(g).empty()) __builtin_trap();
    } catch (const st::io::InputError&) {
    }
    return 0;
}
