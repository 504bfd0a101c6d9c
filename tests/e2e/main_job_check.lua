-- Checks one main-job output folder:
--   duet tests/e2e/main_job_check.lua OUT SONG [--no-video | --mocap]
-- (--mocap: the output was made from the CMU clips; no video either way but the first.)
local out, song_path, flag = arg[1], arg[2], arg[3]
local midi, danceplan, stepspace, ik = require "midi", require "danceplan", require "stepspace", require "ik"

local song = midi.load(song_path)
local rules = danceplan.load_rules "media/salsa/rules.xml"
local moves = danceplan.load_moves "media/salsa/moves.xml"

-- The plan follows the rules and covers the song.
local plan = danceplan.load(out .. "/danceplan.xml")
local problems = plan:check(rules, moves)
for _, p in ipairs(problems) do print(p.severity, p.message) end
assert(#problems == 0, "the plan leaves the rules")
local s = plan:summary()
assert(s.song_beats == #song:beats(), ("the plan covers %d beats of %d"):format(s.song_beats, #song:beats()))

-- Both BVH files load back, at the song's length.
local leader = stepspace.load_bvh(out .. "/leader.bvh")
local partner = stepspace.load_bvh(out .. "/partner.bvh")
assert(leader:frames() == partner:frames() and leader:frames() > 0)
assert(math.abs(leader:frames() / leader:fps() - song.duration) < 2, "the motion lasts as long as the song")

-- The evaluation meets the synthesis goals, on the files as saved.
local fl, fp = stepspace.footplans(plan, song)
local e = stepspace.evaluate { leader = leader, partner = partner, footplans = { fl, fp }, song = song }
for _, who in ipairs { "leader", "partner" } do
  local d = e[who]
  assert(d.touchdowns_within_frame == d.steps, who .. ": a touch-down off the beat")
  assert(d.placement_mean_cm <= 1 and d.placement_max_cm <= 3, who .. ": placement")
  assert(d.slide_mean_cm <= 0.5, who .. ": slide")
end
assert(e.couple.trunk_min_cm >= 20, "trunks too close")
assert(e.couple.hip_median_cm >= 40 and e.couple.hip_median_cm <= 110, "hip-to-hip distance out of range")

-- Hands: no popping at the IK switches with the blend window.
for _, who in ipairs { "leader", "partner" } do
  local m = who == "leader" and leader or partner
  local p = ik.popping { motion = m, leader = leader, partner = partner, plan = plan }
  assert(p.switches > 0, who .. ": no IK switches to check")
  assert(p.worst_switch <= 2 * p.p99, ("%s pops: %.2f cm at a switch, p99 %.2f cm"):format(who, p.worst_switch, p.p99))
end

-- ... and the same check fails without the blend window: the plan's switches would pop.
-- (Synthesis is re-run from the saved plan with the default built-in steps; fast.)
if flag ~= "--mocap" then
  local pipeline = require "duet.pipeline"
  -- Joined hands touch palm to palm: while a pair's IK is fully on, the palms' contact points
  -- are within 2 cm and the wrists about the two palm offsets apart (not on one point).
  local l1, p1 = pipeline.synthesize(fl, fp, pipeline.database())
  local _, _, hands = ik.hands { leader = l1, partner = p1, plan = plan }
  assert(hands.solved_arms > 0 and hands.held_pairs > 0, "no joined hands held")
  assert(hands.worst_joined_gap <= 2 and hands.contact_within_2cm >= 0.99,
    ("joined palms %.2f cm apart while IK is fully on (%.1f%% within 2 cm)"):format(hands.worst_joined_gap, 100 * hands.contact_within_2cm))
  assert(hands.held_wrist_median >= 10 and hands.held_wrist_median <= 22,
    ("held wrists %.1f cm apart (median), expected about the two palm offsets"):format(hands.held_wrist_median))
  assert(hands.palms_facing >= 0.9, ("palms facing in %.1f%% of held pairs"):format(100 * hands.palms_facing))
  assert(hands.elbow_backwards == 0, hands.elbow_backwards .. " elbow frames bent backwards")
  assert(hands.elbow_off_hinge <= 0.01 * hands.elbow_frames, "elbows off their hinge plane")
  -- (The goal is 0.5 %; the rest are couples whose shoulders are more than two arms apart,
  -- which needs reach with the body or the footplans: issue 16, item 3.)
  assert(hands.short_of_target <= 0.01 * hands.solved_arms, hands.short_of_target .. " arm solves short of their target")
  local l2, p2 = pipeline.synthesize(fl, fp, pipeline.database())
  ik.hands { leader = l2, partner = p2, plan = plan, blend = 0 }
  local popped = false
  for _, m in ipairs { l2, p2 } do
    local p = ik.popping { motion = m, leader = l2, partner = p2, plan = plan, blend = 0 }
    if p.worst_switch > 2 * p.p99 then popped = true end
  end
  assert(popped, "without the blend window the IK switches should pop")
end

-- The video: one video and one audio stream, both of the song's length.
if flag == nil then
  local probe = io.popen(('ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 "%s/duet.mp4"'):format(out))
  local kinds = {}
  for line in probe:lines() do
    local kind, duration = line:match("^(%a+),([%d.]+)")
    if kind then
      kinds[#kinds + 1] = kind
      assert(math.abs(tonumber(duration) - song.duration) < 1.0,
        ("%s stream of %.2f s for a song of %.2f s"):format(kind, tonumber(duration), song.duration))
    end
  end
  probe:close()
  table.sort(kinds)
  assert(table.concat(kinds, ",") == "audio,video", "streams: " .. table.concat(kinds, ","))
end
print("main job output " .. out .. ": ok")
