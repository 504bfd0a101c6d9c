-- dances_tracking.lua: each dance's own song (media/songs/make_latin.lua, make_salsa.lua),
-- the waltz's in 3/4,
-- rendered to audio with FluidSynth and tracked with the dance's music (duet.music, its rules'
-- Tempo), against the MIDI's true beats: F >= 0.95 within +-70 ms after the first 5 s (the
-- MIREX convention, as tests/unit/midi/audio/beat_score.h). The songs change tempo at their
-- Middle and slow down at the end. Skips (77) without fluidsynth and its GM soundfont.
local music = require "duet.music"
local danceplan = require "danceplan"

local SOUNDFONT = "/usr/share/sounds/sf2/FluidR3_GM.sf2"
if os.execute("command -v fluidsynth > /dev/null 2>&1") ~= true or not io.open(SOUNDFONT, "rb") then
  print("skip: fluidsynth and " .. SOUNDFONT .. " are needed")
  os.exit(77)
end

-- One-to-one matching within `window` after `skip` seconds; the F-measure.
local function f_measure(truth, estimate, window, skip)
  local ref, est, used, matched = {}, {}, {}, 0
  for _, t in ipairs(truth) do if t >= skip then ref[#ref + 1] = t end end
  for _, t in ipairs(estimate) do if t >= skip then est[#est + 1] = t end end
  for _, r in ipairs(ref) do
    local best
    for j, e in ipairs(est) do
      if not used[j] and math.abs(e - r) <= window and (not best or math.abs(e - r) < math.abs(est[best] - r)) then best = j end
    end
    if best then used[best] = true matched = matched + 1 end
  end
  if matched == 0 then return 0 end
  local p, r = matched / #est, matched / #ref
  return 2 * p * r / (p + r)
end

local function times(song)
  local t = {}
  for i, b in ipairs(song:beats()) do t[i] = b.time end
  return t
end

local dir = os.tmpname()
os.remove(dir)
assert(os.execute(("mkdir -p '%s'"):format(dir)))

local failures = {}
for _, dance in ipairs { "cha-cha", "bachata", "merengue", "waltz", "salsa" } do
  local mid = dance == "salsa" and "media/songs/salsa.mid" or ("%s/%s.mid"):format(dir, dance)
  if dance ~= "salsa" then
    arg = { dance, mid }
    dofile "media/songs/make_latin.lua"
  end
  local wav = ("%s/%s.wav"):format(dir, dance)
  assert(os.execute(("fluidsynth -ni -g 0.8 -r 44100 -F '%s' %s '%s' > /dev/null 2>&1"):format(wav, SOUNDFONT, mid)))
  local rules = danceplan.load_rules(("media/%s/rules.xml"):format(dance))
  local truth = music.load_song(mid, rules:music())
  local tracked = music.load_song(wav, rules:music())
  local f = f_measure(times(truth), times(tracked), 0.070, 5)
  print(("%-9s %3.0f bpm (true %3.0f): F = %.3f, %d beats tracked, %d true, %d a bar"):format(dance, music.mean_bpm(tracked),
    music.mean_bpm(truth), f, #tracked:beats(), #truth:beats(), tracked:meters()[1].numerator))
  if tracked:meters()[1].numerator ~= truth:meters()[1].numerator then
    failures[#failures + 1] = ("%s: meter %d, expected %d"):format(dance, tracked:meters()[1].numerator, truth:meters()[1].numerator)
  end
  if f < 0.95 then failures[#failures + 1] = ("%s: F %.3f < 0.95"):format(dance, f) end
  -- The song's own pulse, heard without the dance's range, is its true tempo; danced in its own
  -- range there is nothing to say about half or double time.
  local tracked_song, notes = music.load_song(wav, rules:music())
  if not (tracked_song.heard_bpm and math.abs(tracked_song.heard_bpm / music.mean_bpm(truth) - 1) < 0.05) then
    failures[#failures + 1] = ("%s: heard %s bpm, true %.1f"):format(dance, tracked_song.heard_bpm, music.mean_bpm(truth))
  end
  for _, l in ipairs(notes.lines) do
    if l:find("own pulse", 1, true) then failures[#failures + 1] = dance .. ": " .. l end
  end
  -- The cha-cha (about 124 bpm) in salsa's 150-220: tracked at double time, and the report says so.
  if dance == "cha-cha" then
    local salsa = danceplan.load_rules("media/salsa/rules.xml"):music()
    local doubled, salsa_notes = music.load_song(wav, salsa)
    local said = false
    for _, l in ipairs(salsa_notes.lines) do said = said or l:find("danced at double time", 1, true) ~= nil end
    print(("cha-cha in salsa's range: %.0f bpm, pulse %.0f; said: %s"):format(music.mean_bpm(doubled), doubled.heard_bpm, said))
    if not said then failures[#failures + 1] = "cha-cha in salsa's range: double time not said: " .. table.concat(salsa_notes.lines, " | ") end
  end
  os.remove(wav)
end
os.execute(("rm -rf '%s'"):format(dir))
assert(#failures == 0, table.concat(failures, "; "))
print("ok")
