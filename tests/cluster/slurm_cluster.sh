#!/usr/bin/env bash
# scripts/slurm/submit.sh on a real Slurm: munged, slurmctld and slurmd started
# here on 127.0.0.1 (slurm_local.sh), stopped on exit. With formation-cli only
# on PATH and SBATCH_EXPORT=NONE, as the README runs it:
#   - the merged estimate and sweep (and the sweep's --csv) equal one run byte for byte;
#   - a task that fails cancels the merge job (no DependencyNeverSatisfied
#     wait), its log says what failed and how to resume (a requeue appends
#     its attempt, the first is kept), and `submit.sh resume`
#     runs only the missing shard and the merge, giving the same bytes;
#   - a misspelt option or an unwritable submit directory fails at submit time.
# Exit 77 (ctest SKIP) with the reason when the daemons cannot start here.
#   slurm_cluster.sh CLI SLURM_DIR SCENARIO WORKDIR
set -u
cli=$1 dir=$2 sc=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=slurm_local.sh
source "$here/slurm_local.sh"
rm -rf "$work" && mkdir -p "$work/bin" "$work/submit"
work=$(cd "$work" && pwd)
daemons=$(mktemp -d /tmp/fd-slurm-XXXXXX)  # short: the munge socket path is limited to 108 bytes
cleanup() {
  slurm_local_stop
  cp -r "$daemons/log" "$work/daemon-logs" 2>/dev/null
  rm -rf "$daemons"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
slurm_local_start "$daemons" || exit $?
echo "slurm: node idle on 127.0.0.1 (SLURM_CONF=$SLURM_CONF)"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
strip=$here/../cli/strip_provenance.py
same() { cmp -s <(python3 "$strip" "$1") <(python3 "$strip" "$2"); }  # byte for byte but the provenance

# formation-cli on PATH only (no FORMATION_CLI): a wrapper that makes task 2 of the run on f.json
# (a copy of the scenario) fail while $work/fail-2 exists.
cp "$sc" "$work/f.json"
cat >"$work/bin/formation-cli" <<WRAP
#!/bin/sh
case " \$* " in *" $work/f.json "*" --shard 2/"*) [ -e "$work/fail-2" ] && exec "$cli" "\$@" --samples 0 ;; esac
exec "$cli" "\$@"
WRAP
chmod +x "$work/bin/formation-cli"
export PATH="$work/bin:$PATH" SBATCH_EXPORT=NONE
unset FORMATION_CLI

est=(--samples 120 --seed 5)
swp=(--param kappa --values 0.02,0.05,0.1 --param rotation_divisions --values 4,8 --steps 60)
"$cli" estimate "$sc" "${est[@]}" >"$work/estimate-whole.json" || fail "unsharded estimate"
"$cli" estimate "$work/f.json" "${est[@]}" >"$work/estimate-whole-f.json" || fail "unsharded estimate of f.json"
"$cli" sweep "$sc" "${swp[@]}" --csv "$work/sweep-whole.csv" >"$work/sweep-whole.json" || fail "unsharded sweep"

states() { scontrol show job "$1" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort | uniq -c | tr -s ' \n' ' '; }
wait_jobs() {  # JOB...: until none is pending or running (at most 90 s)
  local i j busy
  for ((i = 0; i < 180; i++)); do
    busy=0
    for j in "$@"; do
      scontrol show job "$j" -o 2>/dev/null | grep -qE 'JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING|REQUEUED)' && busy=1
    done
    ((busy)) || return 0
    sleep 0.5
  done
  fail "jobs $* still not finished after 90 s: $(for j in "$@"; do scontrol show job "$j" -o | grep -o 'JobState=[A-Z_]* Reason=[^ ]*'; done)"
}
ids() { sed -n 's/^array job \([0-9]*\) .*merge job \([0-9]*\):.*/\1 \2/p; s/^merge job \([0-9]*\):.*/- \1/p' "$1"; }

cd "$work/submit" || exit 1
# 1. estimate and sweep, merged byte for byte as one run.
bash "$dir/submit.sh" estimate 2 "$work/e" "$sc" "${est[@]}" >"$work/e.out" 2>&1 || fail "submit.sh estimate: $(cat "$work/e.out")"
bash "$dir/submit.sh" sweep 2 "$work/s" "$sc" "${swp[@]}" --csv "$work/s/sweep.csv" >"$work/s.out" 2>&1 ||
  fail "submit.sh sweep: $(cat "$work/s.out")"
# ... and, at the same time, one whose task 2 fails.
touch "$work/fail-2"
bash "$dir/submit.sh" estimate 2 "$work/f" "$work/f.json" "${est[@]}" >"$work/f.out" 2>&1 || fail "submit.sh (failing run): $(cat "$work/f.out")"
read -r ej em < <(ids "$work/e.out")
read -r sj sm < <(ids "$work/s.out")
read -r fj fm < <(ids "$work/f.out")
echo "estimate: $(head -1 "$work/e.out")"
echo "sweep: $(head -1 "$work/s.out")"
echo "failing: $(head -1 "$work/f.out")"
wait_jobs "$ej" "$em" "$sj" "$sm" "$fj" "$fm"
echo "estimate array $ej: $(states "$ej")| merge $em: $(states "$em")"
echo "sweep array $sj: $(states "$sj")| merge $sm: $(states "$sm")"
[ "$(states "$em")" = " 1 COMPLETED " ] || fail "estimate merge job $em: $(states "$em")"
[ "$(states "$sm")" = " 1 COMPLETED " ] || fail "sweep merge job $sm: $(states "$sm")"
same "$work/estimate-whole.json" "$work/e/estimate.json" || fail "estimate: the merge of 2 tasks differs from one run"
same "$work/sweep-whole.json" "$work/s/sweep.json" || fail "sweep: the merge of 2 tasks differs from one run"
same "$work/sweep-whole.csv" "$work/s/sweep.csv" || fail "sweep --csv: the merge's CSV differs from one run's"
log1=$work/submit/fd-estimate-${ej}_1.log
for want in "command: $work/bin/formation-cli estimate $sc --samples 120 --seed 5 --shard 1/2 --threads 1" \
  "host $(hostname)" "threads 1, formation-cli (Formation Designer) " "attempt 1" "task 1/2: done in "; do
  grep -qF -- "$want" "$log1" || fail "task log $log1 lacks '$want': $(cat "$log1")"
