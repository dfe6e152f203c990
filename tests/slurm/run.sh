#!/usr/bin/env bash
# Brings up a one-node Slurm cluster on localhost (Debian slurm-wlm + munge), runs a 4-task job
# array of a small population evaluation through scripts/slurm/submit.sh, merges it, checks the
# merged files against a serial run byte for byte, and tears everything down.
#   tests/slurm/run.sh WHEELLEG SOURCE_DIR
# Exit 0: pass; 1: fail; 77 (ctest SKIP): Slurm cannot run on this machine, with the exact reason.
set -uo pipefail
wheelleg=$1 src=$2
skip() { echo "SKIP: $*" >&2; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || skip "$b is not installed (scripts/install-deps.sh installs slurm-wlm and munge)"
done
[[ $(id -u) -eq 0 ]] || skip "slurmd must run as root to launch jobs as the submitting user; this test runs as uid $(id -u)"

t=$(mktemp -d /tmp/wheelleg-slurm.XXXXXX)
chmod 0700 "$t"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  rm -rf "$t"
}
trap cleanup EXIT

# ---- munge: a private key and socket in the temporary folder.
dd if=/dev/urandom of="$t/munge.key" bs=1024 count=1 status=none
chmod 0400 "$t/munge.key"
munged --foreground --force --key-file="$t/munge.key" --socket="$t/munge.sock" --pid-file="$t/munged.pid" \
  --log-file="$t/munged.log" --seed-file="$t/munged.seed" >"$t/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S $t/munge.sock ]] && break; sleep 0.1; done
[[ -S $t/munge.sock ]] || skip "munged did not start: $(tail -n 3 "$t/munged.out" "$t/munged.log" 2>/dev/null | tr '\n' ' ')"

# ---- slurm.conf: one node (this host), ports picked free.
host=$(hostname -s)
port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
cport=$(port) dport=$(port)
mkdir -p "$t/state" "$t/spool" "$t/work"
cat >"$t/slurm.conf" <<CONF
ClusterName=wheelleg-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$cport
SlurmdPort=$dport
AuthType=auth/munge
AuthInfo=socket=$t/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$t/slurm.conf
slurmctld -D -f "$t/slurm.conf" >"$t/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$t/slurm.conf" >"$t/slurmd.out" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 150); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null | head -n 1)
  [[ $state == idle* ]] && { up=1; break; }
  for p in "${pids[@]:1}"; do kill -0 "$p" 2>/dev/null || break 2; done
  sleep 0.2
done
if [[ -z $up ]]; then
  why=$(tail -n 4 "$t/slurmd.out" "$t/slurmd.log" "$t/slurmctld.out" "$t/slurmctld.log" 2>/dev/null | grep -iE 'error|fatal' | tail -n 3 | tr '\n' ' ')
  skip "the one-node Slurm did not come up (node state '${state:-none}'): ${why:-no error logged}"
fi

# ---- the job array through the project's scripts, and the serial run.
cd "$t/work"
export WHEELLEG=$wheelleg
ids=$(bash "$src/scripts/slurm/submit.sh" 4 "$src/tests/slurm/population.json" "$t/work/partials" "$t/work/merged" --evaluate) ||
  fail "submit.sh failed"
for _ in $(seq 600); do
  [[ -z $(squeue -h -o '%i' 2>/dev/null) ]] && break
  sleep 0.5
done
[[ -z $(squeue -h -o '%i' 2>/dev/null) ]] || fail "jobs $ids still queued after 300 s: $(squeue -h 2>&1 | head -n 5)"
n=$(ls "$t/work/partials"/partial-*-of-4.json 2>/dev/null | wc -l)
[[ $n -eq 4 ]] || fail "expected 4 partials from the array, found $n; job output: $(cat slurm-*.out 2>/dev/null | tail -n 5)"
[[ -f $t/work/merged/evaluation.json ]] || fail "the merge job wrote nothing: $(cat slurm-merge-*.out 2>/dev/null | tail -n 5)"
"$wheelleg" optimize "$src/tests/slurm/population.json" --evaluate --threads 1 --out "$t/work/serial" >/dev/null || fail "serial run failed"
for f in evaluation.json per_stair.csv; do
  cmp -s "$t/work/serial/$f" "$t/work/merged/$f" || fail "$f: merged result of the Slurm array differs from the serial run"
done
echo "PASS: 4-task Slurm array (jobs $ids) merged into the serial run's bytes ($(wc -l <"$t/work/merged/per_stair.csv") CSV lines)"
