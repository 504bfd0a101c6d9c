// camera.cpp: orbit camera maths.
#include "camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace duet::viewer {

Camera Camera::of(CameraPreset p) {
    Camera c;
    c.preset = p;
    if (p == CameraPreset::Top) {
        c.pitch = 1.55f;
        c.distance = 560.0f;
        c.target.y = 0.0f;
    } else if (p == CameraPreset::Front) {
        c.pitch = 0.18f;
        c.distance = 460.0f;
    }
    return c;
}

glm::vec3 Camera::eye() const {
    glm::vec3 d(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + distance * d;
}

glm::mat4 Camera::view() const {
    glm::vec3 e = eye();
    glm::vec3 forward = glm::normalize(target - e);
    glm::vec3 right(std::cos(yaw), 0.0f, -std::sin(yaw));  // stays defined looking straight down
    glm::vec3 up = glm::normalize(glm::cross(right, forward));
    return glm::lookAt(e, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(fov, aspect, 10.0f, 20000.0f);
}

void Camera::orbit(float dyaw, float dpitch) {
    yaw += dyaw;
    pitch = std::clamp(pitch + dpitch, -0.1f, 1.55f);
}

void Camera::zoom(float factor) { distance = std::clamp(distance * factor, 80.0f, 3000.0f); }

} // namespace duet::viewer
