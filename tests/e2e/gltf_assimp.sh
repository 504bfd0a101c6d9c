#!/usr/bin/env bash
# e2e.gltf_assimp: the main job's out/duet.glb read by Debian's assimp (assimp-utils): two meshes
# skinned on the skeleton's joints (as many bones each as leader.bvh has joints), one animation
# as long as the song (the footplan's duration, within a frame). Skipped (77) without assimp.
#   gltf_assimp.sh DUET_EXE SOURCE_DIR
set -euo pipefail
duet=$1 src=$2
command -v assimp > /dev/null || { echo "SKIPPED: assimp is not installed (Debian: assimp-utils)"; exit 77; }
out=$(mktemp -d "${TMPDIR:-/tmp}/duet-gltf-assimp.XXXXXX")
trap 'rm -rf "$out"' EXIT
cd "$src"
"$duet" scripts/salsa.lua --out "$out" --no-video > "$out/job.log"
fail() { echo "FAIL: $*"; exit 1; }

assimp info "$out/duet.glb" > "$out/info.txt" 2>&1 || fail "assimp cannot read duet.glb: $(tail -3 "$out/info.txt")"
field() { sed -n "s/^$1: *\([0-9]*\).*/\1/p" "$out/info.txt" | head -1; }
joints=$(grep -cE '^\s*(ROOT|JOINT) ' "$out/leader.bvh")
[ "$(field Meshes)" = 2 ] || fail "$(field Meshes) meshes (expected 2: one body per dancer)"
[ "$(field Animations)" = 1 ] || fail "$(field Animations) animations (expected 1)"
[ "$(field Bones)" = $((2 * joints)) ] || fail "$(field Bones) bones (expected 2 x $joints)"
for who in leader partner; do
  bones=$(sed -n "s/^ *[0-9]* ($who body): \[[0-9]* \/ \([0-9]*\) \/.*/\1/p" "$out/info.txt")
  [ "$bones" = "$joints" ] || fail "$who body: ${bones:-no} bones (expected $joints, the skeleton's joints)"
done

# The animation's length: assimp counts it in ticks (1000 a second for glTF).
assimp dump "$out/duet.glb" "$out/duet.assxml" -s > /dev/null 2>&1 || fail "assimp dump failed"
read -r ticks rate < <(sed -n 's/.*<Animation name="duet" duration="\([^"]*\)" tick_cnt="\([^"]*\)".*/\1 \2/p' "$out/duet.assxml")
song=$(sed -n 's/^# duration: //p' "$out/leader.footplan.csv")
awk -v t="$ticks" -v r="$rate" -v s="$song" 'BEGIN {
  seconds = t / r
  printf "assimp: 2 meshes, 2 skins x %d joints, animation %.3f s, song %.3f s\n", '"$joints"', seconds, s
  exit (seconds > s - 1.0 / 60 - 1e-3 && seconds < s + 1e-3) ? 0 : 1
}' || fail "the animation lasts $ticks / $rate s, the song $song s (expected within a frame)"
