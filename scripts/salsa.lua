-- scripts/salsa.lua: the main job — from a song to a finished duet.
--
--   duet scripts/salsa.lua [--song F] [--rules F] [--moves F] [--seed N] [--mocap DIR]
--                          [--reference DIR] [--out DIR] [--view] [--no-video]
--
-- Loads the song, generates the danceplan, writes out/danceplan.xml and its chart, converts it
-- to footplans, synthesizes both dancers (from the built-in example steps, or the BVH clips in
-- --mocap), joins their hands, writes out/leader.bvh and out/partner.bvh, renders out/duet.mp4
-- with the music (or opens the window with --view), and writes out/report.md (with a Naturalness
-- section against the real couples of --reference, default the --mocap folder, when it has any).
-- A mistake in the command line or an input file (a missing or unreadable song, rules or moves,
-- an --out that cannot be a folder, an unknown option): one line, exit status 2, nothing written.
local options = require "duet.options"
local pipeline = require "duet.pipeline"
local report = require "duet.report"

local d = pipeline.defaults()
local specs = {
  { "song", d.song, "the song (MIDI, or WAV/FLAC/OGG/MP3)" },
  { "rules", d.rules, "the rules file" },
  { "moves", d.moves, "the moves file" },
  { "seed", d.seed, "random seed of the danceplan", type = "integer" },
  { "mocap", nil, "a folder of BVH clips to take the example steps from", type = "string" },
  { "reference", nil, "a folder of real couples for the report's Naturalness section (default: --mocap)", type = "string" },
  { "out", d.out, "the folder for the results" },
  { "view", false, "open the window instead of rendering the video" },
  { "video", true, "render out/duet.mp4 (--no-video skips it)" },
}

-- A mistake in what the user gave: one line and exit status 2 (the traceback too under
-- DUET_LOG=debug, for a bug report). Errors after the inputs are loaded are duet's own: they
-- propagate, and the host prints them with their traceback and exits 1 (host/app/main.cpp).
local function usage_failure(lines, traceback)
  io.stderr:write("duet: ", table.concat(lines, "\nduet: "), "\n")
  if traceback and os.getenv("DUET_LOG") == "debug" then io.stderr:write(traceback, "\n") end
  os.exit(2, true)
end

local function first_line(message)
  return (tostring(message):match("^[^\n]*"))
end

options.main(arg, specs, "scripts/salsa.lua", function(opts)
  for k, v in pairs(d) do
    if opts[k] == nil then opts[k] = v end
  end
  -- The Naturalness section's real couples: --reference (which must have some), else --mocap's, if any.
  opts.reference_given = opts.reference ~= nil
  if opts.reference == nil then opts.reference = opts.mocap end
  local problems = pipeline.check_inputs(opts)
  if #problems > 0 then usage_failure(problems) end
  local traceback
  local ok, inputs = xpcall(pipeline.load_inputs, function(e)
    traceback = debug.traceback(tostring(e), 2)
    return e
  end, opts)
  if not ok then usage_failure({ first_line(inputs) }, traceback) end
  local results = pipeline.run(opts, nil, inputs)
  print(report.summary(results))
end)
