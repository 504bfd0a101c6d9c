-- readme_examples: the README's Lua examples run in order, as one script, and print what their
-- `-->` comments say. A README whose examples have drifted from the code fails here.
--
--   duet tests/e2e/readme_examples.lua [README.md]    (from the source folder)
--
-- Every ```lua block between "## Lua API" and the next "## " heading is taken, in order, and run
-- as one chunk (so later examples use what earlier ones made, as a reader would). A line
--   print(a, b)   --> 1  two   (a note)
-- expects that print to write the tokens `1` and `two`: tokens are compared one by one, numbers
-- to 6 significant digits; the expectation may go on with a note in parentheses, which is not
-- compared. Lines without `-->`, or whose `-->` follows no print, are only run.
local readme = arg[1] or "README.md"

local function fail(message)
  io.stderr:write("readme_examples: " .. message .. "\n")
  os.exit(1)
end

local f = io.open(readme, "rb")
if not f then fail(readme .. ": cannot open (run from the source folder)") end
local text = f:read("a")
f:close()

-- The Lua API section's lua blocks, with the README line each chunk line came from.
local chunk, origin = {}, {}
local in_api, in_block = false, false
local n = 0
for line in (text .. "\n"):gmatch("(.-)\n") do
  n = n + 1
  if line:match("^## ") then in_api = line:match("^## Lua API") ~= nil end
  if in_api then
    if in_block then
      if line:match("^```") then in_block = false
      else
        chunk[#chunk + 1] = line
        origin[#chunk] = n
      end
    elseif line:match("^```lua") then
      in_block = true
    end
  end
end
if #chunk == 0 then fail(readme .. ": no ```lua block under \"## Lua API\"") end

-- The expectations: chunk line -> tokens after `-->` (up to a parenthesised note).
local function tokens(s)
  local t = {}
  for word in s:gmatch("%S+") do t[#t + 1] = word end
  return t
end
local expected = {}
for i, line in ipairs(chunk) do
  local code, want = line:match("^(.-)%-%->%s*(.*)$")
  if code and code:find("print", 1, true) then
    local words = tokens(want)
    for k, w in ipairs(words) do
      if w:sub(1, 1) == "(" then
        for j = #words, k, -1 do words[j] = nil end
        break
      end
    end
    expected[i] = words
  end
end

local function same(got, want)
  if got == want then return true end
  local a, b = tonumber(got), tonumber(want)
  if a and b then return math.abs(a - b) <= 1e-6 * math.max(1, math.abs(a), math.abs(b)) end
  return false
end

-- print, recording what each line of the chunk printed.
local printed = {}
local real_print = print
local chunk_name = "=" .. readme
print = function(...)
  local info = debug.getinfo(2, "Sl")
  local parts = {}
  for i = 1, select("#", ...) do parts[i] = tostring((select(i, ...))) end
  local line = table.concat(parts, "\t")
  if info and info.source == chunk_name then
    printed[info.currentline] = printed[info.currentline] or {}
    table.insert(printed[info.currentline], line)
  end
  real_print(line)
end

local fn, err = load(table.concat(chunk, "\n"), chunk_name)
if not fn then
  local at = tonumber(err:match(":(%d+):"))
  fail(("%s:%s: the examples do not compile: %s"):format(readme, at and origin[at] or "?", err))
end
local ok, run_err = xpcall(fn, debug.traceback)
if not ok then
  local at = tonumber(tostring(run_err):match(readme:gsub("%p", "%%%0") .. ":(%d+):"))
  if tostring(run_err):find("cannot open a window", 1, true) and not os.getenv("DISPLAY") then
    io.stderr:write(("readme_examples: skipped at %s:%s: viewer.show needs a display (run under xvfb-run)\n"):format(readme, origin[at] or "?"))
    os.exit(77)
  end
  fail(("%s:%s: an example failed: %s"):format(readme, at and origin[at] or "?", run_err))
end
print = real_print

local checked, wrong = 0, 0
for i = 1, #chunk do
  local want = expected[i]
  if want then
    checked = checked + 1
    local got = printed[i] and tokens(printed[i][1]) or nil
    local good = got ~= nil and #got >= #want
    if good then
      for k = 1, #want do
        if not same(got[k], want[k]) then good = false end
      end
      -- More printed than expected is wrong too, unless the expectation stopped at a note.
      if #got > #want and not chunk[i]:match("%-%->.-%(") then good = false end
    end
    if not good then
      wrong = wrong + 1
      io.stderr:write(("%s:%d: printed [%s], the README says [%s]\n"):format(readme, origin[i],
        printed[i] and table.concat(tokens(printed[i][1]), " ") or "nothing", table.concat(want, " ")))
    end
  end
end
if wrong > 0 then fail(("%d of %d printed results differ from the README"):format(wrong, checked)) end
real_print(("readme_examples: %d lines of examples ran; %d printed results match the README"):format(#chunk, checked))
