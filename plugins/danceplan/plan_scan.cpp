// plan_scan.cpp: reading save_plan's own layout without building a document first.
//
// Every check here mirrors one in plan_xml.cpp's tinyxml2 reader; where this scanner is
// unsure (entities, other spacing, comments, a value out of range...) it gives up and the
// tinyxml2 reader decides. tests/unit/danceplan/test_plan_scan.cpp holds the two to the same
// plans, and the bad-file fixtures to the tinyxml2 reader's messages.
#include "plan_scan.h"

#include <charconv>
#include <limits>

#include "moves.h"
#include "xml_util.h"

namespace duet::danceplan {

namespace {

constexpr long long kMaxBeat = std::numeric_limits<int>::max();

// Every attribute name the plan format has; an element's allowed ones are a mask of these.
enum Attr : int { DanceBeat, ParentMove, MoveBeat, Foot, X, Z, Rot, IK, IKTarget, IKGrip, Time, Moves, BeatsPerSecond, Seed, Song, StillBeats, kAttrs };
constexpr const char* kAttrNames[kAttrs] = {"DanceBeat", "ParentMove", "MoveBeat", "Foot", "X", "Z", "Rot", "IK",
                                            "IKTarget", "IKGrip", "Time", "Moves", "BeatsPerSecond", "Seed", "Song", "StillBeats"};

constexpr unsigned bit(Attr a) { return 1u << a; }
constexpr unsigned kRootAttrs = bit(Moves) | bit(BeatsPerSecond) | bit(Seed) | bit(Song) | bit(StillBeats);
constexpr unsigned kStepAttrs = bit(DanceBeat) | bit(ParentMove) | bit(MoveBeat) | bit(Foot) | bit(X) | bit(Z) | bit(Rot) |
                                bit(IK) | bit(IKTarget) | bit(IKGrip) | bit(Time);
constexpr unsigned kInnerPartnerAttrs = bit(ParentMove) | bit(Foot) | bit(X) | bit(Z) | bit(Rot) | bit(IK) | bit(IKTarget) | bit(IKGrip) |
                                        bit(MoveBeat);
constexpr unsigned kEmptyAttrs = bit(DanceBeat) | bit(Time);

// One element's start tag: its name, attribute values by Attr, and how it ended.
struct Tag {
    std::string_view name;
    std::string_view value[kAttrs];
    unsigned present = 0;
    bool closed = false;  // "/>" rather than ">"
    int line = 0;
    bool has(Attr a) const { return present & bit(a); }
};

// The value bytes tinyxml2 hands over unchanged: printable ASCII except the quote and the
// characters that start markup or an entity. (Control characters, CR and non-ASCII bytes are
// legal in places; the tinyxml2 reader handles those files.)
bool plain(char c) { return c >= 0x20 && c <= 0x7e && c != '"' && c != '&' && c != '<'; }

bool letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

class Scanner {
public:
    explicit Scanner(std::string_view s) : s_(s) {}

    bool literal(std::string_view t) {
        if (s_.substr(i_, t.size()) != t) return false;
        i_ += t.size();
        return true;
    }
    bool newline() {
        if (i_ >= s_.size() || s_[i_] != '\n') return false;
        ++i_, ++line_;
        return true;
    }
    bool at_end() const { return i_ == s_.size(); }
    bool peek(std::string_view t) const { return s_.substr(i_, t.size()) == t; }

