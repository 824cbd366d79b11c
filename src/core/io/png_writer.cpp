// PNG writer (stb_image_write), through a temporary file.
#include <stb_image_write.h>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/png.hpp"

namespace st::io {

void write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
    AtomicFile f(path);
    auto sink = [](void* ctx, void* data, int size) { static_cast<AtomicFile*>(ctx)->write(data, static_cast<size_t>(size)); };
    if (!stbi_write_png_to_func(sink, &f, width, height, 4, rgba.data(), width * 4))
        throw std::runtime_error(path + ": PNG encoding failed");
    f.commit();
}

}  // namespace st::io
