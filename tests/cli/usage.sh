#!/usr/bin/env bash
# formation-cli usage errors and file-level errors: each case gives the
# expected exit code and a first stderr line "error: ..." with the given text.
#   usage.sh CLI GOOD_SCENARIO OUTDIR
set -u
cli=$1 good=$2 outdir=$3
mkdir -p "$outdir"
fails=0 cases=0
check() {  # expected-exit expected-text args...
  local want_exit=$1 want_text=$2; shift 2
  cases=$((cases + 1))
  timeout 60 "$cli" "$@" >"$outdir/usage.out" 2>"$outdir/usage.err"
  local rc=$? first
  first=$(head -1 "$outdir/usage.err")
  if [ "$rc" != "$want_exit" ] || [[ "$first" != "error: "*"$want_text"* ]] || grep -q internal "$outdir/usage.err"; then
    echo "FAIL: formation-cli $* -> exit $rc, stderr: $first (expected exit $want_exit, '$want_text')"
    fails=$((fails + 1))
  fi
}
check 2 "missing command"
check 2 "unknown command 'bogus'" bogus
check 2 "missing scenario FILE" simulate
check 2 "missing scenario FILE" analyze --steps 10
check 2 "--steps: expected an integer, got 'abc'" simulate "$good" --steps abc
check 2 "--steps: expected an integer" simulate "$good" --steps 99999999999999999999999
check 2 "--steps: must be in 1..1000000, got 0" analyze "$good" --steps 0
check 2 "--steps: must be in 1..1000000, got -5" simulate "$good" --steps -5
check 2 "--steps needs a value" simulate "$good" --steps
check 2 "--csv needs a value" simulate "$good" --csv
check 2 "unknown option '--frobnicate'" simulate "$good" --frobnicate
check 2 "unknown option '--csv'" analyze "$good" --csv out.csv
check 2 "unknown option '--unquantized'" analyze "$good" --unquantized
check 2 "unexpected argument 'second.json'" simulate "$good" second.json
check 2 "generate needs --robots N" generate
check 2 "--robots: must be in 1..100000, got 0" generate --robots 0
check 2 "--robots: must be in 1..100000, got 100001" generate --robots 100001
check 2 "--degree: must be in 1..1000" generate --robots 3 --degree 0
check 2 "no-such-file.json: cannot open the file: it does not exist" simulate "$outdir/no-such-file.json"
check 2 "is a directory" analyze "$outdir"
check 2 "is not a regular file" simulate /dev/null
check 1 "cannot open for writing" simulate "$good" --csv "$outdir/no-such-dir/out.csv"
# A file name with a newline still gives one line (control characters escaped).
weird="$outdir/two
lines.json"
printf '{' >"$weird"
check 2 'two\x0alines.json: malformed JSON' simulate "$weird"
[ "$(wc -l <"$outdir/usage.err")" = 1 ] || { echo "FAIL: a newline in a file name split the error line"; fails=$((fails + 1)); }
rm -f "$weird"
# --steps is held to the same limits as simulation.steps.
"$cli" generate --robots 201 >"$outdir/gen201.json" || fails=$((fails + 1))
check 2 "gen201.json: --steps 1000000: robots x steps = 201000000 exceeds the limit" simulate "$outdir/gen201.json" --steps 1000000
check 2 "robots x steps = 201000000 exceeds the limit" analyze "$outdir/gen201.json" --steps 1000000
# Help is not an error.
"$cli" --help >/dev/null 2>&1 || { echo "FAIL: --help"; fails=$((fails + 1)); }
echo "usage cases: $cases, failures: $fails"
[ "$fails" = 0 ]
