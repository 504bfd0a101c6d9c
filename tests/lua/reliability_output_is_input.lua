-- reliability_output_is_input: an output path that names a file this run has read is
-- refused (duet/files.h: write_file_atomic refuses to write over an input), however the path
-- is spelled, and the input is left untouched. A new path is still written.
local t = require "tests.lua.lib.testlib"
local midi = t.require_or_skip("reliability_output_is_input", "midi")
local shell_quote, read = t.shell_quote, t.read
local function copy(from, to)
  local bytes = assert(read(from), from)
  t.write(to, bytes)
  return bytes
end

local dir = t.temp_dir("sub")

-- Expects fn() to fail with the refusal naming `path`, and the input to keep its bytes.
local function refused(what, path, input, bytes, fn)
  local ok, err = pcall(fn)
  assert(not ok, what .. ": writing over the input " .. path .. " was not refused")
  local expected = path .. ": refusing to write over an input of this run (choose another output path)"
  assert(tostring(err) == expected, what .. ":\n  expected: " .. expected .. "\n  got:      " .. tostring(err))
  assert(read(input) == bytes, what .. ": the input changed")
end

-- MIDI: load a song, then save a writer's file over it, by the same and by other spellings.
local song_path = dir .. "/song.mid"
local song_bytes = copy("media/songs/salsa.mid", song_path)
midi.load(song_path)
local w = midi.new{ppq = 96}
w:note(1, 1, 0, 96, 60, 100)
refused("MidiWriter:save, same path", song_path, song_path, song_bytes, function() w:save(song_path) end)
local other_spelling = dir .. "/sub/../song.mid"
refused("MidiWriter:save, path through sub/..", other_spelling, song_path, song_bytes, function() w:save(other_spelling) end)
local link = dir .. "/link.mid"
assert(os.execute("ln -s " .. shell_quote(song_path) .. " " .. shell_quote(link)))
refused("MidiWriter:save, symbolic link to the input", link, song_path, song_bytes, function() w:save(link) end)

-- A path that is no input is written.
local fresh = dir .. "/fresh.mid"
w:save(fresh)
assert(read(fresh) == w:bytes(), "the fresh output was not written")

-- danceplan: a plan loaded from a file cannot be saved over itself.
local ok_dp, dp = pcall(require, "danceplan")
if ok_dp then
  local plan = dp.generate{song = {bpm = 120, beats = 128}, rules = dp.load_rules("media/salsa/rules.xml"),
                           moves = dp.load_moves("media/salsa/moves.xml"), seed = 7}
  local plan_path = dir .. "/plan.xml"
  plan:save(plan_path)
  local plan_bytes = read(plan_path)
  local loaded = dp.load(plan_path)
  refused("plan:save over the plan it was loaded from", plan_path, plan_path, plan_bytes,
          function() loaded:save(plan_path) end)
  refused("plan:save over the rules read", "media/salsa/rules.xml", "media/salsa/rules.xml",
          read("media/salsa/rules.xml"), function() plan:save("media/salsa/rules.xml") end)
else
  print("danceplan not built: its part skipped")
end

os.execute("rm -rf " .. shell_quote(dir))
print("outputs naming an input are refused; other outputs are written")
