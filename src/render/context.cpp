#include "render/context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>
#include <map>
#include <mutex>
#include <stdexcept>

namespace st::render {

struct HeadlessContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

// eglInitialize/eglTerminate count per display: every context of this
// process shares the surfaceless display, so only the last one terminates it.
static std::mutex display_mutex;
static std::map<EGLDisplay, int> display_users;

static std::runtime_error egl_error(const char* what) {
    return std::runtime_error(fmt::format("EGL: {} failed (0x{:x})", what, eglGetError()));
}

HeadlessContext::HeadlessContext(GlApi api) : impl_(std::make_unique<Impl>()), api_(api) {
    // Surfaceless first (Mesa), then the first EGL device, then the default display.
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        impl_->display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (impl_->display == EGL_NO_DISPLAY && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[8];
        EGLint n = 0;
        if (eglQueryDevicesEXT(8, devices, &n) && n > 0)
            impl_->display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    }
    if (impl_->display == EGL_NO_DISPLAY) impl_->display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (impl_->display == EGL_NO_DISPLAY) throw egl_error("no display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(impl_->display, &major, &minor)) throw egl_error("eglInitialize");
    {
        const std::lock_guard<std::mutex> lock(display_mutex);
        ++display_users[impl_->display];
    }
    const bool es = api == GlApi::Gles30;
    if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) throw egl_error(es ? "eglBindAPI(OpenGL ES)" : "eglBindAPI(OpenGL)");
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint nconf = 0;
    if (!eglChooseConfig(impl_->display, config_attribs, &config, 1, &nconf) || nconf < 1) config = nullptr;
    const EGLint gl_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    const EGLint es_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, es ? es_attribs : gl_attribs);
    if (impl_->context == EGL_NO_CONTEXT) throw egl_error(es ? "eglCreateContext(OpenGL ES 3.0)" : "eglCreateContext(OpenGL 3.3 core)");
    if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
        throw egl_error("eglMakeCurrent (surfaceless)");
}

void HeadlessContext::make_current() const {
    if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context)) throw egl_error("eglMakeCurrent");
}

HeadlessContext::~HeadlessContext() {
    if (impl_->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (impl_->context != EGL_NO_CONTEXT) eglDestroyContext(impl_->display, impl_->context);
        const std::lock_guard<std::mutex> lock(display_mutex);
        if (--display_users[impl_->display] <= 0) {
            display_users.erase(impl_->display);
            eglTerminate(impl_->display);
        }
    }
}

}  // namespace st::render
