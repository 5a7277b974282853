#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for SECONDS each, seeded from the bundled examples
# and the test files (docs/fuzzing.md). Fails on any crash, leak, timeout or round-trip
# difference; a finding is left as crash-*/leak-*/timeout-* in the build's fuzz-findings folder.
#   tests/fuzz/run.sh [SECONDS] [BUILD_DIR]      (defaults: 60, build/fuzz)
# FUZZ_TIMEOUT (seconds an input may take, default 10) can be raised for runs on a busy machine.
set -euo pipefail
seconds=${1:-60}
cd "$(dirname "$0")/../.."
build=${2:-build/fuzz}
findings="$build/fuzz-findings"
mkdir -p "$findings"
for target in fuzz_project_loader fuzz_svg_reader fuzz_dxf_reader fuzz_point_text; do
    corpus="$build/fuzz-corpus/$target"
    mkdir -p "$corpus"
    case $target in
    fuzz_project_loader) seeds=(-name '*.curves'); dict=tests/fuzz/project.dict ;;
    fuzz_svg_reader) seeds=(-name '*.svg'); dict=tests/fuzz/svg.dict ;;
    fuzz_dxf_reader) seeds=(-name '*.dxf'); dict=tests/fuzz/dxf.dict ;;
    fuzz_point_text) seeds=(-name '*.csv' -o -name '*.txt' -o -name '*.tsv'); dict= ;;
    esac
    find resources/examples tests/data docs \( "${seeds[@]}" \) -size -64k -exec cp -n {} "$corpus/" \;
    echo "== $target for ${seconds} s"
    # the corpus grows in place, so a later run starts from what this one found
    log="$build/$target.log"
    status=0
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "$build/bin/$target" "$corpus" ${dict:+-dict=$dict} -max_total_time="$seconds" \
        -max_len=65536 -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$findings/" >"$log" 2>&1 || status=$?
    grep -E '^(Done|stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb)|cov: ' "$log" | tail -5
    # slow-unit-* files are notes, not findings
    if [ "$status" -ne 0 ] || compgen -G "$findings/[!s]*" >/dev/null; then
        tail -60 "$log" >&2
        echo "$target: findings in $findings:" >&2
        ls "$findings" >&2
        exit 1
    fi
done