    // `<Name a="v" ... />` or `... >` on one line, each attribute in `allowed` at most once.
    bool tag(Tag& t, unsigned allowed) {
        t.line = line_;
        if (!literal("<")) return false;
        size_t start = i_;
        while (i_ < s_.size() && letter(s_[i_])) ++i_;
        t.name = s_.substr(start, i_ - start);
        for (;;) {
            bool space = literal(" ");
            if (literal("/>")) return t.closed = true;
            if (literal(">")) return true;
            if (!space) return false;
            start = i_;
            while (i_ < s_.size() && letter(s_[i_])) ++i_;
            int a = attr_index(s_.substr(start, i_ - start));
            if (a < 0 || !(allowed & (1u << a)) || (t.present & (1u << a))) return false;
            if (!literal("=\"")) return false;
            start = i_;
            while (i_ < s_.size() && plain(s_[i_])) ++i_;
            t.value[a] = s_.substr(start, i_ - start);
            t.present |= 1u << a;
            if (!literal("\"")) return false;
        }
    }

private:
    static int attr_index(std::string_view name) {
        for (int a = 0; a < kAttrs; ++a)
            if (name == kAttrNames[a]) return a;
        return -1;
    }

    std::string_view s_;
    size_t i_ = 0;
    int line_ = 1;
};

bool integer(std::string_view v, long long min, long long max, int& out) {
    long long n = 0;
    if (!parse_integer(v, n) || n < min || n > max) return false;
    out = int(n);
    return true;
}

// A DanceBeat or MoveBeat, 1..max in the file, as the 0-based index the types keep.
bool beat_number(std::string_view v, long long max, int& out) {
    if (!integer(v, 1, max, out)) return false;
    --out;
    return true;
}

// XmlFile::name's rule (the value bytes are printable ASCII already).
bool name(std::string_view v, std::string& out) {
    if (v.empty() || v.size() > kMaxNameLength) return false;
    out.assign(v);
    return true;
}

// ParentMove, Foot, X, Z, Rot and the IK extras: read_step_body.
bool step_body(const Tag& t, PlanStep& s) {
    if (!t.has(ParentMove) || !name(t.value[ParentMove], s.move)) return false;
    if (!t.has(Foot) || !integer(t.value[Foot], 0, 2, s.foot)) return false;
    if (!t.has(X) || !parse_number(t.value[X], s.x)) return false;
    if (!t.has(Z) || !parse_number(t.value[Z], s.z)) return false;
    if (!t.has(Rot) || !parse_number(t.value[Rot], s.rot)) return false;
    if (t.has(IK)) {
        int hand = 0;
        if (!integer(t.value[IK], 0, 3, hand)) return false;
        s.ik.hand = IKHand(hand);
    }
    if (t.has(IKTarget) && !name(t.value[IKTarget], s.ik.target)) return false;
    if (t.has(IKGrip)) {  // only the names as save_plan writes them; anything else: the full reader
        if (t.value[IKGrip] == grip_name(Grip::Cup)) s.ik.grip = Grip::Cup;
        else if (t.value[IKGrip] == grip_name(Grip::Closed)) s.ik.grip = Grip::Closed;
        else return false;
    }
    return true;
}

// A top-level step with its own DanceBeat and MoveBeat.
bool step(const Tag& t, PlanStep& s) {
    if (!t.has(MoveBeat) || !beat_number(t.value[MoveBeat], kMaxMoveBeats, s.beat_in_move)) return false;
    return step_body(t, s);
}

class Beats {
public:
    explicit Beats(DancePlan& plan) : plan_(plan) {}

