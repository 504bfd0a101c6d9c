#!/usr/bin/env bash
# run.sh: builds the libFuzzer targets, runs each for a given time on seed corpora taken from
# the tests, and turns every crash, leak, hang or UBSan report into a minimised regression file
# under tests/fixtures/crash/fuzz_<name>/ (replayed by tests/unit/reliability).
#
#   tests/fuzz/run.sh [-j N] [SECONDS] [TARGET...]
#
#   SECONDS  time per target (default 600)
#   TARGET   midi rules moves danceplan bvh footplan (default: every one that is built)
#   -j N     run N targets at once (default 1; the machine is shared)
#
# Work folders (gitignored): tests/fuzz/corpus-<name>/ (the corpus, kept between runs) and
# build-fuzz/fuzz/work-<name>/ (artifacts, log). Exit status 0 when no target found anything,
# 1 when some did (the regression files are then in the working tree), 2 on a usage error.
# Environment: DUET_FUZZ_BUILD (default <source>/build-fuzz), DUET_SHARED_DIR (default
# <source>/../shared; seeds from it are used when it exists), DUET_FUZZ_NO_BUILD=1 (skip the
# build step).
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build_dir=${DUET_FUZZ_BUILD:-$source_dir/build-fuzz}
shared_dir=${DUET_SHARED_DIR:-$source_dir/../shared}
all_targets=(midi rules moves danceplan bvh footplan)

jobs=1
if [[ ${1:-} == -j ]]; then
    jobs=${2:?"-j needs a number"}
    shift 2
