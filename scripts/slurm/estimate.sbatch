#!/usr/bin/env bash
# An estimate of E (docs/estimate.md) as a Slurm job array: task I of K runs
# shard I/K of the random phase into OUTDIR/shard-I.json; a merge job, started
# after every task succeeded, combines them and runs the local search into
# OUTDIR/estimate.json, equal byte for byte to the unsharded run.
#
#   job=$(sbatch --parsable --array=1-K estimate.sbatch [--cli PATH] K OUTDIR FILE --samples N --seed S [--spread R])
#   sbatch --dependency=afterok:${job%%;*} --kill-on-invalid-dep=yes --output=fd-estimate-%j-merge.log \
#          estimate.sbatch [--cli PATH] --merge K OUTDIR
# or both at once (checked before submitting; with resume):
#   scripts/slurm/submit.sh estimate K OUTDIR FILE --samples N --seed S
#
# formation-cli is --cli PATH, else $FORMATION_CLI, else the one on PATH. Each
# task logs to fd-estimate-JOB_TASK.log in the submit directory: the command,
# host, formation-cli version, threads, attempt and time taken (a requeued
# task appends: every attempt is kept). Outputs are written to a temporary
# file and renamed, so a failed or stopped task leaves no partial shard.
#SBATCH --job-name=fd-estimate
#SBATCH --output=fd-estimate-%A_%a.log
#SBATCH --open-mode=append
#SBATCH --cpus-per-task=1
set -euo pipefail
cli=${FORMATION_CLI:-formation-cli}
if [ "${1:-}" = --cli ]; then
  cli=$2
  shift 2
fi
threads=${SLURM_CPUS_PER_TASK:-1}
log() { echo "fd-estimate: $*"; }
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
  run "merge of $k shards" "$out/estimate.json" "$cli" estimate --merge "${shards[@]}" --threads "$threads" "$@"
  exit 0
fi
k=$1 out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-$k}"
id=$((SLURM_ARRAY_TASK_ID))
note="; the merge job is cancelled (its dependency can never be satisfied). Fix the cause, then: scripts/slurm/submit.sh resume $out"
mkdir -p "$out"
run "task $id/$k" "$out/shard-$id.json" "$cli" estimate "$@" --shard "$id/$k" --threads "$threads"
