-- scripts/salsa.lua: the main job — from a song to a finished duet.
--
--   duet scripts/salsa.lua [--song F] [--rules F] [--moves F] [--seed N] [--mocap DIR]
--                          [--reference DIR] [--out DIR] [--view] [--no-video] [--bpm N]
--                          [--min-bpm N] [--max-bpm N] [--strict]
--
-- Loads the song, generates the danceplan, writes out/danceplan.xml and its chart, converts it
-- to footplans, synthesizes both dancers (from the built-in example steps, or the BVH clips in
-- --mocap), joins their hands, writes out/leader.bvh, out/partner.bvh and out/duet.glb (glTF),
-- renders out/duet.mp4 with the music (or opens the window with --view), and writes out/report.md
-- (with a Naturalness section against the real couples of --reference, default the --mocap
-- folder, when it has any).
-- A mistake in the command line or an input file (a missing or unreadable song, rules or moves,
-- an --out that cannot be a folder, an unknown option): one line, exit status 2, nothing written.
-- The options and the run are duet.job's (lua/duet/job.lua), shared with scripts/dance.lua.
local job = require "duet.job"
local pipeline = require "duet.pipeline"

job.main(arg, "scripts/salsa.lua", job.specs(pipeline.defaults()))