fi
seconds=${1:-600}
[[ $# -gt 0 ]] && shift
if ! [[ $seconds =~ ^[0-9]+$ && $jobs =~ ^[0-9]+$ && $jobs -ge 1 ]]; then
    echo "usage: tests/fuzz/run.sh [-j N] [SECONDS] [TARGET...]" >&2
    exit 2
fi
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all_targets[@]}")

# ---- build ---------------------------------------------------------------------------------
if [[ ! -f $build_dir/CMakeCache.txt ]]; then
    (cd "$source_dir" && cmake --preset fuzz -B "$build_dir" \
        -DDUET_PLUGINS="midi;danceplan;stepspace" -DDUET_TEST_AREAS=reliability)
fi
build_list=()
for t in "${targets[@]}"; do
    if [[ ! -f $source_dir/tests/fuzz/fuzz_$t.cpp ]]; then
        echo "run.sh: no tests/fuzz/fuzz_$t.cpp (expected one of: ${all_targets[*]})" >&2
        exit 2
    fi
    build_list+=(--target "fuzz_$t")
done
# DUET_FUZZ_NO_BUILD=1 runs the targets as built (while another build is busy in the tree).
[[ ${DUET_FUZZ_NO_BUILD:-0} == 1 ]] || cmake --build "$build_dir" -j2 "${build_list[@]}"

# ---- seed corpora --------------------------------------------------------------------------
# Copies the files matching the patterns (missing ones are skipped) into a corpus folder.
copy_seeds() {
    local corpus=$1
    shift
    local f
    for f in "$@"; do
        [[ -f $f ]] && cp -f "$f" "$corpus/seed-$(basename "$f")"
    done
    return 0
}

# A small BVH from a big one: the whole hierarchy and its first few frames, so the fuzzer
# mutates structure, not megabytes of numbers.
cut_bvh() {
    local from=$1 to=$2 frames=${3:-4}
    awk -v keep="$frames" '
        /^[ \t]*MOTION/ { motion = 1; print; next }
        motion && /^[ \t]*Frames:/ { print "Frames: " keep; next }
        motion && /^[ \t]*Frame Time:/ { print; data = 1; next }
        data { if (n++ < keep) print; next }
        { print }' "$from" > "$to"
}

seed_corpus() {
    local name=$1 corpus=$source_dir/tests/fuzz/corpus-$1
    local fixtures=$source_dir/tests/fixtures
    mkdir -p "$corpus"
    shopt -s nullglob
    case $name in
        midi)
            copy_seeds "$corpus" "$fixtures"/bad/midi/*.mid "$source_dir"/media/songs/*.mid \
                "$shared_dir"/songs/*.mid "$fixtures"/midi/*.mid ;;
        rules)
            copy_seeds "$corpus" "$source_dir"/media/*/rules.xml "$shared_dir"/fixtures/seed/rules.xml \
                "$fixtures"/bad/xml/rules_*.xml ;;
        moves)
            copy_seeds "$corpus" "$source_dir"/media/*/moves.xml "$shared_dir"/fixtures/seed/moves.xml \
                "$fixtures"/bad/xml/moves_*.xml ;;
        danceplan)
            copy_seeds "$corpus" "$shared_dir"/fixtures/seed/danceplan.xml "$fixtures"/bad/xml/plan_*.xml \
                "$fixtures"/danceplan/*.xml ;;
        footplan)
            copy_seeds "$corpus" "$fixtures"/footplan/*.csv
            ;;
        bvh)
            copy_seeds "$corpus" "$fixtures"/bad/bvh/*.bvh
            local f
            for f in "$source_dir"/media/steps/*.bvh "$shared_dir"/mocap/*.bvh; do
                cut_bvh "$f" "$corpus/seed-cut-$(basename "$f")"
            done ;;
    esac
    # Earlier findings stay in the corpus, so a fixed bug is re-checked first.
    copy_seeds "$corpus" "$fixtures"/crash/fuzz_"$name"/*
    shopt -u nullglob
}

# ---- run one target ------------------------------------------------------------------------
# Runs fuzz_<name>, then minimises each finding into tests/fixtures/crash/fuzz_<name>/.
# Writes "name execs cov ft corpus findings" to work-<name>/summary.
fuzz_one() {
    local name=$1
    local exe=$build_dir/fuzz/fuzz_$name
    local corpus=$source_dir/tests/fuzz/corpus-$name
    local work=$build_dir/fuzz/work-$name
    local crash_dir=$source_dir/tests/fixtures/crash/fuzz_$name
    local dict=$source_dir/tests/fuzz/xml.dict  # rules, moves and danceplan share one
    [[ $name == midi || $name == bvh ]] && dict=$source_dir/tests/fuzz/$name.dict
    rm -rf "$work"
    mkdir -p "$work/artifacts"
    seed_corpus "$name"

    local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048
                -print_final_stats=1 -artifact_prefix="$work/artifacts/")
    [[ -f $dict ]] && args+=(-dict="$dict")
    echo "fuzz_$name: ${seconds}s, corpus $(ls "$corpus" | wc -l) files, log $work/log"
    # libFuzzer stops at the first finding; a non-zero status is read from the artifacts.
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "$exe" "${args[@]}" "$corpus" > "$work/log" 2>&1 || true

    local findings=0 artifact
    for artifact in "$work"/artifacts/{crash,leak,timeout,oom}-*; do
        [[ -f $artifact ]] || continue
        findings=$((findings + 1))
        local kind=${artifact##*/}
        kind=${kind%%-*}
        local minimised=$work/min-${artifact##*/}
        # Minimising keeps the input failing the same way; if it cannot, keep the original.
        if [[ $kind == crash || $kind == leak ]]; then
            "$exe" -minimize_crash=1 -max_total_time=60 -runs=100000 -timeout=10 \
                -exact_artifact_path="$minimised" "$artifact" >> "$work/minimise.log" 2>&1 || true
        fi
        [[ -s $minimised ]] || cp "$artifact" "$minimised"
        mkdir -p "$crash_dir"
        local sum
        sum=$(sha1sum "$minimised" | cut -c1-16)
        cp "$minimised" "$crash_dir/$kind-$sum"
        echo "fuzz_$name: FOUND $kind: tests/fixtures/crash/fuzz_$name/$kind-$sum (log $work/log)"
    done

    # "#123456 DONE cov: 812 ft: 3040 corp: 211/40Kb ..." and "stat::number_of_executed_units: N"
    local done_line execs cov ft corp
    done_line=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$work/log" | tail -1 || true)
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$done_line")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$done_line")
    corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<< "$done_line")
    echo "fuzz_$name ${execs:-?} ${cov:-?} ${ft:-?} ${corp:-?} $findings" > "$work/summary"
}

pids=()
for t in "${targets[@]}"; do
    fuzz_one "$t" &
    pids+=($!)
    if [[ ${#pids[@]} -ge $jobs ]]; then
        wait "${pids[0]}" || true
        pids=("${pids[@]:1}")
    fi
done
for p in "${pids[@]}"; do wait "$p" || true; done

# ---- summary -------------------------------------------------------------------------------
status=0
printf '%-16s %12s %8s %8s %14s %9s\n' target executions cov ft corpus findings
for t in "${targets[@]}"; do
    if [[ ! -f $build_dir/fuzz/work-$t/summary ]]; then
        printf '%-16s %s\n' "fuzz_$t" "did not finish (see $build_dir/fuzz/work-$t/log)"
        status=1
        continue
    fi
    read -r name execs cov ft corp findings < "$build_dir/fuzz/work-$t/summary"
    printf '%-16s %12s %8s %8s %14s %9s\n' "$name" "$execs" "$cov" "$ft" "$corp" "$findings"
    [[ $findings -gt 0 ]] && status=1
done
exit $status
