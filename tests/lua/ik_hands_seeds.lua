-- The hands' goals of the main job on seeds 3 and 11 (e2e.main_job checks seed 7): the plan,
-- the footplans, the built-in steps' synthesis and ik.hands as scripts/salsa.lua runs them,
-- without the video or any file. No popping at the IK switches (the largest per-frame hand
-- jump at a switch at most twice the 99th percentile), palms held, elbows, reach, clearance
-- from the other's trunk, and the held hands over the head of a dancer turning under the arm.
local pipeline, ik = require "duet.pipeline", require "ik"

local inputs = pipeline.load_inputs(pipeline.defaults())
for _, seed in ipairs { 3, 11 } do
  local plan = pipeline.plan { song = inputs.song, rules = inputs.rules, moves = inputs.moves, seed = seed }
  local fl, fp = pipeline.footplans(plan, inputs.song)
  local leader, partner = pipeline.synthesize(fl, fp, inputs.db)
  local _, _, h = pipeline.join_hands(leader, partner, plan, {}, inputs.song)
  local function say(what, ok)
    assert(ok, ("seed %d: %s"):format(seed, what))
  end
  print(("seed %d: %d held pairs, wrists %.1f cm (median), %d of %d arm solves short, over the turner's head %d of %d, near the other's trunk %d frames of %d")
    :format(seed, h.held_pairs, h.held_wrist_median, h.short_of_target, h.solved_arms, h.turn_over_head, h.turn_held_pairs,
            h.near_other_trunk_frames, h.frames))
  say("no held hands", h.held_pairs > 0)
  say("arm solves short of their target", h.short_of_target <= 0.005 * h.solved_arms)
  say("held wrists not about two palm offsets apart", h.held_wrist_median >= 10 and h.held_wrist_median <= 22)
  say("palms not facing", h.palms_facing >= 0.9)
  say("palm contact gaps", h.contact_within_2cm >= 0.99)
  say("elbows bent backwards", h.elbow_backwards == 0)
  say("elbows off their hinge", h.elbow_off_hinge <= 0.01 * h.elbow_frames)
  say("elbows locked straight", h.elbow_straight <= 0.05 * h.elbow_frames)
  say("arms near the other's trunk (0.25-0.34 % today, 1.5-2.5 % without the free arms' and the joined forearms' push)", h.near_other_trunk_frames <= 0.006 * h.frames)
  say("arms near the other's head (0.5-0.9 % today)", h.near_head_frames <= 0.015 * h.frames)
  say("no turn under a held hand", h.turn_held_pairs > 0)
  say("held hands below the turner's head (100 % today, 96.7-100 % with the lift down 0.2 s before a let-go)", h.turn_over_head >= 0.95 * h.turn_held_pairs)
  for who, m in pairs { leader = leader, partner = partner } do
    local p = ik.popping { motion = m, leader = leader, partner = partner, plan = plan, song = inputs.song }
    print(("seed %d, %s: worst jump at a switch %.2f cm at %.2f s, p99 %.2f cm"):format(seed, who, p.worst_switch, p.worst_time, p.p99))
    say(who .. " pops at a switch", p.switches > 0 and p.worst_switch <= 2 * p.p99)
  end
end
