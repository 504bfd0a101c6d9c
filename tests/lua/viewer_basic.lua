-- viewer: snapshot, frames, chart and the options' errors, through the real duet binary.
local viewer = require "viewer"

local tmp = os.getenv("TMPDIR") or "/tmp"
local dir = tmp .. "/duet-lua-viewer-" .. tostring(os.time()) .. "-" .. tostring(math.random(1e6))
assert(os.execute("mkdir -p '" .. dir .. "'"))

local function contains(s, part) return s:find(part, 1, true) ~= nil end
local function read(path)
  local f = assert(io.open(path, "rb")); local s = f:read("a"); f:close(); return s
end

-- Options are checked before anything is drawn.
local leader = viewer.mannequin{seconds = 1, fps = 30}
local partner = viewer.mannequin{dancer = "partner", seconds = 1, fps = 30}
assert(tostring(leader):find("duet.Motion"), tostring(leader))
local ok, err = pcall(viewer.render, {leader = leader, frames = dir .. "/f", fsp = 30})
assert(not ok and contains(err, "unknown option 'fsp'"), err)
ok, err = pcall(viewer.snapshot, {leader = 42, path = dir .. "/x.png"})
assert(not ok and contains(err, "duet.Motion"), err)
ok, err = pcall(viewer.render, {leader = leader, frames = dir .. "/f", size = {10}})
assert(not ok and contains(err, "size"), err)

-- The chart: tests/lua/viewer_chart.lua (it needs the danceplan plug-in).

-- Rendering needs an OpenGL context (EGL surfaceless or an X server): skip without one.
ok, err = pcall(viewer.snapshot, {leader = leader, partner = partner, time = 0.5, path = dir .. "/snap.png", size = {320, 180}})
if not ok and contains(err, "cannot create an OpenGL") then
  print("viewer_basic: skipped rendering: " .. err)
  os.exit(77)
end
assert(ok, err)
assert(read(dir .. "/snap.png"):sub(2, 4) == "PNG")
local r = viewer.render{leader = leader, partner = partner, frames = dir .. "/frames", size = {160, 90}, fps = 12, to = 0.5, quiet = true}
assert(r.frames == 6, r.frames)
assert(io.open(dir .. "/frames/frame_000006.png", "rb")):close()
assert(io.open(dir .. "/frames/frame_000007.png", "rb") == nil)
os.execute("rm -rf '" .. dir .. "'")
print("viewer_basic: ok (" .. r.context .. ")")
