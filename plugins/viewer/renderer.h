// renderer.h: draws a Scene with OpenGL 3.3 core — lit capsule bodies, the floor with its
// footprints, beat labels and the HUD — into the current framebuffer; and an offscreen target.
#pragma once

#include "camera.h"
#include "image.h"
#include "scene.h"

#include <memory>

namespace duet::viewer {

// A framebuffer object to render into without a window; multisampled when samples > 1 (resolved
// into a plain one for reading).
class Offscreen {
public:
    Offscreen(int width, int height, int samples);
    ~Offscreen();
    Offscreen(const Offscreen&) = delete;
    Offscreen& operator=(const Offscreen&) = delete;
    void bind();               // the target of the next draw
    void read(Image& out);     // resolves and reads the pixels (rows top to bottom)
    // The same pixels in two halves, so a frame's read-back overlaps the next frame's drawing:
    // start_read copies the frame into pixel buffer `slot` (0 or 1) and returns at once;
    // finish_read(slot) waits for that copy and hands the pixels over (rows top to bottom).
    void start_read(int slot);
    void finish_read(int slot, Image& out);
    int width() const { return w_; }
    int height() const { return h_; }

private:
    int w_, h_, samples_;
    unsigned fbo_ = 0, colour_ = 0, depth_ = 0;         // what draws go into
    unsigned resolve_fbo_ = 0, resolve_colour_ = 0;     // single-sampled copy when multisampled
    unsigned pbo_[2] = {0, 0};                          // pixel buffers of start_read (made on first use)
    void resolve();                                      // binds the single-sampled picture for reading
};

class Renderer {
public:
    Renderer();  // needs a current OpenGL 3.3 core context
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the scene over the whole width x height viewport of the bound framebuffer.
    void draw(const Scene& scene, const Camera& camera, int width, int height, bool hud = true);

    // 2-D text in pixels from the top-left (for the HUD and the window's own messages).
    void text(float x, float y, const std::string& s, const glm::vec3& colour, float scale);
    void rect(float x0, float y0, float x1, float y1, const glm::vec4& colour);
    void flush_2d(int width, int height);  // draws the queued text and rectangles

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace duet::viewer
