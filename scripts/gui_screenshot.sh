#!/usr/bin/env bash
# Runs the demo's dense SUMO run (sumo/default/dense.sumocfg, the grid pair trained with seed 1,
# SUMO seed 1) in sumo-gui under Xvfb and takes SUMO's own screenshot (gui.screenshot) of it:
# camera coverage as polygons, persons coloured by what the city knows and sent this step, the
# EV by its Table 1 state (docs/sumo.md, "Watching it in sumo-gui"). The same run's objects log
# and trace go beside the screenshot, so the picture can be read against them.
#
#   scripts/gui_screenshot.sh [OUT_DIR [SECONDS]]     (default out/gui, 70)
#   scripts/gui_screenshot.sh --install [...]         first `apt-get install -y xvfb` if needed
#
# Writes OUT_DIR/screenshot.png, OUT_DIR/trace_learned_1_<label>_h<hash>.csv, OUT_DIR/objects_<same>.csv
# (and .json), OUT_DIR/summary.csv. Exit 3 (and one line saying so) when Xvfb is not installed.
set -euo pipefail

install=0
if [[ "${1:-}" == "--install" ]]; then
    install=1
    shift
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-out/gui}"
at="${2:-70}"
if ! command -v xvfb-run >/dev/null; then
    if [[ $install == 1 ]]; then
        apt-get install -y xvfb >/dev/null
    else
        echo "gui_screenshot.sh: Xvfb is not installed (Debian/Ubuntu: apt-get install -y xvfb, or run with --install)" >&2
        exit 3
    fi
fi
goalcom="${GOALCOM:-$root/target/release/goalcom}"
[[ -x "$goalcom" ]] || (cd "$root" && cargo build --release --quiet)
mkdir -p "$out"
out="$(cd "$out" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The demo's grid pair: `goalcom demo` trains it with seed 1 and the paper's values.
"$goalcom" train grid --seed 1 --out "$work/grid" >/dev/null
# Persons drawn 3x and named, vehicles 2x, no delay, polygons under the road.
cat >"$work/view.xml" <<'EOF'
<viewsettings>
    <scheme name="goalcom">
        <vehicles vehicleMode="0" vehicle_exaggeration="1.50"/>
        <persons personMode="0" personQuality="2" person_minSize="1.00" person_exaggeration="3.00"
                 person_constantSize="0" personName_show="1" personName_size="40.00"
                 personName_color="black" personName_bgColor="255,255,255,200" personName_constantSize="1"/>
        <polys poly_exaggeration="1.00"/>
    </scheme>
    <delay value="0"/>
</viewsettings>
EOF
# sumo-gui runs the TraCI session only once started (--start) and quits when it ends.
cd "$work"
xvfb-run -a -s "-screen 0 1600x1000x24" "$goalcom" sumo -c "$root/sumo/default/dense.sumocfg" \
    --policy "$work/grid/policy.json" --seed 1 --gui --objects \
    --screenshot "$out/screenshot.png" --screenshot-at "$at" --out "$out" \
    -- --start --quit-on-end --window-size 1400,700 --gui-settings-file "$work/view.xml" \
    2> >(grep -v '^Fontconfig' >&2)
[[ -s "$out/screenshot.png" ]] || { echo "gui_screenshot.sh: sumo-gui wrote no screenshot" >&2; exit 1; }
echo "wrote $out/screenshot.png"
