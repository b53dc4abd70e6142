#!/usr/bin/env bash
# Submits a sharded estimate or sweep to Slurm: the array job of K tasks
# (estimate.sbatch / sweep.sbatch) and the merge job that waits for all of
# them (afterok; cancelled at once if a task fails). Prints both job ids.
#   scripts/slurm/submit.sh estimate K OUTDIR FILE --samples N --seed S [--spread R]
#   scripts/slurm/submit.sh sweep K OUTDIR FILE --param NAME --values a,b,c [...] [--csv OUT]
#   scripts/slurm/submit.sh resume OUTDIR
# Before submitting, the command is checked here (`formation-cli VERB ...
# --check`): a bad option or scenario fails now, not in every task. The
# formation-cli used is $FORMATION_CLI or the one on PATH, passed to the jobs
# by absolute path (no PATH needed on the nodes; works under
# SBATCH_EXPORT=NONE). Task logs go to fd-VERB-JOB_TASK.log in the submit
# directory (appended to on a requeue, so every attempt is kept); `resume`
# resubmits only the shards that are missing in OUTDIR, and the merge.
# Extra sbatch options (partition, account, time) go in SBATCH_* environment
# variables, e.g. SBATCH_PARTITION=short.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
die() {
  echo "submit.sh: error: $*" >&2
  exit 2
}
usage() {
  echo "usage: $0 estimate|sweep K OUTDIR FILE [options of formation-cli estimate|sweep]" >&2
  echo "       $0 resume OUTDIR" >&2
  exit 2
}
writable() {  # DIR: a file can be created in it (as this user, on this filesystem)
  local t
  t=$(mktemp "$1/.fd-submit-XXXXXX" 2>/dev/null) || return 1
  rm -f "$t"
}
# submit TASKS MERGE_AFTER: the array job of TASKS ("1-K" or "2,5"; empty: none) and the merge job.
submit() {
  local tasks=$1 job="" merge dep=()
  if [ -n "$tasks" ]; then
    job=$(sbatch --parsable --array="$tasks" --open-mode=append --output="$logs/fd-$verb-%A_%a.log" \
      "$here/$verb.sbatch" --cli "$cli" "$k" "$out" "$file" "${args[@]}") || die "sbatch refused the array job"
    job=${job%%;*}
    dep=(--dependency=afterok:"$job" --kill-on-invalid-dep=yes)
  fi
  merge=$(sbatch --parsable "${dep[@]}" --open-mode=append --output="$logs/fd-$verb-%j-merge.log" \
    "$here/$verb.sbatch" --cli "$cli" --merge "$k" "$out" "${mergeargs[@]}") || die "sbatch refused the merge job"
  merge=${merge%%;*}
  {
    printf 'verb=%q k=%q out=%q file=%q cli=%q logs=%q\n' "$verb" "$k" "$out" "$file" "$cli" "$logs"
    jobs=("$job" "$merge")
    declare -p args mergeargs jobs
  } >"$out/submit.env"
  if [ -n "$job" ]; then
    echo "array job ${job} (tasks ${tasks} of ${k}), merge job ${merge}: ${out}/${verb}.json when done"
  else
    echo "merge job ${merge}: ${out}/${verb}.json when done"
  fi
  echo "logs: ${logs}/fd-${verb}-*.log; if a task fails the merge job is cancelled: fix the cause, then $0 resume ${out}"
}

[ $# -ge 1 ] || usage
if [ "$1" = resume ]; then
  [ $# = 2 ] || usage
  [ -f "$2/submit.env" ] || die "$2: no submit.env (not an OUTDIR of submit.sh)"
  # shellcheck source=/dev/null
  source "$2/submit.env"
  [ -x "$cli" ] || die "$cli (the formation-cli of the first submission) is gone"
  if command -v squeue >/dev/null; then
    for j in "${jobs[@]}"; do
      [ -n "$j" ] || continue
      left=$(squeue -h -j "$j" -o '%i %T' 2>/dev/null | head -3 | tr '\n' ' ') || true
      [ -z "$left" ] || die "job $j is still queued or running ($left): wait for it or scancel $j first"
    done
  fi
  missing=()
  for ((i = 1; i <= k; i++)); do [ -s "$out/shard-$i.json" ] || missing+=("$i"); done
  if ((${#missing[@]} == 0)) && [ -s "$out/$verb.json" ]; then
    echo "nothing to resume: ${out}/${verb}.json and its ${k} shards are complete"
    exit 0
  fi
  "$cli" "$verb" "$file" "${args[@]}" --shard "1/$k" --check >/dev/null || die "the command no longer checks (see above)"
  writable "$logs" || die "$logs: cannot create files here (the task logs go here)"
  echo "resuming: shards missing: ${missing[*]:-none}"
  submit "$(IFS=,; echo "${missing[*]:-}")"
  exit 0
fi

if [ $# -lt 4 ] || { [ "$1" != estimate ] && [ "$1" != sweep ]; }; then usage; fi
verb=$1 k=$2 out=$3 file=$4
shift 4
[[ $k =~ ^[1-9][0-9]*$ ]] || die "K must be a positive number of tasks, got '$k'"
c=${FORMATION_CLI:-formation-cli}
cli=$(command -v -- "$c") || die "$c: not found (put formation-cli on PATH or set FORMATION_CLI to it)"
cli=$(realpath -- "$cli")
[ -f "$file" ] || die "$file: no such scenario file"
file=$(realpath -- "$file")
args=() mergeargs=()
while (($#)); do  # a sweep's --csv is written by the merge (the shards cannot write a whole sweep)
  if [ "$verb" = sweep ] && [ "$1" = --csv ] && (($# >= 2)); then
    mergeargs=(--csv "$(realpath -m -- "$2")")
    shift 2
  else
    args+=("$1")
    shift
  fi
done
# The whole command as every task will run it, checked here: a misspelt option fails now.
"$cli" "$verb" "$file" "${args[@]}" --shard "1/$k" --check >/dev/null ||
  die "$verb: the command does not check (see above); nothing submitted"
logs=$(pwd)
writable "$logs" || die "submit directory $logs: cannot create files here (the task logs go here); cd to a writable directory; nothing submitted"
mkdir -p "$out" 2>/dev/null || die "$out: cannot create the output directory; nothing submitted"
out=$(realpath -- "$out")
writable "$out" || die "$out: cannot create files in the output directory; nothing submitted"
if ((${#mergeargs[@]})); then
  writable "$(dirname "${mergeargs[1]}")" || die "--csv ${mergeargs[1]}: cannot create files in its directory; nothing submitted"
fi
submit "1-$k"
