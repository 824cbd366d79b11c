#include "render/gl_util.hpp"

#include <fmt/format.h>
#include <map>
#include <vector>

#include "render/shader_sources.hpp"

namespace st::render {

void check_gl(const char* where) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    std::string all;
    for (int guard = 0; e != GL_NO_ERROR && guard < 8; e = glGetError(), ++guard)
        all += fmt::format("{}0x{:04x}", all.empty() ? "" : ", ", e);
    throw GlError(fmt::format("GL error in {}: {}", where, all));
}

const std::string& shader_source(const std::string& name) {
    static const std::map<std::string, std::string> files = [] {
        std::map<std::string, std::string> m;
        for (const auto& f : embedded_shaders()) m.emplace(f.name, f.text);
        return m;
    }();
    const auto it = files.find(name);
    if (it == files.end()) throw GlError("no embedded shader " + name);
    return it->second;
}

static GLuint compile(GLenum type, const std::string& name) {
    const std::string& src = shader_source(name);
    const GLuint s = glCreateShader(type);
    const char* p = src.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
        glGetShaderInfoLog(s, len, nullptr, log.data());
        glDeleteShader(s);
        throw GlError(fmt::format("shaders/{}: {}", name, log.data()));
    }
    return s;
}

GLuint make_program(const std::string& vertex_file, const std::string& fragment_file) {
    const GLuint v = compile(GL_VERTEX_SHADER, vertex_file);
    const GLuint f = compile(GL_FRAGMENT_SHADER, fragment_file);
    const GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
        glGetProgramInfoLog(p, len, nullptr, log.data());
        glDeleteProgram(p);
        throw GlError(fmt::format("linking {} + {}: {}", vertex_file, fragment_file, log.data()));
    }
    check_gl("make_program");
    return p;
}

}  // namespace st::render
