// The "duet.ik.leg/1" service table (duet/services/ik_leg.h) over solve_leg (leg.h).
#pragma once

#include "duet/services/ik_leg.h"

namespace duet::ik {

const duet_ik_leg_v1* leg_service();

} // namespace duet::ik
