#!/usr/bin/env bash
# formation-cli estimate: the same output for any --threads and sharding,
# --merge equal to one run, e_estimate equal to `analyze` of the written
# start, the histogram summing to valid, the violation path, bad arguments.
#   estimate.sh CLI SCENARIO OUTDIR
set -u
cli=$1 sc=$2 out=$3
mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { "$cli" estimate "$sc" --samples 400 --seed 99 "$@"; }

run --threads 1 >"$out/t1.json" || fail "threads 1"
run --threads 2 >"$out/t2.json" || fail "threads 2"
run --threads 3 --write-start "$out/worst.json" >"$out/t3.json" || fail "threads 3"
cmp -s "$out/t1.json" "$out/t2.json" || fail "--threads 1 and 2 differ"
cmp -s "$out/t1.json" "$out/t3.json" || fail "--threads 1 and 3 differ"
for k in 2 3; do
  files=()
  for ((i = 1; i <= k; i++)); do
    run --shard "$i/$k" --threads $((i % 2 + 1)) >"$out/s$i-$k.json" || fail "shard $i/$k"
    files=("$out/s$i-$k.json" "${files[@]}")  # merged in reverse order
  done
  "$cli" estimate --merge "${files[@]}" >"$out/m$k.json" || fail "merge of $k"
  cmp -s "$out/t1.json" "$out/m$k.json" || fail "--merge of $k shards differs from one run"
done
# The written start gives exactly e_estimate, without saturation; the histogram sums to valid.
"$cli" analyze "$out/worst.json" >"$out/worst-analyze.json" || fail "analyze of the written start"
python3 - "$out/t1.json" "$out/worst-analyze.json" <<'PY' || fail "e_estimate / histogram checks"
import json, sys
e = json.load(open(sys.argv[1])); a = json.load(open(sys.argv[2]))
assert e["e_estimate"] == a["performance_index"], (e["e_estimate"], a["performance_index"])
assert a["saturated"] is False
assert sum(e["histogram"]["counts"]) == e["valid"]
assert e["valid"] + e["saturated"] + e["failed"] == e["samples"] == 400
assert e["violation"] is False and e["ratio"] == e["theorem1_bound"] / e["e_estimate"]
PY
ls "$out"/worst.json.tmp* >/dev/null 2>&1 && fail "a temporary file was left behind"
# A bound below the index: a loud warning, "violation": true, the start kept.
run --bound 0.001 >"$out/v.json" 2>"$out/v.err" || fail "--bound run"
grep -q '"violation": true' "$out/v.json" || fail "no \"violation\": true"
grep -q 'warning: VIOLATION' "$out/v.err" || fail "no VIOLATION warning on stderr"
grep -q '"start": \[' "$out/v.json" || fail "violating start not kept"
# Bad arguments: exit 2 with one line.
check() {  # expected-text args...
  local want=$1; shift
  "$cli" estimate "$@" >"$out/bad.out" 2>"$out/bad.err"
  local rc=$?
  if [ "$rc" != 2 ] || [ "$(wc -l <"$out/bad.err")" != 1 ] || ! grep -qF -- "$want" "$out/bad.err"; then
    fail "estimate $* -> exit $rc, stderr: $(head -1 "$out/bad.err") (expected exit 2, '$want')"
  fi
}
check "needs --samples" "$sc"
check "missing scenario FILE" --samples 10
check "--samples: must be in 1..1000000000, got 0" "$sc" --samples 0
check "--samples: expected an integer, got 'ten'" "$sc" --samples ten
check "--spread: must be in 0..1e+06, got -1" "$sc" --samples 10 --spread -1
check "--spread: must be in 0..1e+06, got nan" "$sc" --samples 10 --spread nan
check "--threads: must be in 1..1024" "$sc" --samples 10 --threads 0
check "--shard: expected I/K" "$sc" --samples 10 --shard 2
check "--shard I: must be in 1..2, got 3" "$sc" --samples 10 --shard 3/2
check "--shard: needs 1 <= I <= K <= 9" "$sc" --samples 10 --shard 1/10
check "unknown option '--steps'" "$sc" --samples 10 --steps 5
check "--merge needs shard files" --merge
check "shard 3/3 is missing" --merge "$out/s1-3.json" "$out/s2-3.json"
check "is also" --merge "$out/s1-2.json" "$out/s1-2.json"
check "is a finished estimate, not a shard" --merge "$out/t1.json"
check "not a shard of formation-cli estimate" --merge "$sc"
check "no-such.json" "$out/no-such.json" --samples 10
echo "estimate CLI failures: $fails"
[ "$fails" = 0 ]
