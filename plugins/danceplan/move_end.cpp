// move_end.cpp: where a move leaves the dancer (move_end.h).
#include "move_end.h"

#include <cmath>

#include "duet/error.h"
#include "duet/footplan_convert.h"
#include "xml_util.h"

namespace duet::danceplan {

namespace {

constexpr double kDeg = M_PI / 180.0;
// A move ends "exactly" when within these: a millimetre of rounding in the file, a degree.
constexpr double kEndDegrees = 1.0;
constexpr double kEndCm = 2.0;

struct Foot { double x, z, yaw; };  // yaw in degrees, unwrapped

// The step (x, z, rot) in the support foot's frame, placed (docs/formats.md "Coordinates").
Foot place(const Foot& sup, double x, double z, double rot) {
    const double a = sup.yaw * kDeg, c = std::cos(a), s = std::sin(a);
    return {sup.x + x * c + z * s, sup.z - x * s + z * c, sup.yaw + rot};
}

std::string degrees(double d) { return format_number(std::round(d * 10) / 10 + 0.0); }

} // namespace

MoveEnd move_end(const Move& move) {
    Foot feet[2] = {{0, -kStanceWidth / 2, 0}, {0, kStanceWidth / 2, 0}};
    auto take = [&](const PlanStep& s) {
        if (s.foot == kFootLeft || s.foot == kFootRight) feet[s.foot] = place(feet[1 - s.foot], s.x, s.z, s.rot);
    };
    for (int b = 0; b < move.beats; ++b) {
        take(resolve_step_on(move, b));
        if (const auto half = resolve_and_step_after(move, b)) take(*half);  // the step on the "and" (Beat="3.5")
    }
    MoveEnd e;
    e.x = (feet[0].x + feet[1].x) / 2;
    e.z = (feet[0].z + feet[1].z) / 2;
    e.yaw = (feet[0].yaw + feet[1].yaw) / 2;
    e.feet_apart_deg = std::abs(feet[0].yaw - feet[1].yaw);
    return e;
}

MoveEnd danced_end(const Move& move) {
    const MoveEnd e = move_end(move);
    const FootplanOptions o;
    if (std::abs(std::abs(std::remainder(e.yaw, 360.0)) - 180) > o.travel_degrees) return MoveEnd{};
    return e;
}

MoveEnd then(const MoveEnd& start, const MoveEnd& next) {
    const Foot at = place({start.x, start.z, start.yaw}, next.x, next.z, next.yaw);
    return {at.x, at.z, at.yaw, next.feet_apart_deg};
}

std::optional<Problem> turn_problem(const Move& move, const std::string& path) {
    const MoveEnd e = move_end(move);
    const std::string where = "<Move Type=\"" + move.type + "\">: " + move.type;
    if (e.feet_apart_deg > kEndDegrees)
        return warning_problem(at_line(path, move.line, where + ": its feet end turned " + degrees(e.feet_apart_deg) +
                                                            " degrees apart (expected side by side, turned the same way, to start the next move)"));
    const double whole = std::round(e.yaw / 90) * 90 + 0.0;
    if (std::abs(e.yaw - whole) > kEndDegrees)
        return warning_problem(at_line(path, move.line, where + " ends at " + degrees(e.yaw) + " degrees, not " + degrees(whole) +
                                                            " (its steps' Rot should add up to whole quarter turns: a box, a place change, a spin)"));
    return std::nullopt;
}

std::optional<Problem> step_turn_problem(const Move& move, const std::string& path) {
    double yaw[2] = {0, 0};  // each foot's turn so far, unwrapped (degrees)
    for (const MoveStep& s : move.steps) {  // in beat order, the "and" after its beat
        if (s.foot != kFootLeft && s.foot != kFootRight) continue;
        const double to = yaw[1 - s.foot] + s.rot, turn = to - yaw[s.foot];
        yaw[s.foot] = to;
        if (std::abs(turn) <= kMaxStepTurnDegrees + 1e-9) continue;
        const std::string beat = beat_attribute(s);
        return warning_problem(at_line(path, s.line, "<Move Type=\"" + move.type + "\">: beat " + beat + ": the " +
                                                         (s.foot == kFootLeft ? "left" : "right") + " foot turns " + degrees(std::abs(turn)) +
                                                         " degrees in one step, at most " + degrees(kMaxStepTurnDegrees) +
                                                         " (a spin is several steps: add steps on the \"and\", Beat=\"N.5\")"));
    }
    return std::nullopt;
}

std::optional<Problem> pair_problem(const Move& leader, const Move& partner, double distance, const std::string& where) {
    // World frame: the leader starts at the origin facing +X, the partner at (distance, 0) facing
    // -X; her frame's +X is the world's -X and her +Z the world's -Z.
    const MoveEnd l = danced_end(leader), p = danced_end(partner);
    const double px = distance - p.x, pz = -p.z;
    const double a = l.yaw * kDeg;
    const double wx = l.x + distance * std::cos(a), wz = l.z - distance * std::sin(a);  // where she should be
    const double off = std::hypot(px - wx, pz - wz);
    const double facing = std::remainder(p.yaw - l.yaw, 360.0);
    if (off <= kEndCm && std::abs(facing) <= kEndDegrees) return std::nullopt;
    std::string what;
    if (off > kEndCm) what = "the partner ends " + format_number(std::round(off)) + " cm from where the leader faces";
    if (std::abs(facing) > kEndDegrees)
        what += std::string(what.empty() ? "the partner ends" : ",") + " turned " + degrees(facing) + " degrees from facing him";
    return warning_problem(where + ": " + partner.type + " after " + leader.type + ": " + what + " (expected " +
                           format_number(distance) + " cm apart, face to face, as they started)");
}

} // namespace duet::danceplan
