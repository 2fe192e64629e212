#!/usr/bin/env bash
# Byte-identity check for refactors: runs a fixed set of goalcom commands into OUT and writes
# SHAFILE (one line per output file; results.csv rows sorted, wall-clock columns and timings blanked).
# Compare two commits with: scripts/golden.sh /tmp/a.sha256, change, then
# scripts/golden.sh /tmp/b.sha256 && diff /tmp/a.sha256 /tmp/b.sha256 (outputs are kept in /tmp/goalcom-golden)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd -P)
# one run at a time on this machine (the folder is fixed)
exec 9>/tmp/goalcom-golden.lock; flock 9
SHA=$(realpath -m "${1:?usage: scripts/golden.sh SHAFILE}")
G=$(realpath "${GOALCOM:-target/release/goalcom}")
# one fixed folder: batch plan ids hash the paths they name
OUT=/tmp/goalcom-golden
rm -rf "$OUT"; mkdir -p "$OUT"
run() { echo "+ $*" >>"$OUT/commands.log"; "$G" "$@" >>"$OUT/stdout.log" 2>>"$OUT/stderr.log" || echo "exit $? : $*" >>"$OUT/stdout.log"; }
S=sumo/default
run demo --out "$OUT/demo"
run config show line
run config show grid
run train line --runs 300 --seed 3 --out "$OUT/tl"
run train grid --runs 300 --seed 2 --out "$OUT/tg"
run eval line --policy "$OUT/tl/policy.json" --p-enter 0.02,0.05 --p-exit 0.4,0.5 --seeds 1..3 --out "$OUT/el"
run eval grid --policy "$OUT/tg/policy.json" --p-enter 0.3,0.45 --seeds 1,4 --out "$OUT/eg"
for p in optimal full silent; do
  run eval line --policy $p --seeds 2..3 --out "$OUT/el_$p"
  run eval grid --policy $p --seeds 2..3 --out "$OUT/eg_$p"
done
P=$OUT/demo/grid/train/policy.json
for p in optimal full silent cpm periodic "$P"; do
  run sumo -c $S/dense.sumocfg --policy "$p" --seed 2 --out "$OUT/s_$(basename "$p")"
done
run sumo -c $S/normal.sumocfg --policy cpm --vehicle "$P" --seed 3 --out "$OUT/s_cpmv"
run sumo -c $S/normal.sumocfg --policy "$P" --loss 0.3 --latency 1 --seed 3 --out "$OUT/s_chan"
run sumo -c $S/normal.sumocfg --policy "$P" --free-space --seed 3 --out "$OUT/s_free"
run sumo -c $S/normal.sumocfg --policy optimal --demand $S/demand_sparse.rou.xml --seed 4 --out "$OUT/s_dem"
run sumo -c $S/normal.sumocfg --policy "$P" --backend traci --seed 5 --out "$OUT/s_traci" -- --step-length 0.5
run sumo -c $S/normal.sumocfg --policy optimal --grid-config /nonexistent.toml --out "$OUT/s_bad"
run sumo -c /nonexistent.sumocfg --out "$OUT/s_bad2"
run eval grid --policy "$OUT/tl/policy.json" --out "$OUT/e_bad"
run batch --world sumo --configs $S/normal.sumocfg,$S/dense.sumocfg --seeds 1..2 --policies optimal,silent,"$P" --losses 0,0.3 --jobs 2 --out "$OUT/b_sumo"
run batch --world line --p-enter 0.01,0.05 --seeds 1..2 --policies optimal,"$OUT/tl/policy.json" --jobs 2 --out "$OUT/b_line"
run batch --world grid --p-enter 0.35 --seeds 1..3 --policies full,"$OUT/tg/policy.json" --jobs 2 --shard 1/2 --out "$OUT/b_grid1"
run batch --world grid --p-enter 0.35 --seeds 1..3 --policies full,"$OUT/tg/policy.json" --jobs 2 --shard 2/2 --out "$OUT/b_grid2"
run merge "$OUT/b_grid1" "$OUT/b_grid2" --out "$OUT/b_grid"
run batch --world grid --p-enter 0.35 --seeds 1..3 --policies full --dry-run --out "$OUT/b_dry"
run sweep lambda --world grid --values 0,2 --seeds 1..2 --runs 300 --out "$OUT/sw_l"
run sweep lambda --world line --values 1,4 --seeds 1..2 --runs 300 --out "$OUT/sw_ll"
run sweep channel --policy "$OUT/tg/policy.json" --loss 0,0.5 --latency 0,1 --seeds 1..2 --out "$OUT/sw_c"
run plot "$OUT/el" --out "$OUT/el_fig"
# normalise: wall-clock columns, the output folder's own name
cd "$OUT"
find . -name results.csv | while read -r f; do
  python3 - "$f" <<'PY'
import csv, sys
f = sys.argv[1]
rows = list(csv.reader(open(f)))
if rows:
    h = rows[0]
    for c in ("wall_seconds",):
        if c in h:
            i = h.index(c)
            for r in rows[1:]:
                r[i] = ""
    # parallel workers finish in any order
    csv.writer(open(f, "w", newline="")).writerows(rows[:1] + sorted(rows[1:]))
PY
done
# timings are not outputs
find . -name summary.csv -exec sed -i "s#$ROOT/#ROOT/#g" {} +
sed -i -E "s#$OUT#OUT#g; s/[0-9]+(\.[0-9]+)? ?(s|ms)\b/T/g; /venv|installed/d" stdout.log stderr.log commands.log demo/REPORT.md
find . -type f | LC_ALL=C sort | xargs sha256sum > "$SHA"
wc -l < "$SHA"
