-- duet.music: the song as the dance hears it — the dance's tempo range and meter (its rules
-- file's Tempo, Meter and Count, docs/formats.md "Rules") applied to loading a song.
--
--   local music = require "duet.music"
--   local song, notes = music.load_song("song.wav", rules:music(), { bpm = 124, strict = false })
--
-- What it does with the dance's music:
-- - audio: the beat tracker's prior is the dance's tempo range (or --min-bpm/--max-bpm, or
--   --bpm N: a steady song at N, one tempo); the tracker then picks the tempo octave inside it.
-- - MIDI: beats are counted in the dance's Count (a quarter unless it says); a song whose tempo
--   lies outside the range is counted at half or double time when that lands inside it.
-- - either: a tempo that stays outside the range, or a meter that does not fit the dance's, is a
--   warning (returned in notes.warnings); with `strict`, a meter that does not fit is an error.
-- notes = { lines = {...} (what was decided, for the report), warnings = {...} }.
local M = {}

-- How far either side of --bpm the tracker may look (a steady song's tempo, given by a person).
local BPM_SLACK = 0.04

-- The count twice as long (half time) and half as long (double time), where midi.load has one.
local HALF = { quarter = "half", eighth = "quarter", ["dotted-eighth"] = "dotted-quarter", ["dotted-quarter"] = "dotted-half" }
local DOUBLE = { quarter = "eighth", half = "quarter", ["dotted-quarter"] = "dotted-eighth", ["dotted-half"] = "dotted-quarter" }

local function is_audio(path)
  local ext = (path:match("%.([%w]+)$") or ""):lower()
  return ext == "wav" or ext == "flac" or ext == "ogg" or ext == "mp3"
end

-- The tempo range to dance in: --bpm, else --min-bpm/--max-bpm over the dance's Tempo; nil
-- bounds when neither the options nor the dance say (the tracker's own default then).
function M.range(dance, opts)
  opts = opts or {}
  if opts.bpm then
    if not (opts.bpm >= 20 and opts.bpm <= 600) then
      error(("--bpm %s: expected a tempo of 20 to 600 beats per minute"):format(opts.bpm), 0)
    end
    return opts.bpm * (1 - BPM_SLACK), opts.bpm * (1 + BPM_SLACK), "--bpm"
  end
  local lo, hi = opts.min_bpm or dance.min_bpm, opts.max_bpm or dance.max_bpm
  -- One bound alone (--min-bpm without a dance Tempo): the other is the tracker's limit.
  if lo or hi then lo, hi = lo or 20, hi or 600 end
  if lo and hi and not (lo < hi) then
    error(("tempo range %s-%s bpm runs backwards (expected --min-bpm below --max-bpm, and within the dance's Tempo when only one is given)")
      :format(lo, hi), 0)
  end
  local from = (opts.min_bpm or opts.max_bpm) and "--min-bpm/--max-bpm" or "the rules' Tempo"
  return lo, hi, (lo or hi) and from or nil
end

-- The mean tempo of a song's beats (counted beats per minute), or nil with fewer than 2.
function M.mean_bpm(song)
  local beats = song:beats()
  if #beats < 2 then return nil end
  return 60 * (#beats - 1) / (beats[#beats].time - beats[1].time)
end

-- The song's usual bar length in counted beats (the most common one; the first on a tie).
local function beats_per_bar(song)
  local count, best = {}, nil
  for _, b in ipairs(song:bars()) do
    count[b.beats] = (count[b.beats] or 0) + 1
    if not best or count[b.beats] > count[best] then best = b.beats end
  end
  return best
end

-- Does a song with `song_bar` beats a bar fit a dance of `dance_bar`? The same bar, or even bars
-- one of which is a whole number of the other (a 2/4 dance on a 4/4 song).
function M.meter_fits(song_bar, dance_bar)
  if song_bar == dance_bar then return true end
  if song_bar % 2 ~= 0 or dance_bar % 2 ~= 0 then return false end
  return song_bar % dance_bar == 0 or dance_bar % song_bar == 0
end

local function fmt_bpm(v) return ("%.0f"):format(v) end

-- "double" or "half" when the tempo danced is about twice or half the song's own pulse
-- (`heard`, song.heard_bpm) and that pulse lies outside the range [lo, hi]; else nil. The 6 %
-- slack covers the difference between one tempo for the song and the mean of tracked beats.
function M.octave(heard, danced, lo, hi)
  if not (heard and danced and lo) or (heard >= lo and heard <= hi) then return nil end
  local ratio = danced / heard
  if math.abs(ratio - 2) <= 0.12 then return "double" end
  if math.abs(ratio - 0.5) <= 0.03 then return "half" end
  return nil
end

-- Loads `path` for a dance whose rules declare `dance` (rules:music()); opts: bpm, min_bpm,
-- max_bpm, strict, beats_per_bar. Returns the song and its notes.
function M.load_song(path, dance, opts)
  local midi = require "midi"
  dance, opts = dance or {}, opts or {}
  local notes = { lines = {}, warnings = {} }
  local function line(s) notes.lines[#notes.lines + 1] = s end
  local function warn(s) notes.warnings[#notes.warnings + 1] = s end
  local lo, hi, from = M.range(dance, opts)
  local range = lo and ("%s-%s bpm (%s)"):format(fmt_bpm(lo), fmt_bpm(hi), from)
  local song
  if is_audio(path) then
    local o = { follow_tempo = opts.bpm == nil }
    if lo then o.min_bpm, o.max_bpm = lo, hi end
    song = midi.load(path, o)
    for _, w in ipairs(song:warnings()) do warn(w) end
    if range then line(("Beats tracked from the audio in %s."):format(range)) end
    local octave = M.octave(song.heard_bpm, M.mean_bpm(song), lo, hi)
    if octave then
      line(("The song's own pulse is about %s bpm, outside %s: danced at %s time (%s bpm)."):format(
        fmt_bpm(song.heard_bpm), range, octave, fmt_bpm(M.mean_bpm(song))))
    end
  else
    local count = dance.count or "quarter"
    song = midi.load(path, { beat = count })
    local bpm = M.mean_bpm(song)
    if lo and bpm and (bpm < lo or bpm > hi) then
      local half, double = HALF[count], DOUBLE[count]
      if half and bpm / 2 >= lo and bpm / 2 <= hi then
        song = midi.load(path, { beat = half })
        line(("The song's %s bpm is outside %s: danced at half time, one count every %s note (%s bpm)."):format(
          fmt_bpm(bpm), range, half, fmt_bpm(bpm / 2)))
      elseif double and bpm * 2 >= lo and bpm * 2 <= hi then
        song = midi.load(path, { beat = double })
        line(("The song's %s bpm is outside %s: danced at double time, one count every %s note (%s bpm)."):format(
          fmt_bpm(bpm), range, double, fmt_bpm(bpm * 2)))
      end
    end
  end
  local bpm = M.mean_bpm(song)
  if lo and bpm and (bpm < lo * 0.98 or bpm > hi * 1.02) then
    warn(("%s: %s bpm, outside the dance's %s, and neither half nor double time fits: danced at %s bpm as it is")
      :format(path, fmt_bpm(bpm), range, fmt_bpm(bpm)))
  elseif bpm then
    line(("Danced at %s counted beats a minute (mean)."):format(fmt_bpm(bpm)))
  end
  local dance_bar, song_bar = dance.numerator, beats_per_bar(song)
  if dance_bar and song_bar and not M.meter_fits(song_bar, dance_bar) then
    local message = ("%s: %d beats a bar, but the dance is in %d/%d (Meter on line %d of its rules)")
      :format(path, song_bar, dance.numerator, dance.denominator, dance.line or 0)
    if opts.strict then error(message .. "; --strict refuses it", 0) end
    warn(message)
  elseif dance_bar then
    line(("Meter: the song's bars of %d fit the dance's %d/%d."):format(song_bar or 0, dance.numerator, dance.denominator))
  end
  return song, notes
end

return M
