-- duet.naturalness: issue 15's naturalness figures of a duet against a folder of real couples,
-- and their section of the report.
--
--   local naturalness = require "duet.naturalness"
--   local list, numbers = naturalness.couples(dir)          -- nil, message when there are none
--   local r = naturalness.measure(leader, partner, list)    -- stepspace.naturalness's result
--   naturalness.markdown(w, r, numbers, dir)                -- lines of report.md through w
--
-- A folder's couples are cmu_60_NN_salsa_leader.bvh with cmu_61_NN_salsa_follower.bvh, paired by NN.
local M = {}

-- The couples of `dir` (`wanted`: a set of pair numbers, nil for all) loaded, and their numbers;
-- nil and a message when the folder has none.
function M.couples(dir, wanted)
  local pipeline = require "duet.pipeline"
  local leaders, followers = {}, {}
  for _, path in ipairs(pipeline.mocap_files(dir)) do
    local name = path:match("([^/]+)$")
    local n = name:match("^cmu_60_(%d+)_salsa_leader%.bvh$")
    if n then leaders[tonumber(n)] = path end
    n = name:match("^cmu_61_(%d+)_salsa_follower%.bvh$")
    if n then followers[tonumber(n)] = path end
  end
  local numbers = {}
  for n in pairs(leaders) do
    if followers[n] and (not wanted or wanted[n]) then numbers[#numbers + 1] = n end
  end
  table.sort(numbers)
  if #numbers == 0 then
    return nil, ("%s: no couples cmu_60_NN_salsa_leader.bvh / cmu_61_NN_salsa_follower.bvh there"):format(dir)
  end
  local stepspace = require "stepspace"
  local list = {}
  for _, n in ipairs(numbers) do
    list[#list + 1] = { leader = stepspace.load_bvh(leaders[n]), partner = stepspace.load_bvh(followers[n]), number = n }
  end
  return list, numbers
end

function M.measure(leader, partner, reference)
  return require("stepspace").naturalness { leader = leader, partner = partner, reference = reference }
end

-- Issue 15's goals: {key, label, goal text, test, percent?}; real couples' figures from its table.
M.goals = {
  { "fid_k", "FID_k, kinetic features", "≤ 30", function(v) return v <= 30 end, real = "13" },
  { "fid_g", "FID_g, bone directions", "≤ 30", function(v) return v <= 30 end, real = "18" },
  { "fid_i", "FID_i, couple interaction", "≤ 2.5", function(v) return v <= 2.5 end, real = "1.3" },
  { "landing_vertical_cm_s", "landing speed, vertical (cm/s, median)", "≤ 25", function(v) return v <= 25 end, real = "13" },
  { "landing_horizontal_cm_s", "landing speed, horizontal (cm/s, median)", "≤ 35", function(v) return v <= 35 end, real = "24" },
  { "hips_range_per_step_cm", "hips up-down range per step (cm)", "1.2–3.5", function(v) return v >= 1.2 and v <= 3.5 end, real = "2.1" },
  { "foot_pitch_amp_deg", "heel-toe roll (°)", "≥ 12", function(v) return v >= 12 end, real = "20" },
  { "trunk_tilt_forward_deg", "trunk tilt forward (°)", "", nil, real = "3.9" },
  { "trunk_tilt_side_deg", "trunk tilt side (°)", "", nil, real = "4.2" },
  { "elbow_locked_fraction", "elbows locked straight (> 170°)", "≤ 5 %", function(v) return v <= 0.05 end, percent = true, real = "0 %" },
  { "wrist_speed_cm_s", "wrist speed relative to the chest (cm/s)", "≥ 30", function(v) return v >= 30 end, real = "58" },
  { "copied_snippet_fraction", "0.4 s snippets with a copy (< 1 cm RMS)", "≤ 5 %", function(v) return v <= 0.05 end, percent = true, real = "0.7 %" },
  { "mirror_rms_cm", "partner vs mirrored leader (RMS cm)", "≥ 10", function(v) return v >= 10 end, real = "17" },
  { "hips_accel_p99_cm_s2", "hips acceleration p99, low-passed (cm/s²)", "≤ 1050", function(v) return v <= 1050 end, real = "690" },
  { "accel_spike_fraction", "frames with a joint over 2× the real p99", "≤ 2 %", function(v) return v <= 0.02 end, percent = true, real = "0.5 %" },
  { "hip_distance_std_cm", "hip-to-hip distance std within 2 s (cm)", "", nil, real = "12.4" },
}

local function cell(v, percent)
  if v == nil then return "–" end
  if percent then return ("%.1f %%"):format(100 * v) end
  return ("%.2f"):format(v)
end

-- The report's Naturalness section, written line by line through `w`.
function M.markdown(w, r, numbers, dir)
  w("## Naturalness")
  w()
  w(("Against the real couples %s of `%s` (%d windows; issue 15's definitions, `stepspace.naturalness`). Couple figures pool both dancers; \"real\" is real couples against the reference, from the issue.")
    :format(table.concat(numbers, ", "), dir, r.reference_windows or 0))
  w()
  w("| measure | couple | leader | partner | real | goal | met |")
  w("|---|---|---|---|---|---|---|")
  for _, g in ipairs(M.goals) do
    local v = r.couple[g[1]]
    local met = ""
    if g[4] then met = (v ~= nil and g[4](v)) and "yes" or "**no**" end
    w(("| %s | %s | %s | %s | %s | %s | %s |"):format(g[2], cell(v, g.percent), cell(r.leader[g[1]], g.percent),
      cell(r.partner[g[1]], g.percent), g.real, g[3], met))
  end
  w()
end

return M
