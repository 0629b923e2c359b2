#!/usr/bin/env bash
# Stops the one-node cluster scripts/slurm/start-local-cluster.sh started in
# STATE_DIR: cancels its jobs (stopping the daemons would leave them
# running), waits for the queue to empty, then ends slurmd, slurmctld and
# munged (the last only if that script started it), each by its recorded
# pid. The state folder stays (delete it or reuse it).
# usage: scripts/slurm/stop-local-cluster.sh STATE_DIR
set -uo pipefail
state=${1:?usage: stop-local-cluster.sh STATE_DIR}
client_timeout=${SLURM_CLIENT_TIMEOUT_S:-20}
export SLURM_CONF=$state/slurm.conf

if [ -f "$SLURM_CONF" ] && [ -f "$state/run/slurmctld.daemon.pid" ] &&
   kill -0 "$(cat "$state/run/slurmctld.daemon.pid")" 2>/dev/null; then
  timeout "$client_timeout" scancel --full --user=root >/dev/null 2>&1 || true
  for _ in $(seq 1 60); do
    left=$(timeout "$client_timeout" squeue -h -o %i 2>/dev/null | wc -l) || left=0
    [ "$left" -eq 0 ] && break
    sleep 0.5
  done
  [ "${left:-0}" -eq 0 ] || echo "stop-local-cluster: $left jobs still listed after 30 s" >&2
fi

stop_pid() {  # NAME PIDFILE
  local f=$2 pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f")
  if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then kill -9 "$pid" 2>/dev/null; fi
    echo "stop-local-cluster: stopped $1 (pid $pid)"
  fi
  rm -f "$f"
}
stop_pid slurmd "$state/run/slurmd.daemon.pid"
stop_pid slurmctld "$state/run/slurmctld.daemon.pid"
stop_pid munged "$state/run/munged.pid"
exit 0
