#!/usr/bin/env bash
# The C++ SDK as a user gets it: `cmake --install BUILD --prefix TMP --component sdk`,
# then a project of its own built against TMP with find_package(FormationDesigner)
# and, separately, with pkg-config; both print the Theorem 1 bound of SCENARIO,
# which must equal formation-cli analyze's theorem1_bound exactly.
#   consumer.sh BUILD_DIR CONSUMER_SRC CLI SCENARIO OUTDIR [CXX_LAUNCHER]
set -eu
build=$1 src=$2 cli=$3 scenario=$4 out=$5 launcher=${6:-}
rm -rf "$out" && mkdir -p "$out"
prefix="$out/prefix"
cmake --install "$build" --prefix "$prefix" --component sdk >"$out/install.log"
for f in include/formation/analysis.h lib/cmake/FormationDesigner/FormationDesignerConfig.cmake; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
args=()
[ -n "$launcher" ] && args+=("-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher")
cmake -S "$src" -B "$out/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "${args[@]}" \
  >"$out/configure.log" || { cat "$out/configure.log"; echo "FAIL: configure"; exit 1; }
cmake --build "$out/cmake-build" >"$out/build.log" || { tail -30 "$out/build.log"; echo "FAIL: build"; exit 1; }
got_cmake=$("$out/cmake-build/consumer" "$scenario")
pc_dir=$(dirname "$(find "$prefix" -name formation-designer.pc | head -1)")
# shellcheck disable=SC2046
${launcher:+$launcher} g++ -std=c++20 -O1 "$src/main.cpp" -o "$out/consumer-pc" \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs formation-designer) \
  || { echo "FAIL: the pkg-config build"; exit 1; }
got_pc=$("$out/consumer-pc" "$scenario")
want=$("$cli" analyze "$scenario" | python3 -c 'import json, sys; print("theorem1_bound %.17g" % json.load(sys.stdin)["theorem1_bound"])')
echo "cmake consumer:      $got_cmake"
echo "pkg-config consumer: $got_pc"
echo "formation-cli:       $want"
[ "$got_cmake" = "$want" ] && [ "$got_pc" = "$want" ] || { echo "FAIL: the consumers disagree with formation-cli"; exit 1; }
echo "ok"
