#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ (clang, ASan + UBSan) in their own
# directory and runs each for a bounded time; fails on any crash, leak,
# sanitizer report, timeout (> 10 s for one input) or allocation above 2 GiB.
#   FUZZ_SECONDS   seconds per target (default 60)
#   FUZZ_BUILD_DIR build directory (default build-fuzz)
#   JOBS           parallel build jobs (default nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
secs=${FUZZ_SECONDS:-60}
dir=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
start=$(date +%s)

cmake -S fuzz -B "$dir" -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$dir" -j"$jobs"

# Seeds: every scenario file of the project (examples, golden run, bad corpus)
# and the expression seeds. The growing corpus lives in the build directory.
seeds_scenario="$dir/seeds/scenario"
mkdir -p "$seeds_scenario" "$dir/corpus/scenario" "$dir/corpus/expression" "$dir/artifacts"
for f in examples/*.json tests/data/golden/*.json tests/data/bad/*.json; do
  [ -f "$f" ] && cp "$f" "$seeds_scenario/$(echo "$f" | tr '/' '_')"
done

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
run() {  # target dict corpus seed-dir: runs one target, prints its summary to $dir/$target.summary
  local target=$1 dict=$2 corpus=$3 seeds=$4 log="$dir/$1.log" summary="$dir/$1.summary"
  if "$dir/$target" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
       -max_len=16384 -dict="$dict" -print_final_stats=1 -artifact_prefix="$dir/artifacts/$target-" \
       "$corpus" "$seeds" >"$log" 2>&1; then
    local runs
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "== $target: $runs executions in $secs s, no crash (corpus $(ls "$corpus" | wc -l) inputs)" >"$summary"
  else
    { echo "== $target: FAILED, see $root/$log"
      grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -20; } >"$summary"
    return 1
  fi
}
# The two targets run side by side (one core each).
run fuzz_scenario fuzz/scenario.dict "$dir/corpus/scenario" "$seeds_scenario" & p1=$!
run fuzz_expression fuzz/expression.dict "$dir/corpus/expression" fuzz/seeds/expression & p2=$!
status=0
wait $p1 || status=1
wait $p2 || status=1
cat "$dir/fuzz_scenario.summary" "$dir/fuzz_expression.summary"
echo "ci-fuzz: $([ $status -eq 0 ] && echo passed || echo FAILED) in $(( $(date +%s) - start )) s"
exit $status
