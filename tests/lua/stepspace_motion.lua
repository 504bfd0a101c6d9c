-- stepspace from Lua: load_bvh, Motion methods, contacts, save_bvh round trip, the databases.
local stepspace = require "stepspace"

local m = stepspace.load_bvh("media/steps/mambo_leader.bvh")
assert(tostring(m):match("^duet.Motion"), tostring(m))
assert(m:frames() == 106, m:frames())
assert(math.abs(m:fps() - 30) < 1e-6)
local joints = m:joints()
assert(joints[1] == "Hips" and #joints == 31, #joints)
assert(m:tpose_first_frame() == false)

local p = m:pose(0.5)
assert(p.LeftFoot and p.LeftFoot.y > 0 and p.LeftFoot.y < 20, "ankle near the floor")
assert(math.abs(p.Hips.qw ^ 2 + p.Hips.qx ^ 2 + p.Hips.qy ^ 2 + p.Hips.qz ^ 2 - 1) < 1e-9)

local contacts = m:contacts()
assert(#contacts == 8, #contacts)
for _, c in ipairs(contacts) do
  assert(c.foot == "left" or c.foot == "right")
  assert(c.first >= 1 and c.last >= c.first and c.last <= m:frames())
end

local out = os.tmpname() .. ".bvh"
m:save_bvh(out)
local back = stepspace.load_bvh(out)
assert(back:frames() == m:frames())
local a, b = m:pose(1.0).RightToeBase, back:pose(1.0).RightToeBase
assert(math.abs(a.x - b.x) + math.abs(a.y - b.y) + math.abs(a.z - b.z) < 1e-3)
os.remove(out)

-- Errors name the problem and never crash.
local ok, err = pcall(stepspace.load_bvh, "tests/fixtures/bad/bvh/short_row.bvh")
assert(not ok and err:match("short_row.bvh:20: frame 2 has 7 values"), err)
ok, err = pcall(m.save_bvh, m, out, { decimal = 3 })
assert(not ok and err:match("did you mean 'decimals'"), err)

-- The built-in database and a database from files, with a cache round trip.
local db = stepspace.database()
assert(tostring(db):match("^duet.StepDatabase"))
assert(db:size() >= 70, db:size())
local best = db:query { foot = "left", f0z = -20, f1x = -35, f1z = -15, f1yaw = math.pi / 2, swing = 0.17, k = 3 }
assert(#best == 3 and best[1].distance <= best[2].distance)
assert(best[1].foot == "left")

local db2 = stepspace.database { "media/steps/mambo_leader.bvh", "media/steps/cumbia_leader.bvh" }
assert(db2:size() > 0 and db2:size() < db:size())
local cache = os.tmpname()
db2:save(cache)
local db3 = stepspace.load_database(cache)
assert(db3:size() == db2:size())
os.remove(cache)

ok, err = pcall(stepspace.database, { 42 })
assert(not ok and err:match("entry 1"), err)
print("stepspace_motion: ok")
