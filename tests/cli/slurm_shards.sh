#!/usr/bin/env bash
# scripts/slurm/{estimate,sweep}.sbatch run the way a Slurm job array runs
# them: each task a separate process with its own SLURM_ARRAY_TASK_ID (all at
# once), then the merge; the merged JSON equals the unsharded run byte for
# byte. Then scripts/slurm/submit.sh against a stand-in `sbatch` that records
# its arguments and runs the array's tasks (no Slurm here: sbatch and srun
# must be absent from PATH for the first part).
#   slurm_shards.sh CLI SLURM_DIR SCENARIO OUTDIR
set -u
cli=$1 dir=$2 sc=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
strip=$(dirname "$0")/strip_provenance.py
same() { cmp -s <(python3 "$strip" "$1") <(python3 "$strip" "$2"); }  # byte for byte but the provenance member
export FORMATION_CLI=$cli
command -v sbatch >/dev/null && fail "sbatch on PATH: the test must not submit anything"
command -v srun >/dev/null && fail "srun on PATH"
est=(--samples 300 --seed 5)
swp=(--param kappa --values 0.02,0.05,0.1,0.3,0.5 --param rotation_divisions --values 4,8 --steps 80)
"$cli" estimate "$sc" "${est[@]}" >"$out/estimate-whole.json" || fail "unsharded estimate"
"$cli" sweep "$sc" "${swp[@]}" >"$out/sweep-whole.json" || fail "unsharded sweep"

array() {  # verb K outdir args...: the K tasks as separate processes at once, then the merge job
  local verb=$1 k=$2 o=$3 pids=() i
  shift 3
  for ((i = 1; i <= k; i++)); do
    SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=$k SLURM_CPUS_PER_TASK=1 \
      bash "$dir/$verb.sbatch" "$k" "$o" "$@" 2>"$o.task$i.log" &
    pids+=($!)
  done
  for i in "${!pids[@]}"; do wait "${pids[$i]}" || fail "$verb task $((i + 1))/$k: $(head -1 "$o.task$((i + 1)).log")"; done
  bash "$dir/$verb.sbatch" --merge "$k" "$o" || fail "$verb merge job of $k"
}
for k in 3 4; do
  array estimate $k "$out/e$k" "$sc" "${est[@]}"
  same "$out/estimate-whole.json" "$out/e$k/estimate.json" || fail "estimate: merge of $k tasks differs from one run"
  array sweep $k "$out/s$k" "$sc" "${swp[@]}"
  same "$out/sweep-whole.json" "$out/s$k/sweep.json" || fail "sweep: merge of $k tasks differs from one run"
  for ((i = 1; i <= k; i++)); do
    grep -q "\"count\": $k" "$out/s$k/shard-$i.json" || fail "sweep shard $i/$k: not a shard of $k"
  done
done
ls "$out"/*/*.tmp >/dev/null 2>&1 && fail "a temporary file was left behind"

# A failed task leaves no shard, and the merge job (run anyway here) fails naming the missing shard.
SLURM_ARRAY_TASK_ID=2 bash "$dir/estimate.sbatch" 2 "$out/bad" "$out/no-such.json" "${est[@]}" 2>"$out/bad.log" &&
  fail "a task of a missing scenario succeeded"
ls "$out/bad"/shard-2.json* >/dev/null 2>&1 && fail "a failed task left a shard file"
SLURM_ARRAY_TASK_ID=1 bash "$dir/estimate.sbatch" 2 "$out/bad" "$sc" "${est[@]}" || fail "task 1/2"
bash "$dir/estimate.sbatch" --merge 2 "$out/bad" 2>"$out/bad-merge.log" && fail "merge with a shard missing succeeded"
grep -q "shard-2.json" "$out/bad-merge.log" || fail "merge error does not name shard-2.json: $(cat "$out/bad-merge.log")"
[ -e "$out/bad/estimate.json" ] && fail "a failed merge wrote estimate.json"
env -u SLURM_ARRAY_TASK_ID bash "$dir/estimate.sbatch" 2 "$out/bad" "$sc" "${est[@]}" 2>"$out/noarray.log" &&
  fail "a task outside an array succeeded"
grep -q "run as an array job" "$out/noarray.log" || fail "no array-job message: $(cat "$out/noarray.log")"

# submit.sh: the array (--array=1-K) and the merge job (--dependency=afterok:JOB) through a stand-in sbatch.
mkdir -p "$out/bin"
cat >"$out/bin/sbatch" <<'SB'
#!/usr/bin/env bash
# Stand-in for sbatch: records the call; runs an array's tasks as separate processes, then other jobs.
echo "sbatch $*" >>"$SBATCH_LOG"
array=
while [[ $1 == --* ]]; do
  case $1 in --array=*) array=${1#--array=} ;; --dependency=afterok:*) grep -q "^done ${1#--dependency=afterok:}$" "$SBATCH_LOG" || exit 1 ;; esac
  shift
done
id=$(($(grep -c '^sbatch ' "$SBATCH_LOG") + 1000))
if [ -n "$array" ]; then
  pids=()
  for ((i = ${array%-*}; i <= ${array#*-}; i++)); do SLURM_ARRAY_TASK_ID=$i bash "$@" & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p" || exit 1; done
else
  bash "$@" || exit 1
fi
echo "done $id" >>"$SBATCH_LOG"
echo "$id;cluster"
SB
chmod +x "$out/bin/sbatch"
export SBATCH_LOG=$out/sbatch.log
: >"$SBATCH_LOG"
PATH="$out/bin:$PATH" bash "$dir/submit.sh" estimate 3 "$out/submit-e" "$sc" "${est[@]}" >"$out/submit.out" ||
  fail "submit.sh estimate"
PATH="$out/bin:$PATH" bash "$dir/submit.sh" sweep 2 "$out/submit-s" "$sc" "${swp[@]}" >>"$out/submit.out" ||
  fail "submit.sh sweep"
same "$out/estimate-whole.json" "$out/submit-e/estimate.json" || fail "submit.sh estimate: differs from one run"
same "$out/sweep-whole.json" "$out/submit-s/sweep.json" || fail "submit.sh sweep: differs from one run"
grep -q -- "--array=1-3 $dir/estimate.sbatch 3 $out/submit-e $sc --samples 300" "$SBATCH_LOG" || fail "no array job"
grep -q -- "--dependency=afterok:1001 .*estimate.sbatch --merge 3 $out/submit-e" "$SBATCH_LOG" ||
  fail "no dependent merge job: $(cat "$SBATCH_LOG")"
grep -q "array job 1001 (3 tasks), merge job 1002" "$out/submit.out" || fail "submit.sh output: $(cat "$out/submit.out")"
bash "$dir/submit.sh" 2>/dev/null
[ $? = 2 ] || fail "submit.sh without arguments: not exit 2"
echo "slurm shard failures: $fails"
[ "$fails" = 0 ]
