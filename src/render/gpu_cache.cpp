#include "render/gpu_cache.hpp"

namespace st::render {

GpuCache::~GpuCache() { clear(); }

void GpuCache::release(Item& it) {
    if (it.is_texture) glDeleteTextures(1, &it.name);
    else glDeleteBuffers(1, &it.name);
    bytes_ -= it.bytes;
}

GLuint GpuCache::buffer(uint64_t key, const std::function<size_t(GLuint)>& upload, GLenum target) {
    auto it = items_.find(key);
    if (it == items_.end()) {
        Item item;
        glGenBuffers(1, &item.name);
        glBindBuffer(target, item.name);
        item.bytes = upload(item.name);
        bytes_ += item.bytes;
        it = items_.emplace(key, item).first;
    }
    it->second.last_used = frame_;
    return it->second.name;
}

GLuint GpuCache::texture(uint64_t key, const std::function<GLuint(size_t&)>& make) {
    auto it = items_.find(key);
    if (it == items_.end()) {
        Item item;
        item.is_texture = true;
        item.name = make(item.bytes);
        bytes_ += item.bytes;
        it = items_.emplace(key, item).first;
    }
    it->second.last_used = frame_;
    return it->second.name;
}

void GpuCache::end_frame() {
    for (auto it = items_.begin(); it != items_.end();) {
        if (frame_ - it->second.last_used >= kIdleFrames) {
            release(it->second);
            it = items_.erase(it);
        } else {
            ++it;
        }
    }
    ++frame_;
}

void GpuCache::clear() {
    for (auto& [k, it] : items_) release(it);
    items_.clear();
}

}  // namespace st::render
