#!/usr/bin/env bash
# A throw-away single-node Slurm on 127.0.0.1, for tests: sourced, it defines
#   slurm_local_start DIR   munged, slurmctld and slurmd with everything in
#                           DIR (key, socket, slurm.conf, state, spool, logs,
#                           pid files, free ports); returns 0 once the node is
#                           idle, 77 (with a reason on stderr) when a daemon
#                           cannot start here; exports SLURM_CONF.
#   slurm_local_stop        stops the daemons it started (call from a trap).
# No cgroups (proctrack/linuxproc, task/none), no accounting, no systemd.
_sl_pids=()

_sl_port() {  # a free TCP port on 127.0.0.1
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

_sl_skip() {
  echo "SKIP: $*" >&2
  slurm_local_stop
  return 77
}

slurm_local_start() {
  local d=$1 c
  for c in munged mungekey slurmctld slurmd sbatch scontrol; do
    command -v "$c" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin:/sbin command -v "$c" >/dev/null 2>&1 ||
      { _sl_skip "$c not installed (scripts/setup.sh installs slurm-wlm and munge)"; return 77; }
  done
  export PATH=$PATH:/usr/sbin:/sbin
  mkdir -p "$d"/{munge,state,spool,log}
  chmod 700 "$d/munge"
  mungekey -c -k "$d/munge/munge.key" >/dev/null 2>&1 ||
    dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
  chmod 600 "$d/munge/munge.key"
  local sock=$d/munge/munge.socket
  munged -f --socket="$sock" --key-file="$d/munge/munge.key" --log-file="$d/log/munged.log" \
    --pid-file="$d/munge/munged.pid" --seed-file="$d/munge/munged.seed" >"$d/log/munged.out" 2>&1 ||
    { _sl_skip "munged does not start here: $(tail -1 "$d/log/munged.out")"; return 77; }
  _sl_pids+=("$(cat "$d/munge/munged.pid")")
  local host node user cport dport
  host=$(hostname -s)
  user=$(id -un)
  slurmd -C 2>/dev/null | grep -q '^NodeName=' || { _sl_skip "slurmd -C does not describe this machine"; return 77; }
  # 8 CPUs whatever the machine has (config_overrides): the tasks are short, and run at once.
  node="NodeName=$host CPUs=8 RealMemory=1000"
  cport=$(_sl_port) dport=$(_sl_port)
  : >"$d/plugstack.conf"
  cat >"$d/slurm.conf" <<CONF
ClusterName=fdtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$cport
SlurmdPort=$dport
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
PlugStackConfig=$d/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
MailProg=/bin/true
SlurmdParameters=config_overrides
SlurmdTimeout=60
SlurmctldTimeout=60
InactiveLimit=0
KillWait=5
$node NodeAddr=127.0.0.1 NodeHostname=$host State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$d/slurm.conf
  slurmctld -D -i -f "$SLURM_CONF" >"$d/log/slurmctld.out" 2>&1 &
  _sl_pids+=($!)
  slurmd -D -f "$SLURM_CONF" >"$d/log/slurmd.out" 2>&1 &
  _sl_pids+=($!)
  local i state=
  for ((i = 0; i < 120; i++)); do
    state=$(sinfo -h -o %T 2>/dev/null | head -1)
    [ "$state" = idle ] && return 0
    kill -0 "${_sl_pids[1]}" 2>/dev/null ||
      { _sl_skip "slurmctld does not start here: $(tail -2 "$d/log/slurmctld.log" "$d/log/slurmctld.out" 2>/dev/null | tr '\n' ' ')"; return 77; }
    kill -0 "${_sl_pids[2]}" 2>/dev/null ||
      { _sl_skip "slurmd does not start here: $(tail -2 "$d/log/slurmd.log" "$d/log/slurmd.out" 2>/dev/null | tr '\n' ' ')"; return 77; }
    sleep 0.5
  done
  _sl_skip "the node is not idle after 60 s (state '${state}'): see $d/log"
  return 77
}

slurm_local_stop() {
  local p
  for p in "${_sl_pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${_sl_pids[@]}"; do
    for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$p" 2>/dev/null || break; sleep 0.3; done
    kill -9 "$p" 2>/dev/null
  done
  _sl_pids=()
}
