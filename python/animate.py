#!/usr/bin/env python3
"""Animates one run from its objects log (`goalcom plot --animate OBJECTS.csv`).

    animate.py OBJECTS.csv [--out FILE.gif] [--fps N] [--max-frames N]

OBJECTS.csv is an `objects_<stem>.csv` of `goalcom sumo --objects` or `goalcom eval grid
--objects`; `objects_<stem>.json` (the scene) and `trace_<stem>.csv` (the EV's state and the
bytes sent) must be beside it. The GIF (default: `objects_<stem>.gif` beside the CSV) shows the
road from above: the EV's path, the crossings of it, the cameras' coverage (SUMO: each camera's
disc; grid: the span of road each camera sees), every pedestrian in the log coloured by what
happened to it (unseen: in the ground truth only; seen: a camera or the onboard sensor saw it;
sent: the city's message carried it; received: the channel delivered it to the EV), the EV
coloured by its Table 1 state (S0 nobody known ahead, S1 near, S2 mid, S3 far), a clock, the
running byte count of the city's messages and the ids sent and received. Top panel: the whole
route; bottom panel: 70 m around the EV, every pedestrian labelled with its id.

Long runs are subsampled to at most --max-frames frames (default 150) at --fps (default 10);
a frame then shows a pedestrian as sent (or received) if that happened in any step since the
previous frame, so no report is lost from the picture. Output is deterministic (fixed size,
dpi and palette: Okabe-Ito, colour-blind safe). One line `wrote <path>` on stdout; an input
problem is one line on stderr and exit code 2.
"""

import argparse
import csv
import importlib.util
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
from matplotlib.animation import PillowWriter  # noqa: E402


def _drawing():
    """goalcom/animation.py beside this script, loaded by path: the CLI's venv has matplotlib
    but not the package (whose __init__ needs the extension module)."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "goalcom", "animation.py")
    spec = importlib.util.spec_from_file_location("goalcom_animation", here)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_anim = _drawing()
Animation, DPI = _anim.Animation, _anim.DPI

PROG = "animate.py"


class Fail(Exception):
    pass


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise Fail(f"{path}: {e.strerror}")


def stem_of(path):
    name = os.path.basename(path)
    if not (name.startswith("objects_") and name.endswith(".csv")):
        raise Fail(f"{path}: not an objects log (objects_<stem>.csv of --objects)")
    return name[len("objects_"):-len(".csv")]


def load(path):
    rows = read_csv(path)
    need = {"step", "time", "id", "class", "s", "d", "x", "y", "sensor", "sent", "received"}
    if not rows or not need <= set(rows[0]):
        raise Fail(f"{path}: empty or not an objects log (need columns {', '.join(sorted(need))})")
    folder, stem = os.path.dirname(path) or ".", stem_of(path)
    scene_path = os.path.join(folder, f"objects_{stem}.json")
    try:
        with open(scene_path) as f:
            scene = json.load(f)
    except (OSError, ValueError) as e:
        raise Fail(f"{scene_path}: the objects log's scene is missing or broken ({e})")
    keys = {"world", "path", "cameras", "coverage", "crossings", "road_width", "ev_length",
            "ev_width"}
    if not isinstance(scene, dict) or not keys <= set(scene):
        raise Fail(f"{scene_path}: not an objects scene (need keys {', '.join(sorted(keys))}); "
                   "rerun with --objects")
    trace = {int(r["step"]): r for r in read_csv(os.path.join(folder, f"trace_{stem}.csv"))}
    steps = {}
    for r in rows:
        steps.setdefault(int(r["step"]), []).append(r)
    return scene, trace, steps


def frames_of(steps, max_frames):
    order = sorted(steps)
    k = max(1, math.ceil(len(order) / max_frames))
    return [order[i:i + k] for i in range(0, len(order), k)]


def animate(path, out, fps, max_frames):
    scene, trace, steps = load(path)
    anim = Animation(scene, trace, steps)
    writer = PillowWriter(fps=fps)
    with writer.saving(anim.fig, out, DPI):
        for group in frames_of(steps, max_frames):
            anim.draw(group)
            writer.grab_frame()


def main(argv):
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    ap.add_argument("objects", help="objects_<stem>.csv of --objects")
    ap.add_argument("--out", help="the GIF (default: objects_<stem>.gif beside the CSV)")
    ap.add_argument("--fps", type=int, default=10)
    ap.add_argument("--max-frames", type=int, default=150)
    args = ap.parse_args(argv)
    if args.fps < 1 or args.max_frames < 1:
        ap.error("--fps and --max-frames must be at least 1")
    try:
        out = args.out or os.path.join(os.path.dirname(args.objects) or ".",
                                       f"objects_{stem_of(args.objects)}.gif")
        tmp = os.path.join(os.path.dirname(out) or ".", f".{os.path.basename(out)}.{os.getpid()}.tmp.gif")
        try:
            animate(args.objects, tmp, args.fps, args.max_frames)
            os.replace(tmp, out)
            print(f"wrote {out}")
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    except (Fail, OSError) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
