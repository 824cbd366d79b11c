#include "render/gl_util.hpp"
#include <algorithm>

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
    // Files as embedded, with each line `#include "file"` replaced by that file.
    static const std::map<std::string, std::string> files = [] {
        std::map<std::string, std::string> raw, m;
        for (const auto& f : embedded_shaders()) raw.emplace(f.name, f.text);
        for (const auto& [n, text] : raw) {
            std::string out;
            size_t pos = 0;
            while (pos < text.size()) {
                size_t end = text.find('\n', pos);
                if (end == std::string::npos) end = text.size();
                const std::string line = text.substr(pos, end - pos);
                if (line.rfind("#include \"", 0) == 0) {
                    const std::string inc = line.substr(10, line.rfind('"') - 10);
                    const auto it = raw.find(inc);
                    if (it == raw.end()) throw GlError(fmt::format("shaders/{}: no shader file {} to include", n, inc));
                    out += it->second + "\n";
                } else {
                    out += line + "\n";
                }
                pos = end + 1;
            }
            m.emplace(n, out);
        }
        return m;
    }();
    const auto it = files.find(name);
    if (it == files.end()) throw GlError("no embedded shader " + name);
    return it->second;
}

// The info log of a shader or a program.
template <class GetIv, class GetLog>
static std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
    GLint len = 0;
    get_iv(object, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
    get_log(object, len, nullptr, log.data());
    return log.data();
}

std::string shader_prologue(GlApi api) {
    if (api == GlApi::Gles30)
        return "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"
               "precision highp usampler2D;\n";
    return "#version 330 core\n";
}

static GLuint compile(GlApi api, GLenum type, const std::string& name, const std::string& defines) {
    const std::string src = shader_prologue(api) + defines + shader_source(name);
    const GLuint s = glCreateShader(type);
    const char* p = src.c_str();
    glShaderSource(s, 1, &p, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(s, glGetShaderiv, glGetShaderInfoLog);
        glDeleteShader(s);
        throw GlError(fmt::format("shaders/{}: {}", name, log));
    }
    return s;
}

static GLuint link(GlApi api, const std::string& vertex_file, const std::string& fragment_file, const std::string& defines) {
    const GLuint v = compile(api, GL_VERTEX_SHADER, vertex_file, defines);
    const GLuint f = compile(api, GL_FRAGMENT_SHADER, fragment_file, defines);
    const GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = info_log(p, glGetProgramiv, glGetProgramInfoLog);
        glDeleteProgram(p);
        throw GlError(fmt::format("linking {} + {}: {}", vertex_file, fragment_file, log));
    }
    check_gl("link program");
    return p;
}

std::string variant_defines(unsigned bits, std::initializer_list<const char*> names) {
    std::string out;
    unsigned bit = 0;
    for (const char* name : names) {
        if ((bits >> bit++) & 1u) out += std::string("#define ") + name + "\n";
    }
    return out;
}

Program::Program(GlApi api, const std::string& vertex_file, const std::string& fragment_file, const std::string& defines)
    : id_(link(api, vertex_file, fragment_file, defines)) {}
Program::~Program() { glDeleteProgram(id_); }

float point_sprite_limit(float wanted, float smallest) {
    GLfloat range[2] = {1, 1};
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
    const float limit = std::min(wanted, range[1] - 1);
    return limit < smallest ? 0.0f : limit;
}

}  // namespace st::render
