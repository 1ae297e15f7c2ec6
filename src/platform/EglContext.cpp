#include "platform/EglContext.h"

#include "core/Translate.h"
#include "platform/MemoryLimit.h"

#include <cstring>
#include <epoxy/egl.h>
#include <stdexcept>
#include <string>

namespace lightlab::platform {
namespace {

// The end of the messages a missing EGL gives: what to install.
std::string hint() {
    return core::fill(core::tr(" (install Mesa's EGL and its software renderer: %s)"),
                      {"apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri"});
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

EGLDisplay openDisplay() {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    // Surfaceless first: it needs no X server, no GPU and no device node.
    // The EXT entry point: libepoxy aborts on a function the driver lacks, and the EGL 1.5 core
    // one is missing from some EGL 1.4 builds that do have the extension.
    if (hasExtension(clientExtensions, "EGL_EXT_platform_base") &&
        hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) return d;
    }
    return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

EglContext::EglContext() {
    checkAddressSpaceForGl();
    EGLDisplay display = openDisplay();
    if (display == EGL_NO_DISPLAY) throw std::runtime_error(core::fill(core::tr("no EGL display%s"), {hint()}));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        throw std::runtime_error(core::fill(core::tr("eglInitialize failed%s"), {hint()}));
    mDisplay = display;
    auto fail = [this](const std::string& what) {
        eglTerminate(mDisplay);
        throw std::runtime_error(what);
    };
    if (!eglBindAPI(EGL_OPENGL_API)) fail(core::fill(core::tr("this EGL has no desktop OpenGL%s"), {hint()}));

    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    const bool noConfig = hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count == 0) {
        if (!noConfig) fail(core::fill(core::tr("no EGL configuration for desktop OpenGL%s"), {hint()}));
        config = EGL_NO_CONFIG_KHR;
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT)
        fail(core::tr("this driver has no OpenGL 3.3 core profile through EGL (lightlab needs OpenGL 3.3)"));
    mContext = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        fail(core::tr("eglMakeCurrent without a surface failed (the driver lacks EGL_KHR_surfaceless_context)"));
    }
}

EglContext::~EglContext() {
    eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(mDisplay, mContext);
    eglTerminate(mDisplay);
}

}  // namespace lightlab::platform
