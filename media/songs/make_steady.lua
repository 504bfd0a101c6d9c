-- make_steady.lua: writes a steady salsa of any length, for timing the main job on long songs
-- (the scaling table of issue 20): 180 bpm, 4/4, a 2-3 son clave and a bass note each bar,
-- with a section marker every 32 bars (Verse, Montuno, Mambo, in turn).
--
--   build/bin/duet media/songs/make_steady.lua MINUTES out.mid
--   build/bin/duet scripts/salsa.lua --no-video --song out.mid
--
-- Deterministic: the same arguments always write the same bytes.
local midi = require "midi"

local minutes = tonumber(arg and arg[1]) or error("usage: make_steady.lua MINUTES out.mid")
local out = (arg and arg[2]) or error("usage: make_steady.lua MINUTES out.mid")
local PPQ, BPM = 480, 180
local E, BAR = PPQ // 2, 4 * PPQ
local bars = math.max(1, math.floor(minutes * BPM / 4 + 0.5))

local s = midi.new { ppq = PPQ }
s:track_name(1, ("steady salsa, %g minutes"):format(minutes))
s:track_name(2, "bass")
s:track_name(3, "clave")
s:program(2, 2, 0, 32)
s:meter(0, 4, 4)
s:tempo(0, BPM)
local names = { "Verse", "Montuno", "Mambo" }
local CLAVE = { 2, 4, 8, 11, 14 }  -- eighths of two bars, the 2-side first
for bar = 0, bars - 1 do
  local tick = bar * BAR
  if bar % 32 == 0 then s:marker(tick, names[(bar // 32) % #names + 1]) end
  s:note(2, 2, tick, 2 * PPQ, 36, 90)
  local half = (bar % 2) * 8
  for _, p in ipairs(CLAVE) do
    if p >= half and p < half + 8 then s:note(3, 10, tick + (p - half) * E, E, 75, 100) end
  end
end
s:finish(1, bars * BAR)
s:finish(2, bars * BAR)
s:finish(3, bars * BAR)
s:save(out)
print(("%s: %d bars, %g minutes at %d bpm"):format(out, bars, minutes, BPM))
