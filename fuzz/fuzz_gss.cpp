// libFuzzer target: the GSS reader must either parse or throw InputError;
// anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/error.hpp"
#include "core/io/gss.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        st::io::ImportReport report;
        const st::Genome g = st::io::parse_gss(text, "fuzz.gss", {}, report);
        if (!st::validate(g).empty()) __builtin_trap();  // accepted input must be consistent
    } catch (const st::io::InputError&) {
    }
    return 0;
}
