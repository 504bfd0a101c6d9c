// plan_xml.cpp: reading and writing danceplan files.
#include "plan_xml.h"

#include <charconv>
#include <limits>

#include "duet/error.h"
#include "moves.h"
#include "plan_scan.h"
#include "xml_util.h"

namespace duet::danceplan {

using tinyxml2::XMLElement;

// ---- reading --------------------------------------------------------------------------------

namespace {

constexpr long long kMaxBeat = std::numeric_limits<int>::max();

// A DanceBeat or MoveBeat attribute (1..max in the file) as the 0-based index the types keep.
int beat_number(const XmlFile& f, const XMLElement& e, const char* name, long long max) {
    return f.integer(e, name, 1, max) - 1;
}

IKHand ik_code(const XmlFile& f, const XMLElement& e) {
    return IKHand(f.integer(e, "IK", 0, 3));
}

// The attributes every step has: ParentMove, Foot, X, Z, Rot and the IK extras.
void read_step_body(const XmlFile& f, const XMLElement& e, PlanStep& s, bool ik_required) {
    s.move = f.name(e, "ParentMove");
    s.foot = f.integer(e, "Foot", 0, 2);
    s.x = f.number(e, "X");
    s.z = f.number(e, "Z");
    s.rot = f.number(e, "Rot");
    if (ik_required || e.Attribute("IK")) s.ik.hand = ik_code(f, e);
    if (e.Attribute("IKTarget")) s.ik.target = f.name(e, "IKTarget");
    if (e.Attribute("IKGrip")) s.ik.grip = read_grip(f, e, "IKGrip");
}

class PlanReader {
public:
    PlanReader(const XmlFile& f, DancePlan& plan) : f_(f), plan_(plan) {}

    void leader(const XMLElement& e) {
        f_.check_attributes(e, {"DanceBeat", "ParentMove", "MoveBeat", "Foot", "X", "Z", "Rot", "IK", "IKTarget", "IKGrip", "Time"});
        PlanBeat& b = start(e);
        PlanStep s;
        s.beat_in_move = beat_number(f_, e, "MoveBeat", kMaxMoveBeats);
        read_step_body(f_, e, s, false);
        b.leader = std::move(s);
        f_.for_each_child(e, {"PartnerStep", "AndStep", "PartnerAndStep"}, [&](const XMLElement& p) {
            const std::string_view name = p.Name();
            if (name != "PartnerStep") return and_step(b, p, name == "AndStep");
            if (b.partner) f_.fail(p, "second <PartnerStep> on beat " + std::to_string(dance_beat(b)) + " (expected at most one)");
            f_.check_attributes(p, {"ParentMove", "Foot", "X", "Z", "Rot", "IK", "IKTarget", "IKGrip", "MoveBeat"});
            PlanStep ps;
            ps.beat_in_move = p.Attribute("MoveBeat") ? beat_number(f_, p, "MoveBeat", kMaxMoveBeats) : b.leader->beat_in_move;
            read_step_body(f_, p, ps, false);
            b.partner = std::move(ps);
        });
        if (b.partner_and && !b.partner)
            f_.fail(e, "<PartnerAndStep> on beat " + std::to_string(dance_beat(b)) + " without a <PartnerStep> (expected the partner's step on the beat first)");
        if (b.leader_and) b.leader_and->beat_in_move = b.leader->beat_in_move;
        if (b.partner_and) b.partner_and->beat_in_move = b.partner->beat_in_move;
    }

    // <AndStep> (the leader's) or <PartnerAndStep>: the step on the "and" after the beat, of the
    // same move and MoveBeat as the beat's step; a real step (Foot 0 or 1).
    void and_step(PlanBeat& b, const XMLElement& p, bool leader) {
        std::optional<PlanStep>& slot = leader ? b.leader_and : b.partner_and;
        if (slot) f_.fail(p, "second <" + std::string(p.Name()) + "> on beat " + std::to_string(dance_beat(b)) + " (expected at most one)");
        f_.check_attributes(p, {"ParentMove", "Foot", "X", "Z", "Rot", "IK", "IKTarget", "IKGrip"});
        f_.for_each_child(p, {}, [](const XMLElement&) {});
        PlanStep s;
        read_step_body(f_, p, s, false);
        if (s.foot == kFootNone) f_.fail(p, "Foot=\"2\" (expected 0 = left or 1 = right: a half beat without a step is left out)");
        slot = std::move(s);
    }

