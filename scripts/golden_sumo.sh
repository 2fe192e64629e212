#!/usr/bin/env bash
# Byte-identity check of the co-simulation on every shipped scenario (scripts/golden.sh runs
# sumo/default's single EV only): each .sumocfg under sumo/ with --policy optimal, the fleet
# configs with --ev-type fleetType, and a few runs with the objects log, misses, imperfect
# detection, broadcast delivery, tracking and SUMO's own lane changes. Writes SHAFILE (one line
# per output file, every output kept in OUT).
# Compare two builds with: scripts/golden_sumo.sh /tmp/a.sha256, change, then
# scripts/golden_sumo.sh /tmp/b.sha256 && diff /tmp/a.sha256 /tmp/b.sha256
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd -P)
SHA=$(realpath -m "${1:?usage: scripts/golden_sumo.sh SHAFILE}")
G=$(realpath "${GOALCOM:-target/release/goalcom}")
OUT=${OUT:-/tmp/goalcom-golden-sumo-$(id -u)}
exec 9>"$OUT.lock"; flock 9
rm -rf "$OUT"; mkdir -p "$OUT"
run() { echo "+ $*" >>"$OUT/commands.log"; "$G" "$@" >>"$OUT/stdout.log" 2>>"$OUT/stderr.log" || echo "exit $? : $*" >>"$OUT/stdout.log"; }
for cfg in sumo/*/*.sumocfg; do
  name=$(echo "${cfg#sumo/}" | tr / _)
  case $cfg in
    */fleet_*) run sumo -c "$cfg" --ev-type fleetType --policy optimal --seed 1 --out "$OUT/$name" ;;
    *) run sumo -c "$cfg" --policy optimal --seed 1 --out "$OUT/$name" ;;
  esac
done
run sumo -c sumo/city/dense.sumocfg --policy cpm --seed 2 --objects --misses --detect 0.95,0.6 --noise 0.2,0.1 --out "$OUT/x_city_objects"
run sumo -c sumo/city/fleet_dense.sumocfg --ev-type fleetType --policy cpm --delivery broadcast --seed 2 --out "$OUT/x_city_broadcast"
run sumo -c sumo/city/fleet_normal.sumocfg --ev-type fleetType --policy full --tracking --bandwidth 400 --seed 3 --out "$OUT/x_city_tracking"
run sumo -c sumo/city/dense.sumocfg --policy optimal --sumo-lane-changes --seed 3 --out "$OUT/x_city_sumo_lc"
run sumo -c sumo/default/fleet_dense.sumocfg --ev-type fleetType --policy periodic --no-occlusion --seed 4 --out "$OUT/x_default_fleet"
cd "$OUT"
find . -name summary.csv -exec sed -i "s#$ROOT/#ROOT/#g" {} +
sed -i -E "s#$OUT#OUT#g; s/[0-9]+(\.[0-9]+)? ?(s|ms)\b/T/g; /venv|installed/d" stdout.log stderr.log commands.log
find . -type f ! -name '*.lock' | LC_ALL=C sort | xargs sha256sum > "$SHA"
wc -l < "$SHA"
