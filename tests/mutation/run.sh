#!/usr/bin/env bash
# Mutation run: each deliberate breakage of tests/mutation/mutations.txt is applied in a scratch
# copy of this source tree (never in place), the affected targets rebuilt there, the relevant
# tests run (ctest -R), and a table printed of which breakages the tests caught ("killed") and
# which survived. Not part of CI (README.md in this folder).
#   tests/mutation/run.sh [NAME...]        all mutations, or only those named
# Environment: DUET_MUTATION_DIR (scratch, default /tmp/duet-mutation; its build is kept for the
# next run), DUET_MUTATION_JOBS (build jobs, default 2), DUET_SHARED_DIR (as for ctest).
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
list=$src/tests/mutation/mutations.txt
scratch=${DUET_MUTATION_DIR:-/tmp/duet-mutation}
jobs=${DUET_MUTATION_JOBS:-2}
copy=$scratch/src
build=$scratch/build
case "$scratch" in "$src"|"$src"/*) echo "run.sh: DUET_MUTATION_DIR must be outside the source tree" >&2; exit 2;; esac

# The mutations: name, targets, test regex, file, original, replacement.
mapfile -t lines < <(grep -v '^\s*\(#\|$\)' "$list")
selected=()
for line in "${lines[@]}"; do
  name=${line%% @@ *}
  if (($# == 0)); then selected+=("$line"); continue; fi
  for want in "$@"; do [ "$want" = "$name" ] && selected+=("$line"); done
done
((${#selected[@]})) || { echo "run.sh: no mutation selected (names: $(printf '%s\n' "${lines[@]}" | sed 's/ @@ .*//' | tr '\n' ' '))" >&2; exit 2; }

# The working tree into the copy (uncommitted changes included; build and output folders left
# out): only files whose bytes differ are written, so they get a new modification time and the
# kept build rebuilds exactly those (keeping the source's times would miss a file edited after
# the copy's last build); files gone from the tree go from the copy.
echo "== copying $src to $copy"
mkdir -p "$copy" "$build"
python3 - "$src" "$copy" <<'PY'
import os, shutil, sys
src, copy = sys.argv[1], sys.argv[2]
def skip(rel):
    top = rel.split(os.sep)[0]
    return top in (".git", "out", "build") or top.startswith("build-")
def files_of(top):
    for root, dirs, files in os.walk(top):
        rel_root = os.path.relpath(root, top)
        dirs[:] = [d for d in dirs if not skip(os.path.normpath(os.path.join(rel_root, d)))]
        for f in files:
            yield os.path.normpath(os.path.join(rel_root, f))
seen = set()
for rel in files_of(src):
    seen.add(rel)
    a, b = os.path.join(src, rel), os.path.join(copy, rel)
    if os.path.islink(a) or not os.path.isfile(a):
        continue
    with open(a, "rb") as fa:
        data = fa.read()
    if os.path.isfile(b):
        with open(b, "rb") as fb:
            if fb.read() == data:
                continue
    os.makedirs(os.path.dirname(b), exist_ok=True)
    with open(b, "wb") as fb:
        fb.write(data)
    shutil.copymode(a, b)
for rel in list(files_of(copy)):
    if rel not in seen:
        os.remove(os.path.join(copy, rel))
PY
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "== configuring $build (the first run builds the targets from scratch: a while)"
  cmake -S "$copy" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo ${DUET_SHARED_DIR:+-DDUET_SHARED_DIR=$DUET_SHARED_DIR} > "$scratch/configure.log"
fi

