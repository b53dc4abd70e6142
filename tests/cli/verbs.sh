#!/usr/bin/env bash
# The verb table of formation-cli: --version (the project version and the git
# commit), --help for the tool and for every verb (generated from the table:
# every option of the verb listed with its help), --check on every verb
# (validates the arguments and the scenario, prints "ok", runs nothing;
# the usual one-line error otherwise).
#   verbs.sh CLI GOOD_SCENARIO OUTDIR PROJECT_VERSION SOURCE_DIR
set -u
cli=$1 good=$2 out=$3 version=$4 src=$5
mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# --version: "formation-cli (Formation Designer) VERSION" and the commit of the source tree.
"$cli" --version >"$out/version.txt" 2>&1 || fail "--version exits $?"
[ "$(sed -n 1p "$out/version.txt")" = "formation-cli (Formation Designer) $version" ] ||
  fail "--version first line: $(sed -n 1p "$out/version.txt")"
want_commit=unknown
if head=$(git -C "$src" rev-parse --short=12 HEAD 2>/dev/null); then want_commit=$head; fi
got_commit=$(sed -n 2p "$out/version.txt")
[[ "$got_commit" == "commit $want_commit" || "$got_commit" == "commit $want_commit-dirty" ]] ||
  fail "--version commit: '$got_commit', expected 'commit $want_commit[-dirty]'"

# --help: every verb listed by the tool's help has its own, with every option.
verbs=(simulate analyze generate estimate sweep suggest commands)
"$cli" --help >"$out/help.txt" || fail "--help"
for v in "${verbs[@]}"; do
  grep -q "^usage: formation-cli $v \|^       formation-cli $v " "$out/help.txt" || fail "--help lacks $v"
  "$cli" "$v" --help >"$out/$v.help" 2>"$out/$v.help.err" || fail "$v --help exits $?"
  [ -s "$out/$v.help.err" ] && fail "$v --help wrote to stderr"
  grep -q "^usage: formation-cli $v" "$out/$v.help" || fail "$v --help: no usage line"
  for o in --check --help; do grep -q "^  $o " "$out/$v.help" || fail "$v --help lacks $o"; done
done
for o in --samples --seed --spread --threads --shard --bound --write-start --merge; do
  grep -q "^  $o" "$out/estimate.help" || fail "estimate --help lacks $o"
done
# --help comes before anything else that is wrong after it.
"$cli" estimate --help --bogus >/dev/null 2>&1 || fail "estimate --help --bogus"

# --check: ok and exit 0; nothing written, nothing run.
check_ok() {
  "$cli" "$@" --check >"$out/check.out" 2>"$out/check.err"
  local rc=$?
  [ "$rc" = 0 ] && [ "$(cat "$out/check.out")" = ok ] || fail "$* --check -> exit $rc, stdout '$(head -c 200 "$out/check.out")', stderr '$(head -1 "$out/check.err")'"
}
check_bad() {  # expected-text args...
  local want=$1; shift
  "$cli" "$@" >"$out/check.out" 2>"$out/check.err"
  local rc=$?
  if [ "$rc" != 2 ] || [ "$(wc -l <"$out/check.err")" != 1 ] || ! grep -qF -- "$want" "$out/check.err" || [ -s "$out/check.out" ]; then
    fail "$* -> exit $rc, stderr '$(head -1 "$out/check.err")' (expected exit 2, '$want')"
  fi
}
rm -f "$out/never.csv" "$out/never.h5" "$out/never.json"
check_ok simulate "$good" --csv "$out/never.csv" --h5 "$out/never.h5"
check_ok analyze "$good" --steps 20
check_ok generate --robots 5
check_ok estimate "$good" --samples 10 --shard 2/9
check_ok estimate --merge "$out/not-yet-1.json" "$out/not-yet-2.json"
check_ok sweep "$good" --param kappa --values 0.1,0.2 --shard 1/2
check_ok suggest "$good" --top 2
check_ok commands "$good" --json "$out/never.json"
for f in never.csv never.h5 never.json; do [ -e "$out/$f" ] && fail "--check wrote $f"; done
check_bad "error: estimate: unknown option '--sampels'" estimate "$good" --sampels 10 --check
check_bad "error: --shard: needs 1 <= I <= K <= 9 (the random samples)" estimate "$good" --samples 10 --shard 1/10 --check
check_bad "error: sweep: --param kappa: controller.kappa: must be a finite number > 0, got -1" sweep "$good" --param kappa --values 0.1,-1 --check
check_bad "error: simulate: missing scenario FILE" simulate --check
check_bad "no-such.json: cannot open the file: it does not exist" analyze "$out/no-such.json" --check
printf '{' >"$out/broken.json"
check_bad "broken.json: malformed JSON" sweep "$out/broken.json" --param kappa --values 1 --check
"$cli" generate --robots 201 >"$out/gen201.json" || fail "generate"
check_bad "gen201.json: --steps 1000000: robots x steps = 201000000 exceeds the limit" simulate "$out/gen201.json" --steps 1000000 --check
echo "verb table failures: $fails"
[ "$fails" = 0 ]
