#!/usr/bin/env bash
# The main job end to end, headless, on the default media (and on the CMU clips when
# ../shared/mocap is there): outputs, their checks, determinism, and the usage errors.
#   main_job.sh DUET_EXE SOURCE_DIR [SHARED_DIR] [mocap]
# With "mocap" only the run on the CMU clips (part 4), which exits 77 (skipped) without them; it is
# the test e2e.main_job_mocap, so a missing ../shared/mocap never passes as part of e2e.main_job.
set -euo pipefail
duet=$1
src=$2
shared=${3:-}
mode=${4:-}
cd "$src"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "main job: $*" >&2; exit 1; }

# 4. The real salsa examples, when the CMU clips are there.
if [ "$mode" = mocap ]; then
  if [ -z "$shared" ] || [ ! -d "$shared/mocap" ]; then
    echo "main job: skipped: ../shared/mocap is absent (the CMU clips)"
    exit 77
  fi
  "$duet" scripts/salsa.lua --out "$tmp/m" --mocap "$shared/mocap" --no-video > "$tmp/m.log" 2>&1 || { cat "$tmp/m.log"; fail "--mocap run failed"; }
  grep -q "all goals met" "$tmp/m.log" || { cat "$tmp/m.log"; fail "goals missed with --mocap"; }
  "$duet" tests/e2e/main_job_check.lua "$tmp/m" media/songs/salsa.mid --mocap
  echo "main job (mocap): ok"
  exit 0
fi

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

# 3. Usage errors: every mistake in the command line or an input file exits 2 with one line on
# standard error (no traceback), before anything is written. Each case: NAME, the expected
# message, then the arguments after --out.
bad=$tmp/bad
mkdir -p "$bad"
head -c 4096 /dev/zero | { printf 'RIFF\x24\x10\x00\x00WAVEfmt '; cat; } > "$bad/song.mid"   # a WAV renamed .mid
sed 's|<Edge Type="Rumba" />|<Edge Type="Rumba" /|' media/salsa/rules.xml > "$bad/rules.xml"  # a typo in the XML
grep -q '<Edge Type="Rumba" />' "$bad/rules.xml" && fail "the rules typo was not made"
: > "$bad/moves.xml"                                                                     # an empty moves file
echo "not a folder" > "$bad/out-file"                                                   # an --out that is a file
usage_case() {  # NAME MESSAGE ARGS...
  local name=$1 message=$2 out="$tmp/u-$1"
  shift 2
  set +e
  "$duet" scripts/salsa.lua --out "$out" "$@" > "$tmp/u-$name.log" 2>&1
  local status=$?
  set -e
  [ $status -eq 2 ] || { cat "$tmp/u-$name.log"; fail "$name: exited $status, not 2"; }
  grep -qF -- "$message" "$tmp/u-$name.log" || fail "$name: unclear message: $(cat "$tmp/u-$name.log")"
  [ "$(wc -l < "$tmp/u-$name.log")" -eq 1 ] || fail "$name: more than one line: $(cat "$tmp/u-$name.log")"
  [ -e "$out" ] && fail "$name: still wrote $out"
  return 0
}
usage_case missing-song "no-such-song.mid: no such file" --song "$tmp/no-such-song.mid"
usage_case unknown-option "unknown option '--sead'; did you mean '--seed'?" --sead 7
usage_case wav-as-midi "$bad/song.mid" --song "$bad/song.mid"
usage_case rules-typo "$bad/rules.xml" --rules "$bad/rules.xml"
usage_case empty-moves "$bad/moves.xml" --moves "$bad/moves.xml"
usage_case no-mocap "no .bvh files there" --mocap "$bad"
usage_case bad-seed "--seed: an integer expected, got 'x'" --seed x
# An --out that is a file: checked before any work, and the file is left as it was.
set +e
"$duet" scripts/salsa.lua --out "$bad/out-file" > "$tmp/u-out-file.log" 2>&1
status=$?
set -e
[ $status -eq 2 ] || { cat "$tmp/u-out-file.log"; fail "an --out that is a file exited $status, not 2"; }
grep -qF "out-file: a file is there, not a folder" "$tmp/u-out-file.log" || fail "an --out file: unclear message: $(cat "$tmp/u-out-file.log")"
[ "$(wc -l < "$tmp/u-out-file.log")" -eq 1 ] || fail "an --out file: more than one line"
grep -q "^song\|^inputs\|^danceplan" "$tmp/u-out-file.log" && fail "an --out file: work began before the check"
[ "$(cat "$bad/out-file")" = "not a folder" ] || fail "an --out file was changed"
# --view without a display: refused before any work, not after it.
set +e
env -u DISPLAY -u WAYLAND_DISPLAY "$duet" scripts/salsa.lua --out "$tmp/u-view" --view > "$tmp/u-view.log" 2>&1
status=$?
set -e
[ $status -eq 2 ] || { cat "$tmp/u-view.log"; fail "--view without a display exited $status, not 2"; }
grep -qF -- "--view: no display" "$tmp/u-view.log" || fail "--view without a display: unclear message: $(cat "$tmp/u-view.log")"
[ -e "$tmp/u-view" ] && fail "--view without a display still wrote $tmp/u-view"
# The traceback is there for a bug report under DUET_LOG=debug, and only there.
set +e
DUET_LOG=debug "$duet" scripts/salsa.lua --out "$tmp/u-debug" --rules "$bad/rules.xml" > "$tmp/u-debug.log" 2>&1
status=$?
set -e
[ $status -eq 2 ] || fail "DUET_LOG=debug: a bad rules file exited $status, not 2"
grep -q "stack traceback" "$tmp/u-debug.log" || fail "DUET_LOG=debug: no traceback: $(cat "$tmp/u-debug.log")"
grep -q "stack traceback" "$tmp/u-rules-typo.log" && fail "a traceback without DUET_LOG=debug"

echo "main job: ok"
