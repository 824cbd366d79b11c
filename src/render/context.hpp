// A headless OpenGL 3.3 core context through EGL (Mesa's surfaceless or
// device platform; the GPU driver's where there is one). No window.
#pragma once

#include <memory>
#include <string>

namespace st::render {

class HeadlessContext {
public:
    HeadlessContext();  // throws std::runtime_error with the EGL error
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    std::string description() const;  // "OpenGL 3.3 (Core Profile) Mesa ... llvmpipe"

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace st::render