done

# 2. the failed task: the merge job is cancelled, the log says so, resume completes it.
echo "failing run: array $fj: $(states "$fj")| merge $fm: $(states "$fm")"
[ "$(states "$fj")" = " 1 COMPLETED 1 FAILED " ] || fail "array $fj: expected task 1 COMPLETED, 2 FAILED: $(states "$fj")"
[ "$(states "$fm")" = " 1 CANCELLED " ] || fail "merge job $fm after a failed task: $(states "$fm") (expected CANCELLED)"
scontrol show job "$fm" -o | grep -q 'Reason=DependencyNeverSatisfied' || fail "merge job $fm: not cancelled for its dependency"
flog=$work/submit/fd-estimate-${fj}_2.log
echo "the failed task's log ($flog):"
sed 's/^/  | /' "$flog"
grep -q -- "--samples: must be in 1" "$flog" || fail "the failed task's log lacks the CLI's error"
grep -q "task 2/2: FAILED with exit 2 .*merge job is cancelled.*submit.sh resume $work/f" "$flog" ||
  fail "the failed task's log does not say what happened and how to resume"
[ -e "$work/f/shard-2.json" ] && fail "a failed task left its shard"
ls "$work/f" | grep -q partial && fail "a temporary file left in $work/f: $(ls "$work/f")"
# A requeued task (scontrol requeue; Slurm does it after a node failure) appends its attempt to the log.
scontrol requeue "${fj}_2" || fail "scontrol requeue ${fj}_2"
# A requeued job waits for its old credential to expire (cred_expire, 120 s): start it now.
scontrol update JobId="${fj}_2" StartTime=now || fail "scontrol update ${fj}_2 StartTime=now"
sleep 1
wait_jobs "$fj"
grep -q "task 2/2: .*attempt 2, host" "$flog" && grep -q "task 2/2: .*attempt 1, host" "$flog" ||
  fail "the requeued task's log does not keep both attempts: $(cat "$flog")"
echo "after scontrol requeue ${fj}_2: $(grep -c 'FAILED with exit' "$flog") failed attempts in its log"
rm -f "$work/fail-2"
bash "$dir/submit.sh" resume "$work/f" >"$work/r.out" 2>&1 || fail "submit.sh resume: $(cat "$work/r.out")"
echo "resume: $(tr '\n' ' ' <"$work/r.out")"
grep -q "shards missing: 2$" "$work/r.out" || fail "resume did not resubmit exactly shard 2: $(cat "$work/r.out")"
read -r rj rm_ < <(ids "$work/r.out")
wait_jobs "$rj" "$rm_"
echo "resume: array $rj: $(states "$rj")| merge $rm_: $(states "$rm_")"
[ "$(states "$rj")" = " 1 COMPLETED " ] || fail "resumed array $rj: $(states "$rj")"
[ "$(states "$rm_")" = " 1 COMPLETED " ] || fail "resumed merge $rm_: $(states "$rm_")"
same "$work/estimate-whole-f.json" "$work/f/estimate.json" || fail "the resumed estimate differs from one run"
[ -e "$flog" ] && grep -q FAILED "$flog" || fail "the failed attempt's log was not kept"
bash "$dir/submit.sh" resume "$work/f" >"$work/r2.out" 2>&1 && grep -q "nothing to resume" "$work/r2.out" ||
  fail "a second resume: $(cat "$work/r2.out")"

# 3. refused at submit time, nothing submitted.
before=$(squeue -h | wc -l)
last=$(scontrol show job -o | grep -o 'JobId=[0-9]*' | cut -d= -f2 | sort -n | tail -1)
bash "$dir/submit.sh" estimate 3 "$work/x" "$sc" --sampels 120 >"$work/x.out" 2>&1 && fail "a misspelt option was submitted"
echo "misspelt option: $(tr '\n' ' ' <"$work/x.out")"
grep -q -- "--sampels" "$work/x.out" || fail "the message does not name --sampels: $(cat "$work/x.out")"
(cd /proc && bash "$dir/submit.sh" estimate 3 "$work/y" "$sc" "${est[@]}") >"$work/y.out" 2>&1 &&
  fail "an unwritable submit directory was accepted"
echo "unwritable submit directory: $(tr '\n' ' ' <"$work/y.out")"
grep -q "submit directory /proc: cannot create files" "$work/y.out" || fail "unclear message: $(cat "$work/y.out")"
now=$(scontrol show job -o | grep -o 'JobId=[0-9]*' | cut -d= -f2 | sort -n | tail -1)
[ "$now" = "$last" ] || fail "a job was submitted by a refused submit.sh (last job $last, now $now)"
[ "$(squeue -h | wc -l)" = "$before" ] || fail "the queue changed"

echo "slurm cluster failures: $fails"
[ "$fails" = 0 ]
