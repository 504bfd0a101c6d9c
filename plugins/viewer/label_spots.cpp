// label_spots.cpp: the first free spot in rings around a label's own place.
#include "label_spots.h"

#include <cmath>

namespace duet::viewer {

glm::vec2 free_spot(PlacedBoxes& placed, glm::vec2 c, float hw, float hh) {
    auto free = [&](glm::vec2 q) {
        for (const glm::vec4& b : placed)
            if (std::abs(q.x - b.x) < hw + b.z && std::abs(q.y - b.y) < hh + b.w) return false;
        return true;
    };
    glm::vec2 best = c;
    bool found = free(c);
    for (int ring = 1; ring <= 4 && !found; ++ring)
        for (int k = 0; k < 8 && !found; ++k) {
            const float a = float(k) * float(M_PI) / 4 - float(M_PI) / 2;
            const glm::vec2 q = c + glm::vec2(std::cos(a) * (2 * hw + 2), std::sin(a) * (2 * hh + 2)) * float(ring);
            if (free(q)) best = q, found = true;
        }
    placed.push_back({best.x, best.y, hw, hh});
    return best;
}

} // namespace duet::viewer
