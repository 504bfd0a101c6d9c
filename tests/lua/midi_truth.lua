-- midi_truth.lua: midi.load on every song of ../shared/songs against its truth file (mido's
-- numbers): duration, tempo map, meters, and every beat with its bar, to 1 microsecond.
local midi = require "midi"

local shared = os.getenv("DUET_SHARED_DIR") or "../shared"
local names = { "salsa_180", "chacha_124", "latinwaltz_3_4" }
local found = 0
local us = 1e-6 + 1e-9  -- the truth files round to 1 µs

for _, name in ipairs(names) do
  local f = io.open(shared .. "/songs/" .. name .. ".truth.json", "rb")
  if f then
    found = found + 1
    local truth = f:read("a")
    f:close()
    local song = midi.load(shared .. "/songs/" .. name .. ".mid")
    local function number(key) return tonumber(truth:match('"' .. key .. '":%s*([%d%.%-e]+)')) end
    assert(math.abs(song.duration - number("duration_s")) <= us, name .. ": duration " .. song.duration)
    assert(song.ppq == number("ppq") and song.format == number("format"), name .. ": header")

    local beats = song:beats()
    assert(#beats == number("n_beats"), name .. ": " .. #beats .. " beats")
    assert(#song:bars() == number("n_bars"), name .. ": bars")
    local i = 0
    for t, bar, beat in truth:match('"beats":%s*(%b[])'):gmatch('"t":%s*([%d%.e%-]+),%s*"bar":%s*(%d+),%s*"beat":%s*(%d+)') do
      i = i + 1
      local b = beats[i]
      assert(math.abs(b.time - tonumber(t)) <= us, ("%s: beat %d at %.9f, truth %s"):format(name, i, b.time, t))
      assert(b.bar == tonumber(bar) and b.beat == tonumber(beat), ("%s: beat %d is %d.%d"):format(name, i, b.bar, b.beat))
      assert(math.abs(song:time_at_beat(i) - tonumber(t)) <= us, name .. ": time_at_beat " .. i)
    end
    assert(i == #beats, name .. ": read " .. i .. " truth beats")

    local map = song:tempo_map()
    local j = 0
    for tick, sec, bpm in truth:match('"tempo_map":%s*(%b[])'):gmatch('"tick":%s*(%d+),%s*"sec":%s*([%d%.e%-]+),%s*"bpm":%s*([%d%.e%-]+)') do
      j = j + 1
      assert(map[j].tick == tonumber(tick) and math.abs(map[j].time - tonumber(sec)) <= us, name .. ": tempo " .. j)
      assert(math.abs(map[j].bpm - tonumber(bpm)) <= 1e-4, name .. ": bpm " .. j)
    end
    assert(j == #map, name .. ": tempo map has " .. #map .. " entries, truth " .. j)
  end
end

if found == 0 then
  print("skipped: " .. shared .. "/songs is absent")
  os.exit(77)
end
