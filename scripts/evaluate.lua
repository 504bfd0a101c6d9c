-- scripts/evaluate.lua: the evaluation of any two BVH clips, with a plan and a song.
--
--   duet scripts/evaluate.lua --leader L.bvh --partner P.bvh [--plan danceplan.xml] [--song S.mid]
--
-- With a plan and a song, the clips are measured against the plan's footplans (placement,
-- slide, timing); without them, only what the clips themselves show (slide of planted feet,
-- root drift, the couple's clearance and hip-to-hip distance). The CMU salsa pairs, for example:
--   duet scripts/evaluate.lua --leader ../shared/mocap/cmu_60_02_salsa_leader.bvh \
--                             --partner ../shared/mocap/cmu_61_02_salsa_follower.bvh
local options = require "duet.options"
local specs = {
  { "leader", nil, "the leader's BVH clip", type = "string" },
  { "partner", nil, "the partner's BVH clip", type = "string" },
  { "plan", nil, "a danceplan to measure the clips against (needs --song)", type = "string" },
  { "song", nil, "the song of the plan", type = "string" },
}

local function show(name, t, keys)
  print(name)
  for _, k in ipairs(keys) do
    if t[k] ~= nil then print(("  %-26s %s"):format(k, type(t[k]) == "number" and ("%.3f"):format(t[k]) or tostring(t[k]))) end
  end
end

options.main(arg, specs, "scripts/evaluate.lua", function(o)
  if not (o.leader and o.partner) then
    io.stderr:write("duet: --leader and --partner are both needed\n", options.help(specs, "scripts/evaluate.lua"), "\n")
    os.exit(2, true)
  end
  if (o.plan == nil) ~= (o.song == nil) then
    io.stderr:write("duet: --plan and --song go together\n")
    os.exit(2, true)
  end
  local stepspace = require "stepspace"
  local args = { leader = stepspace.load_bvh(o.leader), partner = stepspace.load_bvh(o.partner) }
  if o.plan then
    args.song = require("midi").load(o.song)
    local plan = require("danceplan").load(o.plan)
    local fl, fp = stepspace.footplans(plan, args.song)
    args.footplans = { fl, fp }
  end
  local r = stepspace.evaluate(args)
  local per_dancer = { "steps", "stances", "touchdowns_within_frame", "timing_mean_ms", "timing_max_ms", "placement_mean_cm",
                       "placement_max_cm", "heading_error_max_deg", "slide_mean_cm", "slide_max_cm", "root_drift_cm",
                       "root_wander_cm" }
  show("leader", r.leader, per_dancer)
  show("partner", r.partner, per_dancer)
  show("couple", r.couple, { "trunk_min_cm", "legs_min_cm", "hip_median_cm", "hip_p5_cm", "hip_min_cm", "hip_max_cm",
                             "facing_fraction" })
end)
