"""``gymnasium.make("goalcom/Grid-v0")`` and ``gymnasium.make("goalcom/Sumo-v0")``: one agent
(``agent="vehicle"`` or ``"city"``) played from Python, the other by the core (``city`` or
``vehicle``), on the Table 1 observation or (``observation="rich"``) the rich one.

Spaces: the vehicle observes ``Discrete(4)``, its Table 1 state in the order of a policy
file's ``vehicle.states``, and acts ``Discrete(3)`` in the order of ``vehicle.actions``; the
city observes its state index (``city.states``) and acts in the order of ``city.actions``.
Rewards are the paper's (the config's ``[vehicle.rewards]`` and ``[city.rewards]``), as the
core's learners get them: the vehicle every step, the city for the steps it decides in (it
is asked only where a table city decides: a pedestrian in sight while the EV is in range).
An episode ends ``terminated`` when the EV arrives, ``truncated`` otherwise (step cap,
SUMO's end, a teleport, or a run that failed under way: then ``info["error"]`` says why).

With ``observation="rich"`` (``slots=K``, default 8) each agent observes a ``Box`` of
``2 + 6K`` floats (own speed, channel load, then K object slots present, s, d, speed,
heading, age; docs/python.md), and the city acts with a ``MultiBinary(K)`` send mask over its
slots. ``reward=callable(agent, info)`` replaces the paper's reward by its return value
(``info``: ``paper_reward``, ``steps`` (the step records since the agent last decided),
``observation``, and at the episode's end ``summary``).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from ._session import CITY, OWN, SLOTS, Face, open_session, read
from .render import MODES, Renderer


class GoalcomEnv(gym.Env):
    """One agent of goalcom's step in the grid (``world="grid"``) or SUMO (``"sumo"``)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 10}

    def __init__(
        self,
        world: str = "grid",
        agent: str = "vehicle",
        city: str | None = "optimal",
        vehicle: str | None = "table1",
        p_enter: float | None = None,
        observation: str = "table1",
        slots: int = SLOTS,
        reward=None,
        render_mode: str | None = None,
        seed: int = 1,
        seed_stride: int = 1,
        **kwargs,
    ):
        if agent not in ("vehicle", CITY):
            raise ValueError(f"agent={agent!r}: not an agent (vehicle, city)")
        self._face = face = Face.of(observation, slots, reward)
        if agent == "vehicle":
            if city is None:
                raise ValueError("agent='vehicle' needs the core's city: city=None is for PettingZoo")
            vehicle = None
        else:
            if vehicle is None:
                raise ValueError("agent='city' needs the core's vehicle: vehicle=None is for PettingZoo")
            city = None
        self.world, self.agent = world, agent
        if world == "sumo":
            kwargs["seed"] = seed
        self._session = open_session(world, city, vehicle, kwargs, face, render_mode)
        self.render_mode = render_mode
        self._renderer = Renderer() if render_mode == "rgb_array" else None
        # sumo-gui is SUMO's; the grid renders frames only
        self.metadata = dict(self.metadata, render_modes=list(MODES if world == "sumo" else MODES[:1]))
        names = self._session.names()
        self.names = names
        if agent == "vehicle" and len(names["vehicles"]) != 1:
            raise ValueError(
                f"agent='vehicle' with the fleet {names['vehicles']}: one agent drives one "
                "vehicle; use goalcom.env or goalcom.parallel_env (or agent='city')"
            )
        self._vehicle = names["vehicles"][0]
        self.observation_space, self.action_space = face.spaces(names, self._me())
        self.p_enter = p_enter
        self._next_seed = seed
        self._stride = seed_stride
        self._obs = self.observation_space.sample() * 0

    def _me(self) -> str:
        return self._vehicle if self.agent == "vehicle" else CITY

    def _episode_seed(self, seed):
        if seed is not None:
            self._next_seed = seed
        s = self._next_seed
        self._next_seed += self._stride
        return s

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = options or {}
        skipped = 0
        while True:
            ep_seed = self._episode_seed(seed if skipped == 0 else None)
            p_enter = options.get("p_enter", self.p_enter)
            if self.world == "grid" and p_enter is None:
                lo, hi = self.names["p_enter_range"]
                p_enter = float(self.np_random.uniform(lo, hi))
            turn = self._seen(read(self._session, self._session.start(ep_seed, p_enter)))
            if turn.agent is not None:
                break
            skipped += 1  # the city was never asked in that episode: the next seed
        self._obs = self._face.observe(turn, self.observation_space)
        info = {"seed": ep_seed, "skipped_episodes": skipped}
        if p_enter is not None:
            info["p_enter"] = p_enter
        return self._obs, info

    def step(self, action):
        if not self._session.running:
            raise RuntimeError("step after the episode ended: call reset")
        as_given = action if isinstance(self.action_space, gym.spaces.Discrete) else np.asarray(action)
        if not self.action_space.contains(as_given):
            raise ValueError(f"action {action!r}: not in {self.action_space}")
        me = self._me()
        try:
            turn = self._seen(read(self._session, self._session.act(self._face.action(me, action))))
        except ValueError as e:
            # The run failed under way (SUMO's error, say): this episode ends, the learner
            # goes on; reset starts the next one.
            return self._obs, 0.0, False, True, {"error": str(e)}
        if turn.agent is not None:
            self._obs = self._face.observe(turn, self.observation_space)
        reward = self._face.rewards(turn, {me: self._obs}).get(me, 0.0)
        if turn.agent is not None:
            return self._obs, reward, False, False, {}
        arrived = bool(turn.summary.get("arrived"))
        info = {"summary": turn.summary}
        return self._obs, reward, arrived, not arrived, info

    def _seen(self, turn):
        if self._renderer is not None:
            me = self._me()
            self._renderer.feed(turn.drawn.get(me, []), turn.steps.get(me, []))
        return turn

    def render(self):
        """``rgb_array``: the animation's frame of the last step (``goalcom.render``);
        ``human``: sumo-gui shows the run itself (None)."""
        if self._renderer is None:
            return None
        return self._renderer.render()

    def close(self):
        self._session.stop()
        super().close()
