#!/usr/bin/env bash
# formation-cli stopped by SIGTERM (Slurm's time limit, scancel) or SIGINT
# (Ctrl+C) mid-run: exit 128 + n, one line on stderr saying what was stopped
# (and, for estimate and sweep, how far it got), the previous output file
# untouched and no temporary file left: with the unnamed temporary file
# (O_TMPFILE) and with the named fallback (FD_ATOMIC_FILE_NAMED=1), for
# simulate --csv and --h5 and sweep --csv. SIGKILL leaves nothing visible
# where the filesystem has O_TMPFILE (not for --h5: HDF5 needs a named file).
#   signals.sh CLI FIG07.json OUTDIR
set -u
cli=$1 fig07=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
out=$(cd "$out" && pwd)
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
"$cli" generate --robots 1000 --seed 1 >"$out/big.json" || fail "generate"

# started PID DIR NAMED: until PID has its output file open (the named one visible in DIR when NAMED).
started() {
  local pid=$1 d=$2 named=$3 i
  for ((i = 0; i < 1000; i++)); do
    if ((named)); then
      ls "$d" | grep -q 'partial-' && return 0
    else
      ls -l "/proc/$pid/fd" 2>/dev/null | grep -q -- "-> $d/" && return 0
    fi
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.01
  done
  return 1
}
# stop NAME SIG NAMED OUTFILE WANT COMMAND...: COMMAND writes OUTFILE in a directory of its own
# (holding a previous OUTFILE); SIG once it runs; checks the exit code, the message (WANT, a
# grep -E pattern), the directory and the previous file.
stop() {
  local name=$1 sig=$2 named=$3 file=$4 want=$5 d=$out/$1 pid rc code
  shift 5
  mkdir -p "$d"
  echo previous >"$d/$file"
  if ((named)); then
    FD_ATOMIC_FILE_NAMED=1 "$@" >"$d.stdout" 2>"$d.stderr" &
  else
    "$@" >"$d.stdout" 2>"$d.stderr" &
  fi
  pid=$!
  if [ "$file" != none ]; then
    started "$pid" "$d" "$named" || fail "$name: the run did not open its output: $(cat "$d.stderr")"
    sleep 0.3
  else
    sleep 1.5  # past the loading: the counts are set
  fi
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  case $sig in INT) code=130 ;; TERM) code=143 ;; KILL) code=137 ;; esac
  [ "$rc" = "$code" ] || fail "$name: exit $rc after SIG$sig, expected $code: $(cat "$d.stderr")"
  if [ "$sig" != KILL ]; then
    [ "$(wc -l <"$d.stderr")" = 1 ] || fail "$name: not one line on stderr: $(cat "$d.stderr")"
    grep -qE "^formation-cli: $want; no output written \(previous files unchanged\)$" "$d.stderr" ||
      fail "$name: message '$(cat "$d.stderr")' does not match '$want'"
  fi
  [ "$(ls -A "$d")" = "$file" ] || fail "$name: left in the directory: $(ls -A "$d" | tr '\n' ' ')"
  [ "$(cat "$d/$file")" = previous ] || fail "$name: the previous $file was changed"
  echo "$name: exit $rc: $(cat "$d.stderr")"
}
steps=(--steps 100000)
stop csv-term TERM 0 out.csv "simulate stopped by SIGTERM" "$cli" simulate "$out/big.json" "${steps[@]}" --csv "$out/csv-term/out.csv"
stop csv-int INT 0 out.csv "simulate stopped by SIGINT" "$cli" simulate "$out/big.json" "${steps[@]}" --csv "$out/csv-int/out.csv"
stop h5-term TERM 1 out.h5 "simulate stopped by SIGTERM" "$cli" simulate "$out/big.json" "${steps[@]}" --h5 "$out/h5-term/out.h5"
stop csv-named TERM 1 out.csv "simulate stopped by SIGTERM" "$cli" simulate "$out/big.json" "${steps[@]}" --csv "$out/csv-named/out.csv"
stop h5-named INT 1 out.h5 "simulate stopped by SIGINT" "$cli" simulate "$out/big.json" "${steps[@]}" --h5 "$out/h5-named/out.h5"
stop both-named TERM 1 out.csv "simulate stopped by SIGTERM" "$cli" simulate "$out/big.json" "${steps[@]}" --csv "$out/both-named/out.csv" --h5 "$out/both-named.h5"
[ -e "$out/both-named.h5" ] && fail "both-named: an HDF5 file was written"
ls "$out" | grep -q partial && fail "a temporary file left in $out: $(ls "$out" | grep partial)"
# estimate and sweep say how far they got.
stop estimate TERM 0 none "estimate stopped by SIGTERM after [0-9]+ of 100000000 samples" \
  "$cli" estimate "$out/big.json" --samples 100000000 --threads 1
stop estimate-shard INT 0 none "estimate stopped by SIGINT after [0-9]+ of 450000 samples" \
  "$cli" estimate "$fig07" --samples 1000000 --shard 2/2 --threads 1
stop sweep TERM 1 none "sweep stopped by SIGTERM after [0-9]+ of 400 points" \
  "$cli" sweep "$out/big.json" --param kappa --from 0.01 --to 0.5 --count 400 --threads 1 --csv "$out/sweep/none"
# SIGKILL: nothing can clean up, and nothing is visible (where the filesystem has O_TMPFILE).
if python3 -c "import os, sys; os.close(os.open(sys.argv[1], os.O_TMPFILE | os.O_WRONLY))" "$out" 2>/dev/null; then
  stop kill-csv KILL 0 out.csv "" "$cli" simulate "$out/big.json" "${steps[@]}" --csv "$out/kill-csv/out.csv"
else
  echo "note: no O_TMPFILE on $out: SIGKILL leaves OUT.partial-XXXXXX there (not tested)"
fi
echo "signal failures: $fails"
[ "$fails" = 0 ]