    void partner_alone(const XMLElement& e) {
        f_.check_attributes(e, {"DanceBeat", "ParentMove", "MoveBeat", "Foot", "X", "Z", "Rot", "IK", "IKTarget", "IKGrip", "Time"});
        PlanBeat& b = start(e);
        f_.for_each_child(e, {}, [](const XMLElement&) {});
        PlanStep s;
        s.beat_in_move = beat_number(f_, e, "MoveBeat", kMaxMoveBeats);
        read_step_body(f_, e, s, false);
        b.partner = std::move(s);
    }

    void empty(const XMLElement& e) {
        f_.check_attributes(e, {"DanceBeat", "Time"});
        start(e);
        f_.for_each_child(e, {}, [](const XMLElement&) {});
    }

private:
    PlanBeat& start(const XMLElement& e) {
        PlanBeat b;
        b.line = e.GetLineNum();
        b.song_beat = beat_number(f_, e, "DanceBeat", kMaxBeat);
        if (!plan_.beats.empty() && b.song_beat <= plan_.beats.back().song_beat)
            f_.fail(e, "DanceBeat=\"" + std::to_string(dance_beat(b)) + "\" does not follow DanceBeat=\"" +
                           std::to_string(dance_beat(plan_.beats.back())) + "\" (expected increasing beats, one element each)");
        b.time = f_.opt_number(e, "Time");
        if (b.time) {
            if (*b.time < 0) f_.fail(e, "Time=\"" + format_number(*b.time) + "\" is negative (expected seconds >= 0)");
            if (last_time_ && *b.time < *last_time_)
                f_.fail(e, "Time=\"" + format_number(*b.time) + "\" is before the previous beat's " +
                               format_number(*last_time_) + " (expected times that never go back)");
            last_time_ = b.time;
        }
        plan_.beats.push_back(std::move(b));
        return plan_.beats.back();
    }

    const XmlFile& f_;
    DancePlan& plan_;
    std::optional<double> last_time_;
};

} // namespace

DancePlan parse_plan(std::string_view bytes, const std::string& path) {
    XmlFile f(bytes, path, "DancePlan");
    const XMLElement& root = f.root();
    f.check_attributes(root, {"Moves", "BeatsPerSecond", "Seed", "Song", "StillBeats"});
    DancePlan plan;
    plan.source = path;
    plan.moves = f.integer(root, "Moves", 0, kMaxBeat);
    plan.beats_per_second = f.number(root, "BeatsPerSecond");
    if (plan.beats_per_second <= 0)
        f.fail(root, "BeatsPerSecond=\"" + format_number(plan.beats_per_second) + "\" (expected a tempo > 0)");
    if (const char* seed = root.Attribute("Seed")) {
        unsigned long long v = 0;
        std::string_view s(seed);
        auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
            f.fail(root, "Seed=\"" + std::string(s.substr(0, 40)) + "\" (expected an integer 0..18446744073709551615)");
        plan.seed = v;
    }
    plan.song = f.text(root, "Song");
    plan.still_beats = f.opt_integer(root, "StillBeats", 0, kMaxBeat);
    size_t elements = 0;
    for (const XMLElement* e = root.FirstChildElement(); e; e = e->NextSiblingElement()) ++elements;
    plan.beats.reserve(elements);
    PlanReader reader(f, plan);
    f.for_each_child(root, {"LeaderStep", "PartnerStep", "EmptyBeat"}, [&](const XMLElement& e) {
        std::string_view name = e.Name();
        if (name == "LeaderStep") reader.leader(e);
        else if (name == "PartnerStep") reader.partner_alone(e);
        else reader.empty(e);
    });
    return plan;
}

DancePlan load_plan(std::string_view bytes, const std::string& path) {
    // Our own files take the scanner's way, which reads them several times faster; every other
    // file, and every file with a problem, takes tinyxml2's, whose messages name the problem.
    if (auto plan = scan_plan(bytes, path)) return std::move(*plan);
    return parse_plan(bytes, path);
}

// ---- writing --------------------------------------------------------------------------------

namespace {

void escaped(std::string& out, std::string_view s) {
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) out += "&#" + std::to_string(int(c)) + ";";
            else out += c;
        }
    }
}

