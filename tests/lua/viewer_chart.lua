-- viewer.chart: a plan's footprints as SVG and PNG, and the formats it refuses. The plan is
-- generated from the project's salsa files (media/salsa), so no ../shared is needed; without the
-- danceplan plug-in the script is reported skipped (exit 77), never passed.
local viewer = require "viewer"
local have_dp, danceplan = pcall(require, "danceplan")
if not have_dp then
  print("viewer_chart: skipped: the danceplan plug-in is not built")
  os.exit(77)
end

local tmp = os.getenv("TMPDIR") or "/tmp"
local dir = tmp .. "/duet-lua-chart-" .. tostring(os.time()) .. "-" .. tostring(math.random(1e6))
assert(os.execute("mkdir -p '" .. dir .. "'"))
local function contains(s, part) return s:find(part, 1, true) ~= nil end
local function read(path)
  local f = assert(io.open(path, "rb")); local s = f:read("a"); f:close(); return s
end

local plan = danceplan.generate{song = {bpm = 180, beats = 64}, rules = danceplan.load_rules "media/salsa/rules.xml",
                                moves = danceplan.load_moves "media/salsa/moves.xml", seed = 7}
local n = viewer.chart(plan, dir .. "/plan.svg")
local svg = read(dir .. "/plan.svg")
local steps = select(2, svg:gsub('class="step"', ""))
assert(n > 0 and steps == n, ("chart: %d footprints, %d in the SVG"):format(n, steps))
local png_n, files = viewer.chart(plan, dir .. "/plan.png")
assert(png_n == n)
-- The files written: a plan that fits one page is the one PNG (plugins/viewer/chart.h).
assert(#files == 1 and files[1] == dir .. "/plan.png", table.concat(files, ", "))
assert(read(dir .. "/plan.png"):sub(2, 4) == "PNG")
local ok, err = pcall(viewer.chart, plan, dir .. "/plan.pdf")
assert(not ok and contains(err, ".svg, .png"), err)
os.execute("rm -rf '" .. dir .. "'")
print(("viewer_chart: ok (%d footprints)"):format(n))
