"""``render_mode="rgb_array"``: the frame of the animation ``goalcom plot --animate`` draws
(``goalcom.animation``: the road from above, the cameras, every pedestrian coloured by what
happened to it, the EV by its Table 1 state, the clock and the bytes sent so far) for the
step just taken, as a ``uint8`` array of shape ``(480, 768, 3)``. The core hands the
environment each step's objects log rows and, at an episode's first step, its scene; the
frame follows one agent (the Gymnasium env's; PettingZoo: the first vehicle Python plays,
else the city). ``render_mode="human"`` is sumo-gui (SUMO only, and only with a display).
"""

from __future__ import annotations

import csv
import io
import json
import os

import numpy as np

MODES = ("rgb_array", "human")
NO_DISPLAY = ("render_mode='human': no display (DISPLAY and WAYLAND_DISPLAY are unset): "
              "sumo-gui cannot start; use render_mode='rgb_array'")


def check(render_mode, world: str) -> None:
    """Refuses a render mode that cannot work here, in one line, before anything starts."""
    if render_mode is None:
        return
    if render_mode not in MODES:
        raise ValueError(f"render_mode={render_mode!r}: not a render mode (rgb_array, human)")
    if render_mode == "human":
        if world != "sumo":
            raise ValueError("render_mode='human' is sumo-gui: world='sumo' only "
                             "(the grid renders with render_mode='rgb_array')")
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise ValueError(NO_DISPLAY)
        return
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise ImportError("render_mode='rgb_array' needs matplotlib: "
                          "pip install 'goalcom[render]' (or matplotlib)") from None


class Renderer:
    """The animation of the episode being played, fed from the core's events."""

    def __init__(self):
        self.anim = None
        self.pending: list[int] = []
        self.frame = None

    def feed(self, drawn: list[str], steps: list[dict]) -> None:
        """Adds what the followed agent drew (JSON ``{"scene", "rows"}`` per event) and its
        step records (the trace's ``state``, ``action``, ``city_action``, ``tx_bytes``)."""
        from .animation import Animation, DPI

        for text in drawn:
            d = json.loads(text)
            if d.get("scene"):
                if self.anim is not None:
                    self.anim.fig.clear()
                self.anim = Animation(json.loads(d["scene"]), {}, {})
                self.anim.fig.set_dpi(DPI)
                self.pending, self.frame = [], None
            if self.anim is None:
                continue
            for r in csv.DictReader(io.StringIO(d["rows"])):
                st = int(r["step"])
                if st not in self.anim.steps:
                    self.pending.append(st)
                self.anim.steps.setdefault(st, []).append(r)
        if self.anim is None:
            return
        for s in steps:
            self.anim.trace[int(s["step"])] = {
                "state": s["state"], "action": s["action"], "city_action": s["city_action"],
                "tx_bytes": str(s["tx_bytes"]),
            }

    def render(self):
        """The frame of the last step (None before the first)."""
        if self.anim is None:
            return None
        if self.pending:
            self.anim.draw(sorted(set(self.pending)))
            self.pending = []
            canvas = self.anim.fig.canvas
            canvas.draw()
            self.frame = np.asarray(canvas.buffer_rgba())[..., :3].copy()
        return self.frame
