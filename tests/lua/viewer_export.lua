-- viewer.export: the dancers as one .glb (docs/gltf.md), its summary and its errors, through the
-- real duet binary.
local viewer = require "viewer"

local tmp = os.getenv("TMPDIR") or "/tmp"
local dir = tmp .. "/duet-lua-export-" .. tostring(os.time()) .. "-" .. tostring(math.random(1e6))
assert(os.execute("mkdir -p '" .. dir .. "'"))
local function contains(s, part) return tostring(s):find(part, 1, true) ~= nil end

local leader = viewer.mannequin { seconds = 2, fps = 60 }
local partner = viewer.mannequin { dancer = "partner", seconds = 2, fps = 60 }
local r = viewer.export { path = dir .. "/duet.glb", leader = leader, partner = partner }
assert(r.path == dir .. "/duet.glb", r.path)
assert(r.skins == 2 and r.joints == 62 and r.frames == 121, ("%d skins, %d joints, %d frames"):format(r.skins, r.joints, r.frames))
assert(math.abs(r.seconds - 2) < 1e-9, r.seconds)
assert(r.vertices > 4000 and r.triangles > 8000, r.vertices)
local f = assert(io.open(r.path, "rb"))
local bytes = f:read("a")
f:close()
assert(#bytes == r.bytes and bytes:sub(1, 4) == "glTF", #bytes)

-- One dancer is enough; nothing, a path that is not .glb, a folder that is not there are not.
assert(viewer.export { path = dir .. "/leader.glb", leader = leader }.skins == 1)
local ok, err = pcall(viewer.export, { path = dir .. "/none.glb" })
assert(not ok and contains(err, "nothing to export"), err)
ok, err = pcall(viewer.export, { path = dir .. "/duet.gltf", leader = leader })
assert(not ok and contains(err, "path") and contains(err, ".glb"), err)
ok, err = pcall(viewer.export, { path = dir .. "/no/such/duet.glb", leader = leader })
assert(not ok and contains(err, dir .. "/no/such/duet.glb") and contains(err, "cannot write"), err)
ok, err = pcall(viewer.export, { leader = leader })
assert(not ok and contains(err, "path"), err)
ok, err = pcall(viewer.export, { path = dir .. "/x.glb", leader = leader, partenr = partner })
assert(not ok and contains(err, "partner"), err)

os.execute("rm -rf '" .. dir .. "'")
print("viewer_export: ok")
