// IK time keys and blend weights: when a hand is under IK, and how strongly.
//
// A hand's IK is on over spans of time. The weight rises and falls with a smoothstep over a
// blend window centred on each switch (so a switch stays on its beat); a span shorter than the
// window never reaches full weight. Where one span ends as the next begins with another target or
// grip (a change of hold), the hand lets go over the window before the switch and takes the new
// hold over the window after it, so it never jumps from one contact point to the other. With a
// window of 0 the weight is a step (the thesis' behaviour, which pops).
#pragma once

#include "duet/danceplan.h"
#include "duet/motion.h"

#include <string>
#include <vector>

namespace duet::ik {

// One hand under IK from start to end (seconds), toward `target` ("Opposite" or a joint name).
struct HandSpan {
    double start = 0;
    double end = 0;
    std::string target = "Opposite";
    Grip grip = Grip::Palm;  // how a joined pair holds (duet/danceplan.h)
};

// 3x^2 - 2x^3 on [0, 1], clamped outside (the model's, duet/motion.h).
using duet::smoothstep;

// The IK weight in [0, 1] at time t. Spans must be in time order and not overlap.
double ik_weight(const std::vector<HandSpan>& spans, double t, double blend);

// The span whose weight is largest at t (its target applies), or nullptr.
const HandSpan* span_at(const std::vector<HandSpan>& spans, double t, double blend);

// Appends [start, end) toward target, merging with the last span when they touch and agree.
void add_span(std::vector<HandSpan>& spans, double start, double end, const std::string& target, Grip grip = Grip::Palm);

// The times at which the IK of these spans switches on or off.
std::vector<double> switch_times(const std::vector<HandSpan>& spans);

} // namespace duet::ik
