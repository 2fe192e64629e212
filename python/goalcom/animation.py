"""The animation's drawing: one frame of a run from its objects log rows, its trace and its
scene (``objects_<stem>.json``). ``python/animate.py`` (``goalcom plot --animate``) draws every
frame of a logged run into a GIF; the environments' ``render_mode="rgb_array"``
(``goalcom.render``) draw the step just taken with the same code. Only matplotlib is needed
(no pyplot: the figures use the Agg canvas, whatever backend the process has).
"""

import math

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Polygon, Rectangle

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


def num(text):
    return float(text) if text not in ("", None) else None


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
    handles = [Line2D([], [], marker="o", linestyle="", color=PERSON[k], markersize=7,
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
        fig = self.fig = Figure(figsize=(9.6, 6.0))
        FigureCanvasAgg(fig)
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
