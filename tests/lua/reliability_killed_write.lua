-- reliability_killed_write: a run killed half-way through writing its output leaves no
-- half-written file where the output goes: the old file stays byte for byte, or no file at all.
--
-- The writer is a second duet process saving a large MIDI file through the midi plug-in
-- (MidiWriter:save -> write_file_atomic) under a file-size limit (ulimit -f) smaller than the
-- file, so the kernel kills it (SIGXFSZ) in the middle of writing, every time. The temporary
-- file it leaves behind proves the kill came half-way; it is never the output's name.
local t = require "tests.lua.lib.testlib"
local midi = t.require_or_skip("reliability_killed_write", "midi")
local exe = os.getenv("DUET_EXE") or "build/bin/duet"
local shell_quote, read, write = t.shell_quote, t.read, t.write
local function files_in(dir)
  local names = {}
  local p = assert(io.popen("ls -A " .. shell_quote(dir)))
  for n in p:lines() do names[#names + 1] = n end
  p:close()
  table.sort(names)
  return names
end

local dir = t.temp_dir()
local out = dir .. "/song.mid"

-- The writer: `notes` notes, about 8 bytes each, then one save to arg[1].
local writer_script = dir .. "/writer.lua"
write(writer_script, [[
local midi = require "midi"
local notes = tonumber(arg[2])
local w = midi.new{ppq = 480}
for i = 0, notes - 1 do w:note(1, 1, i * 120, 60, 48 + i % 24, 90) end
w:save(arg[1])
print("saved")
]])
local function song_bytes(notes)
  local w = midi.new{ppq = 480}
  for i = 0, notes - 1 do w:note(1, 1, i * 120, 60, 48 + i % 24, 90) end
  return w:bytes()
end

local big_notes = 400000
local big = song_bytes(big_notes)
local limit_blocks = 1024  -- ulimit -f counts 512-byte blocks in sh: 512 KiB, far below #big
assert(#big > 4 * limit_blocks * 512, "the file must be much larger than the size limit")

-- Runs the writer under the limit; returns the shell's status for it (128 + signal if killed).
local function killed_writer()
  local cmd = ("ulimit -f %d; %s %s %s %d > %s 2>&1; echo $? > %s"):format(limit_blocks, shell_quote(exe),
      shell_quote(writer_script), shell_quote(out), big_notes, shell_quote(dir .. "/log"), shell_quote(dir .. "/status"))
  os.execute("sh -c " .. shell_quote(cmd))
  return tonumber(read(dir .. "/status"))
end

-- The temporary files a killed writer left, removed after checking they are only partial.
local function partial_leftovers()
  local left = {}
  for _, n in ipairs(files_in(dir)) do
    if n:match("^song%.mid.+") then
      local bytes = read(dir .. "/" .. n)
      assert(#bytes < #big, n .. ": a leftover temporary file should be cut short, is " .. #bytes .. " bytes")
      left[#left + 1] = n
      os.remove(dir .. "/" .. n)
    end
  end
  return left
end

-- 1. No file before: none after.
local status = killed_writer()
assert(status and status > 128, "the writer was not killed (status " .. tostring(status) .. "): " .. (read(dir .. "/log") or ""))
assert(read(out) == nil, "a killed first write left a file at the output path")
local left = partial_leftovers()
assert(#left >= 1, "no temporary file left: the kill did not come half-way through the write")

-- 2. An older complete file stays, byte for byte.
local old = song_bytes(100)
write(out, old)
status = killed_writer()
assert(status and status > 128, "the writer was not killed (status " .. tostring(status) .. ")")
assert(read(out) == old, "the killed write changed the existing output")
assert(#partial_leftovers() >= 1, "no temporary file left: the kill did not come half-way through the write")

-- 3. Without the limit the same writer completes, and the output is the whole file.
os.remove(out)
local cmd = ("%s %s %s %d > %s 2>&1"):format(shell_quote(exe), shell_quote(writer_script), shell_quote(out),
    big_notes, shell_quote(dir .. "/log"))
assert(os.execute(cmd), "the writer failed without a size limit: " .. (read(dir .. "/log") or ""))
assert(read(out) == big, "the complete write is not the writer's bytes")
assert(#files_in(dir) == 4, "a completed write left extra files: " .. table.concat(files_in(dir), " "))

os.execute("rm -rf " .. shell_quote(dir))
print(("a write killed half-way (%d of %d bytes allowed) left no output file and kept the old one"):format(
    limit_blocks * 512, #big))
