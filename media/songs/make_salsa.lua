-- make_salsa.lua: writes media/songs/salsa.mid, the main job's default music, with the midi
-- plug-in's writer. A son-clave salsa in C minor, 4/4, 176 bpm (178 in the montuno, slowing to
-- 170 at the very end), 68 bars, about 93 s: clave, bass tumbao, piano montuno, congas,
-- cowbell and guiro, with Intro, Verse, Montuno and Ending markers.
--
--   build/bin/duet media/songs/make_salsa.lua [out.mid]
--
-- Deterministic: the same script always writes the same bytes (no random numbers).
local midi = require "midi"

local out = (arg and arg[1]) or "media/songs/salsa.mid"
local PPQ = 480
local E = PPQ // 2          -- an eighth note
local BAR = 4 * PPQ

local s = midi.new { ppq = PPQ }

-- Tracks (1-based): 1 conductor, 2 piano, 3 bass, 4 percussion. Channel 10 is GM percussion.
local PIANO, BASS, PERC = 2, 3, 4
local PIANO_CH, BASS_CH, DRUM_CH = 1, 2, 10
s:track_name(1, "salsa")
s:track_name(PIANO, "piano montuno")
s:track_name(BASS, "bass tumbao")
s:track_name(PERC, "percussion")
s:program(PIANO, PIANO_CH, 0, 0)   -- acoustic grand piano
s:program(BASS, BASS_CH, 0, 32)    -- acoustic bass

-- Form: sections in bars.
local sections = {
  { name = "Intro",   bars = 8 },
  { name = "Verse",   bars = 24 },
  { name = "Montuno", bars = 28 },
  { name = "Ending",  bars = 8 },
}

s:meter(0, 4, 4)
s:tempo(0, 176)

-- Chords, one a bar, as MIDI keys of root, third, fifth, seventh (C minor: i - iv - V7 - i,
-- and in the montuno i - iv - bVII7 - V7).
local chords = {
  Cm = { 48, 51, 55, 58 }, Fm = { 53, 56, 60, 63 }, G7 = { 55, 59, 62, 65 }, Bb7 = { 46, 50, 53, 56 },
}
local verse_cycle = { "Cm", "Fm", "G7", "Cm" }
local montuno_cycle = { "Cm", "Fm", "Bb7", "G7" }

-- Velocity accents that repeat every two bars, so the groove breathes without randomness.
local function accent(base, position)
  local lift = ({ 8, 0, 4, 0, 6, 0, 3, 0 })[position % 8 + 1]
  return math.min(127, base + lift)
end

-- 2-3 son clave, in eighths within two bars: the 2-side (beats 2, 3), then the 3-side
-- (beat 1, the and of 2, beat 4).
local CLAVE = { 2, 4, 8, 11, 14 }
-- Piano montuno: a syncopated two-bar figure in eighths; "low" plays root and octave,
-- "high" third and fifth.
local MONTUNO = { { 0, "low" }, { 1, "high" }, { 3, "low" }, { 4, "high" }, { 6, "low" }, { 7, "high" },
                  { 8, "low" }, { 10, "high" }, { 11, "low" }, { 13, "high" }, { 14, "low" }, { 15, "high" } }
-- Conga tumbao per bar: slap on 2, open tones on 4 and the and of 4, heel-tip fillers.
local CONGA = { { 0, 62, 60 }, { 2, 62, 90 }, { 4, 62, 55 }, { 6, 63, 95 }, { 7, 64, 95 } }

local function play_bar(bar, tick, chord, next_chord, section, bar_in_section)
  local c, n = chords[chord], chords[next_chord]
  local half = (bar % 2) * 8  -- which half of the two-bar figures this bar plays
  local loud = section == "Montuno" and 12 or 0
  local intro = section == "Intro"

  -- clave, always
  for _, p in ipairs(CLAVE) do
    if p >= half and p < half + 8 then s:note(PERC, DRUM_CH, tick + (p - half) * E, E, 75, 100 + loud // 2) end
  end

  -- piano montuno, always
  for _, step in ipairs(MONTUNO) do
    local p, voice = step[1], step[2]
    if p >= half and p < half + 8 then
      local t = tick + (p - half) * E
      local v = accent(72 + loud, p)
      if voice == "low" then
        s:note(PIANO, PIANO_CH, t, E - 20, c[1] + 12, v)
        s:note(PIANO, PIANO_CH, t, E - 20, c[1] + 24, v)
      else
        s:note(PIANO, PIANO_CH, t, E - 20, c[2] + 12, v - 6)
        s:note(PIANO, PIANO_CH, t, E - 20, c[3] + 12, v - 6)
      end
    end
  end

  -- bass tumbao from the fifth bar of the intro: the and of 2 (fifth), beat 4 (next root,
  -- anticipated and held over the bar line)
  if not intro or bar_in_section >= 4 then
    s:note(BASS, BASS_CH, tick + 3 * E, 3 * E - 30, c[3] - 12, 96 + loud // 2)
    s:note(BASS, BASS_CH, tick + 6 * E, 4 * E - 30, n[1] - 12, 100 + loud // 2)
  end

  -- congas after the intro's first four bars
  if not intro or bar_in_section >= 4 then
    for _, hit in ipairs(CONGA) do s:note(PERC, DRUM_CH, tick + hit[1] * E, E, hit[2], hit[3] + loud // 2) end
  end

  -- guiro in the verse (long-short-short on every beat), cowbell on every beat in the montuno
  if section == "Verse" then
    for beat = 0, 3 do
      s:note(PERC, DRUM_CH, tick + beat * PPQ, E, 74, 70)
      s:note(PERC, DRUM_CH, tick + beat * PPQ + E, E // 2, 73, 55)
    end
  elseif section == "Montuno" then
    for beat = 0, 3 do s:note(PERC, DRUM_CH, tick + beat * PPQ, E, 56, beat == 0 and 110 or 92) end
  end

  -- a crash at the start of every section but the first
  if bar_in_section == 0 and section ~= "Intro" then s:note(PERC, DRUM_CH, tick, 4 * PPQ, 49, 110) end
end

local bar = 0
for si, section in ipairs(sections) do
  local start = bar * BAR
  s:marker(start, section.name)
  if section.name == "Montuno" then s:tempo(start, 178) end
  if section.name == "Ending" then s:tempo(start, 176) end
  local cycle = section.name == "Montuno" and montuno_cycle or verse_cycle
  for b = 0, section.bars - 1 do
    local chord = cycle[b % 4 + 1]
    local next_chord = cycle[(b + 1) % 4 + 1]
    if si == #sections and b == section.bars - 1 then next_chord = "Cm" end
    play_bar(bar, bar * BAR, chord, next_chord, section.name, b)
    bar = bar + 1
  end
end

-- Ending: slow down over the last two bars (176 -> 170), then a final C minor hit with
-- everyone on the downbeat after the last bar.
local last_bars = (bar - 2) * BAR
for i = 0, 7 do s:tempo(last_bars + i * PPQ, 176 - i * 6 / 7) end
local final = bar * BAR
for _, key in ipairs { 48, 55, 60, 63, 67 } do s:note(PIANO, PIANO_CH, final, 2 * PPQ, key, 110) end
s:note(BASS, BASS_CH, final, 2 * PPQ, 36, 112)
s:note(PERC, DRUM_CH, final, 2 * PPQ, 49, 120)
s:note(PERC, DRUM_CH, final, E, 75, 110)
s:note(PERC, DRUM_CH, final, E, 63, 110)

s:save(out)
print(("wrote %s: %d bars, salsa at 176-178 bpm"):format(out, bar + 1))
