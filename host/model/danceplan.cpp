// danceplan.cpp: the small helpers of the DancePlan vocabulary type (duet/danceplan.h).
#include "duet/danceplan.h"

#include "duet/text.h"

namespace duet {

const char* ik_hand_name(IKHand hand) {
    switch (hand) {
    case IKHand::Both: return "Both";
    case IKHand::Left: return "Left";
    case IKHand::Right: return "Right";
    case IKHand::None: break;
    }
    return "None";
}

const char* grip_name(Grip grip) {
    switch (grip) {
    case Grip::Cup: return "cup";
    case Grip::Closed: return "closed";
    case Grip::Palm: break;
    }
    return "palm";
}

bool ik_hand_from_name(std::string_view name, IKHand& hand) {
    for (IKHand h : {IKHand::Both, IKHand::Left, IKHand::Right}) {
        if (same_ignoring_case(name, ik_hand_name(h))) {
            hand = h;
            return true;
        }
    }
    return false;
}

double DancePlan::time_of(const PlanBeat& b) const {
    if (b.time) return *b.time;
    return beats_per_second > 0 ? b.song_beat / beats_per_second : 0.0;
}

int DancePlan::song_beats() const {
    int last = beats.empty() ? 0 : beats.back().song_beat + 1;
    return last + still_beats.value_or(0);
}

} // namespace duet
