#!/usr/bin/env bash
# The main job end to end, headless, on the default media (and on the CMU clips when
# ../shared/mocap is there): outputs, their checks, determinism, and the usage errors.
#   main_job.sh DUET_EXE SOURCE_DIR [SHARED_DIR]
set -euo pipefail
duet=$1
src=$2
shared=${3:-}
cd "$src"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "main job: $*" >&2; exit 1; }

# 1. The full job with the video.
"$duet" scripts/salsa.lua --out "$tmp/a" --seed 7 > "$tmp/a.log" 2>&1 || { cat "$tmp/a.log"; fail "the main job failed"; }
for f in danceplan.xml danceplan.svg leader.footplan.csv partner.footplan.csv leader.bvh partner.bvh duet.mp4 duet.png report.md; do
  [ -s "$tmp/a/$f" ] || fail "out/$f is missing"
done
grep -q "all goals met" "$tmp/a.log" || { cat "$tmp/a.log"; fail "goals missed"; }
ls "$tmp/a" | grep -q '\.tmp-' && fail "a temporary file was left behind"
"$duet" tests/e2e/main_job_check.lua "$tmp/a" media/songs/salsa.mid

# 2. The same seed again (without the video): byte-identical plan, footplans and motion.
"$duet" scripts/salsa.lua --out "$tmp/b" --seed 7 --no-video > "$tmp/b.log" 2>&1 || { cat "$tmp/b.log"; fail "second run failed"; }
for f in danceplan.xml leader.footplan.csv partner.footplan.csv leader.bvh partner.bvh; do
  cmp -s "$tmp/a/$f" "$tmp/b/$f" || fail "$f differs between two runs with the same seed"
done
[ -e "$tmp/b/duet.mp4" ] && fail "--no-video wrote a video"
# The report too, between two runs with the same options.
"$duet" scripts/salsa.lua --out "$tmp/b2" --seed 7 --no-video > /dev/null 2>&1 || fail "third run failed"
cmp -s "$tmp/b/report.md" "$tmp/b2/report.md" || fail "report.md differs between two runs with the same options"
# Another seed gives another plan.
"$duet" scripts/salsa.lua --out "$tmp/c" --seed 8 --no-video > /dev/null 2>&1 || fail "seed 8 failed"
cmp -s "$tmp/a/danceplan.xml" "$tmp/c/danceplan.xml" && fail "seeds 7 and 8 gave the same plan"

# 3. Usage errors: a clear message, exit status 2, nothing written.
set +e
"$duet" scripts/salsa.lua --out "$tmp/d" --song "$tmp/no-such-song.mid" > "$tmp/d.log" 2>&1
status=$?
set -e
[ $status -eq 2 ] || fail "a missing song exited $status, not 2"
grep -q "no-such-song.mid: no such file" "$tmp/d.log" || fail "a missing song: unclear message: $(cat "$tmp/d.log")"
[ -e "$tmp/d" ] && fail "a missing song still wrote $tmp/d"
set +e
"$duet" scripts/salsa.lua --out "$tmp/e" --sead 7 > "$tmp/e.log" 2>&1
status=$?
set -e
[ $status -eq 2 ] || fail "an unknown option exited $status, not 2"
grep -q "unknown option '--sead'" "$tmp/e.log" || fail "an unknown option: unclear message: $(cat "$tmp/e.log")"
[ -e "$tmp/e" ] && fail "an unknown option still wrote $tmp/e"

# 4. The real salsa examples, when the CMU clips are there.
if [ -n "$shared" ] && [ -d "$shared/mocap" ]; then
  "$duet" scripts/salsa.lua --out "$tmp/m" --mocap "$shared/mocap" --no-video > "$tmp/m.log" 2>&1 || { cat "$tmp/m.log"; fail "--mocap run failed"; }
  grep -q "all goals met" "$tmp/m.log" || { cat "$tmp/m.log"; fail "goals missed with --mocap"; }
  "$duet" tests/e2e/main_job_check.lua "$tmp/m" media/songs/salsa.mid --mocap
else
  echo "main job: skipped the --mocap run: ../shared/mocap is absent"
fi
echo "main job: ok"
