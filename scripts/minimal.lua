-- scripts/minimal.lua: the smallest useful duet script — a song in, a danceplan file out.
--   duet scripts/minimal.lua [song.mid] [out.xml]
local midi, danceplan = require "midi", require "danceplan"

local song = midi.load(arg[1] or "media/songs/salsa.mid")
local plan = danceplan.generate {
  song = song, seed = 7,
  rules = danceplan.load_rules "media/salsa/rules.xml",
  moves = danceplan.load_moves "media/salsa/moves.xml",
}
plan:save(arg[2] or "danceplan.xml")
print(("%d beats, %d moves -> %s"):format(#plan, plan:summary().moves, arg[2] or "danceplan.xml"))
