// camera.h: an orbit camera around a target, its presets (front, top, follow) and matrices.
#pragma once

#include <glm/glm.hpp>

namespace duet::viewer {

enum class CameraPreset : int { Front = 1, Top = 2, Follow = 3 };

struct Camera {
    CameraPreset preset = CameraPreset::Follow;
    glm::vec3 target{35.0f, 90.0f, 0.0f};  // cm; Follow moves it with the couple
    float yaw = 0.0f;        // radians; 0 looks from +Z at the couple (leader left, partner right)
    float pitch = 0.22f;     // radians above the horizon
    float distance = 430.0f; // cm
    float fov = 0.80f;       // vertical field of view, radians

    static Camera of(CameraPreset p);  // the preset's view, centred on the start position
    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    void orbit(float dyaw, float dpitch);  // keeps the pitch within (-0.1, 1.55)
    void zoom(float factor);               // multiplies the distance, within 80..3000 cm
};

} // namespace duet::viewer
