"""The Rust core's sessions as Python sees them: which agents Python plays, how the
environments' kwargs become the core's policy and run request, and one episode's events.

Every environment of the package steps the same core thread (``goalcom._core.Session``): the
grid's ``pipeline::run_episode`` or ``goalcom sumo``'s own run, with the agents Python plays
asked for their actions in the core's step order (city, then the vehicle on what the city's
message delivered).
"""

from __future__ import annotations

import atexit
import json
import os
import weakref
from dataclasses import dataclass, field
from typing import Any, Callable

import gymnasium as gym
import numpy as np

from . import _core, render

CITY = "city"
NAMED_CITIES = ("optimal", "full", "silent", "cpm", "periodic")
STANDARD_CITIES = ("cpm", "periodic")
# The environments' own kwargs; everything else of a SUMO env is a run-request field.
OWN = ("city", "vehicle", "observation", "slots", "reward", "render_mode", "p_enter", "agent")
OBSERVATIONS = ("table1", "rich")
SLOTS = 8  # the rich observation's object slots by default


def policy_of(city: str | None, vehicle: str | None) -> tuple[str, str | None]:
    """The core's ``policy`` (and a standard city's ``vehicle`` file) for the sides the core
    plays: ``city`` None or a city of ``goalcom sumo --policy``; ``vehicle`` None, ``"table1"``
    or a policy file."""
    if city is not None and vehicle not in (None, "table1"):
        if city in STANDARD_CITIES:
            return city, vehicle
        raise ValueError(
            f"vehicle={vehicle!r}: a policy file's vehicle drives beside city=None, "
            "'cpm' or 'periodic' only (a policy file or baseline city carries its own vehicle)"
        )
    if city is not None:
        if vehicle == "table1" and city not in NAMED_CITIES:
            raise ValueError(
                f"vehicle='table1' with city={city!r}: a policy file carries its own vehicle"
            )
        return city, None
    if vehicle not in (None, "table1"):
        return vehicle, None  # the file's vehicle; Python plays the city
    return "optimal", None  # the Table 1 vehicle (or Python's); Python plays the city


def agents_of(city: str | None, vehicle: str | None) -> list[str]:
    """The agents Python plays: the city if ``city`` is None, the vehicle if ``vehicle`` is."""
    return [n for n, side in ((CITY, city), ("vehicle", vehicle)) if side is None]


def libsumo_site() -> str:
    """The site-packages directory of this interpreter's libsumo."""
    import libsumo

    return os.path.dirname(os.path.dirname(os.path.abspath(libsumo.__file__)))


@dataclass(frozen=True)
class Face:
    """What Python's agents observe and are rewarded with: ``observation`` "table1" or "rich"
    (``slots`` object slots), ``reward`` None (the paper's) or ``callable(agent, info)``."""

    observation: str = "table1"
    slots: int = SLOTS
    reward: Callable[[str, dict], float] | None = None

    @staticmethod
    def of(observation="table1", slots=SLOTS, reward=None) -> "Face":
        if observation not in OBSERVATIONS:
            raise ValueError(f"observation={observation!r}: not an observation (table1, rich)")
        if reward is not None and not callable(reward):
            raise TypeError(f"reward={reward!r}: give None (the paper's) or callable(agent, info)")
        if not isinstance(slots, int) or isinstance(slots, bool) or slots < 1:
            raise ValueError(f"slots={slots!r}: give a number of object slots from 1")
        return Face(observation, slots, reward)

    @property
    def rich(self) -> bool:
        return self.observation == "rich"

    def core_args(self, render_mode=None) -> dict:
        return {"slots": self.slots if self.rich else None, "records": self.reward is not None,
                "render": render_mode == "rgb_array"}

    def spaces(self, names, agent: str):
        """The observation and action spaces of ``agent`` ("city" or a vehicle)."""
        states, actions = (
            (names["city_states"], names["city_actions"]) if agent == CITY
            else (names["vehicle_states"], names["vehicle_actions"])
        )
        if not self.rich:
            return gym.spaces.Discrete(len(states)), gym.spaces.Discrete(len(actions))
        low, high = self.bounds(names)
        obs = gym.spaces.Box(low, high, dtype=np.float32)
        act = gym.spaces.MultiBinary(self.slots) if agent == CITY else gym.spaces.Discrete(len(actions))
        return obs, act

    def bounds(self, names):
        """The rich observation's bounds: own speed, load, then per slot present, s, d, speed,
        heading, age (docs/python.md)."""
        head, per = names["rich_head"], names["rich_per_slot"]
        slot_low = [0.0, -1e4, -1e4, 0.0, -np.pi, 0.0]
        slot_high = [1.0, 1e4, 1e4, 100.0, np.pi, names["rich_age_cap"]]
        assert head == 2 and per == len(slot_low)
        low = np.array([0.0, 0.0] + slot_low * self.slots, dtype=np.float32)
        high = np.array([100.0, 1e6] + slot_high * self.slots, dtype=np.float32)
        return low, high

    def observe(self, turn, space):
        """The observation of the agent that decides in ``turn``."""
        if not self.rich:
            return np.int64(turn.state)
        return np.clip(np.asarray(turn.rich, dtype=np.float32), space.low, space.high)

    def action(self, agent: str, action) -> int:
        """The core's action index (a rich city's send mask as one integer: bit k, slot k)."""
        if self.rich and agent == CITY:
            bits = np.asarray(action).astype(np.int64).ravel()
            return int(sum(int(b != 0) << k for k, b in enumerate(bits)))
        return int(action)

    def rewards(self, turn, obs: dict) -> dict[str, float]:
        """Each agent's reward in ``turn``: the paper's, or the hook's."""
        paper = {a: float(r) for a, r in turn.rewards.items()}
        if self.reward is None:
            return paper
        out = {}
        for agent, r in paper.items():
            info = {"paper_reward": r, "steps": turn.steps.get(agent, []),
                    "observation": obs.get(agent)}
            if turn.summary is not None:
                info["summary"] = turn.summary
            out[agent] = float(self.reward(agent, info))
        return out


