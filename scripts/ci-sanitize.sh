#!/usr/bin/env bash
# Sanitizer build (AddressSanitizer + UndefinedBehaviorSanitizer, every report
# fatal) of the core, formation-cli and their tests, then runs those tests.
#   BUILD_DIR   build directory (default build-asan)
#   JOBS        parallel jobs (default nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${BUILD_DIR:-build-asan}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
# -O1 with line tables: what the sanitizers recommend, and much faster to build;
# NDEBUG as in the release build (tests/core uses Eigen in ways its debug asserts refuse).
flags="-O1 -gline-tables-only -DNDEBUG -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
start=$(date +%s)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DFD_BUILD_GUI=OFF -DFD_BUILD_BENCH=OFF -DFD_SANITIZED=ON
cmake --build "$dir" -j"$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$dir" --output-on-failure -j"$jobs"
echo "ci-sanitize: passed in $(( $(date +%s) - start )) s"
