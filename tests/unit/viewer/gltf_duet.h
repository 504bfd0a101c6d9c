// The couple the glTF tests and benchmark export: two mannequins (mannequin.h) facing each other
// for `seconds` at 60 fps, in the viewer's colours.
#pragma once

#include "gltf_export.h"
#include "mannequin.h"
#include "scene.h"

#include "duet/footplan_convert.h"

#include <vector>

namespace duet::viewer {

struct MannequinDuet {
    Motion leader, partner;
    explicit MannequinDuet(double seconds)
        : leader(mannequin_motion(0, 0, 0, seconds, 60, 1)),
          partner(mannequin_motion(kPartnerDistance, 0, 3.14159265358979, seconds, 60, 1)) {}
    std::vector<GltfDancer> dancers() const {
        const Palette palette;
        return {{"leader", &leader, palette.leader}, {"partner", &partner, palette.partner}};
    }
};

} // namespace duet::viewer
