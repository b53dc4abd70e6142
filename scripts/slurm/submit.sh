#!/usr/bin/env bash
# Submits a sharded estimate or sweep to Slurm: the array job of K tasks
# (estimate.sbatch / sweep.sbatch) and the merge job that waits for all of
# them (afterok). Prints both job ids.
#   scripts/slurm/submit.sh estimate K OUTDIR FILE --samples N --seed S [--spread R]
#   scripts/slurm/submit.sh sweep K OUTDIR FILE --param NAME --values a,b,c [...]
# Extra sbatch options (partition, account, time) go in SBATCH_* environment
# variables, e.g. SBATCH_PARTITION=short; FORMATION_CLI names the binary.
set -euo pipefail
if [ $# -lt 4 ] || { [ "$1" != estimate ] && [ "$1" != sweep ]; }; then
  echo "usage: $0 estimate|sweep K OUTDIR FILE [options of formation-cli estimate|sweep]" >&2
  exit 2
fi
verb=$1 k=$2 out=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
job=$(sbatch --parsable --array=1-"$k" "$here/$verb.sbatch" "$k" "$out" "$@")
job=${job%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$job" --output="fd-$verb-%j-merge.log" "$here/$verb.sbatch" --merge "$k" "$out")
echo "array job ${job} (${k} tasks), merge job ${merge%%;*}: ${out}/${verb}.json when done"
