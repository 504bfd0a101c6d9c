// scene.cpp: posing the bodies, choosing the footprints and the HUD for one moment.
#include "scene.h"

#include "duet/joints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace duet::viewer {

std::vector<std::string> Hud::lines() const {
    char buf[160];
    std::vector<std::string> out;
    std::snprintf(buf, sizeof buf, "%6.2f s   bar %d   count %d   %.0f bpm", time, bar, count, bpm);
    out.push_back(buf);
    out.push_back("leader:  " + (leader_move.empty() ? std::string("-") : leader_move));
    out.push_back("partner: " + (partner_move.empty() ? std::string("-") : partner_move));
    return out;
}

void add_body(std::vector<Body>& out, const Motion& m, const std::shared_ptr<const BodyMesh>& mesh, double t,
              const glm::vec3& colour) {
    if (m.frames() == 0 || m.joints() == 0) return;
    Body body;
    // A Couple made without finish() has no bodies yet: make this one on the spot.
    body.mesh = mesh ? mesh : std::make_shared<const BodyMesh>(make_body_mesh(m.skeleton));
    body.colour = colour;
    pose_body(*body.mesh, m.world_pose(t), body.positions, body.normals);
    out.push_back(std::move(body));
}

namespace {

// The current plan beat at t: the last one whose time is not after t (nullptr before the first).
const PlanBeat* beat_at(const Couple& c, double t) {
    if (!c.plan) return nullptr;
    const PlanBeat* cur = nullptr;
    for (const PlanBeat& b : c.plan->beats) {
        if (c.clock.time(b) <= t + 1e-6) cur = &b;
        else break;
    }
    return cur;
}

// Links between the hands the plan joins at this beat (IK state of the leader's step, else the
// partner's): the leader's left with the partner's right and so on, as two people facing.
void add_hands(Scene& s, const Couple& c, const PlanBeat* b, double t) {
    if (!b || !c.leader || !c.partner) return;
    IKHand hand = IKHand::None;
    if (b->leader && b->leader->ik.on()) hand = b->leader->ik.hand;
    else if (b->partner && b->partner->ik.on()) hand = b->partner->ik.hand;
    if (hand == IKHand::None) return;
    WorldPose lp = c.leader->world_pose(t), pp = c.partner->world_pose(t);
    auto link = [&](JointRole leader_hand, JointRole partner_hand) {
        int a = find_joint(c.leader->skeleton, leader_hand);
        int b2 = find_joint(c.partner->skeleton, partner_hand);
        if (a < 0 || b2 < 0) return;
        s.capsules.push_back({glm::vec3(lp.positions[size_t(a)]), glm::vec3(pp.positions[size_t(b2)]), 1.5f, s.palette.hands});
    };
    if (hand == IKHand::Both || hand == IKHand::Left) link(JointRole::LeftWrist, JointRole::RightWrist);
    if (hand == IKHand::Both || hand == IKHand::Right) link(JointRole::RightWrist, JointRole::LeftWrist);
}

glm::vec3 root_of(const Motion& m, double t) {
    WorldPose p = m.world_pose(t);
    return p.positions.empty() ? glm::vec3(0.0f) : glm::vec3(p.positions[0]);
}

} // namespace

Hud hud_at(const Couple& c, double t) {
    Hud h;
    h.time = t;
    h.bpm = c.bpm_at(t);
    if (c.song && !c.song->beats.empty()) {
        const auto& beats = c.song->beats;
        double f = c.song->beat_at(t);
        size_t i = size_t(std::clamp(std::floor(f + 1e-6), 0.0, double(beats.size() - 1)));
        h.bar = beats[i].bar;
        int per_bar = 4;
        for (const Bar& bar : c.song->bars)
            if (bar.number == h.bar) per_bar = bar.beats;
        h.count = per_bar == 4 ? ((h.bar - 1) % 2) * 4 + beats[i].beat : beats[i].beat;
    } else {
        double bps = h.bpm / 60.0;
        long i = long(std::floor(std::max(0.0, t) * bps + 1e-6));
        h.bar = int(i / 4) + 1;
        h.count = int(i % 8) + 1;
    }
    if (const PlanBeat* b = beat_at(c, t)) {
        char buf[32];
        if (b->leader) {
            std::snprintf(buf, sizeof buf, " (%d)", move_beat(*b->leader));
            h.leader_move = b->leader->move + buf;
        }
        if (b->partner) {
            std::snprintf(buf, sizeof buf, " (%d)", move_beat(*b->partner));
            h.partner_move = b->partner->move + buf;
        }
    }
    return h;
}

