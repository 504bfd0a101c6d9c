-- scripts/naturalness.lua: how much a duet moves like real couples (issue 15's figures).
--
--   duet scripts/naturalness.lua --leader L.bvh --partner P.bvh --reference DIR [--pairs 01-08]
--   duet scripts/naturalness.lua --sample DIR --sample-pairs 01-04 --reference DIR --pairs 05-08
--
-- The reference is a folder of real couples: cmu_60_NN_salsa_leader.bvh with
-- cmu_61_NN_salsa_follower.bvh, paired by NN (--pairs picks some: "01-04", "1,3,5"). --sample
-- measures real couples instead of one duet (the real-vs-real baseline). Prints the couple
-- figures (both dancers pooled) and each dancer's, as stepspace.naturalness computes them.
local options = require "duet.options"
local specs = {
  { "leader", nil, "the leader's BVH clip", type = "string" },
  { "partner", nil, "the partner's BVH clip", type = "string" },
  { "reference", nil, "a folder of real couples (cmu_60_NN_salsa_leader.bvh / cmu_61_NN_salsa_follower.bvh)", type = "string" },
  { "pairs", "", "the reference pairs to use, e.g. 01-08 or 1,3,5 (default: all)", type = "string" },
  { "sample", nil, "measure real couples from this folder instead of --leader/--partner", type = "string" },
  { "sample-pairs", "", "the sample pairs (as --pairs)", type = "string" },
}

local function fail(message)
  io.stderr:write("duet: ", message, "\n")
  os.exit(2, true)
end

-- "01-04" / "1,3,5" -> set of pair numbers; "" -> nil (all).
local function parse_pairs(text, option)
  if text == "" then return nil end
  local set = {}
  for part in text:gmatch("[^,]+") do
    local a, b = part:match("^%s*(%d+)%s*%-%s*(%d+)%s*$")
    if a then
      for n = tonumber(a), tonumber(b) do set[n] = true end
    elseif part:match("^%s*%d+%s*$") then
      set[tonumber(part)] = true
    else
      fail(("--%s %s: expected pair numbers like 01-04 or 1,3,5"):format(option, text))
    end
  end
  return set
end

-- The couples of a folder (duet.naturalness), or the usage failure.
local function couples(dir, wanted, option)
  local list, numbers = require("duet.naturalness").couples(dir, wanted)
  if not list then fail(("--%s %s"):format(option, numbers)) end
  return list, numbers
end

local rows = {
  { "fid_k", "FID_k, kinetic features" },
  { "fid_g", "FID_g, bone directions" },
  { "fid_i", "FID_i, couple interaction" },
  { "landing_vertical_cm_s", "landing speed vertical (cm/s, median)" },
  { "landing_horizontal_cm_s", "landing speed horizontal (cm/s, median)" },
  { "touchdowns", "touch-downs" },
  { "hips_range_per_step_cm", "hips up-down range per step (cm)" },
  { "foot_pitch_amp_deg", "heel-toe roll, foot pitch amplitude (deg)" },
  { "trunk_tilt_forward_deg", "trunk tilt amplitude forward (deg)" },
  { "trunk_tilt_side_deg", "trunk tilt amplitude side (deg)" },
  { "elbow_locked_fraction", "elbows locked straight (> 170 deg), share", percent = true },
  { "wrist_speed_cm_s", "wrist speed relative to the chest (cm/s)" },
  { "copied_snippet_fraction", "0.4 s snippets with a copy (< 1 cm RMS)", percent = true },
  { "mirror_rms_cm", "partner vs mirrored leader (RMS cm)" },
  { "hips_accel_p99_cm_s2", "hips acceleration p99, low-passed (cm/s^2)" },
  { "accel_spike_fraction", "frames with a joint over 2x the real p99", percent = true },
  { "hip_distance_std_cm", "hip-to-hip distance std within 2 s (cm)" },
  { "windows", "2 s windows" },
}

local function cell(t, row)
  local v = t[row[1]]
  if v == nil then return "-" end
  if row.percent then return ("%.2f %%"):format(100 * v) end
  if math.type(v) == "integer" then return tostring(v) end
  return ("%.2f"):format(v)
end

options.main(arg, specs, "scripts/naturalness.lua", function(o)
  if not o.reference then fail("--reference DIR is needed\n" .. options.help(specs, "scripts/naturalness.lua")) end
  if o.sample and (o.leader or o.partner) then fail("--sample goes without --leader and --partner") end
  if not o.sample and not (o.leader and o.partner) then fail("--leader and --partner (or --sample DIR) are needed") end
  local stepspace = require "stepspace"
  local reference, ref_numbers = couples(o.reference, parse_pairs(o.pairs, "pairs"), "reference")
  local args = { reference = reference }
  local what
  if o.sample then
    local numbers
    args.couples, numbers = couples(o.sample, parse_pairs(o["sample-pairs"], "sample-pairs"), "sample")
    what = "couples " .. table.concat(numbers, ",") .. " of " .. o.sample
  else
    args.leader, args.partner = stepspace.load_bvh(o.leader), stepspace.load_bvh(o.partner)
    what = o.leader .. " + " .. o.partner
  end
  local clock = os.clock()
  local r = stepspace.naturalness(args)
  print(("naturalness of %s against reference couples %s of %s (%d windows), %.2f s"):format(what, table.concat(ref_numbers, ","),
    o.reference, r.reference_windows, os.clock() - clock))
  print(("  %-46s %12s %12s %12s"):format("measure", "couple", "leader", "partner"))
  for _, row in ipairs(rows) do
    print(("  %-46s %12s %12s %12s"):format(row[2], cell(r.couple, row), cell(r.leader, row), cell(r.partner, row)))
  end
end)
