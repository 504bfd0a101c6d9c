-- stepspace.naturalness from Lua: a built-in clip pair against itself gives FIDs near 0 and the
-- figures under their snake_case names; bad arguments fail with messages that name them.
local stepspace = require "stepspace"

local clips = stepspace.procedural_clips()
local long
for _, c in ipairs(clips) do
  if c.motion:duration() >= 2.5 and (not long or c.motion:duration() > long:duration()) then long = c.motion end
end
assert(long, "a built-in clip of at least 2.5 s")

local r = stepspace.naturalness{ leader = long, partner = long, reference = { { leader = long, partner = long } } }
for _, key in ipairs { "fid_k", "fid_g", "fid_i" } do
  assert(math.abs(r.couple[key]) < 1e-3, key .. " of a duet against itself: " .. tostring(r.couple[key]))
end
assert(r.couple.mirror_rms_cm < 1e-3, "a copy is one of the 8 transforms: " .. r.couple.mirror_rms_cm)
assert(r.couple.windows == 2 * r.leader.windows and r.leader.windows > 0)
assert(r.leader.fid_i == nil and r.leader.mirror_rms_cm == nil, "couple-only figures stay out of the dancers' tables")
for _, key in ipairs { "elbow_locked_fraction", "wrist_speed_cm_s", "copied_snippet_fraction", "hips_accel_p99_cm_s2",
                       "accel_spike_fraction", "trunk_tilt_forward_deg", "foot_pitch_amp_deg", "hip_distance_std_cm" } do
  assert(type(r.couple[key]) == "number", key .. " is measured")
end
local pooled = stepspace.naturalness{ couples = { { leader = long, partner = long }, { leader = long, partner = long } },
                                      reference = { { leader = long, partner = long } } }
assert(pooled.couple.windows == 2 * r.couple.windows)

local function fails(args, pattern)
  local ok, err = pcall(stepspace.naturalness, args)
  assert(not ok, "expected an error matching " .. pattern)
  assert(tostring(err):find(pattern, 1, true), ("'%s' does not mention '%s'"):format(tostring(err), pattern))
end
fails({ leader = long, reference = { { leader = long, partner = long } } }, "partner")
fails({ leader = long, partner = long }, "reference")
fails({ leader = long, partner = long, reference = {} }, "at least one couple")
fails({ leader = long, partner = long, reference = { { leader = long } } }, "reference")
fails({ leader = long, partner = "x", reference = { { leader = long, partner = long } } }, "duet.Motion")
fails({ leader = long, partner = long, refrence = {} }, "refrence")
-- Shorter than one 2 s window: said so (the clip saved and cut to its first 90 frames, 1.5 s).
local short_path = os.tmpname()
long:save_bvh(short_path)
local text = io.open(short_path):read("a")
local header, frames = text:match("^(.-MOTION\n)Frames:%s*(%d+)")
local rows = {}
for line in text:match("Frame Time:[^\n]*\n(.*)$"):gmatch("[^\n]+") do
  if #rows < 90 then rows[#rows + 1] = line end
end
local f = io.open(short_path, "w")
f:write(header, "Frames: 90\nFrame Time: 0.0166667\n", table.concat(rows, "\n"), "\n")
f:close()
local short = stepspace.load_bvh(short_path)
os.remove(short_path)
assert(short:frames() == 90 and tonumber(frames) > 90)
fails({ leader = short, partner = long, reference = { { leader = long, partner = long } } }, "one 2 s window")
print("ok")
