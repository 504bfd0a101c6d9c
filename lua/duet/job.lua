-- duet.job: the main job's command line — its options and the run around duet.pipeline — shared
-- by scripts/salsa.lua (the default dance) and scripts/dance.lua (any dance in media/).
--
--   local job = require "duet.job"
--   job.main(arg, "scripts/salsa.lua", job.specs(pipeline.defaults()))
--
-- A mistake in the command line or an input file (a missing or unreadable song, rules or moves,
-- an --out that cannot be a folder, an unknown option, a song too short for the first move, a
-- meter that does not fit under --strict): one line, exit status 2, nothing written.
local options = require "duet.options"
local pipeline = require "duet.pipeline"
local report = require "duet.report"

local M = {}

-- The main job's options, with the defaults `d` (pipeline.defaults()).
function M.specs(d)
  return {
    { "song", d.song, "the song (MIDI, or WAV/FLAC/OGG/MP3)" },
    { "rules", d.rules, "the rules file" },
    { "moves", d.moves, "the moves file" },
    { "seed", d.seed, "random seed of the danceplan", type = "integer" },
    { "mocap", nil, "a folder of BVH clips to take the example steps from", type = "string" },
    { "reference", nil, "a folder of real couples for the report's Naturalness section (default: --mocap)", type = "string" },
    { "out", d.out, "the folder for the results" },
    { "view", false, "open the window instead of rendering the video" },
    { "video", true, "render out/duet.mp4 (--no-video skips it)" },
    { "bpm", nil, "a steady song's tempo, for the beat tracker to follow", type = "number" },
    { "min-bpm", nil, "slowest tempo to dance at (default: the dance's Tempo)", type = "number" },
    { "max-bpm", nil, "fastest tempo to dance at (default: the dance's Tempo)", type = "number" },
    { "strict", false, "refuse a song whose meter does not fit the dance" },
  }
end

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

-- Parses `args` against `specs`, then checks and loads every input and runs the pipeline.
-- `resolve(opts)` (optional) may fill options from others before the checks (dance.lua's
-- --dance); it returns a list of problems, empty when all is well.
function M.main(args, program, specs, resolve)
  local d = pipeline.defaults()
  options.main(args, specs, program, function(opts)
    opts.min_bpm, opts.max_bpm = opts["min-bpm"], opts["max-bpm"]
    local problems = resolve and resolve(opts) or {}
    if #problems > 0 then usage_failure(problems) end
    for k, v in pairs(d) do
      if opts[k] == nil then opts[k] = v end
    end
    -- The Naturalness section's real couples: --reference (which must have some), else --mocap's, if any.
    opts.reference_given = opts.reference ~= nil
    if opts.reference == nil then opts.reference = opts.mocap end
    problems = pipeline.check_inputs(opts)
    if #problems > 0 then usage_failure(problems) end
    local traceback
    local ok, inputs = xpcall(pipeline.load_inputs, function(e)
      traceback = debug.traceback(tostring(e), 2)
      return e
    end, opts)
    if not ok then usage_failure({ first_line(inputs) }, traceback) end
    for _, w in ipairs(inputs.music.warnings) do io.stderr:write("duet: warning: ", w, "\n") end
    local results = pipeline.run(opts, nil, inputs)
    print(report.summary(results))
  end)
end

return M
