#!/bin/bash
# SPDX-License-Identifier: MIT
# The tiny grid as a Slurm job array (scripts/sweep_slurm.sbatch, 2 tasks) on a single-node
# cluster this script starts on loopback and tears down: munged, slurmctld and slurmd with their
# key, configs, state and logs in a temporary directory, free ports, every wait bounded. The
# merge must be the unsharded sweep's byte for byte. Exit 77 (skip) with a notice where Slurm
# or munge is missing or the cluster does not come up (needs root: slurmd runs the jobs).
#   sweep_slurm_test.sh SOURCE_DIR LANDLOC_BIN WORK_DIR
set -u
src=${1:?source dir}
bin=${2:?landloc binary}
work=${3:?work dir}
skip() { echo "NOTICE: Slurm test skipped: $*"; exit 77; }
for tool in munged munge slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$tool" >/dev/null || skip "$tool not found (Debian slurm-wlm and munge: scripts/setup.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd launches the jobs)"
rm -rf "$work" && mkdir -p "$work" || exit 1
work=$(cd "$work" && pwd)
t=$(mktemp -d /tmp/landloc-slurm.XXXXXX) || exit 1  # short path: munge's socket name is limited
pids=()
teardown() {
  # Only what this script started, by process id; then the temporary cluster's files.
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  [ -s "$t/munged.pid" ] && kill "$(cat "$t/munged.pid")" 2>/dev/null
  for _ in $(seq 50); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$t"
}
trap teardown EXIT
show_logs() { for f in "$t"/*.log "$t"/*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done; }

# munge: its own key and socket.
head -c 1024 /dev/urandom >"$t/munge.key" && chmod 400 "$t/munge.key"
munged --key-file="$t/munge.key" --socket="$t/munge.socket" --pid-file="$t/munged.pid" \
  --log-file="$t/munged.log" --seed-file="$t/munge.seed" --force >"$t/munged.out" 2>&1 ||
  { show_logs; skip "munged did not start"; }
for _ in $(seq 50); do [ -S "$t/munge.socket" ] && break; sleep 0.1; done
munge -S "$t/munge.socket" -n | unmunge -S "$t/munge.socket" >/dev/null 2>&1 || { show_logs; skip "munge does not work here"; }

read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])') || skip "no free loopback ports"
mkdir -p "$t/state" "$t/spool"
cat >"$t/slurm.conf" <<CONF
ClusterName=landloctest
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$t/munge.socket
CredType=cred/munge
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=landloc NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=2 State=UNKNOWN
PartitionName=landloc Nodes=landloc Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF=$t/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >"$t/slurmctld.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 100); do scontrol ping 2>/dev/null | grep -q "is UP" && { up=1; break; }; sleep 0.2; done
[ $up -eq 1 ] || { show_logs; skip "slurmctld did not come up within 20 s"; }
slurmd -D -f "$SLURM_CONF" -N landloc >"$t/slurmd.out" 2>&1 &
pids+=($!)
idle=0
for _ in $(seq 100); do [ "$(sinfo -h -n landloc -o %T 2>/dev/null)" = idle ] && { idle=1; break; }; sleep 0.2; done
[ $idle -eq 1 ] || { show_logs; skip "the node did not come up idle within 20 s"; }
echo "single-node Slurm up: $(sinfo -h -o '%P %a %D %T %N') (slurmctld $(slurmctld -V | cut -d' ' -f2), ports $ctld_port/$slurmd_port)"

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
grid=$src/tests/sweep/tiny_grid.yaml
cd "$work" || exit 1
# The array job (the task count reaches the script as SLURM_ARRAY_TASK_COUNT), polled every
# 0.2 s for at most 240 s (sbatch --wait polls at growing intervals, tens of seconds here).
jid=$(sbatch --parsable --array=0-1 --time=5 -o "$work/task-%a.out" --export=ALL,LANDLOC_BIN="$bin" \
  "$src/scripts/sweep_slurm.sbatch" "$grid" "$work/slurm" 2>"$work/sbatch.err") || { fail "sbatch: $(cat "$work/sbatch.err")"; show_logs; }
finished=0
for _ in $(seq 1200); do
  [ -z "$(squeue -h -j "$jid" 2>/dev/null)" ] && { finished=1; break; }
  sleep 0.2
done
[ $finished -eq 1 ] || { fail "array job $jid not done within 240 s"; show_logs; scancel "$jid" 2>/dev/null; }
completed=$(scontrol show job "$jid" 2>/dev/null | grep -c "JobState=COMPLETED")
[ "$completed" -eq 2 ] || { fail "$completed of 2 array tasks COMPLETED"; scontrol show job "$jid"; show_logs; }
for a in 0 1; do
  grep -q "shard $a/2: 4 cells written" "$work/task-$a.out" 2>/dev/null || { fail "array task $a did not write its shard"; cat "$work/task-$a.out"; }
done
"$bin" merge "$work/slurm" --out "$work/slurm/table" --no-figures || fail "merge of the array job exit $?"
"$bin" sweep "$grid" --out "$work/whole" --jobs 2 2>/dev/null || fail "unsharded sweep exit $?"
"$bin" merge "$work/whole" --out "$work/whole/table" --no-figures || fail "unsharded merge exit $?"
for ext in csv json; do
  cmp "$work/whole/table.$ext" "$work/slurm/table.$ext" || fail "table.$ext: the array job differs from the unsharded sweep"
done
[ $failures -eq 0 ] && echo "sweep as a Slurm array job (2 tasks): merge equal to the unsharded table byte for byte"
exit $((failures > 0))
