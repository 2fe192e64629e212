"""PettingZoo environments: ``goalcom.env(...)`` (AEC) and ``goalcom.parallel_env(...)``.

The agents are ``"city"`` (if ``city`` is None) and the vehicles (if ``vehicle`` is None:
``"vehicle"`` on the grid, the EV's SUMO id in SUMO, or each id of a fleet's
``ev="a,b,c"``; a vehicle that has not departed yet is never asked, one whose run ended is
done while the others drive on). Within a step of the core the city
decides first and the vehicle then acts on what the city's message delivered, so the agents
take turns: the AEC env selects them in the core's order (the city only in the steps where
a table city decides), and the parallel env is turn-based like PettingZoo's
``turn_based_aec_to_parallel``: every live agent is given an observation, but only the action
of ``infos[agent]["active_agent"]`` is used in a step.
"""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
from pettingzoo import AECEnv, ParallelEnv

from ._session import CITY, SLOTS, Face, open_session, read
from .render import Renderer


class _Core:
    """The state both PettingZoo faces share: the session, spaces, seeds and the turn."""

    def __init__(self, world, city, vehicle, p_enter, seed, kwargs, face, render_mode):
        if world == "sumo":
            kwargs["seed"] = seed
        self.world, self.face = world, face
        self.session = open_session(world, city, vehicle, kwargs, face, render_mode)
        self.renderer = Renderer() if render_mode == "rgb_array" else None
        self.names = n = self.session.names()
        vehicles = n["vehicles"]
        self.agents = ([CITY] if city is None else []) + (list(vehicles) if vehicle is None else [])
        if not self.agents:
            raise ValueError("city and vehicle are both the core's: no agent left to Python")
        self.spaces = {a: face.spaces(n, a) for a in list(vehicles) + [CITY]}
        self.obs = {}
        # the agent the frames follow: the first vehicle Python plays, else the city
        self.followed = next((a for a in self.agents if a != CITY), CITY)
        self.p_enter = p_enter
        self.next_seed = seed
        self.rng = np.random.default_rng(seed)

    def start(self, seed):
        if seed is not None:
            self.next_seed = seed
            self.rng = np.random.default_rng(seed)
        ep_seed, self.next_seed = self.next_seed, self.next_seed + 1
        p_enter = self.p_enter
        if self.world == "grid" and p_enter is None:
            lo, hi = self.names["p_enter_range"]
            p_enter = float(self.rng.uniform(lo, hi))
        self.obs = {}
        return self.seen(read(self.session, self.session.start(ep_seed, p_enter)))

    def act(self, agent, action):
        return self.seen(read(self.session, self.session.act(self.face.action(agent, action))))

    def seen(self, turn):
        """Keeps the deciding agent's observation; the turn's rewards (the paper's or the
        hook's) go to ``turn.rewards``."""
        if turn.agent is not None:
            self.obs[turn.agent] = self.face.observe(turn, self.spaces[turn.agent][0])
        turn.rewards = self.face.rewards(turn, self.obs)
        if self.renderer is not None:
            f = self.followed
            self.renderer.feed(turn.drawn.get(f, []), turn.steps.get(f, []))
        return turn

    def render(self):
        return None if self.renderer is None else self.renderer.render()

    def observation(self, agent):
        """The last observation of ``agent`` (all zeros before its first)."""
        if agent not in self.obs:
            space = self.spaces[agent][0]
            return np.int64(0) if isinstance(space, gym.spaces.Discrete) else np.zeros(
                space.shape, dtype=np.float32)
        return self.obs[agent]


class _OverCore:
    """What the AEC and the parallel environment share: the core they open, its agents'
    spaces, rendering and closing."""

    def _open(self, world, city, vehicle, p_enter, seed, observation, slots, reward, render_mode,
              kwargs):
        face = Face.of(observation, slots, reward)
        self.render_mode = render_mode
        self._core = _Core(world, city, vehicle, p_enter, seed, kwargs, face, render_mode)
        self.possible_agents = list(self._core.agents)

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent):
        return self._core.spaces[agent][0]

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent):
        return self._core.spaces[agent][1]

    def render(self):
        """``rgb_array``: the animation's frame of the last step (``goalcom.render``)."""
        return self._core.render()

    def close(self):
        self._core.session.stop()


