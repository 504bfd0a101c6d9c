#!/usr/bin/env bash
# The main job's window (--view) clicked as a person would, under Xvfb with xdotool: the seed
# field holds --seed, and Regenerate makes a new duet from the run's own inputs with that seed
# (the window says "regenerated with seed N" in its log, which goes to standard error).
#   view_regenerate.sh DUET_EXE SOURCE_DIR
set -euo pipefail
duet=$1
src=$2
for tool in xvfb-run xdotool; do
  command -v $tool > /dev/null || { echo "view_regenerate: skipped: no $tool (Debian's xvfb, xdotool)"; exit 77; }
done
if [ -z "${VIEW_REGENERATE_IN_XVFB:-}" ]; then
  VIEW_REGENERATE_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
cd "$src"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "view_regenerate: $*" >&2; cat "$tmp/err" >&2; exit 1; }

"$duet" scripts/salsa.lua --view --seed 8 --out "$tmp/out" > "$tmp/log" 2> "$tmp/err" &
job=$!
window=$(xdotool search --sync --onlyvisible --name "duet viewer" | head -1)
sleep 2  # the first frames: ImGui lays the panel out
# The panel sits 330 px from the right edge of the 1280 x 720 window (plugins/viewer/panel.cpp);
# its Regenerate button is at (996, 87) there.
xdotool mousemove --window "$window" 996 87 click 1
for _ in $(seq 60); do
  grep -q "regenerated with seed\|regenerate failed" "$tmp/err" && break
  sleep 1
done
xdotool key --window "$window" Escape
wait $job || fail "the main job with --view failed"
grep -q "regenerate failed" "$tmp/err" && fail "Regenerate failed"
grep -q "regenerated with seed 8, IK on" "$tmp/err" || fail "no 'regenerated with seed 8' after the click"
[ -s "$tmp/out/report.md" ] || fail "no report.md after the window closed"
echo "view_regenerate: ok"
