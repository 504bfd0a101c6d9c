-- The main job's window (--view): Regenerate makes a new duet from the run's own inputs and
-- options, and the window opens with it and the plan's seed (headless under xvfb-run; the
-- window part is skipped without a display).
local pipeline = require "duet.pipeline"
local ok_plugins = pcall(require, "midi") and pcall(require, "danceplan") and pcall(require, "stepspace")
if not ok_plugins then
  print("pipeline_view: skipped: the midi, danceplan and stepspace plug-ins are needed")
  os.exit(77)
end

local opts = pipeline.defaults()
local inputs = pipeline.load_inputs(opts)
local r = { song = inputs.song, rules = inputs.rules, moves = inputs.moves, db = inputs.db }
local regenerate = pipeline.regenerator(r, opts)

-- Seed 8 gives seed 8's plan, the same one the main job makes with --seed 8.
local leader, partner, plan, footplans = regenerate(8, true)
assert(tostring(leader):find("duet.Motion") and tostring(partner):find("duet.Motion"))
local expected = pipeline.plan { song = r.song, rules = r.rules, moves = r.moves, seed = 8 }
assert(plan:xml() == expected:xml(), "regenerate(8) is not the plan of seed 8")
local seed7 = pipeline.plan { song = r.song, rules = r.rules, moves = r.moves, seed = 7 }
assert(plan:xml() ~= seed7:xml(), "seeds 7 and 8 gave the same plan")
assert(#footplans == 2 and footplans[1]:dancer() == "leader" and footplans[2]:dancer() == "partner")
assert(math.abs(leader:duration() - r.song.duration) < 1,
       ("leader %.2f s, song %.2f s"):format(leader:duration(), r.song.duration))
-- Without IK the hands are left where synthesis put them: another motion than with IK.
local function bvh(motion)
  local path = os.tmpname()
  motion:save_bvh(path)
  local f = assert(io.open(path, "rb"))
  local text = f:read("a")
  f:close()
  os.remove(path)
  return text
end
local plain = regenerate(8, false)
assert(bvh(plain) ~= bvh(leader), "ik = false changed nothing")

-- The window: opened with the regenerate callback and the seed, closed after a moment.
local viewer = require "viewer"
local ok, err = pcall(viewer.show, { leader = leader, partner = partner, plan = plan, song = r.song,
                                     footplans = footplans, seed = 8, regenerate = regenerate,
                                     music = false, close_after = 0.3, size = { 320, 180 } })
if not ok and (tostring(err):find("window", 1, true) or tostring(err):find("OpenGL", 1, true)) then
  print("pipeline_view: window part skipped: " .. tostring(err))
  os.exit(77)
end
assert(ok, err)
print("pipeline_view: ok")
