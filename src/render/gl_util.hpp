// Small GL helpers for the passes: error checks that throw, shader programs
// built from the GLSL files compiled into the binary.
#pragma once

#include <epoxy/gl.h>
#include <stdexcept>
#include <string>

namespace st::render {

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws GlError naming `where` if any GL error is pending.
void check_gl(const char* where);

// Compiles and links a program from two embedded shader files (by name in
// shaders/); compile and link logs go into the exception.
GLuint make_program(const std::string& vertex_file, const std::string& fragment_file);

// The text of an embedded shader file ("sphere.vert").
const std::string& shader_source(const std::string& name);

}  // namespace st::render
