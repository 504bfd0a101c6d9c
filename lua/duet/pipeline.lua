-- duet.pipeline: the main job's stages as plain functions, for scripts to reuse.
--
--   local pipeline = require "duet.pipeline"
--   local song = pipeline.load_song "media/songs/salsa.mid"
--   local plan = pipeline.plan { song = song, seed = 7 }
--   local fl, fp = pipeline.footplans(plan, song)
--   local leader, partner = pipeline.synthesize(fl, fp, pipeline.database())
--   pipeline.join_hands(leader, partner, plan)
--
-- pipeline.run(options) does all of it and writes the outputs (see scripts/salsa.lua).
-- Each stage takes plain values and returns plain values; none keeps state between calls.
local M = {}

-- The defaults of the main job, with the built-in media relative to the working folder (or,
-- when that has no media/, to the installed share/duet folder).
function M.defaults()
  local root = "."
  local f = io.open("media/songs/salsa.mid", "rb")
  if f then f:close() else root = duet.share_dir end
  return {
    song = root .. "/media/songs/salsa.mid",
    rules = root .. "/media/salsa/rules.xml",
    moves = root .. "/media/salsa/moves.xml",
    seed = 7,
    mocap = nil,          -- a folder of BVH clips; nil for the built-in example steps
    out = "out",
    fps = 60,             -- synthesis frame rate
    video_fps = 30,
    size = { 1280, 720 },
    distance = 70,        -- cm between the partners at the start
    stance_ratio = 0.5,
    blend = 0.2,          -- hand IK blend window (s)
    video = true,
    view = false,
  }
end

-- Whether `path` can be opened for reading (scripts/dance.lua asks it too).
function M.exists(path)
  local f = io.open(path, "rb")
  if f then f:close() return true end
  return false
end
local exists = M.exists

-- The nearest folder above `path` that exists ("." for a relative path with none).
local function existing_parent(path)
  local p = path:gsub("/+$", "")
  repeat
    local up = p:match("^(.*)/[^/]*$")
    if not up then return "." end
    p = up == "" and "/" or up
  until p == "/" or duet.path_kind(p)
  return p
end

-- Why `dir` cannot take the outputs, or nil: it must be a writable folder, or be creatable in
-- the nearest existing folder above it.
function M.output_dir_problem(dir)
  local kind, writable = duet.path_kind(dir)
  if kind == "directory" then
    return not writable and ("--out %s: the folder is not writable"):format(dir) or nil
  elseif kind then
    return ("--out %s: a %s is there, not a folder"):format(dir, kind == "file" and "file" or "special file")
  end
  local parent = existing_parent(dir)
  local parent_kind, parent_writable = duet.path_kind(parent)
  if parent_kind ~= "directory" then
    return ("--out %s: cannot make the folder: %s is not a folder"):format(dir, parent)
  elseif not parent_writable then
    return ("--out %s: cannot make the folder: %s is not writable"):format(dir, parent)
  end
  return nil
end