field() { # field LINE N: the N-th field (1-based) of a mutation line
  python3 - "$1" "$2" <<'PY'
import sys
parts = sys.argv[1].split(" @@ ")
print(parts[int(sys.argv[2]) - 1].strip())
PY
}
# apply FILE ORIGINAL REPLACEMENT: exits 3 when the original is not there exactly once.
apply() {
  python3 - "$1" "$2" "$3" <<'PY'
import sys
path, old, new = sys.argv[1], sys.argv[2].replace("\\n", "\n"), sys.argv[3].replace("\\n", "\n")
text = open(path).read()
n = text.count(old)
if n != 1:
    print(f"the original snippet occurs {n} times in {path}", file=sys.stderr)
    sys.exit(3)
open(path, "w").write(text.replace(old, new))
PY
}
build_targets() { nice cmake --build "$build" -j "$jobs" --target $1 > "$scratch/build.log" 2>&1; }
run_tests() { (cd "$build" && ctest -R "$1" --output-on-failure --timeout 900 > "$scratch/ctest.log" 2>&1); }

# The unmutated tests must pass first, or nothing can be concluded.
all_targets=$(for l in "${selected[@]}"; do field "$l" 2; done | tr ' ' '\n' | sort -u | tr '\n' ' ')
all_tests=$(for l in "${selected[@]}"; do field "$l" 3; done | sort -u | paste -sd'|')
echo "== building $all_targets"
build_targets "$all_targets" || { tail -30 "$scratch/build.log"; echo "run.sh: the unmutated build fails" >&2; exit 1; }
echo "== baseline: ctest -R '$all_tests'"
run_tests "$all_tests" || { tail -40 "$scratch/ctest.log"; echo "run.sh: the unmutated tests fail" >&2; exit 1; }

results=()
survivors=0
for line in "${selected[@]}"; do
  name=$(field "$line" 1); targets=$(field "$line" 2); tests=$(field "$line" 3); file=$(field "$line" 4)
  original=$(field "$line" 5); replacement=$(field "$line" 6)
  cp "$copy/$file" "$scratch/original"
  start=$(date +%s)
  if ! apply "$copy/$file" "$original" "$replacement" 2> "$scratch/apply.log"; then
    result="STALE ($(cat "$scratch/apply.log"))"
  elif ! build_targets "$targets"; then
    result="no build (not a valid mutation)"
    cp "$scratch/build.log" "$scratch/$name.build.log"
  elif run_tests "$tests"; then
    result="SURVIVED"
    survivors=$((survivors + 1))
  else
    failed=$(grep -E '^[[:space:]]*[0-9]+ - ' "$scratch/ctest.log" | sed -E 's/^[[:space:]]*[0-9]+ - //; s/ \(.*//' | paste -sd, || true)
    # The doctest cases that failed, in order: the first named, the others counted.
    # (doctest heads MESSAGE output of passing cases too: only a case with an ERROR line counts)
    cases=$(awk '/^TEST CASE:  /{c=substr($0, 13)} /ERROR: / && c != "" && !seen[c]++ {print c}' "$scratch/ctest.log")
    ncases=$(printf '%s' "$cases" | grep -c . || true)
    detail=""
    if [ "$ncases" -gt 0 ]; then
      detail=": \"$(printf '%s\n' "$cases" | head -1)\""
      [ "$ncases" -gt 1 ] && detail+=" and $((ncases - 1)) more case(s)"
    fi
    result="killed by ${failed:-the tests}$detail"
  fi
  cp "$scratch/ctest.log" "$scratch/$name.ctest.log" 2> /dev/null || true
  cp "$scratch/original" "$copy/$file"  # restore (the next build recompiles it)
  touch "$copy/$file"
  results+=("$(printf '| %s | %s | %s | %ss |' "$name" "$file" "$result" $(($(date +%s) - start)))")
  echo "${results[-1]}"
done

echo
echo "| mutation | file | result | time |"
echo "|---|---|---|---|"
printf '%s\n' "${results[@]}"
echo
echo "$survivors of ${#selected[@]} survived (logs: $scratch/<name>.ctest.log)"
# Leave the scratch build matching the unmutated sources for the next run.
build_targets "$all_targets" || true
[ "$survivors" -eq 0 ]
