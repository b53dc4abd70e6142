#!/usr/bin/env bash
# Runs one bad scenario file through `formation-cli simulate --csv` and
# `formation-cli analyze` and checks what tests/data/bad/README.md promises:
#   run_bad.sh CLI FILE.json OUTDIR [sanitized]
# FILE.expected: line 1 = text that must appear on stderr (in the error line
# when an error is expected); optional line "exit 0" when the file is only
# worth warnings. Without "sanitized", memory is capped with ulimit -v.
set -u
cli=$1 file=$2 outdir=$3 sanitized=${4:-}
name=$(basename "$file" .json)
expected_file="${file%.json}.expected"
[ -f "$expected_file" ] || { echo "FAIL: $expected_file is missing"; exit 1; }
want_text=$(sed -n 1p "$expected_file")
want_exit=2
grep -qx 'exit 0' "$expected_file" && want_exit=0
mkdir -p "$outdir"
csv="$outdir/$name.csv"
fail=0
complain() { echo "FAIL [$mode] $name: $*"; fail=1; }

for mode in simulate analyze; do
  rm -f "$csv"
  err="$outdir/$name.$mode.err"
  out="$outdir/$name.$mode.out"
  if [ "$mode" = simulate ]; then args=(simulate "$file" --csv "$csv"); else args=(analyze "$file"); fi
  (
    [ -n "$sanitized" ] || ulimit -v 4194304   # 4 GiB: "no input allocates without bound"
    exec timeout 60 "$cli" "${args[@]}"
  ) >"$out" 2>"$err"
  rc=$?
  [ "$rc" = 124 ] && complain "timed out (60 s)"
  [ "$rc" = "$want_exit" ] || complain "exit code $rc, expected $want_exit"
  grep -qi 'internal\|terminate\|abort\|AddressSanitizer\|runtime error' "$err" && complain "crash or internal error"
  grep -qv '^\(error\|warning\): ' "$err" && complain "stderr has lines that are neither error: nor warning:"
  errors=$(grep -c '^error: ' "$err")
  if [ "$want_exit" = 2 ]; then
    [ "$errors" = 1 ] || complain "$errors error lines on stderr, expected exactly one"
    line=$(grep '^error: ' "$err" | head -1)
    [[ "$line" == "error: $file: "* ]] || complain "error line does not start with the file name"
    [[ "$line" == *"$want_text"* ]] || complain "error line lacks '$want_text'"
    [ -e "$csv" ] && complain "a CSV was left behind after the error"
  else
    [ "$errors" = 0 ] || complain "unexpected error line"
    [ -z "$want_text" ] || grep -qF -- "$want_text" "$err" || complain "stderr lacks '$want_text'"
    if [ "$mode" = simulate ]; then
      [ -s "$csv" ] || complain "no CSV written"
      grep -qiwE 'nan|inf' "$csv" && complain "non-finite number in the CSV"
    else
      grep -qiwE 'nan|inf' "$out" && complain "non-finite number in the analysis JSON"
    fi
  fi
  if [ "$fail" != 0 ]; then echo "--- stderr:"; head -5 "$err"; fi
done
rm -f "$csv"
[ "$fail" = 0 ] && echo "ok: $name ($want_exit): $want_text"
exit $fail
