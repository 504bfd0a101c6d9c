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

-- The chart needs a plan: the danceplan plug-in reads the thesis' appendix plan when present.
local have_dp, danceplan = pcall(require, "danceplan")
local fixture = "../shared/fixtures/seed/danceplan.xml"
local f = io.open(fixture, "rb")
if have_dp and f then
  f:close()
  local plan = danceplan.load(fixture)
  local n = viewer.chart(plan, dir .. "/plan.svg")
  local svg = read(dir .. "/plan.svg")
  local steps = select(2, svg:gsub('class="step"', ""))
  assert(n > 0 and steps == n, ("chart: %d footprints, %d in the SVG"):format(n, steps))
  local png_n, files = viewer.chart(plan, dir .. "/plan.png")
  assert(png_n == n)
  -- The files written: a plan that fits one page is the one PNG (chart.h).
  assert(#files == 1 and files[1] == dir .. "/plan.png", table.concat(files, ", "))
  assert(read(dir .. "/plan.png"):sub(2, 4) == "PNG")
  ok, err = pcall(viewer.chart, plan, dir .. "/plan.pdf")
  assert(not ok and contains(err, ".svg, .png"), err)
else
  print("viewer_basic: chart part skipped (no danceplan plug-in or no ../shared fixture)")
end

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
