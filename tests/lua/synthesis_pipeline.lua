-- stepspace from danceplan to footplan to motion: the Lua API end to end, on the built-in steps.
-- Needs the midi and danceplan plug-ins (skipped when they are not built).
local stepspace = require "stepspace"
local ok_midi, midi = pcall(require, "midi")
local ok_plan, danceplan = pcall(require, "danceplan")
if not (ok_midi and ok_plan) then
  print("skipped: the midi and danceplan plug-ins are needed")
  os.exit(77)
end

local song = midi.load "media/songs/salsa.mid"
local plan = danceplan.generate { song = song, rules = danceplan.load_rules "media/salsa/rules.xml",
                                  moves = danceplan.load_moves "media/salsa/moves.xml", seed = 4 }

-- Footplans, one per dancer.
local fl, fp, drifts = stepspace.footplans(plan, song, { distance = 70, stance_ratio = 0.5 })
assert(tostring(fl):match("^duet.Footplan"), tostring(fl))
assert(fl:dancer() == "leader" and fp:dancer() == "partner")
assert(fl:size() > 20 and fp:size() > 20, fl:size())
local start = fp:start()
assert(math.abs(start.left.x - 70) < 1e-9 and math.abs(start.left.z - 10) < 1e-9, "the partner faces the leader at 70 cm")
local steps = fl:steps()
for i, s in ipairs(steps) do
  assert(s.foot == "left" or s.foot == "right")
  assert(s.start <= s.lift_off and s.lift_off <= s.touch_down and s.touch_down <= s["end"])
  -- on its beat, or on the "and" after it (the salsa's spins step there too)
  local beats = song:beats()
  local on_beat = math.abs(s.touch_down - beats[s.beat].time) < 1e-9
  local on_and = beats[s.beat + 1] and math.abs(s.touch_down - (beats[s.beat].time + beats[s.beat + 1].time) / 2) < 1e-6
  assert(on_beat or on_and, "touch-down on the beat or its \"and\"")
  if i > 1 then assert(s.touch_down > steps[i - 1].touch_down) end
end
for _, d in ipairs(drifts) do
  assert(d.dancer == "leader" or d.dancer == "partner")
  assert(d.corrected == true and d.degrees >= 0 and d.distance >= 0)
end

-- The CSV file, and back.
local dir = os.tmpname()
os.remove(dir)
assert(os.execute("mkdir -p " .. dir))
fl:save(dir .. "/leader.footplan.csv")
local back = stepspace.load_footplan(dir .. "/leader.footplan.csv")
assert(back:size() == fl:size() and back:dancer() == "leader")
assert(math.abs(back:steps()[5].f1.x - steps[5].f1.x) < 1e-5)

-- Synthesis on the built-in example steps.
local db = stepspace.database()
local leader, report = stepspace.synthesize(fl, db, { fps = 60, seed = 1 })
local partner = stepspace.synthesize(fp, db)
assert(tostring(leader):match("^duet.Motion"))
assert(math.abs(leader:fps() - 60) < 1e-9)
assert(report.steps == fl:size() and report.max_miss < 0.5, report.max_miss)
assert(#report.clips == fl:size())
leader:save_bvh(dir .. "/leader.bvh")
partner:save_bvh(dir .. "/partner.bvh")

-- Evaluation: the issue's goals.
local r = stepspace.evaluate { leader = leader, partner = partner, footplans = { fl, fp }, song = song }
for _, who in ipairs { "leader", "partner", "couple" } do
  local e = r[who]
  print(string.format("%-7s placement %.3g/%.3g cm, heading %.3g deg, slide %.3g cm, timing %.1f/%.1f ms (%d/%d within a frame)",
    who, e.placement_mean_cm, e.placement_max_cm, e.heading_error_max_deg, e.slide_mean_cm, e.timing_mean_ms,
    e.timing_max_ms, e.touchdowns_within_frame, e.steps))
  assert(e.touchdowns_within_frame == e.steps, who .. ": every touch-down within one frame of its beat")
  assert(e.placement_mean_cm <= 1 and e.placement_max_cm <= 3, who .. ": placement")
  assert(e.slide_mean_cm <= 0.5, who .. ": slide")
end
print(string.format("couple: trunks >= %.1f cm, legs >= %.1f cm, hips median %.1f cm (p5 %.1f), facing %.0f%%",
  r.couple.trunk_min_cm, r.couple.legs_min_cm, r.couple.hip_median_cm, r.couple.hip_p5_cm, 100 * r.couple.facing_fraction))
assert(r.couple.trunk_min_cm >= 20)
assert(r.couple.hip_median_cm > 55 and r.couple.hip_median_cm < 90)

-- A reference pair of clips (no footplans): the figures that can be measured.
local ref = stepspace.evaluate { leader = stepspace.load_bvh(dir .. "/leader.bvh"), partner = stepspace.load_bvh(dir .. "/partner.bvh"), song = song }
assert(ref.leader.placement_mean_cm == nil and ref.leader.stances > 0 and ref.couple.hip_median_cm)
assert(math.abs(ref.couple.hip_median_cm - r.couple.hip_median_cm) < 0.01, "the saved BVH dances the same")

-- Determinism: the same inputs, the same bytes.
local again = stepspace.synthesize(fl, db, { fps = 60, seed = 1 })
again:save_bvh(dir .. "/again.bvh")
local function slurp(p) local f = assert(io.open(p, "rb")); local s = f:read("a"); f:close(); return s end
assert(slurp(dir .. "/again.bvh") == slurp(dir .. "/leader.bvh"), "same inputs, same BVH bytes")

-- Errors name the argument and what was expected.
local ok, err = pcall(stepspace.synthesize, fl, db, { fsp = 30 })
assert(not ok and err:match("unknown option 'fsp'"), err)
ok, err = pcall(stepspace.footplans, plan, song, { stance_ratio = 2 })
assert(not ok and err:match("stance_ratio"), err)
ok, err = pcall(stepspace.synthesize, db, fl)
assert(not ok and err:match("duet.Footplan"), err)
ok, err = pcall(stepspace.evaluate, { partner = partner })
assert(not ok and err:match("leader"), err)

os.execute("rm -rf " .. dir)
print("ok")
