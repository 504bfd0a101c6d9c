-- duet.options: command-line options for duet scripts.
--
--   local options = require "duet.options"
--   local opts = options.parse(arg, {
--     { "song",  "media/songs/salsa.mid", "the song (MIDI or audio)" },
--     { "seed",  7,                       "random seed", type = "integer" },
--     { "view",  false,                   "open the window instead of rendering" },
--   })
--
-- Each spec entry is { name, default, help, type = "string"|"integer"|"number"|"boolean" }
-- (the type defaults to the default value's type). `--name value` sets a value, `--name`
-- alone sets a boolean to true and `--no-name` to false. An unknown option, a missing or
-- malformed value raises an error of class options.UsageError, whose message names the
-- option and the closest valid one (or lists them); options.main() turns it into exit status 2.
local M = {}

M.UsageError = setmetatable({}, { __tostring = function() return "duet.options.UsageError" end })
local UsageError = M.UsageError
UsageError.__index = UsageError
UsageError.__tostring = function(e) return e.message end

local function usage_error(message)
  error(setmetatable({ message = message }, UsageError), 0)
end

local function kind_of(spec)
  return spec.type or math.type(spec[2]) or type(spec[2])
end

local function convert(spec, text)
  local kind = kind_of(spec)
  if kind == "integer" then
    local v = math.tointeger(tonumber(text))
    if not v then usage_error(("--%s: an integer expected, got '%s'"):format(spec[1], text)) end
    return v
  elseif kind == "number" or kind == "float" then
    local v = tonumber(text)
    if not v then usage_error(("--%s: a number expected, got '%s'"):format(spec[1], text)) end
    return v
  end
  return text
end

-- "unknown option '--sead'; did you mean '--seed'?", or the list of options when no name is
-- close: the closest name comes from the host's duet.closest_name (host/core/error.cpp), the same
-- rule the plug-ins' option tables follow.
local function unknown_option(given, names)
  local closest = duet and duet.closest_name and given:match("^%-") and duet.closest_name(given, names)
  if closest then return ("unknown option '%s'; did you mean '%s'?"):format(given, closest) end
  return ("unknown option '%s'; expected one of: %s"):format(given, table.concat(names, ", "))
end

-- The help text for a spec list, one option a line.
function M.help(specs, program)
  local lines = { ("usage: duet %s [options]"):format(program or "script.lua") }
  for _, s in ipairs(specs) do
    local kind = kind_of(s)
    local left = kind == "boolean" and ("--" .. s[1]) or ("--%s %s"):format(s[1], kind:upper())
    local default = s[2] == nil and "" or (" (default: %s)"):format(tostring(s[2]))
    lines[#lines + 1] = ("  %-22s %s%s"):format(left, s[3] or "", default)
  end
  return table.concat(lines, "\n")
end

-- Parses the script arguments `args` (the global `arg`) against `specs`; returns a table of
-- values by name, with `help = true` when --help was given.
function M.parse(args, specs)
  local by_name, values, names = {}, {}, {}
  for _, s in ipairs(specs) do
    by_name[s[1]] = s
    values[s[1]] = s[2]
    names[#names + 1] = "--" .. s[1]
  end
  local i = 1
  while i <= #args do
    local a = args[i]
    if a == "--help" or a == "-h" then
      values.help = true
    else
      local name = a:match("^%-%-([%w_-]+)$")
      local negated = name and name:match("^no%-(.+)$")
      local spec = name and (by_name[name] or (negated and by_name[negated]))
      if not spec then usage_error(unknown_option(a, names)) end
      if kind_of(spec) == "boolean" then
        values[spec[1]] = not (negated and by_name[negated] == spec)
      else
        i = i + 1
        if args[i] == nil then usage_error(("--%s needs a value"):format(spec[1])) end
        values[spec[1]] = convert(spec, args[i])
      end
    end
    i = i + 1
  end
  return values
end

-- Runs body(values) with parsed options: --help prints the help and exits 0; a usage error
-- prints its one-line message to standard error and exits 2; other errors propagate.
function M.main(args, specs, program, body)
  local ok, values = pcall(M.parse, args, specs)
  if not ok then
    if getmetatable(values) == UsageError then
      io.stderr:write("duet: ", values.message, " (duet ", program or "script.lua", " --help lists the options)\n")
      os.exit(2, true)
    end
    error(values, 0)
  end
  if values.help then
    print(M.help(specs, program))
    return
  end
  return body(values)
end

return M
