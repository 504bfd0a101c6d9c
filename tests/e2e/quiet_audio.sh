#!/usr/bin/env bash
# The window's sound on this machine: the audio drivers' own lines ("ALSA lib ...") reach
# standard error only under DUET_LOG=debug; otherwise the viewer says in one line what it plays
# or that it runs silent, through the host log (plugins/viewer/quiet_drivers.cpp, duet/plugin_log.h).
#   quiet_audio.sh DUET_EXE SOURCE_DIR
set -euo pipefail
duet=$1
cd "$2"
command -v xvfb-run > /dev/null || { echo "quiet_audio: skipped: no xvfb-run (Debian's xvfb)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "quiet_audio: $*" >&2; exit 1; }
cat > "$tmp/show.lua" <<'LUA'
local viewer = require "viewer"
local song = require("midi").load "media/songs/salsa.mid"
viewer.show { leader = viewer.mannequin { seconds = 1 }, song = song, close_after = 0.3, size = { 160, 90 } }
LUA
xvfb-run -a "$duet" "$tmp/show.lua" > /dev/null 2> "$tmp/quiet.err" || { cat "$tmp/quiet.err"; fail "the window failed"; }
DUET_LOG=debug xvfb-run -a "$duet" "$tmp/show.lua" > /dev/null 2> "$tmp/debug.err" || fail "the window failed under DUET_LOG=debug"
grep -v "^duet: info: viewer: " "$tmp/quiet.err" && fail "lines other than the viewer's on standard error (above)"
[ "$(grep -c "no audio device\|^duet: info: viewer: playing" "$tmp/quiet.err")" -eq 1 ] ||
  fail "not one line about the sound: $(cat "$tmp/quiet.err")"
# Where the drivers do speak (no sound card: ALSA), DUET_LOG=debug lets them.
if grep -q "no audio device" "$tmp/quiet.err" && ! grep -q "^ALSA lib" "$tmp/debug.err"; then
  echo "quiet_audio: note: no ALSA lines even under DUET_LOG=debug here"
fi
echo "quiet_audio: ok ($(grep -c . "$tmp/debug.err") lines under DUET_LOG=debug, $(grep -c . "$tmp/quiet.err") without)"
