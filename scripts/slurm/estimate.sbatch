#!/usr/bin/env bash
# An estimate of E (docs/estimate.md) as a Slurm job array: task I of K runs
# shard I/K of the random phase into OUTDIR/shard-I.json; a merge job, started
# after every task succeeded, combines them and runs the local search into
# OUTDIR/estimate.json, equal byte for byte to the unsharded run.
#
#   job=$(sbatch --parsable --array=1-K estimate.sbatch K OUTDIR FILE --samples N --seed S [--spread R])
#   sbatch --dependency=afterok:${job%%;*} --output=fd-estimate-%j-merge.log estimate.sbatch --merge K OUTDIR
# or both at once: scripts/slurm/submit.sh estimate K OUTDIR FILE --samples N --seed S
#
# formation-cli is taken from $FORMATION_CLI, else from PATH. Each task logs to
# its own fd-estimate-JOB_TASK.log in the submit directory. Outputs are written
# to a temporary file and renamed, so a failed task leaves no partial shard.
#SBATCH --job-name=fd-estimate
#SBATCH --output=fd-estimate-%A_%a.log
#SBATCH --cpus-per-task=1
set -euo pipefail
cli=${FORMATION_CLI:-formation-cli}
if [ "${1:-}" = --merge ]; then
  k=$2 out=$3
  shards=()
  for ((i = 1; i <= k; i++)); do shards+=("$out/shard-$i.json"); done
  "$cli" estimate --merge "${shards[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" >"$out/estimate.json.tmp" || { rm -f "$out/estimate.json.tmp"; exit 1; }
  mv "$out/estimate.json.tmp" "$out/estimate.json"
  exit 0
fi
k=$1 out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-$k}"
id=$((SLURM_ARRAY_TASK_ID))
mkdir -p "$out"
"$cli" estimate "$@" --shard "$id/$k" --threads "${SLURM_CPUS_PER_TASK:-1}" >"$out/shard-$id.json.tmp" || {
  rm -f "$out/shard-$id.json.tmp"
  exit 1
}
mv "$out/shard-$id.json.tmp" "$out/shard-$id.json"
