// scene.h: what one frame shows, as plain geometry — built from a Couple at a time, drawn by the
// renderer. Keeping it free of OpenGL lets the tests check poses, colours and the HUD directly.
#pragma once

#include "couple.h"

#include "duet/body_mesh.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace duet::viewer {

// The dancers' and the floor's colours (linear RGB, 0..1); the tests look for them in pixels.
struct Palette {
    glm::vec3 leader{0.16f, 0.38f, 0.92f};    // blue
    glm::vec3 partner{0.92f, 0.24f, 0.20f};   // red
    glm::vec3 hands{1.00f, 0.85f, 0.15f};     // joined hands: yellow
    glm::vec3 floor_a{0.62f, 0.62f, 0.60f};
    glm::vec3 floor_b{0.55f, 0.55f, 0.53f};
    glm::vec3 sky{0.10f, 0.11f, 0.14f};
    glm::vec3 of(Dancer d) const { return d == Dancer::Leader ? leader : partner; }
};

// A solid capsule between two points (a sphere when a == b).
struct Capsule {
    glm::vec3 a{0.0f}, b{0.0f};
    float radius = 1;
    glm::vec3 colour{1.0f};
};

// One dancer's body posed: the mesh's triangles over these positions and normals (world cm).
struct Body {
    std::shared_ptr<const BodyMesh> mesh;
    std::vector<glm::vec3> positions, normals;
    glm::vec3 colour{1.0f};
};

enum class PrintState : int { Past = 0, Current = 1, Next = 2, Future = 3, Stance = 4 };

struct FloorPrint {
    Footprint print;
    PrintState state = PrintState::Future;
    glm::vec3 colour{1.0f};
    float alpha = 1;
};

// Text anchored to a point of the world (projected by the renderer), e.g. a footprint's beat.
struct Label {
    glm::vec3 at{0.0f};
    std::string text;
    glm::vec3 colour{1.0f};
};

struct Hud {
    double time = 0;
    int bar = 1;
    int count = 1;        // the dancers' count: 1-8 over two bars of 4/4, the bar's beat otherwise
    double bpm = 120;
    std::string leader_move, partner_move;
    std::vector<std::string> lines() const;  // the text the HUD draws, top to bottom
};

struct SceneOptions {
    bool footprints = true;
    bool labels = true;
    double past_beats = 2;    // footprints shown before now, in beats
    double future_beats = 8;  // and after now
};

struct Scene {
    std::vector<Body> bodies;          // both dancers
    std::vector<Capsule> capsules;     // the joined-hands links
    std::vector<FloorPrint> prints;    // footprints to draw, back to front is irrelevant (flat)
    std::vector<glm::vec3> shadows;    // a soft disc under each dancer (x, z, radius)
    std::vector<Label> labels;
    Hud hud;
    glm::vec3 focus{35.0f, 90.0f, 0.0f};  // the couple's centre (follow camera target)
    Palette palette;
};

// One body posed at time t (nothing for a motion without frames or joints).
void add_body(std::vector<Body>& out, const Motion& motion, const std::shared_ptr<const BodyMesh>& mesh, double t,
              const glm::vec3& colour);
// The whole scene at time t.
Scene build_scene(const Couple& couple, double t, const SceneOptions& options = {});
// The HUD values at time t.
Hud hud_at(const Couple& couple, double t);
// The couple's centre at t, averaged over ±0.5 s so a follow camera does not shake with the hips.
glm::vec3 smoothed_focus(const Couple& couple, double t);

} // namespace duet::viewer
