// gl_support.h: what the rendering tests share — a still couple, the front camera's projection
// and a skip (exit 77) when no OpenGL context can be made.
#pragma once

#include "camera.h"
#include "context.h"
#include "mannequin.h"
#include "render.h"

#include "duet/error.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace duet::viewer::gltest {

// Exits 77 (skipped) with the reason when this machine cannot render headless.
inline void require_context() {
    static bool checked = false;
    if (checked) return;
    checked = true;
    try {
        make_headless_context();
    } catch (const Error& e) {
        std::fprintf(stderr, "SKIPPED: %s\n", e.what());
        std::exit(77);
    }
}

// Two still mannequins facing each other, 70 cm apart.
inline Couple still_couple() {
    Couple c;
    c.leader = std::make_shared<Motion>(mannequin_motion(0, 0, 0, 2, 30, 0));
    c.partner = std::make_shared<Motion>(mannequin_motion(duet::kPartnerDistance, 0, 3.14159265358979, 2, 30, 0));
    c.finish();
    return c;
}

// Pixel coordinates of a world point in a w x h render with this camera.
inline glm::ivec2 project(const Camera& cam, glm::vec3 p, int w, int h) {
    glm::vec4 c = cam.projection(float(w) / float(h)) * cam.view() * glm::vec4(p, 1.0f);
    return {int((c.x / c.w * 0.5f + 0.5f) * w), int((0.5f - c.y / c.w * 0.5f) * h)};
}

inline glm::vec3 joint_at(const Motion& m, const char* name, double t) {
    return glm::vec3(m.world_pose(t).positions[size_t(m.skeleton.index(name))]);
}

} // namespace duet::viewer::gltest
