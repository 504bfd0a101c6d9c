-- ik.solve_arm and ik.solve_leg from Lua: reach, clamping, swivel, limits, and argument errors.
local ik = require "ik"

local function dist(a, b) return math.sqrt((a[1]-b[1])^2 + (a[2]-b[2])^2 + (a[3]-b[3])^2) end

-- Reachable: the wrist lands on the target, the bones keep their lengths.
local s = {10, 140, -20}
for i = 1, 200 do
  local a = i * 0.37
  local t = {s[1] + 40 * math.cos(a), s[2] - 20 + 10 * math.sin(3 * a), s[3] + 40 * math.sin(a)}
  local r = ik.solve_arm{shoulder = s, target = t, upper = 30, lower = 27, swivel = 0.3}
  assert(r.reached, "reachable target not reached")
  assert(dist(r.wrist, t) < 1e-9, "wrist off target: " .. dist(r.wrist, t))
  assert(math.abs(dist(r.elbow, s) - 30) < 1e-9 and math.abs(dist(r.elbow, r.wrist) - 27) < 1e-9)
  -- The same pose from the elbow it produced (swivel round trip).
  local r2 = ik.solve_arm{shoulder = s, target = t, upper = 30, lower = 27, elbow = r.elbow}
  assert(math.abs(r2.swivel - r.swivel) < 1e-9)
end

-- Unreachable: the clamped point of the ray; with stretch it reaches.
local far = ik.solve_arm{shoulder = {0, 0, 0}, target = {100, 0, 0}, upper = 30, lower = 27}
assert(not far.reached and dist(far.wrist, {57, 0, 0}) < 1e-9)
local st = ik.solve_arm{shoulder = {0, 0, 0}, target = {60, 0, 0}, upper = 30, lower = 27, stretch = 1.1}
assert(st.reached and math.abs(st.stretch - 60 / 57) < 1e-12)

-- Limits: elbow flexion clamps the reach; shoulder limits move the swivel.
local lim = ik.solve_arm{target = {0, -56, 0}, upper = 30, lower = 27, limits = {elbow = {0.6, 2.5}}}
assert(math.abs(lim.flexion - 0.6) < 1e-12 and not lim.reached)
local sh = ik.solve_arm{target = {40, -20, 10}, upper = 30, lower = 27, swivel = 2.5,
                        limits = {shoulder = {z = {-2, 0.3}, y = {-1, 1}, x = {-0.5, 0.5}}}}
assert(sh.feasible and sh.reached)

-- Argument errors name the function and the option.
local function fails(f, pattern)
  local ok, err = pcall(f)
  assert(not ok, "expected an error matching " .. pattern)
  assert(tostring(err):find(pattern, 1, true), "unexpected message: " .. tostring(err))
end
fails(function() ik.solve_arm{target = {1, 2}, upper = 1, lower = 1} end, "option 'target'")
fails(function() ik.solve_arm{target = {1, 2, 3}, upper = 1} end, "'lower' is required")
fails(function() ik.solve_arm{target = {1, 2, 3}, upper = -1, lower = 1} end, "option 'upper'")
fails(function() ik.solve_arm{target = {1, 2, 3}, upper = 1, lower = 1, swivl = 0} end, "did you mean 'swivel'")
fails(function() ik.solve_arm{target = {1, 2, 3}, upper = 1, lower = 1, limits = {elbow = {2, 1}}} end, "limits.elbow")
fails(function() ik.hands{leader = 1, partner = 2} end, "option 'leader'")

-- Leg: the ankle reaches the target; the foot is flat when asked.
local leg = ik.solve_leg{hip = {0, 90, 0}, knee = {5, 50, 0}, ankle = {0, 10, 0}, target = {8, 14, 3},
                         toe = {15, 2, 0}, align_foot = true,
                         ankle_rotation = {math.cos(0.2), math.sin(0.2), 0, 0}}
assert(leg.reached and dist(leg.ankle, {8, 14, 3}) < 1e-9)
assert(math.abs(dist(leg.knee, {0, 90, 0}) - dist({5, 50, 0}, {0, 90, 0})) < 1e-9)
local q = leg.ankle_rotation  -- the foot's up axis (0, 1, 0) must be world up
local w, x, y, z = q[1], q[2], q[3], q[4]
local up = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)}
assert(dist(up, {0, 1, 0}) < 1e-12, "foot not flat")
fails(function() ik.solve_leg{hip = {0, 0, 0}, knee = {0, 0, 0}, ankle = {0, -1, 0}, target = {0, -1, 0}} end,
      "zero-length")
print("ik_solve: ok")
