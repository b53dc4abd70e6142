#!/usr/bin/env bash
# A sweep (docs/cli.md, `sweep`) as a Slurm job array: task I of K runs
# shard I/K (the points with index % K == I - 1) into OUTDIR/shard-I.json; a
# merge job, started after every task succeeded, combines them into
# OUTDIR/sweep.json, equal byte for byte to the unsharded run.
#
#   job=$(sbatch --parsable --array=1-K sweep.sbatch K OUTDIR FILE --param NAME --values a,b,c ...)
#   sbatch --dependency=afterok:${job%%;*} --output=fd-sweep-%j-merge.log sweep.sbatch --merge K OUTDIR
# or both at once: scripts/slurm/submit.sh sweep K OUTDIR FILE --param kappa --values 0.02,0.05
#
# formation-cli is taken from $FORMATION_CLI, else from PATH. Each task logs to
# its own fd-sweep-JOB_TASK.log in the submit directory. Outputs are written
# to a temporary file and renamed, so a failed task leaves no partial shard.
#SBATCH --job-name=fd-sweep
#SBATCH --output=fd-sweep-%A_%a.log
#SBATCH --cpus-per-task=1
set -euo pipefail
cli=${FORMATION_CLI:-formation-cli}
if [ "${1:-}" = --merge ]; then
  k=$2 out=$3
  shards=()
  for ((i = 1; i <= k; i++)); do shards+=("$out/shard-$i.json"); done
  "$cli" sweep --merge "${shards[@]}" >"$out/sweep.json.tmp" || { rm -f "$out/sweep.json.tmp"; exit 1; }
  mv "$out/sweep.json.tmp" "$out/sweep.json"
  exit 0
fi
k=$1 out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-$k}"
id=$((SLURM_ARRAY_TASK_ID))
mkdir -p "$out"
"$cli" sweep "$@" --shard "$id/$k" --threads "${SLURM_CPUS_PER_TASK:-1}" >"$out/shard-$id.json.tmp" || {
  rm -f "$out/shard-$id.json.tmp"
  exit 1
}
mv "$out/shard-$id.json.tmp" "$out/shard-$id.json"
