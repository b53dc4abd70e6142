#!/usr/bin/env bash
# A full disk (the file-size limit lowered with ulimit -f, SIGXFSZ ignored so
# that write() fails with EFBIG instead of killing the process):
# `formation-cli simulate --csv` fails with one clear error line, exit 1, and
# leaves the previous CSV intact and no temporary file.
#   full_disk.sh CLI GOOD.json OUTDIR
set -u
cli=$1 good=$2 outdir=$3
rm -rf "$outdir"
mkdir -p "$outdir"
fails=0
out="$outdir/out.csv"
printf 'previous,file\n1,2\n' >"$out"
before=$(cat "$out")
(
  trap '' XFSZ
  ulimit -f 4   # 4 KiB: the CSV of good.json is larger
  exec "$cli" simulate "$good" --csv "$out"
) >"$outdir/stdout" 2>"$outdir/stderr"
rc=$?
[ "$rc" = 1 ] || { echo "FAIL: exit code $rc, expected 1"; fails=$((fails + 1)); }
[ "$(grep -c '^error: ' "$outdir/stderr")" = 1 ] || { echo "FAIL: expected one error line"; fails=$((fails + 1)); }
grep -q "out.csv: writing failed (disk full?); the previous file is unchanged" "$outdir/stderr" ||
  { echo "FAIL: unclear message: $(cat "$outdir/stderr")"; fails=$((fails + 1)); }
[ "$(cat "$out")" = "$before" ] || { echo "FAIL: the previous CSV was changed"; fails=$((fails + 1)); }
left=$(find "$outdir" -name 'out.csv.tmp*' | wc -l)
[ "$left" = 0 ] || { echo "FAIL: $left temporary files left behind"; fails=$((fails + 1)); }
# Without the limit the same run replaces the file.
"$cli" simulate "$good" --csv "$out" >/dev/null 2>&1 || { echo "FAIL: unlimited run"; fails=$((fails + 1)); }
grep -v '^#' "$out" | head -1 | grep -q '^t,' || { echo "FAIL: the CSV was not replaced"; fails=$((fails + 1)); }
[ "$(find "$outdir" -name 'out.csv.tmp*' | wc -l)" = 0 ] || { echo "FAIL: temporary file left"; fails=$((fails + 1)); }
echo "full-disk failures: $fails"
[ "$fails" = 0 ]
