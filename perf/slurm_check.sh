#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/paper --slurm against a real one-node Slurm started here: Debian's
# slurmctld, slurmd and munge on this machine (root needed), with a
# configuration of its own in a temporary folder. It submits the traces of
# Figs. 2b-d at --quick as a job array and the job that then draws them,
# waits for them, runs the same panels without Slurm, and compares the
# figures' CSVs, which must be identical (pdem is deterministic).
#   perf/slurm_check.sh        (about 2 minutes on 2 cores once pdem is built)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ "$(id -u)" = 0 ] || { echo "slurm_check: must run as root (it starts Slurm's daemons)" >&2; exit 2; }
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null ||
  ! command -v munged >/dev/null; then
  apt-get update >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null
fi

work=$(mktemp -d)
host=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=pdemcheck
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
MinJobAge=3600
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmdSpoolDir=$work/slurmd
StateSaveLocation=$work/state
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=check Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
mkdir -p "$work/slurmd" "$work/state"

started_munge=0
if ! pgrep -x munged >/dev/null; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  su -s /bin/sh munge -c /usr/sbin/munged
  started_munge=1
fi
cleanup() {
  scancel --user=root >/dev/null 2>&1 || true
  [ -f "$work/slurmd.pid" ] && kill "$(cat "$work/slurmd.pid")" 2>/dev/null || true
  [ -f "$work/slurmctld.pid" ] && kill "$(cat "$work/slurmctld.pid")" 2>/dev/null || true
  [ "$started_munge" = 1 ] && pkill -x munged || true
  rm -rf "$work"
}
trap cleanup EXIT
slurmctld
slurmd
for _ in $(seq 60); do
  [ "$(sinfo -h -o %T 2>/dev/null | head -1)" = idle ] && break
  sleep 1
done
[ "$(sinfo -h -o %T | head -1)" = idle ] || { echo "slurm_check: the node did not come up" >&2; cat "$work"/*.log >&2; exit 1; }

panels=fig2b,fig2c,fig2d
submitted=$("$root/scripts/paper" --quick --only "$panels" --slurm --out "$work/slurm")
echo "$submitted"
job=$(sed -n 's/.*; job \([0-9]*\) merges.*/\1/p' <<<"$submitted")
[ -n "$job" ] || { echo "slurm_check: no job id in scripts/paper's answer" >&2; exit 1; }
for _ in $(seq 900); do
  state=$(scontrol show job "$job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case "$state" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  sleep 1
done
failures=0 checks=0
check() {  # check CONDITION-EXIT-CODE MESSAGE
  checks=$((checks + 1))
  if [ "$1" != 0 ]; then
    echo "FAIL: $2"
    failures=$((failures + 1))
  fi
}
[ "$state" = COMPLETED ]; check $? "the figures job ended $state (log: $(cat "$work/slurm/slurm/figures.log" 2>/dev/null | tail -3))"
tasks=$(cat "$work"/slurm/slurm/commands-*.txt | wc -l)
[ "$tasks" = 3 ]; check $? "three array tasks, one run each (got $tasks)"

"$root/scripts/paper" --quick --only "$panels" --out "$work/local" >/dev/null
for panel in fig2b fig2c fig2d; do
  cmp -s "$work/slurm/figures/$panel.csv" "$work/local/figures/$panel.csv"
  check $? "$panel.csv from the Slurm jobs equals the local run's"
  [ -s "$work/slurm/figures/$panel.png" ]; check $? "$panel.png drawn by the final job"
done
echo "$((checks - failures)) passed, $failures failed"
[ "$failures" = 0 ]
