-- scripts/salsa.lua: the main job. Until every stage has landed, it loads each plug-in and
-- reports what it found (a smoke run), so that the registry is exercised end to end.
local out = "out"
for i = 1, #arg do
  if arg[i] == "--out" then out = arg[i + 1] end
end
for _, name in ipairs { "midi", "danceplan", "stepspace", "ik", "viewer" } do
  local ok, module = pcall(require, name)
  print(string.format("%-10s %s", name, ok and "loaded" or ("FAILED: " .. tostring(module))))
end
