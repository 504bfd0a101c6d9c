#!/usr/bin/env bash
# e2e.gltf_blender: the main job's out/duet.glb in Blender (tools/blender_import.py), every planted
# foot over its footprint within 1 cm (tests/e2e/blender_feet.py). Skipped (77) without Blender.
#   gltf_blender.sh DUET_EXE SOURCE_DIR
set -euo pipefail
duet=$1 src=$2
command -v blender > /dev/null || { echo "SKIPPED: blender is not installed"; exit 77; }
out=$(mktemp -d "${TMPDIR:-/tmp}/duet-gltf-blender.XXXXXX")
trap 'rm -rf "$out"' EXIT
cd "$src"
"$duet" scripts/salsa.lua --out "$out" --no-video > "$out/job.log"
rc=0
blender -b --factory-startup --python-exit-code 2 --python tests/e2e/blender_feet.py -- "$out" "$src" \
  > "$out/blender.log" 2>&1 || rc=$?
grep -E "^(FAIL|leader|partner|feet|blender_import|Traceback|  File|[A-Za-z]*Error)" "$out/blender.log" || true
exit "$rc"
