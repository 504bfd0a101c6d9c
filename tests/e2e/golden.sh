#!/usr/bin/env bash
# The main job's outputs, byte for byte: the SHA-256 of danceplan.xml, danceplan.svg, both
# footplan CSVs, both BVH files and report.md for seeds 3, 7 and 11, against tests/e2e/golden.sha256.
# A change that alters the outputs on purpose says so in its commit message and updates the file
# in the same commit:
#   tests/e2e/golden.sh --update build/bin/duet . ../shared        (by hand; CI only checks)
#
#   golden.sh [--update] DUET_EXE SOURCE_DIR SHARED_DIR builtin|mocap
# "mocap" runs with --mocap SHARED_DIR/mocap and exits 77 (skipped) when that folder is absent.
set -euo pipefail
update=0
if [ "${1:-}" = "--update" ]; then update=1; shift; fi
duet=$(realpath "$1")
src=$(realpath "$2")
shared=$3
modes=${4:-"builtin mocap"}
cd "$src"
golden=tests/e2e/golden.sha256
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
files="danceplan.xml danceplan.svg leader.footplan.csv partner.footplan.csv leader.bvh partner.bvh report.md"

for mode in $modes; do
  extra=()
  if [ "$mode" = mocap ]; then
    if [ ! -d "$shared/mocap" ]; then
      echo "golden: skipped: $shared/mocap is absent (the CMU clips)"
      exit 77
    fi
    extra=(--mocap "$shared/mocap")
  fi
  for seed in 3 7 11; do
    out="$tmp/$mode-$seed"
    "$duet" scripts/salsa.lua --no-video --seed "$seed" --out "$out" "${extra[@]}" > "$out.log" 2>&1 ||
      { cat "$out.log"; echo "golden: the main job failed ($mode, seed $seed)" >&2; exit 1; }
    for f in $files; do
      # The report names the --mocap folder as given, which depends on where ../shared is: the
      # checksum is of the report with that name replaced.
      if [ "$mode" = mocap ] && [ "$f" = report.md ]; then
        sum=$(sed "s|${shared}/mocap|<mocap>|g" "$out/$f" | sha256sum | cut -d' ' -f1)
      else
        sum=$(sha256sum < "$out/$f" | cut -d' ' -f1)
      fi
      echo "$sum  $mode/seed$seed/$f"
    done
  done
done > "$tmp/now"

if [ $update = 1 ]; then
  # Keep the lines of the modes not run, replace those that were.
  { [ -f "$golden" ] && grep -v -F -f <(awk '{print $2}' "$tmp/now") "$golden" || true; cat "$tmp/now"; } |
    sort -k2 > "$tmp/new"
  mv "$tmp/new" "$golden"
  echo "golden: wrote $golden"
  exit 0
fi
status=0
while read -r sum name; do
  want=$(awk -v n="$name" '$2 == n {print $1}' "$golden")
  if [ -z "$want" ]; then echo "golden: $name has no recorded checksum in $golden" >&2; status=1
  elif [ "$want" != "$sum" ]; then echo "golden: $name changed (an intended change updates $golden, see its header)" >&2; status=1
  fi
done < "$tmp/now"
[ $status = 0 ] && echo "golden: $(wc -l < "$tmp/now") outputs identical ($modes)"
exit $status
