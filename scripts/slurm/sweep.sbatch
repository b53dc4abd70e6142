#!/usr/bin/env bash
# A sweep (docs/cli.md, `sweep`) as a Slurm job array: task I of K runs
# shard I/K (the points with index % K == I - 1) into OUTDIR/shard-I.json; a
# merge job, started after every task succeeded, combines them into
# OUTDIR/sweep.json (and, with --csv OUT, OUT), equal byte for byte to the
# unsharded run.
#
#   job=$(sbatch --parsable --array=1-K sweep.sbatch [--cli PATH] K OUTDIR FILE --param NAME --values a,b,c ...)
#   sbatch --dependency=afterok:${job%%;*} --kill-on-invalid-dep=yes --output=fd-sweep-%j-merge.log \
#          sweep.sbatch [--cli PATH] --merge K OUTDIR [--csv OUT]
# or both at once (checked before submitting; with resume):
#   scripts/slurm/submit.sh sweep K OUTDIR FILE --param kappa --values 0.02,0.05
#
# formation-cli is --cli PATH, else $FORMATION_CLI, else the one on PATH. Each
# task logs to fd-sweep-JOB_TASK.log in the submit directory: the command,
# host, formation-cli version, threads, attempt and time taken (a requeued
# task appends: every attempt is kept). Outputs are written to a temporary
# file and renamed, so a failed or stopped task leaves no partial shard.
#SBATCH --job-name=fd-sweep
#SBATCH --output=fd-sweep-%A_%a.log
#SBATCH --open-mode=append
#SBATCH --cpus-per-task=1
set -euo pipefail
cli=${FORMATION_CLI:-formation-cli}
if [ "${1:-}" = --cli ]; then
  cli=$2
  shift 2
fi
threads=${SLURM_CPUS_PER_TASK:-1}
log() { echo "fd-sweep: $*"; }
# run WHAT OUT COMMAND...: COMMAND's standard output into OUT (through OUT.partial-PID), logged.
run() {
  local what=$1 o=$2 rc=0
  shift 2
  log "$what: job ${SLURM_JOB_ID:-none}${SLURM_ARRAY_TASK_ID:+ (${SLURM_ARRAY_JOB_ID:-}_${SLURM_ARRAY_TASK_ID})}, attempt $((${SLURM_RESTART_COUNT:-0} + 1)), host $(hostname), $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  log "threads $threads, $("$cli" --version 2>/dev/null | tr -s '\n' ' ' || echo "formation-cli $cli: version unknown")"
  log "command: $(printf '%q ' "$@")"
  tmp=$o.partial-$$
  trap 'rm -f "$tmp"' EXIT
  trap 'rm -f "$tmp"; log "$what: stopped by SIGTERM after $SECONDS s"; exit 143' TERM
  trap 'rm -f "$tmp"; log "$what: stopped by SIGINT after $SECONDS s"; exit 130' INT
  "$@" >"$tmp" || rc=$?
  if ((rc != 0)); then
    log "$what: FAILED with exit $rc after $SECONDS s (the error is above)${note}"
    exit "$rc"
  fi
  mv "$tmp" "$o"
  log "$what: done in $SECONDS s: $o"
}
note=""
if [ "${1:-}" = --merge ]; then
  k=$2 out=$3
  shift 3
  shards=()
  for ((i = 1; i <= k; i++)); do shards+=("$out/shard-$i.json"); done
  run "merge of $k shards" "$out/sweep.json" "$cli" sweep --merge "${shards[@]}" "$@"
  exit 0
fi
k=$1 out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-$k}"
id=$((SLURM_ARRAY_TASK_ID))
note="; the merge job is cancelled (its dependency can never be satisfied). Fix the cause, then: scripts/slurm/submit.sh resume $out"
mkdir -p "$out"
run "task $id/$k" "$out/shard-$id.json" "$cli" sweep "$@" --shard "$id/$k" --threads "$threads"
