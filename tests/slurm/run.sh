#!/bin/bash
# The real Slurm test of issue 12: start a single-node Slurm cluster on
# localhost (munged, slurmctld, slurmd in the foreground, no systemd, no
# cgroups), render a scene in 4 tiles with `mdart submit`, wait for the
# merge job, and compare the merged picture with a local render, byte for
# byte.  Every daemon this script starts is stopped by its PID at the end,
# also on failure (trap).
#
# Needs root (munged runs as the munge user, the key is /etc/munge/munge.key)
# and the Debian packages slurm-wlm and munge.  Run by `make test` when
# SLURM_TEST=1 and by .ci/run.
#
#   tests/slurm/run.sh [MDART]     MDART: the mdart to test (default
#                                  $M_DART_BIN, else build/bin/checked/mdart)
#
# Environment: SLURM_TEST_DIR (work folder; default a new temp folder),
# SLURM_SCENE (default scenes/sphere.mdart), SLURM_RENDER (the render
# options; default "--resolution 96x72 --spp 4"), SLURM_TASKS (default 4).
set -u
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
MDART=${1:-${M_DART_BIN:-build/bin/checked/mdart}}
MDART=$(readlink -f "$MDART")
SCENE=$(readlink -f "${SLURM_SCENE:-scenes/sphere.mdart}")
RENDER=${SLURM_RENDER:---resolution 96x72 --spp 4}
TASKS=${SLURM_TASKS:-4}
T=${SLURM_TEST_DIR:-$(mktemp -d /tmp/mdart-slurm.XXXXXX)}
H=$(hostname -s)
export SLURM_CONF=$T/etc/slurm.conf

fail() { echo "slurm test: FAIL: $*"; exit 1; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

[ -x "$MDART" ] || fail "no mdart at $MDART (build it first)"
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v $tool >/dev/null || fail "$tool not found: apt-get install slurm-wlm munge"
done
if [ "$(id -u)" != 0 ]; then
  command -v sudo >/dev/null || fail "needs root (munged and the munge key)"
  exec sudo -E "$0" "$MDART"
fi

cleanup() {
  # Stop only what this script started, by PID: TERM, then KILL after 5 s.
  for p in ${SLURMD_PID:-} ${SLURMCTLD_PID:-} ${MUNGED_PID:-}; do
    kill -TERM "$p" 2>/dev/null
  done
  for p in ${SLURMD_PID:-} ${SLURMCTLD_PID:-} ${MUNGED_PID:-}; do
    for i in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$p" 2>/dev/null && { echo "PID $p still alive: KILL"; kill -KILL "$p"; }
  done
}
trap cleanup EXIT

mkdir -p "$T"/etc "$T"/state "$T"/spool "$T"/log "$T"/run
echo "slurm test: work folder $T"

# ---- munge: a key, its socket folder, the daemon as the munge user ------
if [ ! -s /etc/munge/munge.key ]; then
  /usr/sbin/mungekey --create --keyfile=/etc/munge/munge.key \
    || dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
fi
chown munge:munge /etc/munge/munge.key && chmod 0400 /etc/munge/munge.key
mkdir -p /run/munge && chown munge:munge /run/munge && chmod 0755 /run/munge
if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  echo "slurm test: a munged is already running: using it"
else
  # -F: foreground, so $! is munged itself (setpriv execs, no extra fork).
  setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged -F \
    > "$T"/log/munged.out 2>&1 &
  MUNGED_PID=$!
  for i in $(seq 1 50); do [ -S /run/munge/munge.socket.2 ] && break; sleep 0.1; done
  munge -n | unmunge | grep -q 'STATUS: *Success' \
    || { cat "$T"/log/munged.out; fail "munge does not work"; }
fi

# ---- a minimal slurm.conf: one node, this host ----------------------------
CPUS=$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' | head -1)
MEM=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -1)
cat > "$SLURM_CONF" <<CONF
# Written by tests/slurm/run.sh: a single-node cluster on localhost.
ClusterName=mdarttest
SlurmctldHost=$H
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
SlurmctldPort=${SLURM_CTLD_PORT:-6817}
SlurmdPort=${SLURMD_PORT:-6818}
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
# No cgroups, no systemd: track processes by their parents, bind nothing.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
MailProg=/bin/true
MinJobAge=300
NodeName=$H NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=debug Nodes=$H Default=YES MaxTime=INFINITE State=UP
CONF