void attr(std::string& out, const char* name, std::string_view value) {
    out += ' ';
    out += name;
    out += "=\"";
    escaped(out, value);
    out += '"';
}
void attr(std::string& out, const char* name, double value) { attr(out, name, format_number(value)); }
void attr_int(std::string& out, const char* name, long long value) { attr(out, name, std::to_string(value)); }

void step_body(std::string& out, const PlanStep& s) {
    attr(out, "ParentMove", s.move);
    attr_int(out, "Foot", s.foot);
    attr(out, "X", s.x);
    attr(out, "Z", s.z);
    attr(out, "Rot", s.rot);
}

// IKTarget and IKGrip only when not the defaults: old files read and write back unchanged.
void ik_target(std::string& out, const PlanStep& s) {
    if (s.ik.target != "Opposite") attr(out, "IKTarget", s.ik.target);
    if (s.ik.grip != Grip::Palm) attr(out, "IKGrip", grip_name(s.ik.grip));
}

// The start of a top-level step (<LeaderStep>, or <PartnerStep> on a beat without a leader step):
// the beat, then the step with its MoveBeat after ParentMove, as the appendix's plan writes them.
void top_step(std::string& out, const char* element, const PlanBeat& b, const PlanStep& s) {
    out += '<';
    out += element;
    attr_int(out, "DanceBeat", dance_beat(b));
    attr(out, "ParentMove", s.move);
    attr_int(out, "MoveBeat", move_beat(s));
    attr_int(out, "Foot", s.foot);
    attr(out, "X", s.x);
    attr(out, "Z", s.z);
    attr(out, "Rot", s.rot);
}

void time(std::string& out, const PlanBeat& b) {
    if (b.time) attr(out, "Time", *b.time);
}

// The steps on the "and" after a beat, inside its <LeaderStep>.
void and_steps(std::string& out, const PlanBeat& b) {
    const std::pair<const char*, const std::optional<PlanStep>*> both[] = {{"AndStep", &b.leader_and}, {"PartnerAndStep", &b.partner_and}};
    for (const auto& [name, step] : both) {
        if (!*step) continue;
        out += "<";
        out += name;
        step_body(out, **step);
        if ((*step)->ik.hand != IKHand::None) attr_int(out, "IK", int((*step)->ik.hand));
        ik_target(out, **step);
        out += " />\n";
    }
}

} // namespace

std::string save_plan(const DancePlan& plan) {
    std::string out;
    out.reserve(256 + plan.beats.size() * 220);
    out += "<?xml version=\"1.0\" ?>\n<DancePlan";
    attr_int(out, "Moves", plan.moves);
    attr(out, "BeatsPerSecond", plan.beats_per_second);
    if (plan.seed) attr(out, "Seed", std::to_string(*plan.seed));
    if (plan.song) attr(out, "Song", *plan.song);
    if (plan.still_beats) attr_int(out, "StillBeats", *plan.still_beats);
    out += ">\n";
    for (const PlanBeat& b : plan.beats) {
        if (b.leader) {
            const PlanStep& l = *b.leader;
            top_step(out, "LeaderStep", b, l);
            if (l.ik.hand != IKHand::None) attr_int(out, "IK", int(l.ik.hand));
            ik_target(out, l);
            time(out, b);
            if (!b.partner && !b.leader_and) {
                out += " />\n";
                continue;
            }
            out += ">\n";
            if (b.partner) {
                out += "<PartnerStep";
                const PlanStep& p = *b.partner;
                step_body(out, p);
                attr_int(out, "IK", int(p.ik.hand));
                ik_target(out, p);
                if (p.beat_in_move != l.beat_in_move) attr_int(out, "MoveBeat", move_beat(p));
                out += " />\n";
            }
            and_steps(out, b);
            out += "</LeaderStep>\n";
        } else if (b.partner) {
            const PlanStep& p = *b.partner;
            top_step(out, "PartnerStep", b, p);
            attr_int(out, "IK", int(p.ik.hand));
            ik_target(out, p);
            time(out, b);
            out += " />\n";
        } else {
            out += "<EmptyBeat";
            attr_int(out, "DanceBeat", dance_beat(b));
            time(out, b);
            out += " />\n";
        }
    }
    out += "</DancePlan>\n";
    return out;
}

} // namespace duet::danceplan
