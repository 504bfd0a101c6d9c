// moves.cpp: reading a moves file (<MoveDetails>) and resolving its steps into plan steps.
#include "moves.h"

#include "duet/error.h"
#include "xml_util.h"

namespace duet::danceplan {

using tinyxml2::XMLElement;

const char* group_name(MoveGroup g) {
    switch (g) {
    case MoveGroup::Partner: return "Partner";
    case MoveGroup::Both: return "Both";
    case MoveGroup::Leader: break;
    }
    return "Leader";
}

namespace {

PlanStep resolve(const Move& move, int beat_in_move, const MoveStep* m) {
    PlanStep s;
    s.move = move.type;
    s.beat_in_move = beat_in_move;
    if (m) {
        s.foot = m->foot;
        // + 0.0 turns a -0 (direction -1 times size 0) into 0, so files never show "-0".
        s.x = m->dir_x * m->override_x.value_or(move.size_x) + 0.0;
        s.z = m->dir_z * m->override_z.value_or(move.size_z) + 0.0;
        s.rot = m->rot;
        s.ik = m->ik;
    }
    return s;
}

} // namespace

std::string beat_attribute(const MoveStep& s) { return std::to_string(move_beat(s)) + (s.half ? ".5" : ""); }

PlanStep resolve_step_on(const Move& move, int beat_in_move) { return resolve(move, beat_in_move, move.step_on(beat_in_move)); }

std::optional<PlanStep> resolve_and_step_after(const Move& move, int beat_in_move) {
    const MoveStep* m = move.and_step_after(beat_in_move);
    if (!m) return std::nullopt;
    return resolve(move, beat_in_move, m);
}

const Move* MoveSet::find(std::string_view type) const {
    auto it = by_type.find(type);
    return it == by_type.end() ? nullptr : &moves[it->second];
}
const Move* MoveSet::leader(std::string_view type) const {
    const Move* m = find(type);
    return m && m->for_leader() ? m : nullptr;
}
const Move* MoveSet::partner(std::string_view type) const {
    const Move* m = find(type);
    return m && m->for_partner() ? m : nullptr;
}
std::vector<std::string> MoveSet::leader_names() const {
    std::vector<std::string> names;
    for (const auto& m : moves)
        if (m.for_leader()) names.push_back(m.type);
    return names;
}
std::vector<std::string> MoveSet::partner_names() const {
    std::vector<std::string> names;
    for (const auto& m : moves)
        if (m.for_partner()) names.push_back(m.type);
    return names;
}

namespace {

// A size or override: a number >= 0 (the direction gives the sign).
double size_attribute(const XmlFile& f, const XMLElement& e, const char* attr) {
    double v = f.number(e, attr);
    if (v < 0) f.fail(e, std::string(attr) + "=\"" + format_number(v) + "\" is negative (expected a size >= 0; DirX/DirZ give the direction)");
    return v;
}

int direction(const XmlFile& f, const XMLElement& e, const char* attr) {
    const char* v = e.Attribute(attr);
    long long n = 0;
    if (!v) f.fail(e, std::string("missing attribute ") + attr);
    if (!parse_integer(v, n) || n < -1 || n > 1)
        f.fail(e, std::string(attr) + "=\"" + v + "\" (expected -1, 0 or 1)");
    return int(n);
}

MoveStep read_step(const XmlFile& f, const XMLElement& e, const Move& move) {
    f.check_attributes(e, {"Foot", "DirX", "DirZ", "Rot", "Beat"});
    MoveStep s;
    s.line = e.GetLineNum();
    const char* foot = e.Attribute("Foot");
    long long n = 0;
    if (!foot) f.fail(e, "missing attribute Foot");
    if (!parse_integer(foot, n) || n < 0 || n > 2)
        f.fail(e, std::string("Foot=\"") + foot + "\" (expected 0 = left, 1 = right or 2 = no step)");
    s.foot = int(n);
    s.dir_x = direction(f, e, "DirX");
    s.dir_z = direction(f, e, "DirZ");
    s.rot = f.number(e, "Rot");
    if (!(s.rot > -180 && s.rot <= 180))
        f.fail(e, "Rot=\"" + format_number(s.rot) + "\" is outside (-180, 180] degrees");
    const char* beat = e.Attribute("Beat");
    if (!beat) f.fail(e, "missing attribute Beat");
    // A whole beat, or the "and" after one (N.5): the only subdivision the formats know.
    const std::string_view text(beat);
    const bool half = text.size() > 2 && text.substr(text.size() - 2) == ".5";
    if (!parse_integer(half ? text.substr(0, text.size() - 2) : text, n))
        f.fail(e, std::string("Beat=\"") + beat + "\" is neither a whole beat nor a half beat (expected 1.." +
                      std::to_string(move.beats) + ", or N.5 for the \"and\" after beat N)");
    const std::string fits = std::string("Beat=\"") + beat + "\" does not fit move " + move.type + " of Beats=\"" +
                             std::to_string(move.beats) + "\" ";
    if (!half && (n < 1 || n > move.beats)) f.fail(e, fits + "(expected 1.." + std::to_string(move.beats) + ")");
    if (half && (n < 1 || n >= move.beats))
        f.fail(e, fits + "(expected a half beat from 1.5 to " + std::to_string(move.beats - 1) +
                      ".5: the last step is on the move's last beat, and the \"and\" after it belongs to the next move)");
    s.beat_in_move = int(n) - 1;  // the file counts a move's beats from 1
    s.half = half;
    if (half && s.foot == kFootNone)
        f.fail(e, std::string("Foot=\"2\" on Beat=\"") + beat + "\" (expected 0 = left or 1 = right: a half beat without a step needs no <Step>)");
    bool have_override = false, have_ik = false;
    f.for_each_child(e, {"Override", "IK"}, [&](const XMLElement& c) {
        if (std::string_view(c.Name()) == "Override") {
            if (have_override) f.fail(c, "second <Override> in one step (expected at most one)");
            have_override = true;
            f.check_attributes(c, {"X", "Z"});
            if (c.Attribute("X")) s.override_x = size_attribute(f, c, "X");
            if (c.Attribute("Z")) s.override_z = size_attribute(f, c, "Z");
        } else {
            if (have_ik) f.fail(c, "second <IK> in one step (expected at most one)");
            have_ik = true;
            f.check_attributes(c, {"Hand", "Target", "Grip"});
            static constexpr IKHand hands[] = {IKHand::Both, IKHand::Left, IKHand::Right};
            s.ik.hand = hands[f.choice(c, "Hand", {"Both", "Left", "Right"})];
            if (c.Attribute("Target")) s.ik.target = f.name(c, "Target");
            if (c.Attribute("Grip")) s.ik.grip = read_grip(f, c, "Grip");
        }
    });
    return s;
}

Move read_move(const XmlFile& f, const XMLElement& e, MoveGroup group) {
    f.check_attributes(e, {"Type", "SizeX", "SizeZ", "Beats"});
    Move m;
    m.line = e.GetLineNum();
    m.group = group;
    m.type = f.name(e, "Type");
    m.size_x = size_attribute(f, e, "SizeX");
    m.size_z = size_attribute(f, e, "SizeZ");
    m.beats = f.integer(e, "Beats", 1, kMaxMoveBeats);
    m.step_index.assign(size_t(m.beats), -1);
    m.and_index.assign(size_t(m.beats), -1);
    // Beats in half beats, for ordering: 2 * beat_in_move, + 1 on the "and".
    auto halves = [](const MoveStep& s) { return 2 * s.beat_in_move + (s.half ? 1 : 0); };
    f.for_each_child(e, {"Step"}, [&](const XMLElement& c) {
        MoveStep s = read_step(f, c, m);
        if (!m.steps.empty() && s.half && halves(s) == halves(m.steps.back()))
            f.fail(c, "a second step on Beat=\"" + beat_attribute(s) + "\" (first on line " + std::to_string(m.steps.back().line) +
                          "; expected one step per beat or half beat)");
        if (!m.steps.empty() && halves(s) <= halves(m.steps.back()))
            f.fail(c, "Beat=\"" + beat_attribute(s) + "\" does not follow Beat=\"" + beat_attribute(m.steps.back()) +
                          "\" (expected steps in increasing beat order, one per beat)");
        (s.half ? m.and_index : m.step_index)[size_t(s.beat_in_move)] = int(m.steps.size());
        m.steps.push_back(std::move(s));
    });
    if (m.steps.empty()) f.fail(e, "move " + m.type + " has no <Step> (expected its steps, the last on Beat=\"" + std::to_string(m.beats) + "\")");
    if (m.steps.back().beat_in_move != m.beats - 1)
        f.fail(e, "move " + m.type + " ends on Beat=\"" + std::to_string(move_beat(m.steps.back())) + "\" but has Beats=\"" +
                      std::to_string(m.beats) + "\" (expected the last step on the move's last beat)");
    return m;
}

} // namespace

MoveSet load_moves(std::string_view bytes, const std::string& path) {
    XmlFile f(bytes, path, "MoveDetails");
    MoveSet set;
    set.path = path;
    f.check_attributes(f.root(), {});
    bool seen[3] = {false, false, false};
    f.for_each_child(f.root(), {"Leader", "Partner", "Both"}, [&](const XMLElement& g) {
        std::string_view name = g.Name();
        MoveGroup group = name == "Leader" ? MoveGroup::Leader : name == "Partner" ? MoveGroup::Partner : MoveGroup::Both;
        if (seen[int(group)]) f.fail(g, "second <" + std::string(name) + "> group (expected each group once)");
        seen[int(group)] = true;
        f.check_attributes(g, {"Total"});
        auto total = f.opt_integer(g, "Total", 0, 1 << 30);
        int count = 0;
        f.for_each_child(g, {"Move"}, [&](const XMLElement& e) {
            Move m = read_move(f, e, group);
            if (const Move* other = set.find(m.type))
                f.fail(e, "duplicate move type " + m.type + " (first defined on line " + std::to_string(other->line) +
                              " in <" + group_name(other->group) + ">; expected every type once)");
            set.by_type.emplace(m.type, int(set.moves.size()));
            set.moves.push_back(std::move(m));
            ++count;
        });
        if (total && *total != count)
            set.problems.push_back(warning_problem(f.at(g, "Total=\"" + std::to_string(*total) + "\" but the group holds " +
                                                            std::to_string(count) + " moves")));
    });
    return set;
}

} // namespace duet::danceplan
