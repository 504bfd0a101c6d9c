-- ik.hands on the CMU salsa couple 60_01 / 61_01 with IK keys from a hand-made plan: joined
-- hands while IK is fully on, no popping with the blend window, popping without it, and the
-- joined hands survive saving. Skipped (77) when ../shared/mocap is absent.
local shared = os.getenv("DUET_SHARED_DIR") or "../shared"
local leader_path = shared .. "/mocap/cmu_60_01_salsa_leader.bvh"
local partner_path = shared .. "/mocap/cmu_61_01_salsa_follower.bvh"
local f = io.open(leader_path, "rb")
if not f then
  print("skipped: " .. leader_path .. " is absent")
  os.exit(77)
end
f:close()

local ik = require "ik"
local stepspace = require "stepspace"
local danceplan = require "danceplan"

local function dist(a, b) return math.sqrt((a.x-b.x)^2 + (a.y-b.y)^2 + (a.z-b.z)^2) end

-- The IK keys: beats of a second each; a hand pair is put under IK on a beat when its shoulders
-- stay within reach of each other all through it (the couple walks in from 2 m apart and turns,
-- so some beats are out of reach for any arm IK). Plan codes: 1 both, 2 left, 3 right (partner).
local leader0, partner0 = stepspace.load_bvh(leader_path), stepspace.load_bvh(partner_path)
local p0 = leader0:pose(0)
local reach = dist(p0.LeftArm, p0.LeftForeArm) + dist(p0.LeftForeArm, p0.LeftHand)
local q0 = partner0:pose(0)
reach = reach + dist(q0.RightArm, q0.RightForeArm) + dist(q0.RightForeArm, q0.RightHand)
local beats = math.floor(leader0:duration()) - 1
local codes, on_beats = {}, 0
for b = 1, beats do
  local left_ok, right_ok = true, true  -- the partner's left / right hand's pair
  for t = b - 1.2, b + 0.2, 1 / 30 do   -- the beat plus a blend window either side
    local a, c = leader0:pose(math.max(t, 0)), partner0:pose(math.max(t, 0))
    left_ok = left_ok and dist(a.RightArm, c.LeftArm) < 0.95 * reach
    right_ok = right_ok and dist(a.LeftArm, c.RightArm) < 0.95 * reach
  end
  codes[b] = (left_ok and right_ok) and 1 or left_ok and 2 or right_ok and 3 or 0
  if codes[b] > 0 then on_beats = on_beats + 1 end
end
assert(on_beats >= 5, "too few reachable beats to test with: " .. on_beats)

local lines = {'<DancePlan Moves="1" BeatsPerSecond="1">'}
for b = 1, beats do
  lines[#lines + 1] = string.format('<LeaderStep DanceBeat="%d" ParentMove="Mambo" MoveBeat="1" Foot="2" X="0" Z="0" Rot="0">', b)
  lines[#lines + 1] = string.format('<PartnerStep ParentMove="Mambo" Foot="2" X="0" Z="0" Rot="0" IK="%d" />', codes[b])
  lines[#lines + 1] = '</LeaderStep>'
end
lines[#lines + 1] = '</DancePlan>'
local plan = danceplan.parse(table.concat(lines, "\n"))
print(string.format("%d of %d beats under IK (reach of two arms %.1f cm)", on_beats, beats, reach))

local function load() return stepspace.load_bvh(leader_path), stepspace.load_bvh(partner_path) end
-- Joined: sample the fully-on parts (a blend window away from the switches).
local function worst_gap(leader, partner)
  local worst = 0
  for b = 1, beats do
    local c, prev, next = codes[b], codes[b - 1] or 0, codes[b + 1] or 0
    if c > 0 then
      -- Fully on: inside the beat, and a blend window away from a switch at either end.
      local t0 = (b - 1) + ((prev == c or prev == 1) and 0 or 0.1)
      local t1 = b - ((next == c or next == 1) and 0 or 0.1)
      local fps = leader:fps()
      for f = math.ceil(t0 * fps), math.floor(t1 * fps), 2 do  -- whole frames: no interpolation
        local a, p = leader:pose(f / fps), partner:pose(f / fps)
        if c == 1 or c == 3 then worst = math.max(worst, dist(a.LeftHand, p.RightHand)) end
        if c == 1 or c == 2 then worst = math.max(worst, dist(a.RightHand, p.LeftHand)) end
      end
    end
  end
  return worst
end

local leader, partner = load()
local gap_before = worst_gap(leader, partner)
local l2, p2, report = ik.hands{leader = leader, partner = partner, plan = plan, blend = 0.2}
assert(l2 == leader and p2 == partner, "ik.hands returns the motions it changed")
local gap = worst_gap(leader, partner)
print(string.format("joined hands: wrists at most %.1f cm apart (before IK %.1f cm), palms %.3f cm, %d of %d solves short",
                    gap, gap_before, report.worst_joined_gap, report.short_of_target, report.solved_arms))
-- Palm to palm: the contact points meet, the wrists stay about two palm offsets apart.
assert(report.worst_joined_gap <= 2.0, "joined palms more than 2 cm apart while IK is fully on: " .. report.worst_joined_gap)
assert(gap < 30, "joined wrists further apart than two hands while IK is fully on: " .. gap)

for _, m in ipairs{leader, partner} do
  local pop = ik.popping{motion = m, leader = leader, partner = partner, plan = plan, blend = 0.2}
  print(string.format("blend 0.2: worst jump at a switch %.2f cm, p99 %.2f cm", pop.worst_switch, pop.p99))
  assert(pop.worst_switch <= 2 * pop.p99, "popping with the blend window")
end

-- Saving saves the joined hands.
local tmp = os.tmpname()
partner:save_bvh(tmp)
leader:save_bvh(tmp .. ".leader")
local lr, pr = stepspace.load_bvh(tmp .. ".leader"), stepspace.load_bvh(tmp)
os.remove(tmp); os.remove(tmp .. ".leader")
local saved_gap = worst_gap(lr, pr)
print(string.format("after save and reload: worst gap %.3f cm", saved_gap))
assert(math.abs(saved_gap - gap) < 0.5, "the saved joined hands differ from the ones in memory")

-- Without the window the same check fails: IK pops.
local l0, p0 = load()
ik.hands{leader = l0, partner = p0, plan = plan, blend = 0}
local pop0 = ik.popping{motion = p0, leader = l0, partner = p0, plan = plan, blend = 0}
print(string.format("blend 0: worst jump at a switch %.2f cm, p99 %.2f cm", pop0.worst_switch, pop0.p99))
assert(pop0.worst_switch > 2 * pop0.p99, "expected popping without a blend window")
print("ik_hands_mocap: ok")
