#!/usr/bin/env bash
# The dance job (scripts/dance.lua) end to end, without video: every dance in media/ runs and
# meets the report's goals; the user's mistakes about the music exit 2 with one line and write
# nothing (a song too short for the first move, an unknown --dance, a meter --strict refuses,
# a tempo range that runs backwards).
#   dances.sh DUET_EXE SOURCE_DIR
set -euo pipefail
duet=$1
cd "$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "dances: $*" >&2; exit 1; }

# Expects exit status 2, `pattern` on standard error, and no output folder.
refused() {
  local pattern=$1; shift
  local out="$tmp/refused"
  set +e
  "$duet" "$@" --out "$out" --no-video > /dev/null 2> "$tmp/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2: $(cat "$tmp/err")"
  grep -q -- "$pattern" "$tmp/err" || fail "$*: expected '$pattern' on standard error, got: $(cat "$tmp/err")"
  [ ! -e "$out" ] || fail "$*: wrote $out"
}

# A 0.01 s WAV (44 bytes of header, 441 silent samples).
python3 -c "
import wave
w = wave.open('$tmp/short.wav', 'wb'); w.setnchannels(1); w.setsampwidth(2); w.setframerate(44100)
w.writeframes(b'\0\0' * 441); w.close()"
refused "too short for the dance's first move" scripts/salsa.lua --song "$tmp/short.wav"
refused "too short for the dance's first move March" scripts/dance.lua --dance merengue --song "$tmp/short.wav"
refused "no such dance (did you mean 'bachata'" scripts/dance.lua --dance bachatta
refused "4 beats a bar, but the dance is in 3/4 (Meter on line 7 of its rules); --strict refuses it" \
  scripts/dance.lua --dance waltz --song media/songs/salsa.mid --strict
refused "runs backwards" scripts/salsa.lua --min-bpm 200 --max-bpm 150

for dance in salsa cha-cha bachata merengue waltz; do
  "$duet" scripts/dance.lua --dance "$dance" --out "$tmp/$dance" --no-video > "$tmp/$dance.log" 2>&1 ||
    { cat "$tmp/$dance.log"; fail "$dance: the job failed"; }
  grep -q "all goals met" "$tmp/$dance.log" || { cat "$tmp/$dance.log"; fail "$dance: goals missed"; }
  grep -q "fit the dance's [34]/4" "$tmp/$dance/report.md" || fail "$dance: the report says nothing of the meter"
done
grep -q 'ParentMove="Basic" MoveBeat="3"' "$tmp/cha-cha/danceplan.xml" || fail "cha-cha: no Basic"
grep -q '<AndStep ParentMove=' "$tmp/cha-cha/danceplan.xml" || fail "cha-cha: no half-beat steps in the plan"
grep -q '>3&amp;<' "$tmp/cha-cha/danceplan.svg" || fail "cha-cha: the chart does not number the half-beat steps 3&"
# The waltz on the salsa song: it runs, and says the meter does not fit.
"$duet" scripts/dance.lua --dance waltz --song media/songs/salsa.mid --out "$tmp/waltz-salsa" --no-video > /dev/null 2> "$tmp/waltz.err" ||
  fail "waltz on the salsa song failed"
grep -q "warning: .*4 beats a bar, but the dance is in 3/4" "$tmp/waltz.err" || fail "waltz: no meter warning: $(cat "$tmp/waltz.err")"
echo "dances: ok"