-- Checks that every input named by `opts` exists and that the output folder can take the
-- results, before anything is read or written; returns a list of problems (empty when all is
-- well).
function M.check_inputs(opts)
  local problems = {}
  for _, key in ipairs { "song", "rules", "moves" } do
    if not exists(opts[key]) then
      problems[#problems + 1] = ("--%s %s: no such file"):format(key, opts[key])
    end
  end
  if opts.mocap and #M.mocap_files(opts.mocap) == 0 then
    problems[#problems + 1] = ("--mocap %s: no .bvh files there"):format(opts.mocap)
  end
  if opts.reference_given then
    local names = table.concat(M.mocap_files(opts.reference), "\n")
    if not (names:find("cmu_60_%d+_salsa_leader%.bvh") and names:find("cmu_61_%d+_salsa_follower%.bvh")) then
      problems[#problems + 1] = ("--reference %s: no couples cmu_60_NN_salsa_leader.bvh / cmu_61_NN_salsa_follower.bvh there")
        :format(opts.reference)
    end
  end
  if opts.out then problems[#problems + 1] = M.output_dir_problem(opts.out) end
  -- GLFW needs a display for the window: without one, --view would fail after all the work.
  local function set(name) return (os.getenv(name) or "") ~= "" end
  if opts.view and not (set "DISPLAY" or set "WAYLAND_DISPLAY") then
    problems[#problems + 1] = "--view: no display to open the window on (DISPLAY is not set; try xvfb-run, or leave --view out)"
  end
  return problems
end

-- Reads and checks every input of the main job, writing nothing: { song, rules, moves, db,
-- seconds }. Any error here comes from what the user gave (a file that is not what its option
-- says, a typo in the XML, rules naming moves the moves file lacks), so scripts/salsa.lua reports
-- its first line as a usage error; errors after it are duet's own.
function M.load_inputs(opts)
  local t0 = duet.now()
  local danceplan = require "danceplan"
  local inputs = {}
  inputs.rules = danceplan.load_rules(opts.rules)
  inputs.moves = danceplan.load_moves(opts.moves)
  -- The song as the dance hears it: the dance's tempo range and meter (duet.music).
  inputs.song, inputs.music = require("duet.music").load_song(opts.song, inputs.rules:music(), {
    bpm = opts.bpm, min_bpm = opts.min_bpm or opts["min-bpm"], max_bpm = opts.max_bpm or opts["max-bpm"],
    strict = opts.strict })
  M.check_song_length(inputs.song, inputs.rules, inputs.moves, opts.song)
  -- Rules and moves that do not fit each other (a move name misspelt in one of them, a moves
  -- file without moves) are the user's too: danceplan.generate would refuse them later.
  local errors = {}
  for _, p in ipairs(danceplan.lint(inputs.rules, inputs.moves)) do
    if p.severity == "error" then errors[#errors + 1] = p.message end
  end
  if #errors > 0 then
    local more = #errors > 1 and (" (and %d more errors; `danceplan.lint` lists them)"):format(#errors - 1) or ""
    error(errors[1] .. more .. "\n  " .. table.concat(errors, "\n  "), 0)
  end
  inputs.db = M.database(opts.mocap)
  inputs.seconds = duet.now() - t0
  return inputs
end

-- A song with fewer beats than the dance's first move cannot be danced at all: the user's
-- mistake (a wrong or empty file), refused before anything is written.
function M.check_song_length(song, rules, moves, path)
  local beats = #song:beats()
  if beats == 0 then error(("--song %s: no beats found in it"):format(path), 0) end
  local first = rules:moves()[1]
  local ok, move = pcall(moves.move, moves, first)  -- a missing move is lint's to report
  if ok and beats < move.beats then
    error(("--song %s: %d beat%s (%.2f s), too short for the dance's first move %s (expected at least %d beats)")
      :format(path, beats, beats == 1 and "" or "s", song.duration, first, move.beats), 0)
  end
end

-- The .bvh files of a folder, sorted (so the database, and the result, never depend on the
-- order the file system lists them in).
function M.mocap_files(dir)
  local files = {}
  local p = io.popen(('ls -1 "%s" 2>/dev/null'):format(dir:gsub('"', '\\"')))
  if not p then return files end
  for name in p:lines() do
    if name:lower():match("%.bvh$") then files[#files + 1] = dir .. "/" .. name end
  end
  p:close()
  table.sort(files)
  return files
end

function M.load_song(path, options)
  return require("midi").load(path, options)
end

-- The danceplan: { song=, rules= (path or duet.Rules), moves= (path or duet.Moves), seed=, ... }
-- Any other danceplan.generate option passes through.
function M.plan(opts)
  local danceplan = require "danceplan"
  local o = {}
  for k, v in pairs(opts) do o[k] = v end
  if type(o.rules) == "string" then o.rules = danceplan.load_rules(o.rules) end
  if type(o.moves) == "string" then o.moves = danceplan.load_moves(o.moves) end
  return danceplan.generate(o), o.rules, o.moves
end

function M.footplans(plan, song, opts)
  opts = opts or {}
  return require("stepspace").footplans(plan, song,
    { distance = opts.distance or 70, stance_ratio = opts.stance_ratio or 0.5 })
end

-- The step database: the BVH clips of `mocap_dir`, or the built-in example steps.
function M.database(mocap_dir)
  local stepspace = require "stepspace"
  if mocap_dir then return stepspace.database(M.mocap_files(mocap_dir)) end
  return stepspace.database()
end

function M.synthesize(fl, fp, db, opts)
  opts = opts or {}
  local stepspace = require "stepspace"
  local leader, leader_report = stepspace.synthesize(fl, db, { fps = opts.fps or 60, role = "leader" })
  local partner, partner_report = stepspace.synthesize(fp, db, { fps = opts.fps or 60, role = "partner" })
  return leader, partner, { leader = leader_report, partner = partner_report }
end

-- `song` (optional) puts the plan's hand holds on the song's beat clock.
function M.join_hands(leader, partner, plan, opts, song)
  opts = opts or {}
  return require("ik").hands { leader = leader, partner = partner, plan = plan, song = song, blend = opts.blend or 0.2 }
end

-- `synthesis` (optional): the reports of M.synthesize, for how far leg IK pulled the feet.
function M.evaluate(leader, partner, fl, fp, song, synthesis)
  return require("stepspace").evaluate { leader = leader, partner = partner, footplans = { fl, fp }, song = song,
                                         synthesis = synthesis and { synthesis.leader, synthesis.partner } }
end

-- The window's Regenerate button (viewer.show's regenerate): a new plan for `seed` from the
-- run's own song, rules, moves and step database (`r` as M.run makes it), made with the run's
-- options, the hands joined when `ik`; returns leader, partner, plan and the footplans.
function M.regenerator(r, opts)
  return function(seed, ik)
    local plan = M.plan { song = r.song, rules = r.rules, moves = r.moves, seed = seed }
    local fl, fp = M.footplans(plan, r.song, opts)
    local leader, partner = M.synthesize(fl, fp, r.db, opts)
    if ik then M.join_hands(leader, partner, plan, opts, r.song) end
    return leader, partner, plan, { fl, fp }
  end
end

-- Runs one stage, printing its name and how long it took.
local function stage(log, name, fn)
  local t0 = duet.now()
  log(("%-28s"):format(name .. " ..."))
  local results = table.pack(fn())
  log((" %.2f s\n"):format(duet.now() - t0))
  return table.unpack(results, 1, results.n)
end

-- The whole job: opts as from M.defaults(); `log` writes progress (default: standard output).
-- Returns a table of everything it made and the paths it wrote.
-- `inputs` are those of M.load_inputs(opts), loaded here when not given.
function M.run(opts, log, inputs)
  log = log or function(s) io.stdout:write(s) io.stdout:flush() end
  local r = { options = opts, files = {}, started = duet.now() }
  local out = opts.out
  local function path(name) return out .. "/" .. name end

  inputs = inputs or M.load_inputs(opts)
  log(("%-28s %.2f s\n"):format(opts.mocap and "inputs (mocap steps) ..." or "inputs (built-in steps) ...", inputs.seconds))
  r.song, r.db, r.music = inputs.song, inputs.db, inputs.music
  r.plan, r.rules, r.moves = stage(log, "danceplan", function()
    return M.plan { song = r.song, rules = inputs.rules, moves = inputs.moves, seed = opts.seed }
  end)
  r.check = r.plan:check(r.rules, r.moves)
  duet.make_dirs(out)
  r.fl, r.fp, r.drifts, r.out_of_reach = stage(log, "footplans", function()
    return M.footplans(r.plan, r.song, opts)
  end)
  for _, w in ipairs(r.out_of_reach or {}) do  -- held hands the arms cannot bridge (issue 16)
    log(("warning: %s (beats %d-%d) puts held hands out of reach: the dancers %.0f cm apart\n")
      :format(w.move, w.first_beat, w.last_beat, w.distance))
  end
  -- The chart draws the footplans' footprints: stepspace's conversion is the authoritative one
  -- (the viewer's own, for a plan alone, knows nothing of drift correction).
  -- A long plan's PNG chart comes in pages (danceplan.png, danceplan-2.png ...) with an overview
  -- of the whole song beside each chart (plugins/viewer/chart.h); r.chart_pages lists the PNGs.
  local svg_files, png_files
  stage(log, "danceplan.xml, chart", function()
    r.plan:save(path "danceplan.xml")
    local chart = { footplans = { r.fl, r.fp }, song = r.song }
    svg_files = select(2, require("viewer").chart(r.plan, path "danceplan.svg", chart))
    png_files = select(2, require("viewer").chart(r.plan, path "danceplan.png", chart))
  end)
  r.files[#r.files + 1] = path "danceplan.xml"
  for _, f in ipairs(svg_files) do r.files[#r.files + 1] = f end
  r.chart_pages = {}
  for _, f in ipairs(png_files) do
    r.files[#r.files + 1] = f
    if not f:match("%-overview%.png$") then r.chart_pages[#r.chart_pages + 1] = f end
  end
  r.fl:save(path "leader.footplan.csv")
  r.fp:save(path "partner.footplan.csv")
  r.files[#r.files + 1] = path "leader.footplan.csv"
  r.files[#r.files + 1] = path "partner.footplan.csv"

  r.leader, r.partner, r.synthesis = stage(log, "synthesis", function()
    return M.synthesize(r.fl, r.fp, r.db, opts)
  end)
  r.hands = select(3, stage(log, "hands", function() return M.join_hands(r.leader, r.partner, r.plan, opts, r.song) end))
  r.popping = {}
  for _, who in ipairs { "leader", "partner" } do
    r.popping[who] = require("ik").popping { motion = r[who], leader = r.leader, partner = r.partner, plan = r.plan, song = r.song,
                                             blend = opts.blend }
  end
  r.leader:save_bvh(path "leader.bvh")
  r.partner:save_bvh(path "partner.bvh")
  r.files[#r.files + 1] = path "leader.bvh"
  r.files[#r.files + 1] = path "partner.bvh"
  -- Both dancers as skinned bodies for any 3D tool (docs/gltf.md; Blender: tools/blender_import.py).
  r.gltf = stage(log, "duet.glb", function()
    return require("viewer").export { path = path "duet.glb", leader = r.leader, partner = r.partner }
  end)
  r.files[#r.files + 1] = path "duet.glb"

  r.evaluation = stage(log, "evaluation", function()
    return M.evaluate(r.leader, r.partner, r.fl, r.fp, r.song, r.synthesis)
  end)
  -- Issue 15's naturalness against the real couples of opts.reference (scripts/salsa.lua:
  -- --reference, default the --mocap folder), when it has any.
  local reference, numbers = nil, nil
  if opts.reference then reference, numbers = require("duet.naturalness").couples(opts.reference) end
  if reference then
    r.naturalness = stage(log, "naturalness", function()
      return require("duet.naturalness").measure(r.leader, r.partner, reference)
    end)
    r.naturalness_pairs, r.naturalness_dir = numbers, opts.reference
  end

  local viewer = require "viewer"
  local couple = { leader = r.leader, partner = r.partner, plan = r.plan, song = r.song, footplans = { r.fl, r.fp } }
  -- A frame for the report: the first beat of the montuno when the song has one, else a third in.
  local frame_time = r.song.duration / 3
  for _, s in ipairs(r.song:sections()) do
    if s.name:lower():find("montuno") then frame_time = s.time + 2 end
  end
  stage(log, "report frame", function()
    local o = { path = path "duet.png", time = frame_time, size = opts.size }
    for k, v in pairs(couple) do o[k] = v end
    viewer.snapshot(o)
  end)
  r.frame_time = frame_time
  r.files[#r.files + 1] = path "duet.png"

  if opts.view then
    -- The panel shows the plan's seed and regenerates with this run's inputs; close_after
    -- (seconds) is for tests of the window.
    local o = { seed = opts.seed, regenerate = M.regenerator(r, opts), close_after = opts.close_after }
    for k, v in pairs(couple) do o[k] = v end
    viewer.show(o)
  elseif opts.video then
    log("video (" .. path "duet.mp4" .. ")\n")
    local o = { video = path "duet.mp4", fps = opts.video_fps, size = opts.size }
    for k, v in pairs(couple) do o[k] = v end
    local t0 = duet.now()
    r.video = viewer.render(o)
    r.video_seconds = duet.now() - t0
    r.files[#r.files + 1] = path "duet.mp4"
  end

  local report = require "duet.report"
  duet.write_file(path "report.md", report.markdown(r))
  r.files[#r.files + 1] = path "report.md"
  r.seconds = duet.now() - r.started
  return r
end

return M