# ---- the daemons, in the foreground (-D) so $! is each one ----------------
T0=$(now)
slurmctld -D -f "$SLURM_CONF" > "$T"/log/slurmctld.out 2>&1 &
SLURMCTLD_PID=$!
slurmd -D -f "$SLURM_CONF" > "$T"/log/slurmd.out 2>&1 &
SLURMD_PID=$!
ok=0
for i in $(seq 1 600); do
  st=$(sinfo -h -n "$H" -o '%T' 2>/dev/null)
  [ "$st" = idle ] && { ok=1; break; }
  kill -0 $SLURMCTLD_PID 2>/dev/null || break
  kill -0 $SLURMD_PID 2>/dev/null || break
  sleep 0.1
done
if [ $ok != 1 ]; then
  tail -20 "$T"/log/*.log "$T"/log/*.out 2>/dev/null
  fail "the node never became idle (state '${st:-}')"
fi
echo "slurm test: cluster up in $(elapsed $T0 $(now)) s (slurmctld $SLURMCTLD_PID, slurmd $SLURMD_PID)"

# ---- the render on the cluster ---------------------------------------------
cd "$T"
T1=$(now)
# shellcheck disable=SC2086
OUT=$("$MDART" submit "$SCENE" --engine slurm --tasks "$TASKS" --dir "$T/job" \
        -o "$T/cluster.png" $RENDER) || fail "mdart submit: $OUT"
echo "$OUT"
AID=$(echo "$OUT" | sed -n 's/^render job \([0-9]*\).*/\1/p')
MID=$(echo "$OUT" | sed -n 's/^merge job \([0-9]*\).*/\1/p')
[ -n "$AID" ] && [ -n "$MID" ] || fail "no job ids in the output of mdart submit"
done_=0
for i in $(seq 1 3000); do      # up to 300 s
  [ -z "$(squeue -h -j "$AID,$MID" 2>/dev/null)" ] && { done_=1; break; }
  if [ "$(squeue -h -j "$MID" -o %r 2>/dev/null)" = DependencyNeverSatisfied ]; then
    cat "$T"/job/logs/*.out 2>/dev/null
    fail "a render task failed (the merge job's dependency can never be met)"
  fi
  sleep 0.1
done
T2=$(now)
[ $done_ = 1 ] || { squeue; fail "the jobs did not finish within 300 s"; }
CLUSTER_TIME=$(elapsed $T1 $T2)
echo "slurm test: $TASKS-task render and merge on the cluster: $CLUSTER_TIME s"
STATE=$(scontrol show job "$MID" 2>/dev/null | sed -n 's/.*JobState=\([A-Z]*\).*/\1/p')
[ "$STATE" = COMPLETED ] || { cat "$T"/job/logs/*.out; fail "merge job state '$STATE'"; }

# ---- the same render here, and the comparison ----------------------------
T3=$(now)
# shellcheck disable=SC2086
"$MDART" render "$SCENE" -q $RENDER -o "$T/local.png" || fail "local render"
LOCAL_TIME=$(elapsed $T3 $(now))
echo "slurm test: one local render: $LOCAL_TIME s"
cmp "$T/cluster.png" "$T/local.png" || fail "the cluster's picture differs from the local render"
# The linear pixels too: the parts merged again as PFM against a local PFM.
"$MDART" merge -o "$T/cluster.pfm" "$T"/job/parts/tile_*.mdpart || fail "merge to PFM"
# shellcheck disable=SC2086
"$MDART" render "$SCENE" -q $RENDER -o "$T/local.pfm" || fail "local PFM render"
cmp "$T/cluster.pfm" "$T/local.pfm" || fail "the merged PFM differs from the local render"
echo "slurm test: PASS (PNG and PFM identical to the local render)"
cd "$ROOT"
[ -z "${SLURM_TEST_DIR:-}" ] && rm -rf "$T"
exit 0
