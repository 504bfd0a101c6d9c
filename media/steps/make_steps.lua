-- Makes the built-in example steps (media/steps/*.bvh) with the project's procedural step model.
--
--   build/bin/duet media/steps/make_steps.lua [output folder]     (default: media/steps)
--
-- The clips are the leader moves of the salsa moves file (Mambo, Rumba, Cumbia, Diagonal, Pasito,
-- TurnRight) danced by stepspace's procedural model (plugins/stepspace/motion/procedural_steps.cpp) on
-- a skeleton with the CMU joint names and channel layout, 30 fps: by the leader (mambo_leader.bvh)
-- and in the follower's own style (mambo_follower.bvh), two takes each (mambo_leader_2.bvh), 24
-- clips. "leader" / "follower" in the names let the synthesis give each dancer her own. Two
-- decimals keep the files small (about 60 KB each) and world positions within 0.02 cm.
-- Deterministic: running it again writes the same bytes.
local stepspace = require "stepspace"

local out = arg and arg[1] or "media/steps"
local total = 0
for _, clip in ipairs(stepspace.procedural_clips()) do
  local path = out .. "/" .. clip.name .. ".bvh"
  clip.motion:save_bvh(path, { decimals = 2 })
  local f = assert(io.open(path, "rb"))
  local size = f:seek("end")
  f:close()
  total = total + size
  print(string.format("%-28s %4d frames  %6d bytes", path, clip.motion:frames(), size))
end
print(string.format("total %d bytes", total))