class GoalcomAEC(_OverCore, AECEnv):
    """The AEC environment."""

    metadata = {"render_modes": ["rgb_array", "human"], "name": "goalcom_v0",
                "is_parallelizable": False, "render_fps": 10}

    def __init__(self, world="sumo", city=None, vehicle=None, p_enter=None, seed=1,
                 observation="table1", slots=SLOTS, reward=None, render_mode=None, **kwargs):
        super().__init__()
        self._open(world, city, vehicle, p_enter, seed, observation, slots, reward, render_mode,
                   kwargs)

    def observe(self, agent):
        return self._core.observation(agent)

    def reset(self, seed=None, options=None):
        self.agents = list(self.possible_agents)
        self.rewards = {a: 0.0 for a in self.agents}
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos = {a: {} for a in self.agents}
        while True:
            turn = self._core.start(seed)
            seed = None
            if turn.agent is not None:
                break  # an episode in which none of Python's agents decides is skipped
        self._apply(turn)

    def _apply(self, turn):
        for a in self.agents:
            self.rewards[a] = float(turn.rewards.get(a, 0.0))
        if turn.agent is not None:
            dead = [a for a in turn.ended if a in self.agents]
            for a in dead:  # a fleet's vehicle whose run ended while the others drive on
                self.terminations[a] = turn.ended[a]
                self.truncations[a] = not turn.ended[a]
            if dead:  # PettingZoo's order: the dead are stepped (with None) first
                self._skip_agent_selection = turn.agent
                self.agent_selection = dead[0]
            else:
                self.agent_selection = turn.agent
        else:
            arrived = bool(turn.summary.get("arrived"))
            for a in self.agents:
                self.terminations[a] = turn.ended.get(a, arrived)
                self.truncations[a] = not self.terminations[a]
                self.infos[a] = {"summary": turn.summary}
            self.agent_selection = self.agents[0]
        self._accumulate_rewards()

    def step(self, action):
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            self._was_dead_step(action)
            return
        self._cumulative_rewards[agent] = 0.0
        self._apply(self._core.act(agent, action))



class GoalcomParallel(_OverCore, ParallelEnv):
    """The parallel environment (turn-based: see the module)."""

    metadata = {"render_modes": ["rgb_array", "human"], "name": "goalcom_v0", "render_fps": 10}

    def __init__(self, world="sumo", city=None, vehicle=None, p_enter=None, seed=1,
                 observation="table1", slots=SLOTS, reward=None, render_mode=None, **kwargs):
        self._open(world, city, vehicle, p_enter, seed, observation, slots, reward, render_mode,
                   kwargs)
        self.agents = []

    def _out(self):
        return {a: self._core.observation(a) for a in self.agents}

    def reset(self, seed=None, options=None):
        self.agents = list(self.possible_agents)
        while True:
            turn = self._core.start(seed)
            seed = None
            if turn.agent is not None:
                break
        self._active = turn.agent
        return self._out(), {a: {"active_agent": self._active} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            return {}, {}, {}, {}, {}
        if self._active not in actions:
            raise ValueError(f"no action for {self._active!r}, whose turn it is")
        turn = self._core.act(self._active, actions[self._active])
        live = list(self.agents)
        rewards = {a: float(turn.rewards.get(a, 0.0)) for a in live}
        terms = {a: False for a in live}
        truncs = {a: False for a in live}
        infos = {a: {} for a in live}
        if turn.agent is not None:
            self._active = turn.agent
            for a, arrived in turn.ended.items():
                if a in terms:
                    terms[a], truncs[a] = arrived, not arrived
        else:
            arrived = bool(turn.summary.get("arrived"))
            for a in live:
                terms[a] = turn.ended.get(a, arrived)
                truncs[a] = not terms[a]
                infos[a]["summary"] = turn.summary
        obs = {a: self._core.observation(a) for a in live}
        self.agents = [a for a in live if not (terms[a] or truncs[a])]
        for a in self.agents:
            infos[a]["active_agent"] = self._active
        return obs, rewards, terms, truncs, infos

