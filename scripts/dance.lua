-- scripts/dance.lua: the main job for any dance in media/ — salsa (the default), waltz, cha-cha,
-- bachata, merengue — with that dance's rules, moves and song.
--
--   duet scripts/dance.lua --dance cha-cha [--song F] [any option of scripts/salsa.lua]
--
-- --dance NAME picks media/NAME/rules.xml and media/NAME/moves.xml, and media/songs/NAME.mid as
-- the song (the salsa song for a dance without one of its own). --rules, --moves and --song
-- still override.
-- The options and the run are duet.job's (lua/duet/job.lua), shared with scripts/salsa.lua.
local job = require "duet.job"
local pipeline = require "duet.pipeline"

local d = pipeline.defaults()
local root = d.rules:match("^(.*)/media/") or "."
local specs = job.specs(d)
table.insert(specs, 1, { "dance", "salsa", "the dance: a folder of media/ with rules.xml and moves.xml" })
-- Unset, so that --dance can tell a given file from a default one.
for _, s in ipairs(specs) do
  if s[1] == "song" or s[1] == "rules" or s[1] == "moves" then s[2] = nil s.type = "string" end
end

local exists = pipeline.exists

-- The dances in media/: the folders with a rules.xml.
local function dances()
  local names = {}
  local p = io.popen(('ls -1 "%s/media" 2>/dev/null'):format(root))
  for name in p:lines() do
    if exists(("%s/media/%s/rules.xml"):format(root, name)) then names[#names + 1] = name end
  end
  p:close()
  return names
end

job.main(arg, "scripts/dance.lua", specs, function(opts)
  local dir = ("%s/media/%s"):format(root, opts.dance)
  if not exists(dir .. "/rules.xml") then
    local names = dances()
    local closest = duet.closest_name and duet.closest_name(opts.dance, names)
    return { ("--dance %s: no such dance (%sexpected one of: %s)"):format(opts.dance,
      closest and ("did you mean '" .. closest .. "'?; ") or "", table.concat(names, ", ")) }
  end
  opts.rules = opts.rules or dir .. "/rules.xml"
  opts.moves = opts.moves or dir .. "/moves.xml"
  local song = ("%s/media/songs/%s.mid"):format(root, opts.dance)
  opts.song = opts.song or (exists(song) and song or d.song)
  return {}
end)
