// context.cpp: EGL surfaceless and GLFW contexts.
#include "context.h"

#include "gl.h"

#include "duet/error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define DUET_PIN_GL_DRIVER 1
#include <dlfcn.h>
#include <link.h>
#endif

namespace duet::viewer {

std::string gl_renderer() {
    const GLubyte* r = glGetString(GL_RENDERER);
    const GLubyte* v = glGetString(GL_VERSION);
    std::string s = r ? reinterpret_cast<const char*>(r) : "?";
    if (v) s += std::string(", ") + reinterpret_cast<const char*>(v);
    return s;
}

namespace {

// Under AddressSanitizer, keep Mesa's DRI driver mapped: eglTerminate and the last GLX context
// dlclose it, and LeakSanitizer then reports the driver's still-referenced globals as leaks
// from an "<unknown module>". RTLD_NOLOAD | RTLD_NODELETE pins a library already loaded.
void pin_gl_driver() {
#if DUET_PIN_GL_DRIVER
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void*) {
            if (info->dlpi_name && std::strstr(info->dlpi_name, "_dri.so"))
                dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
#endif
}

class EglContext : public GlContext {
public:
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    ~EglContext() override {
        if (display != EGL_NO_DISPLAY) {
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
            eglTerminate(display);
        }
    }
    void make_current() override { eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context); }
    std::string describe() const override { return "EGL surfaceless: " + gl_renderer(); }
};

std::unique_ptr<GlContext> try_egl(std::string& why) {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) {
        why = "EGL: no eglGetPlatformDisplayEXT";
        return nullptr;
    }
    auto ctx = std::make_unique<EglContext>();
    ctx->display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (ctx->display == EGL_NO_DISPLAY || !eglInitialize(ctx->display, &major, &minor)) {
        ctx->display = EGL_NO_DISPLAY;
        why = "EGL: no surfaceless display (Mesa's EGL_MESA_platform_surfaceless)";
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "EGL: desktop OpenGL not available";
        return nullptr;
    }
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(ctx->display, config_attribs, &config, 1, &n) || n < 1) config = nullptr;
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    ctx->context = eglCreateContext(ctx->display, config, EGL_NO_CONTEXT, attribs);
    if (ctx->context == EGL_NO_CONTEXT) {
        why = "EGL: cannot create an OpenGL 3.3 core context";
        return nullptr;
    }
    if (!eglMakeCurrent(ctx->display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx->context)) {
        why = "EGL: cannot make a surfaceless context current";
        return nullptr;
    }
    pin_gl_driver();
    return ctx;
}

std::string glfw_error_text() {
    const char* d = nullptr;
    glfwGetError(&d);
    return d ? d : "unknown error";
}

// GLFW is initialised once and left to process exit (terminating it while a Lua script may
// open another viewer later buys nothing).
bool glfw_ready(std::string& why) {
    static int state = 0;  // 0 untried, 1 ok, -1 failed
    static std::string failure;
    if (state == 0) {
        state = glfwInit() ? 1 : -1;
        if (state < 0) failure = "GLFW: " + glfw_error_text() + (std::getenv("DISPLAY") ? "" : " (DISPLAY is not set)");
    }
    why = failure;
    return state > 0;
}

class GlfwContext : public GlContext {
public:
    GLFWwindow* win = nullptr;
    bool visible = false;
    ~GlfwContext() override {
        if (win) glfwDestroyWindow(win);
    }
    void make_current() override { glfwMakeContextCurrent(win); }
    std::string describe() const override {
        return std::string(visible ? "GLFW window: " : "GLFW hidden window: ") + gl_renderer();
    }
    GLFWwindow* window() override { return win; }
};

std::unique_ptr<GlContext> try_glfw(int w, int h, const std::string& title, bool visible, int samples, std::string& why) {
    if (!glfw_ready(why)) return nullptr;
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, samples);
    auto ctx = std::make_unique<GlfwContext>();
    ctx->visible = visible;
    ctx->win = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
    if (!ctx->win) {
        why = "GLFW: cannot create an OpenGL 3.3 core window: " + glfw_error_text();
        return nullptr;
    }
    glfwMakeContextCurrent(ctx->win);
    pin_gl_driver();
    return ctx;
}

} // namespace

std::unique_ptr<GlContext> make_headless_context(const std::string& which_in) {
    std::string which = which_in;
    const char* env = std::getenv("DUET_VIEWER_CONTEXT");
    if (which == "auto" && env && *env) which = env;
    if (which != "auto" && which != "egl" && which != "glfw")
        throw Error("viewer: unknown context '" + which + "' (expected one of: auto, egl, glfw)");
    std::string why_egl, why_glfw;
    if (which != "glfw")
        if (auto c = try_egl(why_egl)) return c;
    if (which != "egl")
        if (auto c = try_glfw(64, 64, "duet viewer", false, 0, why_glfw)) return c;
    std::string msg = "viewer: cannot create an OpenGL 3.3 core context";
    if (!why_egl.empty()) msg += "; " + why_egl;
    if (!why_glfw.empty()) msg += "; " + why_glfw;
    throw Error(msg + " (run under xvfb-run -a, or on a machine with Mesa's EGL)");
}

std::unique_ptr<GlContext> make_window_context(int width, int height, const std::string& title, int samples) {
    std::string why;
    if (auto c = try_glfw(width, height, title, true, samples, why)) return c;
    throw Error("viewer: cannot open a window: " + why);
}

} // namespace duet::viewer
