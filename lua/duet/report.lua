-- duet.report: what the main job measured, as a Markdown report and a one-screen summary.
--
--   local report = require "duet.report"
--   duet.write_file("out/report.md", report.markdown(results))   -- results from pipeline.run
--   print(report.summary(results))
--
-- The report holds only figures that the inputs and the seed decide, so the same run writes
-- the same report; timings go to the summary.
local M = {}

local function fmt(v, f)
  if v == nil then return "–" end
  return (f or "%.2f"):format(v)
end

-- The goals of the synthesis issue, each as {label, value, goal text, met?}.
function M.goals(e)
  local goals = {}
  local function add(label, value, goal, met) goals[#goals + 1] = { label, value, goal, met } end
  for _, who in ipairs { "leader", "partner" } do
    local d = e[who]
    add(who .. ": touch-downs within one frame of the beat",
      ("%d / %d"):format(d.touchdowns_within_frame or 0, d.steps or 0), "all",
      d.touchdowns_within_frame == d.steps)
    add(who .. ": placement error mean / max (cm)",
      fmt(d.placement_mean_cm, "%.3f") .. " / " .. fmt(d.placement_max_cm, "%.3f"), "≤ 1 / ≤ 3",
      (d.placement_mean_cm or 1e9) <= 1 and (d.placement_max_cm or 1e9) <= 3)
    add(who .. ": planted-foot slide mean (cm per stance)", fmt(d.slide_mean_cm, "%.3f"), "≤ 0.5",
      (d.slide_mean_cm or 1e9) <= 0.5)
  end
  local c = e.couple
  add("couple: closest trunks (cm)", fmt(c.trunk_min_cm, "%.1f"), "≥ 20", (c.trunk_min_cm or 0) >= 20)
  add("couple: hip-to-hip median (cm)", fmt(c.hip_median_cm, "%.1f"), "about 72 (CMU), rarely < 40",
    (c.hip_median_cm or 0) >= 40 and (c.hip_median_cm or 1e9) <= 110)
  return goals
end

function M.markdown(r)
  local lines = {}
  local function w(s) lines[#lines + 1] = s or "" end
  local s = r.plan:summary()
  local e = r.evaluation
  w("# duet report")
  w()
  w(("Song `%s`: %.1f s, %d beats, %.0f bpm at the start. Rules `%s`, moves `%s`, seed %d; example steps: %s.")
    :format(r.options.song, r.song.duration, #r.song:beats(), r.song.bpm, r.options.rules, r.options.moves,
      r.options.seed, r.options.mocap and ("the BVH clips in `" .. r.options.mocap .. "`") or "the built-in set"))
  if r.music and (#r.music.lines > 0 or #r.music.warnings > 0) then
    -- How the song was heard for this dance (duet.music): its tempo range, half or double time, meter.
    w()
    for _, l in ipairs(r.music.lines) do w(l) end
    for _, l in ipairs(r.music.warnings) do w("**Warning:** " .. l) end
  end
  w()
  w(("![a frame of the duet at %.1f s](duet.png)"):format(r.frame_time))
  w()
  w("## Goals")
  w()
  w("| measure | value | goal | met |")
  w("|---|---|---|---|")
  for _, g in ipairs(M.goals(e)) do
    w(("| %s | %s | %s | %s |"):format(g[1], g[2], g[3], g[4] and "yes" or "**no**"))
  end
  w()
  w("## The danceplan")
  w()
  w(("%d leader moves over %d beats (%.1f s); %d beats at the end left still. `plan:check` against the rules: %s.")
    :format(s.moves, s.beats, s.duration, s.still_beats or 0, #r.check == 0 and "no problems" or (#r.check .. " problems")))
  w()
  w("| leader move | times |   | partner move | times |")
  w("|---|---|---|---|---|")
  local function sorted(t)
    local k = {}
    for name in pairs(t or {}) do k[#k + 1] = name end
    table.sort(k)
    return k
  end
  local lm, pm = sorted(s.leader_moves), sorted(s.partner_moves)
  for i = 1, math.max(#lm, #pm) do
    w(("| %s | %s | | %s | %s |"):format(lm[i] or "", lm[i] and s.leader_moves[lm[i]] or "", pm[i] or "",
      pm[i] and s.partner_moves[pm[i]] or ""))
  end
  w()
  w("![every footprint of both dancers, numbered by beat](danceplan.png)")
  w()
  if r.drifts and #r.drifts > 0 then
    w("Moves whose footprints do not return to where they began (corrected over the move's steps):")
    w()
    for _, d in ipairs(r.drifts) do
      w(("- %s, %s (beats %s-%s): %.1f cm, %.1f°"):format(d.dancer, d.move or "?", tostring(d.first_beat or "?"),
        tostring(d.last_beat or "?"), d.distance, d.degrees))
    end
    w()
  end
  if r.out_of_reach and #r.out_of_reach > 0 then
    w("Moves whose footprints put held hands out of reach (the dancers' centres more than 130 cm apart):")
    w()
    for _, d in ipairs(r.out_of_reach) do
      w(("- %s (beats %d-%d): %.0f cm"):format(d.move, d.first_beat, d.last_beat, d.distance))
    end
    w()
  end
  w("## Motion")
  w()
  w("| | leader | partner |")
  w("|---|---|---|")
  local function row(label, key, f)
    w(("| %s | %s | %s |"):format(label, fmt(e.leader[key], f), fmt(e.partner[key], f)))
  end
  row("steps", "steps", "%d")
  row("touch-down − beat, mean (ms)", "timing_mean_ms", "%.1f")
  row("touch-down − beat, max (ms)", "timing_max_ms", "%.1f")
  row("placement error, mean (cm)", "placement_mean_cm", "%.3f")
  row("placement error, max (cm)", "placement_max_cm", "%.3f")
  row("heading error, max (°)", "heading_error_max_deg", "%.3f")
  row("planted-foot slide, mean (cm)", "slide_mean_cm", "%.3f")
  row("planted-foot slide, max (cm)", "slide_max_cm", "%.3f")
  row("root drift (cm)", "root_drift_cm", "%.1f")
  row("leg IK pull on planted feet, mean (cm)", "ik_correction_mean_cm", "%.2f")
  row("leg IK pull on planted feet, max (cm)", "ik_correction_max_cm", "%.2f")
  w()
  w("The leg IK pull is how far leg IK had to move each planted foot from where the blended examples put it (per stance, its largest distance): a placement of 0.000 cm says the IK reached its target, this says how far it had to pull.")
  w()
  local c = e.couple
  w(("Couple: trunks never closer than %s cm, legs %s cm; hip to hip median %s cm (5th percentile %s, min %s, max %s); facing each other %s%% of frames.")
    :format(fmt(c.trunk_min_cm, "%.1f"), fmt(c.legs_min_cm, "%.1f"), fmt(c.hip_median_cm, "%.1f"), fmt(c.hip_p5_cm, "%.1f"),
      fmt(c.hip_min_cm, "%.1f"), fmt(c.hip_max_cm, "%.1f"), fmt(c.facing_fraction and 100 * c.facing_fraction, "%.0f")))
  if r.hands then
    w()
    local h = r.hands
    local function share(n, d) return 100 * (n or 0) / math.max(1, d or 0) end
    w(("Hands: %d arm solves over %d frames (%d = %.2f%% short of their target, goal at most 0.5%%); joined palms at most %.2f cm apart while IK is fully on.")
      :format(h.solved_arms or 0, h.frames or 0, h.short_of_target or 0, share(h.short_of_target, h.solved_arms), h.worst_joined_gap or 0))
    w()
    w(("Hands held in %d frames: closest leader–partner wrist pair median %.1f cm (goal 10–22); palms facing (normals ≥ 150° apart) in %.1f%% of held pairs (goal ≥ 90%%); palm contact gap ≤ 2 cm in %.1f%% (goal ≥ 99%%).")
      :format(h.held_frames or 0, h.held_wrist_median or 0, 100 * (h.palms_facing or 0), 100 * (h.contact_within_2cm or 0)))
    w()
    w(("Elbows (all four arms, %d arm frames): bent backwards %d frames (goal 0), off the hinge plane by more than 45° %.2f%% (goal ≤ 1%%), locked straight (> 170°) %.2f%% (goal ≤ 5%%).")
      :format(h.elbow_frames or 0, h.elbow_backwards or 0, share(h.elbow_off_hinge, h.elbow_frames), share(h.elbow_straight, h.elbow_frames)))
    if h.near_head_frames then
      w()
      w(("Arms clear of the bodies (goal: no arm segment within 5 cm, except the closed hold's hand on the back and on the shoulder): within 5 cm of the other dancer's head in %.2f%% of frames, of the other's trunk in %.2f%%, a forearm of its own trunk in %.2f%%.")
        :format(share(h.near_head_frames, h.frames), share(h.near_other_trunk_frames, h.frames), share(h.near_own_trunk_frames, h.frames)))
    end
    if h.turn_held_pairs then
      w()
      w(("Turns under the arm: %d held pairs while a dancer turns; the held hands above the turner's head in %.1f%% of them.")
        :format(h.turn_held_pairs, share(h.turn_over_head, h.turn_held_pairs)))
    end
  end
  if r.popping then
    w()
    for _, who in ipairs { "leader", "partner" } do
      local p = r.popping[who]
      w(("Hands, %s: %d IK switches; the largest per-frame hand-joint jump at a switch is %.2f cm, against a 99th percentile of %.2f cm of per-frame hand motion (goal: at most twice it).")
        :format(who, p.switches or 0, p.worst_switch or 0, p.p99 or 0))
    end
  end
  w()
  if r.naturalness then require("duet.naturalness").markdown(w, r.naturalness, r.naturalness_pairs, r.naturalness_dir) end
  if r.options.mocap then
    w("The example steps came from the CMU Graphics Lab Motion Capture Database. The data used in this project was")
    w("obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217.")
    w()
  end
  if r.chart_pages and #r.chart_pages > 1 then
    -- A long plan's chart: its pages and the overview, linked (a one-page chart is in the list below).
    local links = {}
    for i, f in ipairs(r.chart_pages) do links[#links + 1] = ("[%d](%s)"):format(i, f:match("[^/]+$") or f) end
    w("## Chart")
    w()
    w(("The danceplan chart in %d pages: %s; the whole song at a glance: [overview](danceplan-overview.svg) ([PNG](danceplan-overview.png)).")
      :format(#r.chart_pages, table.concat(links, ", ")))
    w()
  end
  w("## Files")
  w()
  for _, f in ipairs(r.files) do
    if not f:match("report%.md$") then w("- `" .. (f:match("[^/]+$") or f) .. "`") end
  end
  w()
  return table.concat(lines, "\n")
end

-- One screen: what was made, the goals, where the files are, and how long it took.
function M.summary(r)
  local lines = {}
  local s = r.plan:summary()
  lines[#lines + 1] = ("duet: %d moves, %d beats, %.1f s of dance, seed %d"):format(s.moves, s.beats, s.duration, r.options.seed)
  local failed = 0
  for _, g in ipairs(M.goals(r.evaluation)) do
    lines[#lines + 1] = ("  %-52s %-16s %s"):format(g[1], g[2], g[4] and "ok" or "MISSED (goal " .. g[3] .. ")")
    if not g[4] then failed = failed + 1 end
  end
  lines[#lines + 1] = ("  %d files in %s/ in %.1f s%s"):format(#r.files, r.options.out, r.seconds or 0,
    r.video_seconds and (" (video %.1f s)"):format(r.video_seconds) or "")
  lines[#lines + 1] = failed == 0 and "  all goals met" or ("  %d goals missed"):format(failed)
  return table.concat(lines, "\n")
end

return M
