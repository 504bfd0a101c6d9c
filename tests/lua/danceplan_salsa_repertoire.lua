-- The salsa repertoire (issue 17): media/salsa lints clean, every generated plan obeys its rules
-- (1000 seeds on the default song), and the default plan is varied: no leader move over 30 % of
-- the moves, at least 10 different ones, the hands joined far less than all the time, and the
-- partner's choice varying where a move has several Matches (every Match is chosen in some
-- plan); the two variety goals hold for nearly every one of 1000 seeds; the footplans mark the
-- turning moves' steps, and only theirs, as pivots.
local danceplan = require "danceplan"
local pipeline = require "duet.pipeline"
local d = pipeline.defaults()
local rules = danceplan.load_rules(d.rules)
local moves = danceplan.load_moves(d.moves)
local problems = danceplan.lint(rules, moves)
for _, p in ipairs(problems) do print(p.severity, p.message) end
assert(#problems == 0, "media/salsa lints clean")
local song = pipeline.load_song(d.song)

-- The statistics of one plan: the top move's share, how many moves, how often hands are joined.
local function stats(plan)
  local s = plan:summary()
  local top, distinct = 0, 0
  for _, n in pairs(s.leader_moves) do
    top = math.max(top, n)
    distinct = distinct + 1
  end
  local joined, beats = 0, 0
  for beat in plan:beats() do
    beats = beats + 1
    local l, p = beat.leader, beat.partner
    if (l and l.ik ~= "None") or (p and p.ik ~= "None") then joined = joined + 1 end
  end
  return top / s.moves, distinct, joined / beats, s
end

local share, distinct, joined = stats(danceplan.generate { song = song, rules = rules, moves = moves, seed = d.seed })
print(("default plan (seed %d): top move %.0f %%, %d different leader moves, hands joined %.0f %% of beats")
  :format(d.seed, 100 * share, distinct, 100 * joined))
assert(share <= 0.30, "no leader move takes more than 30 % of the default plan")
assert(distinct >= 10, "at least 10 different leader moves in the default plan")
assert(joined <= 0.75, "the hands are not joined all the time")

local partner_for = {}  -- leader move -> set of partner moves danced with it
local worst_share, fewest = 0, math.huge
local varied = 0  -- plans meeting both goals (top move <= 30 %, >= 10 moves)
for seed = 1, 1000 do
  local plan = danceplan.generate { song = song, rules = rules, moves = moves, seed = seed }
  local found = plan:check(rules, moves)
  assert(#found == 0, ("seed %d: the plan leaves the rules: %s"):format(seed, tostring(found[1] and found[1].message)))
  local sh, n = stats(plan)
  worst_share, fewest = math.max(worst_share, sh), math.min(fewest, n)
  if sh <= 0.30 and n >= 10 then varied = varied + 1 end
  for beat in plan:beats() do
    if beat.leader and beat.partner and beat.leader.move_beat == 1 then
      local set = partner_for[beat.leader.move] or {}
      set[beat.partner.move] = true
      partner_for[beat.leader.move] = set
    end
  end
end
print(("1000 seeds: every plan obeys the rules; the top move's share at most %.0f %%, at least %d different moves")
  :format(100 * worst_share, fewest))
-- The goals hold for nearly every seed, not only the default one: the rules' graph and
-- combinations spread the choices (media/salsa/rules.xml). All 200 of seeds 1-200 when written
-- (before: 86 %); all 1000 now.
print(("seeds 1-1000: %.1f %% of the plans have no move over 30 %% and at least 10 different ones"):format(varied / 10))
assert(varied >= 990, "at least 99 % of 1000 seeds meet both variety goals")
-- The partner's choice varies where the Matches allow: every Match of every leader move danced
-- is chosen in some plan.
for _, m in ipairs(rules:moves()) do
  local matches = rules:matches(m)
  if #matches >= 2 and partner_for[m] then
    for _, p in ipairs(matches) do
      assert(partner_for[m][p], m .. ": its Match " .. p .. " is never chosen in 1000 plans")
    end
  end
end
-- The couple comes back: every place change ends at the same spot, so place changes no longer add
-- up (mixed, they had drifted the couple a median 64 cm by the end of the plan, 128 cm at the 90th
-- percentile), and the generator closes with the ending that brings the couple home. Measured on
-- the footplans (stepspace.footplans), independently of the generator: the centre of the four feet.
local stepspace = require "stepspace"
local home, farthest = 0, 0
for seed = 1, 100 do
  local plan = danceplan.generate { song = song, rules = rules, moves = moves, seed = seed }
  local fl, fp = stepspace.footplans(plan, song)
  local feet = {}
  local function stand(who, fplan)
    local st = fplan:start()
    feet[who .. "left"], feet[who .. "right"] = st.left, st.right
  end
  stand("l", fl)
  stand("p", fp)
  local function centre()
    local x, z = 0, 0
    for _, f in pairs(feet) do x, z = x + f.x / 4, z + f.z / 4 end
    return x, z
  end
  local x0, z0 = centre()
  local steps = {}
  for who, fplan in pairs { l = fl, p = fp } do
    for _, s in ipairs(fplan:steps()) do steps[#steps + 1] = { t = s.touch_down, key = who .. s.foot, at = s.f1 } end
  end
  table.sort(steps, function(a, b) return a.t < b.t end)
  for _, s in ipairs(steps) do
    feet[s.key] = s.at
    local x, z = centre()
    farthest = math.max(farthest, math.sqrt((x - x0) ^ 2 + (z - z0) ^ 2))
  end
  local x, z = centre()
  if math.sqrt((x - x0) ^ 2 + (z - z0) ^ 2) <= 2 then home = home + 1 end
end
print(("seeds 1-100: the couple ends within 2 cm of where it started in %d %%; never farther than %.0f cm from it")
  :format(home, farthest))
assert(home >= 95, "the couple comes back by the end of the plan")
assert(farthest <= 100, "place changes do not add up: the couple stays within a metre of its start")
-- The turn steps are marked as pivots on the ball of the foot (duet/footplan.h, for synthesis):
-- every move that spins or turns a half turn has them, the basics and the shines none. Each
-- leader move with each of its Matches as a one-move plan, as tests/lua/synthesis_salsa_moves.lua.
local turning = { TurnRight = true, HookTurn = true, CrossBodyLead = true, Enchufla = true, DileQueNo = true,
  PartnerRightTurn_P = true, PartnerLeftTurn_P = true, HookTurn_P = true, InsideTurn_P = true, OutsideTurn_P = true,
  Copa_P = true, CrossBodyLead_P = true, Enchufla_P = true, DileQueNo_P = true }
local pivots = {}  -- move -> pivot steps seen
-- One 8-count move, then standing: twelve beats at 180 bpm.
local writer = require("midi").new { ppq = 480 }
writer:tempo(0, 180)
writer:meter(0, 4, 4)
writer:note(1, 1, 0, 480 * 12, 60, 90)
local song_path = os.tmpname()
writer:save(song_path)
local bar_and_a_half = require("midi").load(song_path)
os.remove(song_path)
for _, m in ipairs(rules:moves()) do
  for _, p in ipairs(rules:matches(m)) do
    for seed = 1, 200 do
      local plan = danceplan.generate { song = bar_and_a_half, rules = rules, moves = moves, seed = seed, first = m }
      local b = plan:beat(1)
      if b.partner and b.partner.move == p then
        local fl, fp = stepspace.footplans(plan, bar_and_a_half)
        for _, fplan in ipairs { fl, fp } do
          for _, st in ipairs(fplan:steps()) do
            if st.move == m or st.move == p then
              pivots[st.move] = (pivots[st.move] or 0) + (st.pivot and 1 or 0)
            end
          end
        end
        break
      end
    end
  end
end
for move, n in pairs(pivots) do
  if turning[move] then assert(n > 0, move .. ": its turn steps are not marked as pivots")
  else assert(n == 0, move .. ": " .. n .. " steps marked as pivots in a move that does not turn") end
end
for move in pairs(turning) do assert(pivots[move], move .. ": not danced in any one-move plan") end
print("danceplan_salsa_repertoire: ok")
