#!/bin/bash
# A single-node Slurm cluster of the tests' own (issue 37), in a folder of theirs, as the
# records tests start PostgreSQL: munged with a fresh key, slurmctld and slurmd on free ports,
# one node with this machine's cores and one partition. Nothing of the system's Slurm or munge
# configuration is read or changed: every client command needs SLURM_CONF=DIR/slurm.conf.
#
#   slurm-cluster.sh start DIR CTLD_PORT SLURMD_PORT
#                                  writes DIR/slurm.conf, starts the daemons, waits for the node
#   slurm-cluster.sh stop DIR      stops them (by their pid files)
set -euo pipefail
cmd=${1:?start|stop}
dir=$(realpath -m "${2:?DIR}")

stop() {
  for d in slurmd slurmctld munged; do
    if [ -f "$dir/$d.pid" ]; then
      kill "$(cat "$dir/$d.pid")" 2>/dev/null || true
    fi
  done
  sleep 0.5
  for d in slurmd slurmctld munged; do
    if [ -f "$dir/$d.pid" ]; then
      kill -9 "$(cat "$dir/$d.pid")" 2>/dev/null || true
      rm -f "$dir/$d.pid"
    fi
  done
  if [ -f "$dir/socket-dir" ]; then
    rm -rf "$(cat "$dir/socket-dir")"
    rm -f "$dir/socket-dir"
  fi
}

if [ "$cmd" = stop ]; then
  stop
  exit 0
fi

ctld_port=${3:?the controller port}
slurmd_port=${4:?the slurmd port}
for tool in munged slurmctld slurmd sinfo sbatch; do
  command -v "$tool" >/dev/null || PATH=$PATH:/usr/sbin
  command -v "$tool" >/dev/null || {
    echo "slurm-cluster: $tool is not installed (scripts/setup-debian.sh installs slurmctld, slurmd, slurm-client and munge)" >&2
    exit 1
  }
done

mkdir -p "$dir"/{munge,state,log}
chmod 700 "$dir/munge"
user=$(id -un)
cores=$(nproc)
node=handson-test-node

# munge: a key of its own. Its socket, and slurmd's spool where each job step has its socket,
# in a short folder of their own: a socket's path has at most 108 bytes, and a test's folder
# may be longer.
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
sockets=$(mktemp -d /tmp/handson-slurm.XXXXXX)
echo "$sockets" > "$dir/socket-dir"
socket=$sockets/munge.socket
munged --force --key-file="$dir/munge/munge.key" --socket="$socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed"

cat > "$dir/slurm.conf" <<CONF
ClusterName=handson-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$sockets/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$(hostname -s) CPUs=$cores State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF" -N "$node"

for _ in $(seq 1 150); do
  state=$(sinfo -h -N -n "$node" -o %t 2>/dev/null || true)
  case "$state" in
    idle*|mix*|alloc*)
      echo "slurm-cluster: $node $state ($cores cores), SLURM_CONF=$SLURM_CONF"
      exit 0 ;;
  esac
  sleep 0.2
done
echo "slurm-cluster: the node did not come up (state '${state:-none}'); logs in $dir/log:" >&2
tail -n 20 "$dir"/log/*.log >&2 || true
stop
exit 1
