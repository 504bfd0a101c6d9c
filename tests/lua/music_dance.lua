-- music_dance.lua: duet.music, the song as the dance hears it — half and double time for a MIDI
-- song outside the dance's Tempo, the warning when neither fits, the meter check (a warning; an
-- error with strict), --bpm / --min-bpm / --max-bpm over the dance's range.
local music = require "duet.music"
local danceplan = require "danceplan"

local salsa_song = "media/songs/salsa.mid"  -- 176-178 bpm, 4/4

local function contains(list, pattern)
  for _, s in ipairs(list) do if s:find(pattern, 1, true) then return true end end
  return false
end

-- A salsa song for a dance of 80-100 bpm: half time, one count every half note.
local song, notes = music.load_song(salsa_song, { min_bpm = 80, max_bpm = 100, numerator = 2, denominator = 4 })
assert(math.abs(music.mean_bpm(song) - 88.4) < 1, music.mean_bpm(song))
assert(contains(notes.lines, "danced at half time, one count every half note"), table.concat(notes.lines, "\n"))
assert(#notes.warnings == 0, table.concat(notes.warnings, "\n"))  -- bars of 2 counts fit 2/4

-- For a dance of 300-400: double time (eighths).
song, notes = music.load_song(salsa_song, { min_bpm = 300, max_bpm = 400 })
assert(math.abs(music.mean_bpm(song) - 353.4) < 2, music.mean_bpm(song))
assert(contains(notes.lines, "danced at double time, one count every eighth note"))

-- The bachata's 110-150: neither fits, a warning, and the song as it is.
local bachata = danceplan.load_rules("media/bachata/rules.xml"):music()
song, notes = music.load_song(salsa_song, bachata)
assert(math.abs(music.mean_bpm(song) - 176.7) < 1)
assert(contains(notes.warnings, "177 bpm, outside the dance's 110-150 bpm (the rules' Tempo), and neither half nor double time fits"),
  table.concat(notes.warnings, "\n"))
-- --min-bpm / --max-bpm over the dance's Tempo: no warning then.
song, notes = music.load_song(salsa_song, bachata, { min_bpm = 160, max_bpm = 190 })
assert(#notes.warnings == 0, table.concat(notes.warnings, "\n"))
assert(not pcall(music.load_song, salsa_song, bachata, { min_bpm = 190, max_bpm = 160 }))
assert(not pcall(music.range, {}, { bpm = 5 }))
local lo, hi = music.range({}, { min_bpm = 100 })
assert(lo == 100 and hi == 600)
song, notes = music.load_song(salsa_song, {}, { max_bpm = 100 })
assert(contains(notes.lines, "danced at half time"), table.concat(notes.lines, "\n"))
lo, hi = music.range(bachata, { bpm = 124 })
assert(lo < 124 and hi > 124 and hi - lo < 12)

-- The waltz on a 4/4 song: a warning naming the rules' Meter line; an error with strict.
local waltz = danceplan.load_rules("media/waltz/rules.xml"):music()
song, notes = music.load_song(salsa_song, waltz)
assert(contains(notes.warnings, "media/songs/salsa.mid: 4 beats a bar, but the dance is in 3/4 (Meter on line 7 of its rules)"),
  table.concat(notes.warnings, "\n"))
local ok, err = pcall(music.load_song, salsa_song, waltz, { strict = true })
assert(not ok and err:find("%-%-strict refuses it"), err)

-- A dance counted in eighths (Count="eighth") hears twice the beats, within its Tempo as it is.
song, notes = music.load_song(salsa_song, { count = "eighth", min_bpm = 300, max_bpm = 400, numerator = 8, denominator = 8 })
assert(math.abs(music.mean_bpm(song) - 353.4) < 2 and #notes.warnings == 0, table.concat(notes.warnings, "\n"))
assert(not contains(notes.lines, "double time"))

-- Which bars fit which meters.
assert(music.meter_fits(4, 4) and music.meter_fits(4, 2) and music.meter_fits(2, 4) and music.meter_fits(8, 4))
assert(not music.meter_fits(4, 3) and not music.meter_fits(3, 4) and not music.meter_fits(6, 3))

-- Audio: the song's own pulse against the tempo danced (song.heard_bpm; rendered songs in
-- dances_tracking.lua). Twice or half the pulse, with the pulse outside the range, is said.
assert(music.octave(124, 248, 150, 220) == "double")
assert(music.octave(124, 236, 150, 220) == "double")   -- within 6 %
assert(music.octave(260, 130, 110, 150) == "half")
assert(music.octave(180, 178, 150, 220) == nil)        -- the pulse danced as it is
assert(music.octave(180, 90, 150, 220) == nil)         -- the pulse inside the range: nothing to say
assert(music.octave(124, 200, 150, 220) == nil)        -- neither twice nor half
assert(music.octave(nil, 180, 150, 220) == nil)        -- MIDI has no heard_bpm
assert(music.octave(124, 248, nil, nil) == nil)        -- no range: the tracker's own choice
assert(song.heard_bpm == nil)                          -- a MIDI song

-- A dance that says nothing (the appendix's rules): the song as it is, nothing to say.
song, notes = music.load_song(salsa_song, {})
assert(#notes.warnings == 0 and #song:beats() == 274)
print("ok")
