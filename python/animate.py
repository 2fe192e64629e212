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
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import PillowWriter  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

PROG = "animate.py"
DPI = 80
# The smallest text: 8.5 pt is 9.4 px at DPI (points × DPI / 72).
SMALL_PT = 8.5
# Okabe-Ito: colour-blind safe.
PERSON = {"unseen": "#BBBBBB", "seen": "#0072B2", "sent": "#E69F00", "received": "#009E73"}
PERSON_LABEL = {"unseen": "unseen (truth only)", "seen": "seen by a sensor",
                "sent": "sent by the city", "received": "received by the EV"}
EV_STATE = {"S0": "#56B4E9", "S1": "#D55E00", "S2": "#F0E442", "S3": "#CC79A7"}
EV_LABEL = {"S0": "EV S0 (none known)", "S1": "EV S1 (near)", "S2": "EV S2 (mid)",
            "S3": "EV S3 (far)"}
ZOOM = 35.0  # half-width of the bottom panel (m)


class Fail(Exception):
    pass


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise Fail(f"{path}: {e.strerror}")


def num(text):
    return float(text) if text not in ("", None) else None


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


def place(r, world):
    """World position of a row: SUMO's x, y; on the grid the road coordinates s, d."""
    if world == "sumo":
        x, y = num(r["x"]), num(r["y"])
        return None if x is None else (x, y)
    return (float(r["s"]), float(r["d"]))


def status(r, events):
    if events.get(r["id"]) == "received" or r["received"] == "true":
        return "received"
    if events.get(r["id"]) == "sent" or r["sent"] == "true":
        return "sent"
    return "seen" if r["sensor"] not in ("none", "") else "unseen"


def points_per_metre(ax):
    box = ax.get_position()
    x0, x1 = ax.get_xlim()
    return box.width * ax.figure.get_size_inches()[0] * 72 / (x1 - x0)


def draw_scene(ax, scene):
    """The static picture; call after the axes' limits are set (widths are in metres)."""
    world = scene["world"]
    path = scene["path"]
    pt = points_per_metre(ax)
    xs, ys = [p[0] for p in path], [p[1] for p in path]
    ax.plot(xs, ys, color="0.6", linewidth=max(scene["road_width"] * pt, 2), solid_capstyle="butt",
            zorder=1)
    ax.plot(xs, ys, color="white", linewidth=0.6, linestyle=(0, (4, 4)), zorder=1)
    for c in scene["crossings"]:
        ax.plot([p[0] for p in c], [p[1] for p in c], color="white",
                linewidth=max(3.0 * pt, 1.5), linestyle=(0, (0.15, 0.15)), zorder=2,
                solid_capstyle="butt")
    for cam in scene["cameras"]:
        if world == "sumo":
            ax.add_patch(Circle((cam["x"], cam["y"]), cam["range"], facecolor="#0072B2",
                                alpha=0.08, edgecolor="#0072B2", linewidth=0.8, zorder=0))
            ax.plot([cam["x"]], [cam["y"]], marker="^", color="#0072B2", markersize=6, zorder=3)
        else:
            a, b = cam["span"]
            ax.add_patch(Rectangle((a, -6), b - a, 12, facecolor="#0072B2", alpha=0.08,
                                   edgecolor="#0072B2", linewidth=0.8, zorder=0))


def heading(prev, now, last):
    if prev is None or now is None:
        return last
    dx, dy = now[0] - prev[0], now[1] - prev[1]
    return math.atan2(dy, dx) if math.hypot(dx, dy) > 1e-6 else last


def ev_corners(front, angle, length, width):
    length, width = max(length, 1.0), max(width, 0.8)
    c, s = math.cos(angle), math.sin(angle)
    pts = []
    for a, b in ((0, width / 2), (0, -width / 2), (-length, -width / 2), (-length, width / 2)):
        pts.append((front[0] + a * c - b * s, front[1] + a * s + b * c))
    return pts


def frames_of(steps, max_frames):
    order = sorted(steps)
    k = max(1, math.ceil(len(order) / max_frames))
    return [order[i:i + k] for i in range(0, len(order), k)]


def bounds(scene):
    xs = [p[0] for p in scene["path"]]
    ys = [p[1] for p in scene["path"]]
    for cam in scene["cameras"]:
        if cam.get("range"):
            xs += [cam["x"] - cam["range"], cam["x"] + cam["range"]]
            ys += [cam["y"] - cam["range"], cam["y"] + cam["range"]]
    if scene["world"] != "sumo":
        ys += [-8, 8]
    return min(xs) - 5, max(xs) + 5, min(ys) - 5, max(ys) + 5


def fit(ax, cx, cy, hx, hy):
    """Limits around (cx, cy) of at least ±hx, ±hy at equal scale in the axes' box."""
    box = ax.get_position()
    w, h = ax.figure.get_size_inches()
    ratio = (box.width * w) / (box.height * h)
    hx, hy = max(hx, hy * ratio), max(hy, hx / ratio)
    ax.set_xlim(cx - hx, cx + hx)
    ax.set_ylim(cy - hy, cy + hy)


def legend(fig):
    handles = [plt.Line2D([], [], marker="o", linestyle="", color=PERSON[k], markersize=7,
                          label=PERSON_LABEL[k]) for k in PERSON]
    handles += [Rectangle((0, 0), 1, 1, color=EV_STATE[k], label=EV_LABEL[k]) for k in EV_STATE]
    handles.append(Circle((0, 0), 1, facecolor="#0072B2", alpha=0.25, label="camera coverage"))
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=SMALL_PT, frameon=False,
               bbox_to_anchor=(0.5, 0.0))


