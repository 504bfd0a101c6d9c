-- The danceplan module from Lua: loading, linting, generating, iterating, saving, checking,
-- regenerating; errors that name the argument and list valid values.
local danceplan = require "danceplan"
-- The thesis' six-move salsa set, frozen (tests/fixtures/salsa_thesis/README.md): the counts below are its own.

local rules = danceplan.load_rules "tests/fixtures/salsa_thesis/rules.xml"
local moves = danceplan.load_moves "tests/fixtures/salsa_thesis/moves.xml"
assert(tostring(rules):match("^duet.Rules: tests/fixtures/salsa_thesis/rules.xml %(6 moves, 4 categories%)"))
assert(#rules:moves() == 6 and rules:moves()[1] == "Mambo")
assert(rules:categories()[4] == "Ending")
assert(rules:edges("TurnRight")[2] == "Cumbia")
assert(#moves:leader() == 6 and #moves:partner() == 6)
local mambo = moves:move("Mambo")
assert(mambo.beats == 8 and mambo.steps[1].x == 20 and mambo.steps[1].z == -20)
-- steps[n] is the file's Beat="n": Beat="3" steps the left foot back, Beat="4" is the pause.
assert(mambo.steps[3].beat == 3 and mambo.steps[3].foot == 0 and mambo.steps[3].x == 0 and mambo.steps[3].z == -20)
assert(mambo.steps[4].beat == 4 and mambo.steps[4].foot == 2 and #mambo.steps == 8)
-- The thesis' TurnRight turns 358 degrees and TurnRight_P leaves her feet 179 degrees apart: lint
-- warns of them (media/salsa has both fixed), and of nothing else.
for _, p in ipairs(danceplan.lint(rules, moves)) do
  assert(p.severity == "warning" and p.message:find("TurnRight", 1, true), p.message)
end

-- A song: a duet.Song from the midi plug-in when it can read one, else a steady table song.
local song = {bpm = 180, beats = 400}
local ok, midi = pcall(require, "midi")
local shared = os.getenv("DUET_SHARED_DIR")
if ok and midi and shared then
  local p = io.popen('ls "' .. shared .. '/songs/"*.mid 2>/dev/null')
  local first = p and p:read("l")
  if p then p:close() end
  if first then
    local loaded, s = pcall(midi.load, first)
    if loaded then song = s end
  end
end

local opts = {song = song, rules = rules, moves = moves, seed = 7, first = "Mambo", combination_chance = 0.4,
              parts = {Intro = 0.1, Beginning = 0.3, Middle = 0.85}}
local plan = danceplan.generate(opts)
assert(tostring(plan):match("^duet.DancePlan: %d+ beats, %d+ moves, seed 7"))
local summary = plan:summary()
assert(summary.seed == 7 and summary.moves > 0 and summary.beats == #plan)
assert(summary.song_beats == summary.beats + summary.still_beats)
assert(summary.leader_moves.Mambo >= 1)

-- The beats iterator: one leader step a beat, numbered from 1, with times that grow.
local n, last_time = 0, -1
for beat in plan:beats() do
  n = n + 1
  assert(beat.beat == n and beat.time > last_time)
  last_time = beat.time
  assert(beat.leader and beat.leader.move and beat.leader.move_beat >= 1 and beat.leader.foot <= 2)
  if beat.partner then assert(beat.partner.move:match("_P$") and type(beat.partner.ik) == "string") end
end
assert(n == #plan and n > 0)
assert(plan:beat(1).leader.move == "Mambo" and plan:beat(n + 1) == nil)
assert(#plan:check(rules, moves) == 0)

-- Same seed, same bytes; saving through the atomic writer; loading it back.
assert(danceplan.generate(opts):xml() == plan:xml())
local dir = os.getenv("DUET_BINARY_DIR") or "."
local out = dir .. "/danceplan_api_test.xml"
plan:save(out)
local back = danceplan.load(out)
assert(back:xml() == plan:xml())
os.remove(out)

-- Regenerate the second half with another seed: the first beats stay.
local opts2 = {song = song, rules = rules, moves = moves, seed = 8}
-- Cut in the middle of the plan (whatever the song's length); the kept beats are those before
-- the start of the move holding the cut.
local cut = #plan // 2
local keep = cut
while keep > 1 and plan:beat(keep).leader.move_beat > 1 do keep = keep - 1 end
local again = plan:regenerate_from(cut, opts2)
assert(keep > 1, "the song is long enough for a cut after the first move")
for i = 1, keep - 1 do
  local a, b = plan:beat(i), again:beat(i)
  assert(a.leader.move == b.leader.move and a.leader.x == b.leader.x)
end
assert(again:summary().seed == 8 and #again:check(rules, moves) == 0)

-- The appendix plan, when ../shared is there: loads unchanged, comes back byte for byte.
if shared then
  local path = shared .. "/fixtures/seed/danceplan.xml"
  local f = assert(io.open(path, "rb"))
  local bytes = f:read("a")
  f:close()
  local appendix = danceplan.load(path)
  assert(appendix:xml() == bytes)
  assert(#appendix == 16 and appendix:beat(9).partner.move == "TurnRight")
  local seed_rules = danceplan.load_rules(shared .. "/fixtures/seed/rules.xml")
  local seed_moves = danceplan.load_moves(shared .. "/fixtures/seed/moves.xml")
  local found = false
  for _, p in ipairs(danceplan.lint(seed_rules, seed_moves)) do
    if p.message:find("RightTurn: no such move; did you mean TurnRight?", 1, true) then found = p.severity == "warning" end
  end
  assert(found, "the appendix's RightTurn slip is reported")
end

-- Errors: which function, which option, what was expected.
local function err(f, ...)
  local good, msg = pcall(f, ...)
  assert(not good)
  return msg
end
assert(err(danceplan.generate, {song = song, rules = rules, moves = moves, sead = 1}):find("unknown option 'sead' (did you mean 'seed'?)", 1, true))
assert(err(danceplan.generate, {song = 5, rules = rules, moves = moves}):find("option 'song': duet.Song or table", 1, true))
assert(err(danceplan.generate, {song = song, rules = moves, moves = moves}):find("option 'rules': duet.Rules expected", 1, true))
assert(err(danceplan.generate, {song = song, rules = rules, moves = moves, parts = {Midle = 0.5}})
       :find("Midle: no such category in tests/fixtures/salsa_thesis/rules.xml; did you mean Middle? (expected one of: Intro, Beginning, Middle, Ending)", 1, true))
assert(err(danceplan.generate, {song = song, rules = rules, moves = moves, first = "Mamba"}):find("did you mean Mambo?", 1, true))
assert(err(danceplan.load_rules, "no/such/file.xml"):find("no/such/file.xml", 1, true))
assert(err(danceplan.parse_moves, "<MoveDetails><Leader><Move Type='A' SizeX='1' SizeZ='1' Beats='1'><Step Foot='0' DirX='3' DirZ='0' Rot='0' Beat='1'/></Move></Leader></MoveDetails>", "m.xml")
       :find("m.xml:1: <Step>: DirX=\"3\" (expected -1, 0 or 1)", 1, true))
assert(err(plan.check, plan, moves, moves):find("duet.Rules expected", 1, true))
print("danceplan_api: ok")
