// A headless context through EGL (Mesa's surfaceless or device platform;
// the GPU driver's where there is one): OpenGL 3.3 core, or OpenGL ES 3.0
// (the API a browser's WebGL 2 matches). No window.
#pragma once

#include <memory>
#include <string>

#include "render/gl_context.hpp"

namespace st::render {

class HeadlessContext : public GlContext {
public:
    explicit HeadlessContext(GlApi api = GlApi::Desktop33);  // throws std::runtime_error with the EGL error
    ~HeadlessContext() override;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    GlApi api() const override { return api_; }
    // Makes this context current on the calling thread again (after another was).
    void make_current() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    GlApi api_;
};

}  // namespace st::render
