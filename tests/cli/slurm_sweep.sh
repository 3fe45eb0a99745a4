#!/usr/bin/env bash
# tools/slurm/ on a real Slurm: munged, slurmctld and slurmd on this machine (loopback, free ports,
# config, state and spool in a temporary folder), submit_sweep.sh's 3-task job array and dependent
# merge; the merged sweep.csv must equal the same sweep run whole. Installs Debian's slurm-wlm and
# munge if missing (as root); if they cannot be installed or started, it says so and fails.
set -euo pipefail
amrtwin=$(realpath "$1") src=$2
fail() {
  echo "slurm_sweep: FAIL: $*" >&2
  exit 1
}

missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  { apt-get install -y -q --no-install-recommends "${missing[@]}" ||
    { apt-get update -q && apt-get install -y -q --no-install-recommends "${missing[@]}"; }; } >/dev/null 2>&1 ||
    fail "cannot install ${missing[*]} with apt-get (root and Debian's archive needed)"
fi

tmp=$(mktemp -d)
chmod 755 "$tmp"  # munged wants its socket's folders searchable by all
mkdir -m 755 "$tmp/run" && mkdir -m 700 "$tmp/key" && mkdir "$tmp/state" "$tmp/spool" "$tmp/log"
cleanup() {
  local pids=() f
  if [[ -s $tmp/run/slurmctld.pid ]]; then  # jobs first: their processes outlive slurmd
    scancel --full --partition=ci 2>/dev/null || true
    for _ in $(seq 50); do
      [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.1
    done
  fi
  for f in slurmd slurmctld munged; do
    [[ -s $tmp/run/$f.pid ]] && pids+=("$(cat "$tmp/run/$f.pid")")
  done
  if ((${#pids[@]})); then
    kill "${pids[@]}" 2>/dev/null || true
    for _ in $(seq 50); do
      kill -0 "${pids[@]}" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "${pids[@]}" 2>/dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
logs() {
  tail -n 20 "$tmp"/log/* "$tmp"/out/logs/* 2>/dev/null >&2 || true
}

head -c 1024 /dev/urandom >"$tmp/key/munge.key" && chmod 400 "$tmp/key/munge.key"
munged --socket="$tmp/run/munge.sock" --key-file="$tmp/key/munge.key" --pid-file="$tmp/run/munged.pid" \
  --log-file="$tmp/log/munged.log" --seed-file="$tmp/run/munged.seed" || { logs; fail "munged does not start"; }

read -r ctld_port node_port < <(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
host=$(hostname -s)
export SLURM_CONF=$tmp/slurm.conf
# Slurm 22.05 (Debian 12): no cgroups (task/none, proctrack/linuxproc, no accounting); slurmd
# loads a cgroup plugin all the same (22.05 has no CgroupPlugin=disabled), so cgroup.conf lets
# it pick v1 or v2 and ignore systemd; config_overrides: the node's CPUs as written, not probed.
cat >"$SLURM_CONF" <<CONF
ClusterName=amrtwin-ci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/run/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=ci1 NodeAddr=127.0.0.1 NodeHostname=$host CPUs=2 State=UNKNOWN
PartitionName=ci Nodes=ci1 Default=YES MaxTime=10 State=UP
CONF
printf 'CgroupPlugin=autodetect\nIgnoreSystemd=yes\n' >"$tmp/cgroup.conf"
slurmctld -c -f "$SLURM_CONF" || { logs; fail "slurmctld does not start"; }
slurmd -N ci1 -f "$SLURM_CONF" || { logs; fail "slurmd does not start"; }
for i in $(seq 100); do
  [[ $(sinfo -h -n ci1 -o %t 2>/dev/null) == idle ]] && break
  ((i < 100)) || { logs; fail "the node never became idle: $(sinfo -h -o '%t %E' 2>&1)"; }
  sleep 0.2
done

args=(worlds/square_rounded_corners.yaml --param cruise_speed --values 0.2:0.4:3 --param2 payload --values2 0,5
      --backend analytic)
cd "$src"
read -r array merge < <(AMRTWIN=$amrtwin tools/slurm/submit_sweep.sh 3 "$tmp/out" "${args[@]}") ||
  { logs; fail "sbatch refused the jobs"; }
state=
for _ in $(seq 300); do
  state=$(scontrol show job "$merge" -o 2>&1 | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
  [[ $state =~ ^(PENDING|RUNNING|CONFIGURING|COMPLETING)$ ]] || break
  sleep 0.2
done
[[ $state == COMPLETED ]] || { logs; fail "merge job $merge (after array $array) ended $state"; }
for k in 1 2 3; do test -s "$tmp/out/shards/$k/shard.json" || fail "shard $k wrote no shard.json"; done
"$amrtwin" sweep "${args[@]}" --out "$tmp/whole" >/dev/null 2>&1
cmp "$tmp/whole/sweep.csv" "$tmp/out/merged/sweep.csv" || fail "the merged sweep differs from the whole sweep"
echo "ok: array $array and merge $merge on Slurm $(sinfo -V | cut -d' ' -f2) give the whole sweep's bytes"
