#!/usr/bin/env bash
# The transfer gap (docs/sumo.md): a grid-trained pair against pairs trained in SUMO itself
# (`goalcom train sumo`, one per scenario), evaluated on the same SUMO seeds of the dense
# straight road and the dense sumo/city, each with perfect sensors (--no-occlusion), with
# occlusion (the default) and with occlusion and detection noise.
# Usage: scripts/transfer_gap.sh [OUT]  (default out/transfer; SEEDS=20 JOBS=2)
# Writes OUT/transfer.csv (one row per run) and OUT/transfer.md (the table), and
# OUT/fig_transfer_gap.png.
set -euo pipefail
cd "$(dirname "$0")/.."
G=$(realpath "${GOALCOM:-target/release/goalcom}")
OUT=${1:-out/transfer}
SEEDS=${SEEDS:-20}
JOBS=${JOBS:-2}
NOISY="--detect 0.9,0.6 --noise 0.3,0.2"
mkdir -p "$OUT"
[ -f "$OUT/grid/policy.json" ] || "$G" train grid --seed 1 --out "$OUT/grid"
for scen in default city; do
  [ -f "$OUT/sumo_$scen/policy.json" ] ||
    "$G" train sumo -c "sumo/$scen/dense.sumocfg" --seed 1 --out "$OUT/sumo_$scen"
done
jobs_list() {
  for scen in default city; do
    for cond in perfect occluded noisy; do
      case $cond in perfect) flags=--no-occlusion ;; occluded) flags= ;; noisy) flags=$NOISY ;; esac
      for pair in grid sumo; do
        policy="$OUT/grid/policy.json"
        [ "$pair" = sumo ] && policy="$OUT/sumo_$scen/policy.json"
        for seed in $(seq 1 "$SEEDS"); do
          echo "$scen $cond $pair $seed $policy $flags"
        done
      done
    done
  done
}
run_one() {
  read -r scen cond pair seed policy flags <<<"$1"
  dir="$OUT/runs/$scen/$cond/$pair/$seed"
  [ -f "$dir/summary.csv" ] && return 0
  # shellcheck disable=SC2086
  "$G" sumo -c "sumo/$scen/dense.sumocfg" --policy "$policy" --seed "$seed" --out "$dir" $flags >/dev/null
}
export -f run_one
export G OUT
jobs_list | xargs -P "$JOBS" -I{} bash -c 'run_one "$@"' _ {}
.venv/bin/python - "$OUT" <<'PY'
import csv, os, sys
out = sys.argv[1]
rows = []
for scen in ("default", "city"):
    for cond in ("perfect", "occluded", "noisy"):
        for pair in ("grid", "sumo"):
            base = os.path.join(out, "runs", scen, cond, pair)
            for seed in sorted(os.listdir(base), key=int):
                r = next(csv.DictReader(open(os.path.join(base, seed, "summary.csv"))))
                rows.append(dict(case=scen, sensors=cond, trained_in=pair, **r))
with open(os.path.join(out, "transfer.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
def agg(rs):
    n = len(rs)
    arrived = [r for r in rs if r["arrived"] == "true"]
    tt = sum(float(r["travel_time"]) for r in arrived) / max(len(arrived), 1)
    s = lambda k: sum(float(r[k]) for r in rs)
    return n, len(arrived), tt, s("tx_bytes") / n, s("true_violations") / n, s("close_passes") / n, int(s("sumo_collisions")), int(s("sumo_collisions_in_range")), s("full_objects") / n
names = {"default": "straight road", "city": "sumo/city"}
lines = ["| scenario | sensors | trained in | arrived | travel time (s) | bytes/run | true violations/run | close passes/run | SUMO collisions (in coverage) | objects the cameras saw/run |",
         "|---|---|---|---|---|---|---|---|---|---|"]
table = []
for scen in ("default", "city"):
    for cond in ("perfect", "occluded", "noisy"):
        for pair in ("grid", "sumo"):
            rs = [r for r in rows if (r["case"], r["sensors"], r["trained_in"]) == (scen, cond, pair)]
            n, a, tt, b, v, c, col, cin, seen = agg(rs)
            table.append((scen, cond, pair, tt, b, v))
            lines.append(f"| {names[scen]} | {cond} | {pair} | {a}/{n} | {tt:.1f} | {b:.0f} | {v:.2f} | {c:.2f} | {col} ({cin}) | {seen:.0f} |")
open(os.path.join(out, "transfer.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
labels = [f"{s.replace('default', 'road')}\n{c}" for s in ("default", "city") for c in ("perfect", "occluded", "noisy")]
for ax, k, title in zip(axes, (3, 4, 5), ("travel time (s)", "bytes per run", "true D_min violations per run")):
    for j, pair in enumerate(("grid", "sumo")):
        vals = [t[k] for t in table if t[2] == pair]
        ax.bar([i + 0.4 * j for i in range(len(vals))], vals, width=0.4, label=f"trained in {pair}")
    ax.set_xticks([i + 0.2 for i in range(len(labels))])
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_title(title)
axes[0].legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "fig_transfer_gap.png"), dpi=100)
PY
