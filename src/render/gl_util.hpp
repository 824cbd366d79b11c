// Small GL helpers for the passes: error checks that throw, shader programs
// built from the GLSL files compiled into the binary.
#pragma once

#include "render/gl.hpp"
#include <stdexcept>
#include <initializer_list>
#include <string>

#include "render/gl_context.hpp"

namespace st::render {

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws GlError naming `where` if any GL error is pending.
void check_gl(const char* where);

// The first lines of every shader, injected at compile time so that the
// same files serve desktop GL 3.3 and GLES 3.0 / WebGL 2.
std::string shader_prologue(GlApi api);

// One linked GL program from two embedded shader files (by name in
// shaders/); compile and link logs go into the exception. Passes look up
// their uniform locations once, after construction.
class Program {
public:
    // defines: lines such as "#define X\n" after the prologue (a variant of the same files).
    Program(GlApi api, const std::string& vertex_file, const std::string& fragment_file, const std::string& defines = "");
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    GLuint id() const { return id_; }
    void use() const { glUseProgram(id_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

private:
    GLuint id_ = 0;
};

// The defines of a program variant: "#define NAME\n" for each bit set in
// `bits`, bit i naming names[i] (the passes' variants: one bit per feature,
// the bits also the variant's slot).
std::string variant_defines(unsigned bits, std::initializer_list<const char*> names);

// The text of an embedded shader file ("sphere.vert").
const std::string& shader_source(const std::string& name);

// The largest point sprite to draw: `wanted` pixels, less where the GL's
// point size range ends sooner (one pixel of it kept as margin); 0 when the
// GL's limit is under `smallest` (quads only).
float point_sprite_limit(float wanted, float smallest);

}  // namespace st::render
