// GPU copies of the frame's shared data (instance blocks, template tables,
// strand bases), keyed by the frame layer's cache keys, uploaded once and
// freed when no frame has used them for kIdleFrames frames.
#pragma once

#include <cstdint>
#include "render/gl.hpp"
#include <functional>
#include <unordered_map>

namespace st::render {

inline constexpr uint64_t kIdleFrames = 30;

class GpuCache {
public:
    ~GpuCache();
    // The buffer / texture under key, made by `make` (which returns the object and its bytes) when missing.
    // A buffer is bound to `target` for its upload (GL_ELEMENT_ARRAY_BUFFER:
    // with the caller's vertex array bound; WebGL 2 keeps index buffers apart).
    GLuint buffer(uint64_t key, const std::function<size_t(GLuint)>& upload, GLenum target = GL_ARRAY_BUFFER);
    GLuint texture(uint64_t key, const std::function<GLuint(size_t&)>& make);
    // Ends a frame: frees what was not used in the last kIdleFrames frames.
    void end_frame();
    void clear();
    size_t bytes() const { return bytes_; }
    size_t entries() const { return items_.size(); }

private:
    struct Item {
        GLuint name = 0;
        bool is_texture = false;
        size_t bytes = 0;
        uint64_t last_used = 0;
    };
    void release(Item& it);
    std::unordered_map<uint64_t, Item> items_;
    uint64_t frame_ = 0;
    size_t bytes_ = 0;
};

}  // namespace st::render
