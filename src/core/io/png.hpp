// PNG files of RGBA images (stb_image_write), written through a temporary file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace st::io {

void write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);
// Reads a PNG as RGBA; throws InputError.
void read_png(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba);

}  // namespace st::io