glm::vec3 smoothed_focus(const Couple& c, double t) {
    glm::vec3 sum(0.0f);
    int n = 0;
    for (int k = -2; k <= 2; ++k) {
        double tk = std::clamp(t + 0.25 * k, 0.0, std::max(0.0, c.duration()));
        glm::vec3 centre(0.0f);
        int m = 0;
        for (const auto* motion : {c.leader.get(), c.partner.get()}) {
            if (motion && motion->frames() > 0) {
                centre += root_of(*motion, tk);
                ++m;
            }
        }
        if (m == 0) continue;
        sum += centre / float(m);
        ++n;
    }
    if (n == 0) return {duet::kPartnerDistance * 0.5f, 90.0f, 0.0f};
    glm::vec3 f = sum / float(n);
    f.y = 90.0f;  // look at the chest height, not at the bobbing hips
    return f;
}

Scene build_scene(const Couple& c, double t, const SceneOptions& o) {
    Scene s;
    if (c.leader) add_body(s.bodies, *c.leader, c.leader_body, t, s.palette.leader);
    if (c.partner) add_body(s.bodies, *c.partner, c.partner_body, t, s.palette.partner);
    const PlanBeat* now = beat_at(c, t);
    add_hands(s, c, now, t);
    for (const auto* motion : {c.leader.get(), c.partner.get()}) {
        if (!motion || motion->frames() == 0) continue;
        glm::vec3 r = root_of(*motion, t);
        s.shadows.push_back({r.x, r.z, 28.0f});
    }
    s.focus = smoothed_focus(c, t);
    s.hud = hud_at(c, t);

    if (o.footprints) {
        double beat_len = 60.0 / std::max(1.0, s.hud.bpm);
        double from = t - o.past_beats * beat_len, to = t + o.future_beats * beat_len;
        // Per dancer: the last print at or before t is current, the one after it is next.
        for (int d = 0; d < 2; ++d) {
            const Footprint* current = nullptr;
            const Footprint* next = nullptr;
            for (const Footprint& p : c.prints.steps) {
                if (int(p.dancer) != d) continue;
                if (p.time <= t + 1e-6) current = &p;
                else if (!next) next = &p;
            }
            bool any = false;
            int last_beat = -1;  // a second print on one beat is the step on its "and": "4&"
            for (const Footprint& p : c.prints.steps) {
                if (int(p.dancer) != d) continue;
                const bool half = p.song_beat == last_beat;
                last_beat = p.song_beat;
                if (p.time < from || p.time > to) continue;
                any = true;
                FloorPrint fp{p, PrintState::Future, s.palette.of(p.dancer), 0.45f};
                if (&p == current) fp.state = PrintState::Current, fp.alpha = 1.0f;
                else if (&p == next) fp.state = PrintState::Next, fp.alpha = 0.8f;
                else if (p.time <= t) fp.state = PrintState::Past, fp.alpha = 0.25f;
                s.prints.push_back(fp);
                if (o.labels) {
                    glm::vec3 col = fp.state == PrintState::Current ? glm::vec3(1.0f) : glm::vec3(0.9f);
                    s.labels.push_back({glm::vec3(float(p.x), 1.0f, float(p.z)), std::to_string(p.song_beat + 1) + (half ? "&" : ""), col});
                }
            }
            if (!any && current == nullptr) {
                // Before the first step: the stance, so the floor is never bare.
                for (const Footprint& p : c.prints.stance)
                    if (int(p.dancer) == d) s.prints.push_back({p, PrintState::Stance, s.palette.of(p.dancer), 0.35f});
            }
        }
    }
    return s;
}

} // namespace duet::viewer
