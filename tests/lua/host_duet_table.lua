-- The global duet table: version, plugins(), log(), write_file(), make_dirs(), now(), path_kind(),
-- closest_name().
assert(type(duet.version) == "string" and duet.version:match("^%d+%.%d+%.%d+$"))

local dir = os.tmpname()
os.remove(dir)
duet.make_dirs(dir .. "/a/b")
duet.make_dirs(dir .. "/a/b")  -- again: nothing to do
duet.write_file(dir .. "/a/b/x.txt", "hello")
local f = assert(io.open(dir .. "/a/b/x.txt", "rb"))
assert(f:read("a") == "hello")
f:close()
local ok, e = pcall(duet.write_file, dir .. "/missing/x.txt", "x")
assert(not ok and e:find("cannot write", 1, true), e)
ok, e = pcall(duet.write_file, dir .. "/x.txt")
assert(not ok and e:find("bad argument #2 to", 1, true) and e:find("(string expected, got no value)", 1, true), e)
ok, e = pcall(duet.log, "loud", "x")
assert(not ok and e:find("invalid option 'loud'", 1, true), e)

-- path_kind: what is at a path, and whether it may be written, for checking --out before work.
local kind, writable = duet.path_kind(dir .. "/a/b")
assert(kind == "directory" and writable == true, tostring(kind))
assert(duet.path_kind(dir .. "/a/b/x.txt") == "file")
assert(duet.path_kind(dir .. "/a/b/nothing") == nil)

-- closest_name: the host's suggestion for a misspelt name, nil when nothing is close.
assert(duet.closest_name("--sead", { "--song", "--seed", "--out" }) == "--seed")
assert(duet.closest_name("--tempo", { "--song", "--seed", "--out" }) == nil)

local t0 = duet.now()
assert(type(t0) == "number" and duet.now() >= t0)

for _, p in ipairs(duet.plugins()) do
  assert(p.status == "loaded", p.file .. ": " .. tostring(p.error))
end
os.remove(dir .. "/a/b/x.txt"); os.remove(dir .. "/a/b"); os.remove(dir .. "/a"); os.remove(dir)
print("duet table: ok")
