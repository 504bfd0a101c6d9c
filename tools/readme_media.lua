-- tools/readme_media.lua: the README's pictures, made anew from the main job's results, so that
-- they show the motion as it is today (run it after a change that alters what a viewer sees).
--
--   ./dev.sh run --no-video                 # the main job, seed 7, into out/
--   build/bin/duet tools/readme_media.lua   # then: docs/duet.png, docs/danceplan.png, docs/duet.gif
--
-- docs/duet.png is the report's frame; docs/danceplan.png the chart; docs/duet.gif one 8-count
-- of the duet (about 2.7 s from the report's frame on, 480 x 270 at 15 fps) through ffmpeg's
-- palette filters. Options: --out DIR (the main job's folder, default out), --docs DIR (default docs).
local options = require "duet.options"
local specs = {
  { "out", "out", "the main job's results", type = "string" },
  { "docs", "docs", "where the pictures go", type = "string" },
}

local function copy(from, to)
  local f = assert(io.open(from, "rb"), from .. ": missing (run the main job first)")
  local data = f:read("a")
  f:close()
  duet.write_file(to, data)
end

options.main(arg, specs, "tools/readme_media.lua", function(o)
  local stepspace, viewer = require "stepspace", require "viewer"
  local plan = require("danceplan").load(o.out .. "/danceplan.xml")
  local report = assert(io.open(o.out .. "/report.md", "rb"), o.out .. "/report.md: missing (run the main job first)")
  local text = report:read("a")
  report:close()
  local song_path = assert(text:match("Song `([^`]+)`"), o.out .. "/report.md: no song named")
  local frame_time = tonumber(text:match("a frame of the duet at ([%d.]+) s")) or 0
  local song = require("midi").load(song_path)
  local fl, fp = stepspace.footplans(plan, song)
  local couple = {
    leader = stepspace.load_bvh(o.out .. "/leader.bvh"), partner = stepspace.load_bvh(o.out .. "/partner.bvh"),
    plan = plan, song = song, footplans = { fl, fp },
  }

  copy(o.out .. "/duet.png", o.docs .. "/duet.png")
  copy(o.out .. "/danceplan.png", o.docs .. "/danceplan.png")

  -- One 8-count from the report's frame on, as PNG frames, then a GIF with its own palette.
  local frames = os.tmpname()
  os.remove(frames)
  duet.make_dirs(frames)
  local seconds = 8 * 60 / song.bpm
  local r = { frames = frames, from = frame_time, to = frame_time + seconds, size = { 480, 270 }, fps = 15,
              samples = 4, audio = false, quiet = true }
  for k, v in pairs(couple) do r[k] = v end
  viewer.render(r)
  local gif = o.docs .. "/duet.gif"
  local ok = os.execute(("ffmpeg -hide_banner -loglevel error -y -framerate 15 -i '%s/frame_%%06d.png' "
    .. "-vf 'split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse=dither=bayer' -loop 0 '%s'"):format(frames, gif))
  os.execute(("rm -rf '%s'"):format(frames))
  if not ok then error("ffmpeg could not write " .. gif, 0) end
  print(("wrote %s/duet.png, %s/danceplan.png and %s (%.1f s from %.1f s)"):format(o.docs, o.docs, gif, seconds, frame_time))
end)
