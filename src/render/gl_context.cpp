#include "render/gl_context.hpp"

#include "render/gl.hpp"
#include <fmt/format.h>
#include <stdexcept>

namespace st::render {

std::string GlContext::description() const {
    const auto* v = glGetString(GL_VERSION);
    const auto* r = glGetString(GL_RENDERER);
    return fmt::format("{} / {}", v ? reinterpret_cast<const char*>(v) : "?", r ? reinterpret_cast<const char*>(r) : "?");
}

CurrentContext::CurrentContext() {
    const auto* v = glGetString(GL_VERSION);
    if (!v) throw std::runtime_error("no current GL context");
#ifdef __EMSCRIPTEN__
    api_ = GlApi::Gles30;  // WebGL 2
#else
    api_ = epoxy_is_desktop_gl() ? GlApi::Desktop33 : GlApi::Gles30;
#endif
}

}  // namespace st::render
