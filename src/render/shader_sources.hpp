// The GLSL files of shaders/, compiled into the binary by cmake/embed_shaders.cmake.
#pragma once

#include <vector>

namespace st::render {
struct ShaderFile {
    const char* name;
    const char* text;
};
const std::vector<ShaderFile>& embedded_shaders();
}  // namespace st::render
