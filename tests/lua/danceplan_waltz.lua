-- The second dance from Lua: a 3/4 waltz on a 3/4 song, with markers absent, equal parts.
local danceplan = require "danceplan"
local rules = danceplan.load_rules "media/waltz/rules.xml"
local moves = danceplan.load_moves "media/waltz/moves.xml"
assert(#danceplan.lint(rules, moves) == 0)
local song = {bpm = 84, beats = 300, beats_per_bar = 3}
for seed = 1, 50 do
  local plan = danceplan.generate{song = song, rules = rules, moves = moves, seed = seed}
  assert(#plan:check(rules, moves) == 0)
  local s = plan:summary()
  assert(s.leader_moves.UnderarmTurn == nil, "inactive moves never appear")
  assert(s.song_beats == 300 and s.still_beats < 6)
  for beat in plan:beats() do
    if beat.leader.move_beat == 1 then assert((beat.beat - 1) % 3 == 0, "moves start on the bar") end
  end
end
print("danceplan_waltz: ok")