# Every open session, stopped at exit: an episode still running when the interpreter
# finalises would wait for the GIL forever (its SUMO closes under it) and hang the process.
_OPEN = weakref.WeakSet()


@atexit.register
def _stop_all():
    for s in list(_OPEN):
        s.stop()


def open_session(world: str, city, vehicle, kwargs: dict[str, Any], face: Face = Face(),
                 render_mode=None):
    """A core session (``_open_session``), stopped at the interpreter's exit if still running."""
    s = _open_session(world, city, vehicle, kwargs, face, render_mode)
    _OPEN.add(s)
    return s


def _open_session(world: str, city, vehicle, kwargs: dict[str, Any], face: Face = Face(),
                  render_mode=None):
    """A core session for ``world`` ("grid" or "sumo"); ``render_mode`` checked
    (``goalcom.render``): "human" runs sumo-gui."""
    render.check(render_mode, world)
    if render_mode == "human":
        # sumo-gui that starts by itself and closes at the end (as scripts/gui_screenshot.sh)
        options = list(kwargs.get("sumo_options") or [])
        options += [o for o in ("--start", "--quit-on-end") if o not in options]
        kwargs = dict(kwargs, gui=True, sumo_options=options)
    agents = agents_of(city, vehicle)
    policy, standard_vehicle = policy_of(city, vehicle)
    extra = face.core_args(render_mode)
    if world == "grid":
        unknown = set(kwargs) - {"config"}
        if unknown:
            raise TypeError(f"unknown grid arguments: {', '.join(sorted(unknown))}")
        config = kwargs.get("config")
        return _core.grid(policy, agents, vehicle=standard_vehicle, config=config, **extra)
    if world == "sumo":
        request = {k: (os.fspath(v) if isinstance(v, os.PathLike) else v) for k, v in kwargs.items()}
        request["policy"] = policy
        if standard_vehicle is not None:
            request["vehicle"] = standard_vehicle
        if isinstance(request.get("demand"), (str, os.PathLike)):
            request["demand"] = [request["demand"]]
        return _core.sumo(json.dumps(request), agents, libsumo_site(), **extra)
    raise ValueError(f"world={world!r}: not a world (grid, sumo)")


@dataclass
class Turn:
    """What happened between two decisions of Python's agents."""

    agent: str | None = None  # who decides now (None: the episode is over)
    state: int = 0
    rich: list | None = None  # its rich observation (observation="rich")
    rewards: dict[str, float] = field(default_factory=dict)
    steps: dict[str, list] = field(default_factory=dict)  # agent -> step records (reward hook)
    drawn: dict[str, list] = field(default_factory=dict)  # agent -> what it drew (rendering)
    ended: dict[str, bool] = field(default_factory=dict)  # agent -> arrived
    summary: dict | None = None  # the summary row, once the episode is over

    def gather(self, agent, steps, drawn):
        if steps is not None:
            self.steps.setdefault(agent, []).extend(json.loads(steps))
        if drawn is not None:
            self.drawn.setdefault(agent, []).append(drawn)


def read(session, event) -> Turn:
    """Follows the core's events from ``event`` up to the next decision or the episode's end."""
    turn = Turn()
    while True:
        kind = event[0]
        if kind == "ask":
            _, agent, state, reward, rich, extras = event
            turn.rewards[agent] = turn.rewards.get(agent, 0.0) + reward
            turn.gather(agent, *extras)
            turn.agent, turn.state, turn.rich = agent, int(state), rich
            return turn
        if kind == "end":
            _, agent, reward, arrived, extras = event
            turn.rewards[agent] = turn.rewards.get(agent, 0.0) + reward
            turn.gather(agent, *extras)
            if agent != CITY:
                turn.ended[agent] = bool(arrived)
            event = session.next_event()
            continue
        _, row, last = event
        turn.summary = json.loads(row)
        for agent, reward in last:
            turn.rewards[agent] = turn.rewards.get(agent, 0.0) + reward
        turn.ended[CITY] = bool(turn.summary.get("arrived"))
        return turn
