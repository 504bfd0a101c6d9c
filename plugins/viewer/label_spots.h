// label_spots.h: where to put a text label so that it does not cover the ones already placed
// (the chart's beat numbers, the floor's beat numbers in the 3-D view).
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace duet::viewer {

// Boxes already placed: centre x, y and half width, half height, in one plane (pixels).
using PlacedBoxes = std::vector<glm::vec4>;

// The nearest spot to `c` (the spot itself, then rings of eight around it, up to four rings out)
// where a box of half size (hw, hh) overlaps none of `placed`; `c` itself when none is free.
// The chosen box is added to `placed`.
glm::vec2 free_spot(PlacedBoxes& placed, glm::vec2 c, float hw, float hh);

} // namespace duet::viewer
