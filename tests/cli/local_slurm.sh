#!/usr/bin/env bash
# A one-node Slurm cluster on this machine for the duration of one command (tests only):
#
#   tests/cli/local_slurm.sh DIR COMMAND...
#
# Writes a munge key, slurm.conf and the daemons' state under DIR, starts munged, slurmctld and
# slurmd (as the current user, root in CI; ports chosen at random), waits for the node to be
# idle, runs COMMAND with SLURM_CONF set (so sbatch, squeue, ... talk to this cluster), then
# stops the three daemons (by the pids they wrote) and exits with COMMAND's status.
# Exit 77 when a package is missing (the caller skips), 3 when the cluster does not come up
# (the logs are under DIR).
set -uo pipefail
dir=$1
shift
for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || { echo "local_slurm: $b is not installed (apt-get install munge slurmctld slurmd slurm-client)"; exit 77; }
done
mkdir -p "$dir"/{state,spool,munge}
dir=$(cd "$dir" && pwd)
chmod 700 "$dir/munge"
head -c 1024 /dev/urandom >"$dir/munge/munge.key"
chmod 600 "$dir/munge/munge.key"
sock=$dir/munge/munge.socket
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
user=$(id -un)
node=$(slurmd -C 2>/dev/null | head -1 | sed 's/ UpTime=.*//')
[[ -n "$node" ]] || node="NodeName=$host CPUs=$(nproc)"
cat >"$dir/slurm.conf" <<CONF
ClusterName=raekit-test
SlurmctldHost=$host
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
$node State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf

stop() {
  for p in slurmd slurmctld munged; do
    [[ -s "$dir/$p.pid" ]] && kill "$(cat "$dir/$p.pid")" 2>/dev/null
  done
  sleep 1
  for p in slurmd slurmctld munged; do
    [[ -s "$dir/$p.pid" ]] && kill -9 "$(cat "$dir/$p.pid")" 2>/dev/null
  done
  return 0
}
trap stop EXIT

munged --force --socket="$sock" --key-file="$dir/munge/munge.key" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munge/seed" || { echo "local_slurm: munged did not start"; cat "$dir/munged.log"; exit 3; }
slurmctld -i -f "$SLURM_CONF" || { echo "local_slurm: slurmctld did not start"; exit 3; }
slurmd -f "$SLURM_CONF" || { echo "local_slurm: slurmd did not start"; exit 3; }
up=0
for _ in $(seq 1 60); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -qE '^(idle|mixed)'; then up=1; break; fi
  sleep 0.5
done
if [[ $up -ne 1 ]]; then
  echo "local_slurm: the node did not become idle in 30 s; sinfo says: $(sinfo -h -N -o '%N %T %E' 2>&1)"
  tail -n 5 "$dir/slurmctld.log" "$dir/slurmd.log" 2>/dev/null
  exit 3
fi
"$@"
