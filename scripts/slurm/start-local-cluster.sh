#!/usr/bin/env bash
# Starts a one-node Slurm cluster on this machine, for running campaigns
# through Slurm in CI or to try scripts/slurm/ before a real cluster: munged
# (if not already running), slurmctld and slurmd, all state, spool, pid and
# log files under STATE_DIR. Needs root and the Debian packages slurm-wlm and
# munge (scripts/install-deps.sh). Works without systemd and without cgroups
# (proctrack/linuxproc, task/none); no accounting database.
#
# usage: scripts/slurm/start-local-cluster.sh STATE_DIR
# then:  export SLURM_CONF=STATE_DIR/slurm.conf   (printed at the end)
# stop:  scripts/slurm/stop-local-cluster.sh STATE_DIR
set -euo pipefail
state=${1:?usage: start-local-cluster.sh STATE_DIR}
mkdir -p "$state"
state=$(cd "$state" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
client_timeout=${SLURM_CLIENT_TIMEOUT_S:-20}

for exe in munged munge unmunge slurmctld slurmd sinfo; do
  command -v "$exe" >/dev/null || [ -x "/usr/sbin/$exe" ] ||
    { echo "start-local-cluster: $exe not found (apt-get install slurm-wlm munge)" >&2; exit 1; }
done
if [ "$(id -u)" -ne 0 ]; then
  echo "start-local-cluster: needs root (munged runs as munge, the Slurm daemons as root)" >&2
  exit 1
fi

# A start that fails half-way must not leave daemons behind.
started=0
cleanup() {
  if [ "$started" -ne 1 ]; then
    echo "start-local-cluster: start failed; stopping what was started" >&2
    for log in "$state"/log/*.log; do [ -f "$log" ] && { echo "--- $log" >&2; tail -20 "$log" >&2; }; done
    "$here/stop-local-cluster.sh" "$state" >&2 || true
  fi
}
trap cleanup EXIT

mkdir -p "$state/ctld" "$state/spool" "$state/run" "$state/log"

# munge: its socket folder does not exist without systemd's tmpfiles.
if ! timeout 10 sh -c 'munge -n | unmunge' >/dev/null 2>&1; then
  install -d -o munge -g munge -m 0755 /run/munge
  [ -f /etc/munge/munge.key ] || { echo "start-local-cluster: no /etc/munge/munge.key" >&2; exit 1; }
  runuser -u munge -- /usr/sbin/munged
  for _ in $(seq 1 50); do
    timeout 10 sh -c 'munge -n | unmunge' >/dev/null 2>&1 && break
    sleep 0.1
  done
  timeout 10 sh -c 'munge -n | unmunge' >/dev/null || { echo "start-local-cluster: munged does not answer" >&2; exit 1; }
  cat /run/munge/munged.pid > "$state/run/munged.pid" 2>/dev/null || pgrep -u munge -x munged | head -1 > "$state/run/munged.pid"
  echo "start-local-cluster: started munged (pid $(cat "$state/run/munged.pid"))"
fi

# The node as slurmd sees this machine, with less memory than it has (a
# node reporting less than its configuration is drained).
node=$(slurmd -C | head -1)
cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<< "$node")
mem=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<< "$node")
topology=$(grep -o 'Boards=[0-9]* SocketsPerBoard=[0-9]* CoresPerSocket=[0-9]* ThreadsPerCore=[0-9]*' <<< "$node" || true)
cat > "$state/slurm.conf" <<CONF
# Written by scripts/slurm/start-local-cluster.sh: one node, this machine.
ClusterName=lgmd-rig-local
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=6817
SlurmdPort=6818
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MailProg=/bin/true
ReturnToService=2
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/run/slurmctld.pid
SlurmdPidFile=$state/run/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus $topology RealMemory=$((mem * 3 / 4)) State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$state/slurm.conf

setsid slurmctld -D -f "$SLURM_CONF" > "$state/log/slurmctld.out" 2>&1 < /dev/null &
echo $! > "$state/run/slurmctld.daemon.pid"
setsid slurmd -D -f "$SLURM_CONF" -N localhost > "$state/log/slurmd.out" 2>&1 < /dev/null &
echo $! > "$state/run/slurmd.daemon.pid"

for _ in $(seq 1 60); do
  st=$(timeout "$client_timeout" sinfo -h -n localhost -o %T 2>/dev/null || true)
  case "$st" in idle*|mixed*|allocated*) break ;; esac
  sleep 0.5
done
st=$(timeout "$client_timeout" sinfo -h -n localhost -o %T 2>/dev/null || true)
case "$st" in
  idle*|mixed*|allocated*) ;;
  *) echo "start-local-cluster: node localhost is '$st', not idle, after 30 s" >&2; exit 1 ;;
esac
started=1
echo "start-local-cluster: node localhost ($cpus CPUs) is $st"
echo "export SLURM_CONF=$SLURM_CONF"