class Animation:
    """The figure of one run and the drawing of each of its frames."""

    def __init__(self, scene, trace, steps):
        self.scene, self.trace, self.steps = scene, trace, steps
        self.world = scene["world"]
        fig = self.fig = plt.figure(figsize=(9.6, 6.0))
        self.over = fig.add_axes([0.04, 0.64, 0.92, 0.22])
        self.zoom = fig.add_axes([0.04, 0.14, 0.92, 0.46])
        x0, x1, y0, y1 = bounds(scene)
        fit(self.over, (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2)
        fit(self.zoom, 0.0, 0.0, ZOOM, 1.0)
        for ax in (self.over, self.zoom):
            draw_scene(ax, scene)
            ax.set_xticks([])
            ax.set_yticks([])
        self.over.set_title("the whole route", fontsize=SMALL_PT, loc="left", pad=2)
        self.zoom.set_title(f"{2 * ZOOM:.0f} m around the EV (labels: id, and when the city first "
                            "sent it)", fontsize=SMALL_PT, loc="left", pad=2)
        legend(fig)
        self.clock = fig.text(0.04, 0.95, "", fontsize=10, family="monospace", va="center")
        self.news = fig.text(0.04, 0.91, "", fontsize=SMALL_PT, family="monospace", va="center")
        self.dynamic = []
        path = scene["path"]
        self.angle = math.atan2(path[-1][1] - path[0][1], path[-1][0] - path[0][0])
        self.prev, self.bytes, self.first_sent = None, 0, {}

    def events(self, group):
        """Reports of the steps in `group`: id -> "received" or "sent"; counts their bytes."""
        events = {}
        for st in group:
            self.bytes += int(self.trace.get(st, {}).get("tx_bytes") or 0)
            for r in self.steps[st]:
                if r["class"] != "pedestrian":
                    continue
                if r["sent"] == "true":
                    self.first_sent.setdefault(r["id"], float(r["time"]))
                if r["received"] == "true":
                    events[r["id"]] = "received"
                elif r["sent"] == "true" and events.get(r["id"]) != "received":
                    events[r["id"]] = "sent"
        return events

    def ev(self, row, state):
        """Draws the EV (front at the row's position, heading from its last move)."""
        front = place(row, self.world) if row else None
        self.angle = heading(self.prev, front, self.angle)
        self.prev = front
        if front is None:
            return None
        corners = ev_corners(front, self.angle, self.scene["ev_length"], self.scene["ev_width"])
        for ax in (self.over, self.zoom):
            poly = Polygon(corners, closed=True, facecolor=EV_STATE.get(state, "black"),
                           edgecolor="black", linewidth=0.8, zorder=6)
            ax.add_patch(poly)
            self.dynamic.append(poly)
        fit(self.zoom, front[0], front[1], ZOOM, 1.0)
        return front

    def persons(self, rows, events, front):
        """Draws the step's pedestrians; returns the ids sent and received."""
        sent, received, labelled = [], [], 0
        for r in rows:
            at = place(r, self.world) if r["class"] == "pedestrian" else None
            if at is None:
                continue
            how = status(r, events)
            {"sent": sent, "received": received}.get(how, []).append(r["id"])
            for ax, size in ((self.over, 3.5), (self.zoom, 7)):
                (m,) = ax.plot([at[0]], [at[1]], marker="o", linestyle="", markersize=size,
                               color=PERSON[how], markeredgecolor="black",
                               markeredgewidth=0.4, zorder=5)
                self.dynamic.append(m)
            if front is None or abs(at[0] - front[0]) < ZOOM and abs(at[1] - front[1]) < ZOOM:
                when = self.first_sent.get(r["id"])
                text = r["id"] if when is None else f"{r['id']} (sent {when:.0f} s)"
                labelled += 1
                self.dynamic.append(self.zoom.annotate(
                    text, at, xytext=(4, 4 if labelled % 2 else -12), textcoords="offset points",
                    fontsize=SMALL_PT, color="0.15", zorder=7, clip_on=True))
        return sent, received

    def draw(self, group):
        """One frame: the last step of `group`, with the reports of all its steps."""
        for a in self.dynamic:
            a.remove()
        self.dynamic.clear()
        events = self.events(group)
        st = group[-1]
        rows, t = self.steps[st], self.trace.get(group[-1], {})
        ev = next((r for r in rows if r["class"] == "ev"), None)
        state = t.get("state", "S0")
        front = self.ev(ev, state)
        sent, received = self.persons(rows, events, front)
        time = float((ev or rows[0])["time"])
        self.clock.set_text(f"t = {time:7.1f} s   step {st:4d}   EV {state} {t.get('action', ''):5s}"
                            f"   city: {t.get('city_action', ''):7s}   bytes sent so far: {self.bytes}")
        self.news.set_text(f"sent: {', '.join(sent) or '-'}    "
                           f"received: {', '.join(received) or '-'}"[:150])


def animate(path, out, fps, max_frames):
    scene, trace, steps = load(path)
    anim = Animation(scene, trace, steps)
    writer = PillowWriter(fps=fps)
    with writer.saving(anim.fig, out, DPI):
        for group in frames_of(steps, max_frames):
            anim.draw(group)
            writer.grab_frame()
    plt.close(anim.fig)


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
