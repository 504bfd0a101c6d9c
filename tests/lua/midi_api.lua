-- midi_api.lua: the Lua face of the midi plug-in: fields, 1-based beats, the writer's round
-- trip through a file, beat units, and errors that say what was expected.
local midi = require "midi"

local function near(a, b, what) assert(math.abs(a - b) < 1e-9, ("%s: %.12g, expected %.12g"):format(what, a, b)) end
local function fails(pattern, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, "expected an error matching " .. pattern)
  assert(tostring(err):find(pattern, 1, true), "error '" .. tostring(err) .. "' lacks '" .. pattern .. "'")
end

-- Write a song with tempo and meter changes, markers, notes in two tracks.
local s = midi.new { ppq = 480 }
s:tempo(0, 120)
s:tempo(1920, 60, 2)          -- in the second track, after one bar
s:meter(0, 4, 4)
s:meter(1920 * 2, 6, 8)       -- after two bars
s:marker(0, "Intro")
s:marker(1920, "Verse")
s:cue(1920 * 2, "Bridge")
s:program(2, 1, 0, 0)
s:note(2, 1, 0, 1920 * 2 + 1440, 60, 100)
s:note(3, 10, 960, 240, 42, 90)

local path = os.tmpname()
s:save(path)
local song = midi.load(path)
os.remove(path)

assert(song.format == 1 and song.ppq == 480 and song.tracks == 3, "header fields")
near(song.bpm, 120, "bpm")
-- one bar at 120 (2 s), one at 60 (4 s), a 6/8 bar (3 quarters at 60: 3 s)
near(song.duration, 9, "duration")
local map = song:tempo_map()
assert(#map == 2 and map[2].tick == 1920, "tempo map")
near(map[2].time, 2, "second tempo's time")
local meters = song:meters()
assert(#meters == 2 and meters[2].numerator == 6 and meters[2].denominator == 8, "meters")
near(meters[2].time, 6, "meter time")

local beats = song:beats()
assert(#beats == 4 + 4 + 3, "beats: " .. #beats)
assert(beats[9].bar == 3 and beats[9].beat == 1, "the 6/8 bar restarts the count")
near(song:time_at_beat(1), 0, "time_at_beat(1) is the first beat")
near(song:time_at_beat(5), 2, "time_at_beat(5)")
near(song:time_at_beat(5.5), 2.5, "fractional beats")
near(song:beat_at(2.5), 5.5, "beat_at")
near(song:beat_at(song:time_at_beat(10.25)), 10.25, "both ways")
local bars = song:bars()
assert(#bars == 3 and bars[3].beats == 3 and bars[3].number == 3, "bars")

local sections = song:sections()
assert(#sections == 3 and sections[2].name == "Verse" and sections[3].name == "Bridge", "sections")
near(sections[2].beat, 5, "a section's beat is 1-based")

-- A dotted-quarter beat in 6/8 (two beats a bar), and "meter" does the same.
local dotted_path = os.tmpname()
s:save(dotted_path)
local dotted = midi.load(dotted_path, { beat = "dotted-quarter" })
os.remove(dotted_path)
local counted = s:song { beat = "meter" }
assert(#counted:beats() == 4 + 4 + 2, "meter beats: " .. #counted:beats())
assert(#dotted:beats() == 3 + 3 + 2, "dotted beats: " .. #dotted:beats())  -- a 4/4 bar holds 2 2/3 dotted quarters

-- Errors
fails("cannot open", midi.load, "no/such/file.mid")
fails("unknown option 'bet' (did you mean 'beat'?)", midi.load, "x.mid", { bet = "quarter" })
fails("expected one of: quarter, eighth", midi.load, "x.mid", { beat = "crotchet" })
fails("channel 1 to 16 expected, got 17", s.note, s, 1, 17, 0, 10, 60, 100)
fails("track number 1 or more expected, got 0", s.note, s, 0, 1, 0, 10, 60, 100)
fails("tempo of -5", s.tempo, s, 0, -5)
fails("duet.Song expected", song.time_at_beat, s, 1)
local bad = os.tmpname()
local f = assert(io.open(bad, "wb"))
f:write("MThd\0\0\0\6\0\1\0\1\0\96MTrk\0\0\0\7\0\255\81\3\0\0\0")
f:close()
fails("byte 23: tempo of 0 microseconds per quarter note", midi.load, bad)
os.remove(bad)
assert(tostring(song):find("duet.Song", 1, true), "tostring")
