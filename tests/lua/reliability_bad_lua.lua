-- reliability_bad_lua: every case in tests/fixtures/bad/lua fails with exactly its message.
--
-- A case is <name>.lua, a chunk that calls a plug-in with a bad option table, and
-- <name>.expected holding "error: <message>", the whole message the call raises (the
-- convention of tests/fixtures/bad, see tests/unit/reliability/bad_inputs.h). Cases whose
-- plug-in is not built are skipped and said so; a changed message fails until its .expected
-- file is changed too.
local dir = "tests/fixtures/bad/lua/"

local function read(path)
  local f = assert(io.open(path, "rb"))
  local text = f:read("a")
  f:close()
  return text
end

local listing = assert(io.popen('ls "' .. dir .. '"'))
local names = {}
for name in listing:lines() do
  if name:match("%.lua$") then names[#names + 1] = name end
end
listing:close()
table.sort(names)

local checked, skipped, failures = 0, 0, {}
for _, name in ipairs(names) do
  local stem = name:sub(1, -5)
  local expected = read(dir .. stem .. ".expected"):gsub("[\r\n]+$", "")
  assert(expected:sub(1, 7) == "error: ", stem .. ".expected: the line must start with 'error: '")
  expected = expected:sub(8)
  local chunk = assert(loadfile(dir .. name))
  local ok, err = pcall(chunk)
  err = tostring(err)
  local missing = err:match("^module '([%w_]+)' not found")
  if not ok and missing then
    print(("skipped %s: plug-in '%s' is not built"):format(name, missing))
    skipped = skipped + 1
  elseif ok then
    failures[#failures + 1] = ("%s: ran without an error\n  expected: %s"):format(name, expected)
  elseif err ~= expected then
    failures[#failures + 1] = ("%s:\n  expected: %s\n  got:      %s"):format(name, expected, err)
  else
    checked = checked + 1
  end
end

if #failures > 0 then error(#failures .. " bad-input cases differ:\n" .. table.concat(failures, "\n"), 0) end
if checked == 0 then
  print("skipped: no case could run (" .. skipped .. " need plug-ins not built here)")
  os.exit(77)
end
print(("%d option-table cases give their exact message (%d skipped)"):format(checked, skipped))
