#include "core/io/png.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/io/atomic_file.hpp"
#include "core/io/error.hpp"

namespace st::io {

void write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
    AtomicFile f(path);
    auto sink = [](void* ctx, void* data, int size) { static_cast<AtomicFile*>(ctx)->write(data, static_cast<size_t>(size)); };
    if (!stbi_write_png_to_func(sink, &f, width, height, 4, rgba.data(), width * 4))
        throw std::runtime_error(path + ": PNG encoding failed");
    f.commit();
}

void read_png(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba) {
    int n = 0;
    unsigned char* data = stbi_load(path.c_str(), &width, &height, &n, 4);
    if (!data) throw InputError(path, 0, std::string("cannot read PNG: ") + stbi_failure_reason());
    rgba.assign(data, data + static_cast<size_t>(width) * height * 4);
    stbi_image_free(data);
}

}  // namespace st::io
