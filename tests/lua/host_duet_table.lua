-- The global duet table: version, plugins(), log(), write_file(), make_dirs(), now().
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

local t0 = duet.now()
assert(type(t0) == "number" and duet.now() >= t0)

for _, p in ipairs(duet.plugins()) do
  assert(p.status == "loaded", p.file .. ": " .. tostring(p.error))
end
os.remove(dir .. "/a/b/x.txt"); os.remove(dir .. "/a/b"); os.remove(dir .. "/a"); os.remove(dir)
print("duet table: ok")
