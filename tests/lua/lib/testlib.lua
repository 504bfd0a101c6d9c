-- testlib: what the Lua tests share (require "tests.lua.lib.testlib"; the tests run from the
-- source folder). Files, temporary folders and honest skips: a test whose plug-in or data is
-- missing exits 77, which ctest reports as skipped, never as passed.
local M = {}

-- The module, or a skip naming it and why the test needs it.
function M.require_or_skip(test, module)
  local ok, m = pcall(require, module)
  if not ok then
    print(("%s: skipped: the %s plug-in is not built"):format(test, module))
    os.exit(77)
  end
  return m
end

function M.shell_quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

-- A file's bytes, or nil when it cannot be read.
function M.read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local bytes = f:read("a")
  f:close()
  return bytes
end

function M.write(path, bytes)
  local f = assert(io.open(path, "wb"))
  f:write(bytes)
  f:close()
end

-- A new empty folder under TMPDIR (or /tmp), with `sub` made inside it when given.
function M.temp_dir(sub)
  local dir = os.tmpname()
  os.remove(dir)
  assert(os.execute("mkdir -p " .. M.shell_quote(sub and dir .. "/" .. sub or dir)))
  return dir
end

function M.contains(s, part) return s:find(part, 1, true) ~= nil end

return M
