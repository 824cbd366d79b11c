// The GL context a renderer draws with, passed in: a headless EGL context
// (the CLI, tests), or the current context of a window (a viewer, the
// browser). The renderer asks it which GLSL prologue its shaders need.
#pragma once

#include <string>

namespace st::render {

enum class GlApi { Desktop33, Gles30 };

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual GlApi api() const = 0;
    virtual std::string description() const;  // GL_VERSION / GL_RENDERER
};

// The context current on this thread when constructed (a window's), as GL
// reports it: OpenGL ES 3.x or WebGL 2 gives Gles30, anything else Desktop33.
class CurrentContext : public GlContext {
public:
    CurrentContext();
    GlApi api() const override { return api_; }

private:
    GlApi api_;
};

}  // namespace st::render