    // PlanReader::start: DanceBeat increasing, Time >= 0 and never going back.
    PlanBeat* start(const Tag& t) {
        PlanBeat b;
        b.line = t.line;
        if (!t.has(DanceBeat) || !beat_number(t.value[DanceBeat], kMaxBeat, b.song_beat)) return nullptr;
        if (!plan_.beats.empty() && b.song_beat <= plan_.beats.back().song_beat) return nullptr;
        if (t.has(Time)) {
            double time = 0;
            if (!parse_number(t.value[Time], time) || time < 0 || (last_time_ && time < *last_time_)) return nullptr;
            b.time = last_time_ = time;
        }
        plan_.beats.push_back(std::move(b));
        return &plan_.beats.back();
    }

private:
    DancePlan& plan_;
    std::optional<double> last_time_;
};

bool root(const Tag& t, DancePlan& plan) {
    if (t.name != "DancePlan" || t.closed) return false;
    if (!t.has(Moves) || !integer(t.value[Moves], 0, kMaxBeat, plan.moves)) return false;
    if (!t.has(BeatsPerSecond) || !parse_number(t.value[BeatsPerSecond], plan.beats_per_second) || plan.beats_per_second <= 0)
        return false;
    if (t.has(Seed)) {
        std::string_view s = t.value[Seed];
        unsigned long long v = 0;
        auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
        plan.seed = v;
    }
    if (t.has(Song)) plan.song = std::string(t.value[Song]);
    if (t.has(StillBeats)) {
        int v = 0;
        if (!integer(t.value[StillBeats], 0, kMaxBeat, v)) return false;
        plan.still_beats = v;
    }
    return true;
}

// One top-level element and, for a <LeaderStep> that has them, its <PartnerStep> and "and" lines.
bool element(Scanner& in, Beats& beats) {
    Tag t;
    if (!in.tag(t, kStepAttrs)) return false;
    if (t.name == "EmptyBeat") {
        if (!t.closed || (t.present & ~kEmptyAttrs)) return false;
        return beats.start(t) && in.newline();
    }
    if (t.name == "PartnerStep") {
        if (!t.closed) return false;
        PlanBeat* b = beats.start(t);
        PlanStep s;
        if (!b || !step(t, s)) return false;
        b->partner = std::move(s);
        return in.newline();
    }
    if (t.name != "LeaderStep") return false;
    PlanBeat* b = beats.start(t);
    PlanStep s;
    if (!b || !step(t, s)) return false;
    b->leader = std::move(s);
    if (t.closed) return in.newline();
    if (!in.newline()) return false;
    // Inside, one line each and in save_plan's order: <PartnerStep>, <AndStep>, <PartnerAndStep>.
    while (!in.peek("</LeaderStep>")) {
        Tag p;
        if (!in.tag(p, kInnerPartnerAttrs) || !p.closed || !in.newline()) return false;
        if (p.name == "PartnerStep") {
            if (b->partner || b->leader_and || b->partner_and) return false;
            PlanStep ps;
            ps.beat_in_move = b->leader->beat_in_move;
            if (p.has(MoveBeat) && !beat_number(p.value[MoveBeat], kMaxMoveBeats, ps.beat_in_move)) return false;
            if (!step_body(p, ps)) return false;
            b->partner = std::move(ps);
            continue;
        }
        // PlanReader::and_step: no MoveBeat of its own, a real step; the partner's needs her step.
        const bool leader = p.name == "AndStep";
        if (!leader && p.name != "PartnerAndStep") return false;
        std::optional<PlanStep>& slot = leader ? b->leader_and : b->partner_and;
        if (slot || p.has(MoveBeat) || (leader && b->partner_and) || (!leader && !b->partner)) return false;
        PlanStep half;
        if (!step_body(p, half) || half.foot == kFootNone) return false;
        half.beat_in_move = leader ? b->leader->beat_in_move : b->partner->beat_in_move;
        slot = std::move(half);
    }
    if (!b->partner && !b->leader_and && !b->partner_and) return false;
    return in.literal("</LeaderStep>") && in.newline();
}

} // namespace

std::optional<DancePlan> scan_plan(std::string_view bytes, const std::string& path) {
    if (bytes.size() > kMaxXmlBytes) return std::nullopt;
    Scanner in(bytes);
    DancePlan plan;
    Tag t;
    if (!in.literal("<?xml version=\"1.0\" ?>") || !in.newline() || !in.tag(t, kRootAttrs) || !root(t, plan) || !in.newline())
        return std::nullopt;
    // A beat takes 40 to 250 bytes of file; reserving for the short end saves regrowing.
    plan.beats.reserve(bytes.size() / 40);
    Beats beats(plan);
    while (!in.peek("</"))
        if (!element(in, beats)) return std::nullopt;
    if (!in.literal("</DancePlan>") || !in.newline() || !in.at_end()) return std::nullopt;
    plan.source = path;
    return plan;
}

} // namespace duet::danceplan
