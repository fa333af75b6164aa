# A private one-node Slurm cluster for tests (sourced by tests/cluster/slurm_test.sh; bash).
#   slurm_start DIR    munged, slurmctld and slurmd with their own key, socket, config, state,
#                      spool and log folders under DIR; exports SLURM_CONF for the client commands.
#                      Returns 1 (with the reason in $slurm_reason) when the cluster cannot start.
#   slurm_stop         stops the three daemons by their PIDs (idempotent).
#   slurm_wait JOBID [SECONDS]   waits until the job (every task of an array) has left the queue.
#   slurm_state JOBID  the job's JobState (e.g. COMPLETED, CANCELLED), from slurmctld's memory.
# Needs root (slurmd starts jobs as their user) and slurm-wlm + munge installed.
slurm_pids=()
slurm_reason=""

# Two free TCP ports for slurmctld and slurmd (a random start, so that parallel runs do not meet).
_slurm_ports() {
  local p=$((20000 + RANDOM % 20000)) found=()
  while [ ${#found[@]} -lt 2 ]; do
    (exec 3<>/dev/tcp/127.0.0.1/$p) 2> /dev/null || found+=("$p")
    p=$((p + 1))
  done
  echo "${found[@]}"
}

_slurm_conf() {  # DIR HOST CTLD_PORT SLURMD_PORT NODE_LINE
  cat <<EOC
ClusterName=ntrailer-test
SlurmctldHost=$2(127.0.0.1)
SlurmctldPort=$3
SlurmdPort=$4
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$1/munge/munge.socket
StateSaveLocation=$1/state
SlurmdSpoolDir=$1/spool
SlurmctldPidFile=$1/run/slurmctld.pid
SlurmdPidFile=$1/run/slurmd.pid
SlurmctldLogFile=$1/log/slurmctld.log
SlurmdLogFile=$1/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SwitchType=switch/none
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
KillWait=2
MinJobAge=600
SchedulerParameters=defer_batch=0
$5 NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$2 Default=YES MaxTime=INFINITE State=UP
EOC
}

_slurm_fail() {
  slurm_reason=$1
  local f
  for f in "$slurm_dir"/log/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -15 "$f"; }; done
  slurm_stop
  return 1
}

slurm_start() {
  slurm_dir=$1
  local host node ports
  [ "$(id -u)" -eq 0 ] || { slurm_reason="needs root to start slurmd"; return 1; }
  for c in munged mungekey slurmctld slurmd sbatch scontrol squeue sinfo scancel; do
    command -v "$c" > /dev/null || { slurm_reason="$c not found (install slurm-wlm and munge)"; return 1; }
  done
  mkdir -p "$slurm_dir"/{munge,state,spool,run,log}
  chmod 700 "$slurm_dir/munge"
  mungekey --create --keyfile="$slurm_dir/munge/munge.key" 2> "$slurm_dir/log/mungekey.log" ||
    { _slurm_fail "mungekey failed"; return 1; }
  munged -F -f --socket="$slurm_dir/munge/munge.socket" --key-file="$slurm_dir/munge/munge.key" \
    --pid-file="$slurm_dir/munge/munged.pid" --seed-file="$slurm_dir/munge/munged.seed" \
    --log-file="$slurm_dir/log/munged.log" > /dev/null 2>&1 &
  slurm_pids+=($!)
  for _ in $(seq 100); do [ -S "$slurm_dir/munge/munge.socket" ] && break; sleep 0.1; done
  [ -S "$slurm_dir/munge/munge.socket" ] || { _slurm_fail "munged did not start"; return 1; }
  host=$(hostname -s)
  node=$(slurmd -C | head -1)   # NodeName=HOST CPUs=... RealMemory=...: this machine as it is
  read -r ctld_port slurmd_port <<< "$(_slurm_ports)"
  _slurm_conf "$slurm_dir" "$host" "$ctld_port" "$slurmd_port" "$node" > "$slurm_dir/slurm.conf"
  export SLURM_CONF=$slurm_dir/slurm.conf
  slurmctld -D -i -f "$SLURM_CONF" > "$slurm_dir/log/slurmctld.out" 2>&1 &
  slurm_pids+=($!)
  slurmd -D -f "$SLURM_CONF" > "$slurm_dir/log/slurmd.out" 2>&1 &
  slurm_pids+=($!)
  for _ in $(seq 300); do
    [ "$(sinfo -h -o %T 2> /dev/null)" = idle ] && return 0
    sleep 0.1
  done
  _slurm_fail "the node did not become idle within 30 s (sinfo: $(sinfo -h -o %T 2>&1))"
}

slurm_stop() {
  local p
  for p in "${slurm_pids[@]}"; do kill "$p" 2> /dev/null; done
  for p in "${slurm_pids[@]}"; do wait "$p" 2> /dev/null; done
  slurm_pids=()
}

slurm_wait() {
  local n=$(( ${2:-120} * 10 ))
  for _ in $(seq "$n"); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    sleep 0.1
  done
  return 1
}

slurm_state() { scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
