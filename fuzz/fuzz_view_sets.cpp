// libFuzzer target: stored view sets (frame/view_sets.hpp, a file of the
// cache directory) must decode to consistent sets or be refused; anything
// else (a crash, a sanitizer report, an exception) is a bug. What decodes
// is walked the way the renderer and the frame layer use it. The key is the
// seed's (tests/data/view_sets), so mutations past the header get through.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "core/frame/view_sets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    // The key stands at bytes 8-15; decode against it so the rest is checked.
    uint64_t key = 0;
    if (size >= 16) std::memcpy(&key, data + 8, sizeof(key));
    const auto vs = st::frame::decode_view_sets(bytes, key);
    if (!vs) return 0;
    uint64_t sum = 0;
    const size_t sets = vs->cone_rads.size() * vs->directions.size();
    for (size_t k = 0; k < sets; ++k)
        for (uint32_t i = vs->offsets[k]; i < vs->offsets[k + 1]; ++i) sum += vs->items[i];
    if (!vs->directions.empty()) sum += static_cast<uint64_t>(vs->find(vs->directions[0], 0.01) + 1);
    return sum == 0xFFFFFFFFFFFFFFFFull ? 1 : 0;
}
