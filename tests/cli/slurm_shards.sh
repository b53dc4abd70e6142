#!/usr/bin/env bash
# scripts/slurm/{estimate,sweep}.sbatch run the way a Slurm job array runs
# them: each task a separate process with its own SLURM_ARRAY_TASK_ID (all at
# once), then the merge; the merged JSON equals the unsharded run byte for
# byte. Then scripts/slurm/submit.sh against a stand-in `sbatch` (first on
# PATH) that records its arguments and runs the array's tasks, and a
# stand-in `squeue` that shows an empty queue: nothing reaches a real Slurm
# (tests/cluster/slurm_cluster.sh is the test on one).
#   slurm_shards.sh CLI SLURM_DIR SCENARIO OUTDIR
set -u
cli=$1 dir=$2 sc=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
strip=$(dirname "$0")/strip_provenance.py
same() { cmp -s <(python3 "$strip" "$1") <(python3 "$strip" "$2"); }  # byte for byte but the provenance member
export FORMATION_CLI=$cli
est=(--samples 300 --seed 5)
swp=(--param kappa --values 0.02,0.05,0.1,0.3,0.5 --param rotation_divisions --values 4,8 --steps 80)
"$cli" estimate "$sc" "${est[@]}" >"$out/estimate-whole.json" || fail "unsharded estimate"
"$cli" sweep "$sc" "${swp[@]}" --csv "$out/sweep-whole.csv" >"$out/sweep-whole.json" || fail "unsharded sweep"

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
ls "$out"/*/*.tmp "$out"/*/*.partial-* >/dev/null 2>&1 && fail "a temporary file was left behind"

# A failed task leaves no shard, and the merge job (run anyway here) fails naming the missing shard.
SLURM_ARRAY_TASK_ID=2 bash "$dir/estimate.sbatch" 2 "$out/bad" "$out/no-such.json" "${est[@]}" >"$out/bad.log" 2>&1 &&
  fail "a task of a missing scenario succeeded"
ls "$out/bad"/shard-2.json* >/dev/null 2>&1 && fail "a failed task left a shard file"
grep -q "task 2/2: FAILED with exit 2 .*merge job is cancelled.*submit.sh resume $out/bad" "$out/bad.log" ||
  fail "a failed task's log does not say what happened: $(cat "$out/bad.log")"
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
array= output=/dev/null
while [[ $1 == --* ]]; do
  case $1 in
    --array=*) array=${1#--array=} ;;
    --output=*) output=${1#--output=} ;;
    --dependency=afterok:*) grep -q "^done ${1#--dependency=afterok:}$" "$SBATCH_LOG" || exit 1 ;;
  esac
  shift
done
[[ $array == *-* ]] && array=$(seq -s, "${array%-*}" "${array#*-}")
id=$(($(grep -c '^sbatch ' "$SBATCH_LOG") + 1000))
log() { local o=${output//%A/$id}; o=${o//%j/$id}; echo "${o//%a/$1}"; }  # the log of task $1, as sbatch names it
if [ -n "$array" ]; then
  pids=()
  for i in ${array//,/ }; do SLURM_ARRAY_TASK_ID=$i bash "$@" >>"$(log "$i")" 2>&1 & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p" || exit 1; done
else
  bash "$@" >>"$(log 0)" 2>&1 || exit 1
fi
echo "done $id" >>"$SBATCH_LOG"
echo "$id;cluster"
SB
chmod +x "$out/bin/sbatch"
printf '#!/bin/sh\n' >"$out/bin/squeue"
chmod +x "$out/bin/squeue"
mkdir -p "$out/submitdir" && cd "$out/submitdir"
export SBATCH_LOG=$out/sbatch.log
: >"$SBATCH_LOG"
PATH="$out/bin:$PATH" bash "$dir/submit.sh" estimate 3 "$out/submit-e" "$sc" "${est[@]}" >"$out/submit.out" ||
  fail "submit.sh estimate"
PATH="$out/bin:$PATH" bash "$dir/submit.sh" sweep 2 "$out/submit-s" "$sc" "${swp[@]}" --csv "$out/submit-s.csv" >>"$out/submit.out" ||
  fail "submit.sh sweep"
same "$out/estimate-whole.json" "$out/submit-e/estimate.json" || fail "submit.sh estimate: differs from one run"
same "$out/sweep-whole.json" "$out/submit-s/sweep.json" || fail "submit.sh sweep: differs from one run"
same "$out/sweep-whole.csv" "$out/submit-s.csv" || fail "submit.sh sweep --csv: the merge's CSV differs from one run's"
acli=$(realpath "$cli")
grep -q -- "--array=1-3 .*$dir/estimate.sbatch --cli $acli 3 $out/submit-e $(realpath "$sc") --samples 300" "$SBATCH_LOG" ||
  fail "no array job with the absolute formation-cli: $(cat "$SBATCH_LOG")"
grep -q -- "--dependency=afterok:1001 --kill-on-invalid-dep=yes .*estimate.sbatch --cli $acli --merge 3 $out/submit-e" \
  "$SBATCH_LOG" || fail "no dependent merge job that is cancelled when a task fails: $(cat "$SBATCH_LOG")"
grep -q "array job 1001 (tasks 1-3 of 3), merge job 1002" "$out/submit.out" || fail "submit.sh output: $(cat "$out/submit.out")"
# resume: only the missing shards, then the merge.
rm "$out/submit-e/shard-2.json" "$out/submit-e/estimate.json"
PATH="$out/bin:$PATH" bash "$dir/submit.sh" resume "$out/submit-e" >"$out/resume.out" || fail "submit.sh resume"
grep -q "shards missing: 2$" "$out/resume.out" || fail "resume: $(cat "$out/resume.out")"
grep -q -- "--array=2 " "$SBATCH_LOG" || fail "resume did not resubmit task 2 alone: $(tail -2 "$SBATCH_LOG")"
same "$out/estimate-whole.json" "$out/submit-e/estimate.json" || fail "submit.sh resume: differs from one run"
# refused before anything is submitted: a misspelt option, no formation-cli, an unwritable submit directory.
calls=$(grep -c '^sbatch ' "$SBATCH_LOG")
PATH="$out/bin:$PATH" bash "$dir/submit.sh" estimate 3 "$out/submit-x" "$sc" --sampels 300 2>"$out/x.err" &&
  fail "submit.sh took --sampels"
grep -q -- "--sampels" "$out/x.err" || fail "no message naming --sampels: $(cat "$out/x.err")"
FORMATION_CLI=no-such-formation-cli PATH="$out/bin:$PATH" bash "$dir/submit.sh" estimate 3 "$out/submit-x" "$sc" \
  "${est[@]}" 2>"$out/x.err" && fail "submit.sh without a formation-cli"
grep -q "no-such-formation-cli: not found" "$out/x.err" || fail "no message for a missing formation-cli: $(cat "$out/x.err")"
(cd /proc && PATH="$out/bin:$PATH" bash "$dir/submit.sh" estimate 3 "$out/submit-x" "$sc" "${est[@]}") 2>"$out/x.err" &&
  fail "submit.sh in an unwritable submit directory"
grep -q "submit directory /proc: cannot create files here" "$out/x.err" || fail "unwritable: $(cat "$out/x.err")"
[ "$(grep -c '^sbatch ' "$SBATCH_LOG")" = "$calls" ] || fail "a refused submit.sh called sbatch"
bash "$dir/submit.sh" 2>/dev/null
[ $? = 2 ] || fail "submit.sh without arguments: not exit 2"
echo "slurm shard failures: $fails"
[ "$fails" = 0 ]
