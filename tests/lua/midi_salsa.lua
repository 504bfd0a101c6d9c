-- midi_salsa.lua: the main job's music, media/songs/salsa.mid: what the issue asks of it, and
-- that media/songs/make_salsa.lua still writes exactly the committed file.
local midi = require "midi"

local song = midi.load "media/songs/salsa.mid"
assert(song.duration >= 90, "at least 90 s: " .. song.duration)
for _, t in ipairs(song:tempo_map()) do assert(t.bpm >= 170 - 1e-6 and t.bpm <= 180 + 1e-6, "tempo " .. t.bpm) end
local names = {}
for _, s in ipairs(song:sections()) do names[#names + 1] = s.name end
assert(table.concat(names, ",") == "Intro,Verse,Montuno,Ending", table.concat(names, ","))
assert(song.tracks >= 4, "conductor, piano, bass, percussion")
for i, b in ipairs(song:beats()) do
  assert(b.beat == (i - 1) % 4 + 1, "4/4 throughout")
  assert(math.abs(song:beat_at(b.time) - i) < 1e-9, "beat_at inverts the grid at beat " .. i)
end

-- The script is the source: running it again gives the committed bytes.
local out = os.tmpname()
local saved = arg
arg = { [0] = "media/songs/make_salsa.lua", out }
dofile("media/songs/make_salsa.lua")
arg = saved
local function slurp(p) local f = assert(io.open(p, "rb")); local d = f:read("a"); f:close(); return d end
local fresh, committed = slurp(out), slurp("media/songs/salsa.mid")
os.remove(out)
assert(fresh == committed, "media/songs/salsa.mid differs from what make_salsa.lua writes: run it again")
