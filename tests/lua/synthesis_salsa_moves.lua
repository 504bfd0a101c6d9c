-- Every salsa move on its own (issue 17): each leader move of media/salsa with each partner move
-- it matches, as a one-move plan, through footplans, synthesis on the built-in steps, the hands
-- and the evaluation, meets the report's goals: every touch-down within a frame of its beat,
-- placement within 1 cm on average (3 cm at most), planted feet sliding 0.5 cm or less, trunks at
-- least 20 cm apart (in a cross-body lead too) and no leg through the other dancer's leg.
-- Needs the midi, danceplan and ik plug-ins (skipped when they are not built).
local stepspace = require "stepspace"
local ok_midi, midi = pcall(require, "midi")
local ok_plan, danceplan = pcall(require, "danceplan")
local ok_ik, ik = pcall(require, "ik")
if not (ok_midi and ok_plan and ok_ik) then
  print("skipped: the midi, danceplan and ik plug-ins are needed")
  os.exit(77)
end

local rules = danceplan.load_rules "media/salsa/rules.xml"
local moves = danceplan.load_moves "media/salsa/moves.xml"

-- Three bars at 180 bpm (the default song's tempo): one 8-count move and a bar standing still.
local writer = midi.new { ppq = 480 }
writer:tempo(0, 180)
writer:meter(0, 4, 4)
writer:note(1, 1, 0, 480 * 12, 60, 90)
local song_path = os.tmpname()
writer:save(song_path)
local song = midi.load(song_path)
os.remove(song_path)

local db = stepspace.database()
local LEGS_APART_CM = 8  -- leg bones' centre lines closer than this: one leg through the other
local only = os.getenv("DUET_MOVE")  -- to look at one move: DUET_MOVE=CrossBodyLead
local failures, rows = {}, {}
for _, move in ipairs(rules:moves()) do
  if not only or only == move then
    for _, partner in ipairs(rules:matches(move)) do
      -- The generator pairs a random Match: draw seeds until this one comes.
      local plan
      for seed = 1, 200 do
        local p = danceplan.generate { song = song, rules = rules, moves = moves, seed = seed, first = move }
        local b = p:beat(1)
        if b.partner and b.partner.move == partner then plan = p break end
      end
      assert(plan, move .. " with " .. partner .. ": no seed pairs them")
      assert(plan:summary().moves == 1)
      local fl, fp = stepspace.footplans(plan, song)
      local leader = stepspace.synthesize(fl, db, { fps = 60, role = "leader" })
      local follower = stepspace.synthesize(fp, db, { fps = 60, role = "partner" })
      ik.hands { leader = leader, partner = follower, plan = plan, song = song }
      local e = stepspace.evaluate { leader = leader, partner = follower, footplans = { fl, fp }, song = song }
      local c = e.couple
      local row = ("%-17s %-19s"):format(move, partner)
      for _, who in ipairs { "leader", "partner" } do
        local d = e[who]
        row = row .. (" | %s %d/%d %.2f/%.2f cm slide %.2f"):format(who:sub(1, 1), d.touchdowns_within_frame, d.steps,
          d.placement_mean_cm, d.placement_max_cm, d.slide_mean_cm)
        local function need(ok, what) if not ok then failures[#failures + 1] = move .. "/" .. partner .. ": " .. who .. " " .. what end end
        need(d.touchdowns_within_frame == d.steps, "touch-downs within a frame")
        need(d.placement_mean_cm <= 1 and d.placement_max_cm <= 3, "placement")
        need(d.slide_mean_cm <= 0.5, "slide")
      end
      row = row .. (" | trunks %.1f legs %.1f cm"):format(c.trunk_min_cm, c.legs_min_cm)
      if c.trunk_min_cm < 20 then failures[#failures + 1] = move .. "/" .. partner .. ": trunks closer than 20 cm" end
      if c.legs_min_cm < LEGS_APART_CM then failures[#failures + 1] = move .. "/" .. partner .. ": a leg through the other's" end
      rows[#rows + 1] = row
      print(row)
    end
  end
end
for _, f in ipairs(failures) do print("MISSED " .. f) end
assert(#failures == 0, #failures .. " goals missed")
print(("synthesis_salsa_moves: ok (%d pairs)"):format(#rows))
