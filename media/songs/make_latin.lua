-- make_latin.lua: writes the songs of the cha-cha, bachata, merengue and waltz dances with the midi
-- plug-in's writer, as make_salsa.lua writes salsa's. Each is 4/4 (the waltz 3/4) with Intro, Beginning, Middle
-- and Ending markers (the dances' rule categories), a tempo step up at the Middle and a slowing
-- over the last two bars, so that the songs test the beat tracker on tempo changes too.
--
--   build/bin/duet media/songs/make_latin.lua cha-cha|bachata|merengue|waltz [out.mid]
--
-- cha-cha  (~120 bpm): cowbell on every beat, guiro, conga tumbao, the piano on 1 and the "and"
--          of 2 and 4, bass on 1 and 3, the "cha-cha" (4 and 1) on the timbales.
-- bachata  (~130 bpm): guira eighths, bongo martillo, bass on 1, 3 and the "and" of 3 (the tap
--          on 4 stays quiet), nylon guitar arpeggios in eighths.
-- merengue (~130 bpm): guira on every eighth, tambora on every beat with its rim fill, bass on
--          every beat, piano offbeat chords, accordion on 1 and 3.
-- waltz    (~156 bpm, 3/4): bass on 1, piano chords on 2 and 3, a shaker on every beat, the
--          strings' melody note on 1.
-- Deterministic: the same arguments always write the same bytes.
local midi = require "midi"

local STYLES = {
  ["cha-cha"] = { tempo = 120, middle = 124, key = "G", bars = { 4, 16, 20, 4 } },
  bachata = { tempo = 128, middle = 132, key = "A", bars = { 4, 16, 24, 4 } },
  merengue = { tempo = 130, middle = 134, key = "C", bars = { 4, 16, 24, 4 } },
  waltz = { tempo = 156, middle = 162, key = "G", bars = { 4, 16, 32, 4 }, meter = 3 },
}

local style_name = arg and arg[1]
local style = STYLES[style_name or ""]
if not style then
  io.stderr:write("usage: duet media/songs/make_latin.lua cha-cha|bachata|merengue|waltz [out.mid]\n")
  os.exit(2)
end
local out = (arg and arg[2]) or ("media/songs/" .. style_name .. ".mid")

local PPQ = 480
local E = PPQ // 2
local METER = style.meter or 4
local BAR = METER * PPQ
local s = midi.new { ppq = PPQ }
local CHORDS, BASS, PERC, LEAD = 2, 3, 4, 5
local CHORDS_CH, BASS_CH, DRUM_CH, LEAD_CH = 1, 2, 10, 3
s:track_name(1, style_name)
s:track_name(CHORDS, "chords")
s:track_name(BASS, "bass")
s:track_name(PERC, "percussion")
s:track_name(LEAD, "lead")
s:program(CHORDS, CHORDS_CH, 0, style_name == "bachata" and 24 or 0)  -- nylon guitar or piano
s:program(BASS, BASS_CH, 0, style_name == "bachata" and 33 or 32)     -- electric or acoustic bass
s:program(LEAD, LEAD_CH, 0, ({ merengue = 21, waltz = 48 })[style_name] or 73)  -- accordion, strings or flute

-- Triads (root, third, fifth) of a I - vi - IV - V cycle in each key.
local ROOTS = { G = 55, A = 57, C = 48 }
local function chord(key, degree)
  local r = ROOTS[key] + ({ 0, 9, 5, 7 })[degree]
  local minor = degree == 2
  return { r, r + (minor and 3 or 4), r + 7 }
end

local function drum(tick, key, velocity, length) s:note(PERC, DRUM_CH, tick, length or E, key, velocity) end

local PLAY = {}

function PLAY.cha_cha(tick, c, intro)
  for beat = 0, 3 do drum(tick + beat * PPQ, 56, beat == 0 and 112 or 96) end            -- cowbell
  for beat = 0, 3 do drum(tick + beat * PPQ, 73, 60, E // 2) drum(tick + beat * PPQ + E, 74, 52) end  -- guiro
  drum(tick + 3 * PPQ, 65, 100) drum(tick + 3 * PPQ + E, 65, 104)                      -- timbales: cha-cha
  if not intro then
    drum(tick + PPQ, 62, 88) drum(tick + 3 * PPQ, 63, 96) drum(tick + 3 * PPQ + E, 64, 92)  -- conga
    s:note(BASS, BASS_CH, tick, PPQ + E, c[1] - 12, 104)
    s:note(BASS, BASS_CH, tick + 2 * PPQ, PPQ + E, c[3] - 24, 98)
  end
  for _, t in ipairs { 0, 3 * E, 7 * E } do
    for _, k in ipairs(c) do s:note(CHORDS, CHORDS_CH, tick + t, E - 20, k + 12, t == 0 and 84 or 72) end
  end
end

function PLAY.bachata(tick, c, intro)
  for i = 0, 7 do drum(tick + i * E, 69, i % 2 == 0 and 92 or 58, E // 2) end           -- guira (cabasa)
  for beat = 0, 3 do drum(tick + beat * PPQ, beat % 2 == 0 and 61 or 60, beat == 0 and 100 or 84) end  -- bongo
  if not intro then
    s:note(BASS, BASS_CH, tick, PPQ, c[1] - 24, 104)
    s:note(BASS, BASS_CH, tick + 2 * PPQ, E, c[3] - 24, 96)
    s:note(BASS, BASS_CH, tick + 5 * E, E + PPQ, c[1] - 12, 98)
    drum(tick, 36, 96, PPQ)                                                                 -- kick on 1
  end
  local arpeggio = { c[1], c[2], c[3], c[2] + 12, c[3] + 12, c[2] + 12, c[3], c[2] }
  for i = 0, 7 do s:note(CHORDS, CHORDS_CH, tick + i * E, E, arpeggio[i + 1], i % 2 == 0 and 86 or 66) end
end

function PLAY.merengue(tick, c, intro)
  for i = 0, 7 do drum(tick + i * E, 69, i % 2 == 0 and 96 or 62, E // 2) end           -- guira
  for beat = 0, 3 do drum(tick + beat * PPQ, 64, beat == 0 and 110 or 96) end           -- tambora (low conga)
  drum(tick + 7 * E, 63, 80)                                                             -- its fill
  if not intro then
    for beat = 0, 3 do s:note(BASS, BASS_CH, tick + beat * PPQ, PPQ - 40, (beat % 2 == 0 and c[1] or c[3]) - 24, 100) end
    drum(tick, 36, 100, PPQ) drum(tick + 2 * PPQ, 36, 92, PPQ)
    s:note(LEAD, LEAD_CH, tick, PPQ, c[3] + 12, 76) s:note(LEAD, LEAD_CH, tick + 2 * PPQ, PPQ, c[1] + 24, 72)
  end
  for beat = 0, 3 do
    for _, k in ipairs(c) do s:note(CHORDS, CHORDS_CH, tick + beat * PPQ + E, E - 20, k + 12, 70) end
  end
end

function PLAY.waltz(tick, c, intro)
  for beat = 0, 2 do drum(tick + beat * PPQ, 70, beat == 0 and 96 or 72, E // 2) end     -- maracas
  s:note(BASS, BASS_CH, tick, PPQ, c[1] - 24, 106)
  for beat = 1, 2 do
    for _, k in ipairs(c) do s:note(CHORDS, CHORDS_CH, tick + beat * PPQ, PPQ - 60, k + 12, 76) end
  end
  if not intro then s:note(LEAD, LEAD_CH, tick, 3 * PPQ - 40, c[3] + 12, 70) end
end

local play = PLAY[style_name:gsub("%-", "_")]
local names = { "Intro", "Beginning", "Middle", "Ending" }
s:meter(0, METER, 4)
s:tempo(0, style.tempo)
local bar = 0
for si, name in ipairs(names) do
  s:marker(bar * BAR, name)
  if name == "Middle" then s:tempo(bar * BAR, style.middle) end
  if name == "Ending" then s:tempo(bar * BAR, style.tempo) end
  for b = 0, style.bars[si] - 1 do
    local tick = bar * BAR
    play(tick, chord(style.key, b % 4 + 1), name == "Intro")
    if b == 0 and name ~= "Intro" then drum(tick, 49, 108, BAR) end  -- a crash at each section
    bar = bar + 1
  end
end
-- The last two bars slow by 6 bpm, then one chord on the downbeat after them.
local last = (bar - 2) * BAR
local slow = 2 * METER - 1
for i = 0, slow do s:tempo(last + i * PPQ, style.tempo - i * 6 / slow) end
local final = bar * BAR
for _, k in ipairs(chord(style.key, 1)) do s:note(CHORDS, CHORDS_CH, final, 2 * PPQ, k + 12, 108) end
s:note(BASS, BASS_CH, final, 2 * PPQ, chord(style.key, 1)[1] - 24, 110)
drum(final, 49, 118, 2 * PPQ)
s:save(out)
print(("wrote %s: %d bars, %s at %d-%d bpm"):format(out, bar + 1, style_name, style.tempo, style.middle))
