-- midi_dance_songs.lua: the cha-cha, bachata, merengue and waltz songs — make_latin.lua still
-- writes exactly the committed files, and each is what its dance asks for: its meter, a tempo
-- inside the dance's Tempo, a step up at the Middle, the markers the dance's categories name.
local midi = require "midi"
local danceplan = require "danceplan"

local function read(path) return assert(io.open(path, "rb")):read("a") end

local dir = os.tmpname()
os.remove(dir)
assert(os.execute(("mkdir -p '%s'"):format(dir)))
local expected = { ["cha-cha"] = { 120, 124 }, bachata = { 128, 132 }, merengue = { 130, 134 }, waltz = { 156, 162 } }
for dance, tempo in pairs(expected) do
  local fresh = ("%s/%s.mid"):format(dir, dance)
  arg = { dance, fresh }
  dofile "media/songs/make_latin.lua"
  local committed = ("media/songs/%s.mid"):format(dance)
  assert(read(fresh) == read(committed), committed .. " differs from what make_latin.lua writes: run it again")
  local song = midi.load(committed)
  local music = danceplan.load_rules(("media/%s/rules.xml"):format(dance)):music()
  local map = song:tempo_map()
  assert(math.abs(map[1].bpm - tempo[1]) < 1e-3, dance .. ": starts at " .. map[1].bpm)
  local middle
  for _, s in ipairs(song:sections()) do if s.name == "Middle" then middle = s end end
  assert(middle, dance .. ": no Middle marker")
  assert(math.abs(song:beat_at(middle.time + 1) - song:beat_at(middle.time) - tempo[2] / 60) < 1e-3, dance .. ": no step up at the Middle")
  for _, t in ipairs(map) do
    assert(t.bpm >= music.min_bpm and t.bpm <= music.max_bpm, ("%s: %.1f bpm outside its Tempo"):format(dance, t.bpm))
  end
  local names = {}
  for _, s in ipairs(song:sections()) do names[#names + 1] = s.name end
  assert(table.concat(names, ",") == "Intro,Beginning,Middle,Ending", dance .. ": markers " .. table.concat(names, ","))
  for _, m in ipairs(song:meters()) do
    assert(m.numerator == music.numerator and m.denominator == music.denominator, dance .. ": meter")
  end
end
os.execute(("rm -rf '%s'"):format(dir))
print("ok")
