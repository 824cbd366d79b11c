// PNG reader (stb_image), as RGBA.
#include <stb_image.h>

#include "core/io/error.hpp"
#include "core/io/png.hpp"

namespace st::io {

void read_png(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba) {
    int n = 0;
    unsigned char* data = stbi_load(path.c_str(), &width, &height, &n, 4);
    if (!data) throw InputError(path, 0, std::string("cannot read PNG: ") + stbi_failure_reason());
    rgba.assign(data, data + static_cast<size_t>(width) * height * 4);
    stbi_image_free(data);
}

}  // namespace st::io
