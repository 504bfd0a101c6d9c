// context.h: an OpenGL 3.3 core context to render into — headless (EGL surfaceless on Mesa,
// else a hidden GLFW window, which needs an X server such as Xvfb) or a visible GLFW window.
#pragma once

#include <memory>
#include <string>

struct GLFWwindow;

namespace duet::viewer {

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void make_current() = 0;
    virtual std::string describe() const = 0;  // "EGL surfaceless: llvmpipe ..." for logs
    virtual GLFWwindow* window() { return nullptr; }
};

// A headless context. `which` is "auto" (EGL first, then hidden GLFW), "egl" or "glfw"; the
// environment variable DUET_VIEWER_CONTEXT overrides "auto". Throws duet::Error saying what each
// way answered when none works.
std::unique_ptr<GlContext> make_headless_context(const std::string& which = "auto");

// A visible window with a context (GLFW), `samples` for multisampling. Throws duet::Error.
std::unique_ptr<GlContext> make_window_context(int width, int height, const std::string& title, int samples);

// The GL_RENDERER string of the current context.
std::string gl_renderer();

} // namespace duet::viewer
