-- duet.options: parsing, defaults, flags, and the usage errors scripts exit 2 with.
local options = require "duet.options"
local specs = {
  { "song", "media/songs/salsa.mid", "the song" },
  { "seed", 7, "random seed", type = "integer" },
  { "gain", 0.5, "a number", type = "number" },
  { "view", false, "open the window" },
  { "video", true, "render the video" },
}

local v = options.parse({}, specs)
assert(v.song == "media/songs/salsa.mid" and v.seed == 7 and v.view == false and v.video == true)

v = options.parse({ "--seed", "42", "--view", "--no-video", "--song", "x.mid", "--gain", "1.5" }, specs)
assert(v.seed == 42 and math.type(v.seed) == "integer")
assert(v.view == true and v.video == false and v.song == "x.mid" and v.gain == 1.5)

local function usage(args)
  local ok, e = pcall(options.parse, args, specs)
  assert(not ok and getmetatable(e) == options.UsageError, "expected a usage error")
  return tostring(e)
end
assert(usage { "--sead", "3" } == "unknown option '--sead'; did you mean '--seed'?")
assert(usage { "--vidoe" } == "unknown option '--vidoe'; did you mean '--video'?")
assert(usage { "--tempo", "3" } == "unknown option '--tempo'; expected one of: --song, --seed, --gain, --view, --video")
assert(usage { "--seed", "x" } == "--seed: an integer expected, got 'x'")
assert(usage { "--seed" } == "--seed needs a value")
assert(usage { "stray" }:find("unknown option 'stray'", 1, true))
assert(options.help(specs, "salsa.lua"):find("--seed INTEGER", 1, true))
print("options: ok")
