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

-- The saved footplan CSVs against footprints computed here, independently of stepspace.footplans:
-- the plan's relative steps accumulated by hand as README.md says ("Footplan CSV"; the danceplan's
-- X, Z in the support foot's frame, Rot in degrees), from the neutral stances (the leader at the
-- origin facing +X, left foot at z = -10; the partner 70 cm away facing him), each move's drift
-- taken out k/n at the k-th of n placements of a foot, unless the move ends in a half turn (a
-- place change, kept as written). Touch-downs on the song's beats.
local function wrap(a)
  while a > math.pi do a = a - 2 * math.pi end
  while a <= -math.pi do a = a + 2 * math.pi end
  return a
end
local function from_relative(s, x, z, rot)
  local c, sn = math.cos(s.yaw), math.sin(s.yaw)
  return { x = s.x + x * c + z * sn, z = s.z - x * sn + z * c, yaw = wrap(s.yaw + rot) }
end
local function expected_footprints(who, left, right)
  local feet, out, move = { [0] = left, [1] = right }, {}, nil
  local function close_move()
    if not move then return end
    local turn, start_at, end_at = {}, move.start, {}
    local degrees = 0
    for f = 0, 1 do
      end_at[f] = move.cur[f]
      turn[f] = wrap(end_at[f].yaw - start_at[f].yaw)
      degrees = math.max(degrees, math.abs(math.deg(turn[f])))
    end
    -- A move ending in a half turn (within 10 degrees) is a place change, kept as written.
    if degrees >= 170 then
      for _, p in ipairs(move.placed) do
        out[#out + 1] = { beat = p.beat, foot = p.foot, time = p.time, x = p.raw.x, z = p.raw.z, yaw = p.raw.yaw }
      end
      feet = { [0] = end_at[0], [1] = end_at[1] }
      return
    end
    for _, p in ipairs(move.placed) do
      local f, a = p.foot, p.k / move.count[p.foot]
      local x, z = p.raw.x - end_at[f].x, p.raw.z - end_at[f].z
      local th = -a * turn[f]
      local nx, nz = x * math.cos(th) + z * math.sin(th), -x * math.sin(th) + z * math.cos(th)
      out[#out + 1] = { beat = p.beat, foot = f, time = p.time,
                        x = nx + end_at[f].x + a * (start_at[f].x - end_at[f].x),
                        z = nz + end_at[f].z + a * (start_at[f].z - end_at[f].z), yaw = wrap(p.raw.yaw + th) }
    end
    -- The last placement of each foot (k = n) is back on its start: the next move starts there.
    feet = { [0] = start_at[0], [1] = start_at[1] }
  end
  for b in plan:beats() do
    local s = b[who]
    if s then
      if not (move and move.name == s.move and move.last_beat < s.move_beat) then
        close_move()
        move = { name = s.move, first = b.beat, start = { [0] = feet[0], [1] = feet[1] },
                 cur = { [0] = feet[0], [1] = feet[1] }, count = { [0] = 0, [1] = 0 }, placed = {} }
      end
      move.last_beat = s.move_beat
      local function put(step, time)
        if step.foot == 0 or step.foot == 1 then
          local f = step.foot
          move.cur[f] = from_relative(move.cur[1 - f], step.x, step.z, math.rad(step.rot))
          move.count[f] = move.count[f] + 1
          move.placed[#move.placed + 1] = { foot = f, k = move.count[f], raw = move.cur[f], beat = b.beat, time = time }
        end
      end
      put(s, song:time_at_beat(b.beat))
      -- The step on the "and" after the beat (a spin's, a chasse's): half way to the next beat.
      local half = b[who .. "_and"]
      if half then put(half, (song:time_at_beat(b.beat) + song:time_at_beat(b.beat + 1)) / 2) end
    end
  end
  close_move()
  return out
end
local function read_footplan_csv(path)
  local rows, header = {}, {}
  for line in io.lines(path) do
    local key, v = line:match("^# (%a+): (.*)$")
    if key then header[key] = v end
    if line:match("^%d") then
      local c = {}
      for field in line:gmatch("[^,]+") do c[#c + 1] = field end
      assert(#c == 16, path .. ": a row of " .. #c .. " columns: " .. line)
      rows[#rows + 1] = { beat = tonumber(c[1]), move = c[2], foot = c[3] == "left" and 0 or 1, touch_down = tonumber(c[6]),
                          x = tonumber(c[11]), z = tonumber(c[12]), yaw = math.rad(tonumber(c[13])) }
    end
  end
  return rows, header
end
local neutral = { leader = { { x = 0, z = -10, yaw = 0 }, { x = 0, z = 10, yaw = 0 } },
                  partner = { { x = 70, z = 10, yaw = math.pi }, { x = 70, z = -10, yaw = math.pi } } }
for _, who in ipairs { "leader", "partner" } do
  local rows, header = read_footplan_csv(out .. "/" .. who .. ".footplan.csv")
  assert(header.dancer == who, who .. ".footplan.csv: dancer " .. tostring(header.dancer))
  local want = expected_footprints(who, neutral[who][1], neutral[who][2])
  assert(#rows == #want and #rows > 100, ("%s: %d footprints in the CSV, %d computed"):format(who, #rows, #want))
  local worst = 0
  for i, w in ipairs(want) do
    local r = rows[i]
    local where = ("%s.footplan.csv row %d (beat %d)"):format(who, i, w.beat)
    assert(r.beat == w.beat and r.foot == w.foot, where .. ": beat " .. r.beat .. ", foot " .. r.foot)
    assert(math.abs(r.touch_down - w.time) <= 1e-5, ("%s: touch-down %.6f s, the beat is at %.6f s"):format(where, r.touch_down, w.time))
    local d = math.max(math.abs(r.x - w.x), math.abs(r.z - w.z))
    local dyaw = math.abs(wrap(r.yaw - w.yaw))
    assert(d <= 1e-4 and dyaw <= 1e-5, ("%s: (%.6f, %.6f, %.4f deg), computed (%.6f, %.6f, %.4f deg)"):format(
      where, r.x, r.z, math.deg(r.yaw), w.x, w.z, math.deg(w.yaw)))
    worst = math.max(worst, d)
  end
  print(("%s.footplan.csv: %d footprints as computed (within %.1g cm)"):format(who, #rows, worst))
end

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
  -- (The clavicles lean toward a partner nearly out of reach: reach with the body.)
  assert(hands.short_of_target <= 0.005 * hands.solved_arms, hands.short_of_target .. " arm solves short of their target")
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
