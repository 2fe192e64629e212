#!/usr/bin/env bash
# Runs the project's Slurm array job on a real, single-node Slurm cluster on this machine and
# checks it against a local batch:
#
#   scripts/slurm/selftest.sh            # as root (it installs slurm-wlm and munge with apt)
#
# 1. installs Debian's slurm-wlm and munge if sbatch, slurmctld, slurmd or munged is missing;
# 2. starts munged, slurmctld and slurmd as this user's children, with their own key, socket,
#    ports, state and logs in a fresh temporary directory (nothing of the system's is used);
# 3. submits scripts/slurm_batch.sh as a 3-task array for plans/selftest.toml (2 configs ×
#    3 seeds × 2 policies = 12 SUMO runs), and a merge job that depends on it; waits for both;
# 4. runs the same plan locally with `goalcom batch`, and checks that the merged results.csv
#    has the same rows (by key) with the same values, except wall_seconds;
# 5. stops the daemons it started, by their pid, and removes the directory (kept on failure,
#    or with KEEP=1, for its logs).
#
# Not part of .ci/run (it needs apt and root). Its output is in docs/batch.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd -P)
PLAN=plans/selftest.toml
SHARDS=3
say() { echo "selftest: $*"; }

if ! command -v sbatch >/dev/null || ! command -v slurmctld >/dev/null \
    || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurm-wlm and munge (apt)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi
say "$(slurmctld -V), $(munged -V 2>&1 | head -1)"
cargo build --release --quiet
G=$ROOT/target/release/goalcom

W=$(mktemp -d /tmp/goalcom-slurm.XXXXXX)
chmod 755 "$W"
mkdir -p "$W/state" "$W/spool" "$W/log"
PIDS=()
ok=0
cleanup() {
    set +e
    [[ -f $W/slurm.conf ]] && SLURM_CONF=$W/slurm.conf scancel --quiet --user "$(id -un)" 2>/dev/null
    for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
        kill "${PIDS[i]}" 2>/dev/null
        wait "${PIDS[i]}" 2>/dev/null
    done
    say "stopped the daemons it started (pids ${PIDS[*]:-none})"
    if [[ $ok == 1 && ${KEEP:-0} != 1 ]]; then
        rm -rf "$W"
    else
        say "logs kept in $W"
    fi
}
trap cleanup EXIT

# munge: a key of our own, on a socket of our own.
mungekey --create --keyfile "$W/munge.key" --force
munged --foreground --force --key-file="$W/munge.key" --socket="$W/munge.sock" \
    --pid-file="$W/munged.pid" --log-file="$W/log/munged.log" --seed-file="$W/munged.seed" \
    >"$W/log/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [[ -S $W/munge.sock ]] && break; sleep 0.1; done
munge -S "$W/munge.sock" -n | unmunge -S "$W/munge.sock" >/dev/null

# slurm: one node (this machine), one partition, free ports.
port() { python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])'; }
HOST=$(hostname -s)
cat >"$W/slurm.conf" <<EOF
ClusterName=goalcom-selftest
SlurmctldHost=$HOST
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$W/munge.sock
CredType=cred/munge
SlurmctldPort=$(port)
SlurmdPort=$(port)
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/slurmctld.pid
SlurmdPidFile=$W/slurmd.pid
SlurmctldLogFile=$W/log/slurmctld.log
SlurmdLogFile=$W/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$HOST CPUs=$(nproc) State=UNKNOWN
PartitionName=selftest Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$W/slurm.conf
slurmctld -D -f "$SLURM_CONF" >"$W/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" >"$W/log/slurmd.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 100); do
    [[ $(sinfo -h -o %t 2>/dev/null) == idle ]] && break
    sleep 0.2
done
say "cluster up: $(sinfo -h -o '%P %D node(s) %c cpu(s) %t')"

# The array job, as docs/batch.md gives it, and the merge after it. One CPU per task: the
# script's default (--cpus-per-task=4) does not fit a 2-core node, and the command line wins.
OUT=$W/out
export GOALCOM=$G
jid=$(sbatch --parsable --array=1-$SHARDS --cpus-per-task=1 --output="$W/log/slurm-%A_%a.out" \
    scripts/slurm_batch.sh "$PLAN" "$OUT")
mid=$(sbatch --parsable --dependency=afterany:"$jid" --output="$W/log/merge.out" \
    --wrap "$G merge $OUT/shard-* --out $OUT")
say "submitted array job $jid (tasks 1-$SHARDS) and merge job $mid"
for _ in $(seq 600); do
    [[ -z $(squeue -h -j "$jid,$mid" 2>/dev/null) ]] && break
    sleep 1
done
[[ -z $(squeue -h -j "$jid,$mid") ]] || { say "jobs still queued after 10 min"; exit 1; }
for k in $(seq $SHARDS); do
    say "task $k: $(grep '^batch: plan .* ran in' "$W/log/slurm-${jid}_$k.out")"
done
say "merge: $(cat "$W/log/merge.out")"

# The same plan, locally.
"$G" batch --plan "$PLAN" --out "$W/local" --jobs 2 2>/dev/null | sed 's/^/selftest: local: /'

python3 - "$OUT/results.csv" "$W/local/results.csv" <<'PY'
import csv, sys
def rows(path):
    with open(path, newline="") as f:
        r = list(csv.DictReader(f))
    for row in r:
        row.pop("wall_seconds")
    return {row["key"]: row for row in r}
cluster, local = rows(sys.argv[1]), rows(sys.argv[2])
bad = [k for k in sorted(set(cluster) | set(local)) if cluster.get(k) != local.get(k)]
if bad or len(cluster) != 12:
    print(f"selftest: FAILED: {len(cluster)} rows from Slurm, {len(local)} local; differing keys: {bad}")
    sys.exit(1)
ok = sum(r["status"] == "ok" for r in cluster.values())
print(f"selftest: the merged results.csv equals the local batch row for row: {len(cluster)} rows "
      f"({ok} ok), {len(next(iter(cluster.values())))} columns compared (all but wall_seconds)")
PY
ok=1
