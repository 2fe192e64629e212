"""Run by tests/python_envs.rs in a fresh venv with the package installed (``pip install``):
the API checks of Gymnasium and PettingZoo on the grid and SUMO environments (Table 1 and rich
observations), the rich observation's slots and the city's send mask, a reward hook, the
rendered frames against the animation's, rewards against
the core's summary, the vector env, a SUMO failure under way, and a greedy vehicle from a
policy file whose runs the test compares with the CLI's.

usage: check_envs.py CONFIG FLEET_CONFIG POLICY_JSON OUT_DIR FLEET_OUT_DIR RENDER_OUT_DIR RICH_OUT_DIR
(run in a folder holding python/examples/rich_policy.py, whose acting functions it plays on the
rich observation into RICH_OUT_DIR/vehicle and RICH_OUT_DIR/city for the test to compare with
the CLI's callables; a broadcast fleet's city with a reward hook goes to RICH_OUT_DIR/broadcast).
Prints one JSON line last: the checks' timings and the greedy vehicle's grid summary row.
"""

import csv
import json
import os
import sys
import time
import warnings

import gymnasium as gym
import numpy as np
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import api_test, parallel_api_test

import goalcom

TIMINGS = {}


def timed(name, f):
    t = time.perf_counter()
    f()
    TIMINGS[name] = round(time.perf_counter() - t, 3)


def env_id(world):
    return "goalcom/Grid-v0" if world == "grid" else "goalcom/Sumo-v0"


def api_checks(worlds, observation="table1"):
    for world, kw in worlds.items():
        kw = dict(kw, observation=observation)
        for agent in ("vehicle", "city"):
            env = gym.make(env_id(world), agent=agent, **kw)
            # check_env's render check makes and resets a second env of each render mode while
            # this one's episode runs: libsumo runs one simulation per process, so in SUMO the
            # frames are checked by render_frames instead.
            skip = world == "sumo"
            timed(f"check_env {world} {agent} {observation}",
                  lambda: check_env(env.unwrapped, skip_render_check=skip))
            env.close()
        par = goalcom.parallel_env(world=world, **kw)
        timed(f"parallel_api_test {world} {observation}",
              lambda: parallel_api_test(par, num_cycles=400))
        par.close()
        aec = goalcom.env(world=world, **kw)
        timed(f"api_test {world} {observation}", lambda: api_test(aec, num_cycles=400))
        aec.close()


def slots_of(obs, names, slots):
    """The rich observation's slots as rows (present, s, d, speed, heading, age)."""
    head, per = names["rich_head"], names["rich_per_slot"]
    assert obs.shape == (head + per * slots,), obs.shape
    return obs[head:].reshape(slots, per)


def check_slots(obs, names, slots):
    """Present slots first, nearest first; empty ones all zero."""
    rows = slots_of(obs, names, slots)
    present = rows[:, 0]
    n = int(present.sum())
    assert set(present.tolist()) <= {0.0, 1.0} and present[:n].all(), present
    dist = np.hypot(rows[:n, 1], rows[:n, 2])
    assert (np.diff(dist) >= -1e-3).all(), dist
    assert not rows[n:].any(), rows
    return n


def rich_vehicle(worlds):
    """A random vehicle on the rich observation, rewarded by a hook: the hook sees every step's
    record once (its sum is the summary's), the paper's reward still adds up to the return, and
    the slots hold what the vehicle knows, nearest first."""
    def hook(agent, info):
        calls.append((agent, info["paper_reward"], info["steps"]))
        steps = info["steps"]
        return -float(sum(s["tx_bytes"] for s in steps)) - 100.0 * sum(
            s["true_violation"] for s in steps)

    for world, kw in worlds.items():
        calls = []
        env = gym.make(env_id(world), agent="vehicle", observation="rich", slots=5,
                       reward=hook, **kw)
        names = env.unwrapped.names
        env.action_space.seed(3)
        obs, _ = env.reset(seed=2)
        total, done, known = 0.0, False, 0
        while not done:
            assert env.observation_space.contains(obs), obs
            known = max(known, check_slots(obs, names, 5))
            obs, r, term, trunc, info = env.step(env.action_space.sample())
            total, done = total + r, term or trunc
        s = info["summary"]
        assert known > 0, (world, "the vehicle never knew of anyone")
        assert total == -s["tx_bytes"] - 100 * s["true_violations"], (world, total, s)
        paper = sum(c[1] for c in calls)
        assert abs(paper - s["return_vehicle"]) < 1e-9, (world, paper, s["return_vehicle"])
        steps = [st["step"] for c in calls for st in c[2]]
        assert steps == list(range(s["steps"])), (world, steps[:5], s["steps"])
        assert {c[0] for c in calls} == {env.unwrapped.names["vehicle"]}
        env.close()


def rich_city(config):
    """The rich city's send mask is what is sent: every present slot sent adds up to the
    summary's tx_objects; a mask of zeros sends nothing."""
    for ones in (True, False):
        env = gym.make("goalcom/Sumo-v0", agent="city", observation="rich", config=config)
        names, slots = env.unwrapped.names, env.unwrapped._face.slots
        assert env.action_space == gym.spaces.MultiBinary(slots), env.action_space
        obs, _ = env.reset(seed=2)
        sent, done = 0, False
        while not done:
            sent += check_slots(obs, names, slots) if ones else 0
            mask = np.full(slots, int(ones), dtype=np.int8)
            obs, _, term, trunc, info = env.step(mask)
            done = term or trunc
        tx = info["summary"]["tx_objects"]
        assert (tx == sent and sent > 0) if ones else tx == 0, (ones, tx, sent)
        env.close()


def rewards_add_up(worlds):
    """A random vehicle's rewards add up to the core's return."""
    for world, kw in worlds.items():
        env = gym.make(env_id(world), agent="vehicle", city="optimal", **kw)
        env.action_space.seed(7)
        env.reset(seed=4)
        total, done = 0.0, False
        while not done:
            _, r, term, trunc, info = env.step(env.action_space.sample())
            total, done = total + r, term or trunc
        summary = info["summary"]
        assert abs(total - summary["return_vehicle"]) < 1e-9, (world, total, summary)
        assert term == summary["arrived"], (world, term, summary)
        env.close()


def vector(worlds):
    """n processes: distinct seeds, episodes that end and reset by themselves."""
    for world, kw in worlds.items():
        vec = goalcom.vector_env(2, world=world, agent="vehicle", city="optimal", **kw)
        _, info = vec.reset(seed=10)
        assert list(info["seed"]) == [10, 11], info
        ended = 0
        for _ in range(400):
            _, _, te, tr, _ = vec.step(np.array([1, 2]))
            ended += int(te.sum() + tr.sum())
        vec.close()
        assert ended >= 2, (world, ended)


def sumo_fails_under_way(config):
    """libsumo closed behind the core: that episode ends with info["error"], the next runs."""
    import libsumo

    env = gym.make("goalcom/Sumo-v0", agent="vehicle", config=config)
    env.reset(seed=1)
    env.step(1)
    libsumo.close()
    _, _, terminated, truncated, info = env.step(1)
    assert (terminated, truncated) == (False, True) and "SUMO error" in info["error"], info
    env.reset(seed=1)
    env.close()


class CrashAt(gym.Wrapper):
    """Closes libsumo behind the core's back before the environment's `at`-th step."""

    def __init__(self, env, at):
        super().__init__(env)
        self.at, self.n = at, 0

    def step(self, action):
        self.n += 1
        if self.n == self.at:
            import libsumo

            libsumo.close()
        return self.env.step(action)


def crashing(config, at):
    return CrashAt(goalcom.GoalcomEnv(world="sumo", agent="vehicle", config=config), at)


def vector_survives_a_crash(config):
    """In a vector env's worker process a SUMO failure ends that episode (truncated,
    info["error"]); the worker resets it and the learner goes on; the other worker is
    untouched."""
    import functools

    vec = gym.vector.AsyncVectorEnv(
        [functools.partial(crashing, config, 5), functools.partial(crashing, config, 10**9)],
        context="spawn")
    vec.reset(seed=1)
    for k in range(1, 5):
        _, _, te, tr, info = vec.step(np.array([1, 1]))
        assert not (te.any() or tr.any()) and "error" not in info, (k, info)
    _, _, te, tr, info = vec.step(np.array([1, 1]))
    assert list(tr) == [True, False] and not te.any(), (te, tr)
    assert list(info["_error"]) == [True, False] and "SUMO error" in info["error"][0], info
    for _ in range(20):  # the next step resets env 0; both drive on
        _, _, te, tr, info = vec.step(np.array([1, 1]))
        assert "error" not in info, info
    vec.close()


def exits_with_an_episode_running(config):
    """A script that never closes its env (a SUMO episode under way) still exits, at once."""
    import subprocess

    code = ("import gymnasium as gym, goalcom\n"
            f"env = gym.make('goalcom/Sumo-v0', agent='vehicle', config={config!r})\n"
            "env.reset(seed=1); env.step(1)\n")
    done = subprocess.run([sys.executable, "-c", code], timeout=60, capture_output=True)
    assert done.returncode == 0, done.stderr.decode()


def greedy_runs(worlds, policy, out):
    """The policy file's greedy vehicle beside its own city: the CLI's runs, from Python."""
    with open(policy) as f:
        greedy = json.load(f)["vehicle"]
    states, actions = greedy["states"], greedy["actions"]
    table = [actions.index(greedy["greedy"][s]) for s in states]
    rows = {}
    for world, kw in worlds.items():
        extra = {"out": out} if world == "sumo" else {"p_enter": 0.4}
        env = gym.make(env_id(world), agent="vehicle", city=policy, **kw, **extra)
        assert env.unwrapped.names["vehicle_states"] == states
        assert env.unwrapped.names["vehicle_actions"] == actions
        t = time.perf_counter()
        obs, _ = env.reset(seed=2)
        done = False
        while not done:
            obs, _, term, trunc, info = env.step(table[obs])
            done = term or trunc
        TIMINGS[f"greedy episode {world}"] = round(time.perf_counter() - t, 3)
        rows[world] = info["summary"]
        env.close()
    return rows


def fleet(fleet_config, policy, out):
    """A fleet (the vType's first 3 vehicles): one agent per vehicle; the file's greedy vehicles
    beside its city write, with out, the CLI's fleet run."""
    kw = {"config": fleet_config, "ev_type": "fleetType", "fleet_size": 3}
    aec = goalcom.env(world="sumo", **kw)
    assert aec.possible_agents == ["city", "vehicle_0", "vehicle_1", "vehicle_2"], aec.possible_agents
    timed("api_test sumo fleet", lambda: api_test(aec, num_cycles=2000))
    aec.close()
    par = goalcom.parallel_env(world="sumo", **kw)
    timed("parallel_api_test sumo fleet", lambda: parallel_api_test(par, num_cycles=2000))
    par.close()
    with open(policy) as f:
        greedy = json.load(f)["vehicle"]
    table = [greedy["actions"].index(greedy["greedy"][s]) for s in greedy["states"]]
    aec = goalcom.env(world="sumo", city=policy, out=out, **kw)
    aec.reset(seed=2)
    ended = []
    for agent in aec.agent_iter():
        obs, _, term, trunc, info = aec.last()
        if term or trunc:
            ended.append(agent)
            aec.step(None)
        else:
            aec.step(table[obs])
    assert sorted(ended) == ["vehicle_0", "vehicle_1", "vehicle_2"], ended
    aec.close()


def rich_callables(config, out):
    """rich_policy's vehicle (beside the optimal city) and city (beside the Table 1 vehicle) on
    the rich observation with 5 slots, seed 2, written to OUT/vehicle and OUT/city: the test
    runs the same functions as the CLI's python: callables and compares."""
    sys.path.insert(0, os.getcwd())
    import rich_policy

    for agent, act in (("vehicle", rich_policy.vehicle), ("city", rich_policy.city)):
        env = gym.make("goalcom/Sumo-v0", agent=agent, city="optimal", observation="rich", slots=5,
                       config=config, out=os.path.join(out, agent))
        obs, _ = env.reset(seed=2)
        done = False
        while not done:
            obs, _, term, trunc, info = env.step(act(obs))
            done = term or trunc
        env.close()


def summary_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def broadcast_hook(fleet_config, out):
    """A broadcast fleet's one city played from Python with a reward hook: the hook sees every
    step of every vehicle once, and its rewards add up to what summary.csv reports."""
    calls = []

    def hook(agent, info):
        calls.append((agent, info["steps"]))
        steps = info["steps"]
        return -float(sum(s["tx_objects"] for s in steps)) - 100.0 * sum(
            s["true_violation"] for s in steps)

    kw = {"config": fleet_config, "ev_type": "fleetType", "fleet_size": 3, "delivery": "broadcast"}
    env = gym.make("goalcom/Sumo-v0", agent="city", reward=hook, out=out, **kw)
    env.action_space.seed(5)
    env.reset(seed=2)
    total, done, asked = 0.0, False, 0
    while not done:
        _, r, term, trunc, info = env.step(env.action_space.sample())
        total, done, asked = total + r, term or trunc, asked + 1
    env.close()
    rows = summary_rows(os.path.join(out, "summary.csv"))
    fleet_row = next(r for r in rows if r["vehicle"] == "fleet")
    vehicles = [r for r in rows if r["vehicle"] != "fleet"]
    assert len(vehicles) == 3, rows
    tx = sum(int(r["tx_objects"]) for r in vehicles)
    violations = int(fleet_row["true_violations"])
    assert asked > 1 and tx > 0, (asked, tx)
    assert total == -tx - 100 * violations, (total, tx, violations)
    steps = [s for _, st in calls for s in st]
    assert {a for a, _ in calls} == {"city"}, {a for a, _ in calls}
    assert len(steps) == int(fleet_row["steps"]) == sum(int(r["steps"]) for r in vehicles), (
        len(steps), fleet_row["steps"])
    # each vehicle's steps 0 … N-1 once: step k once per vehicle that drove more than k steps
    per_vehicle = [int(r["steps"]) for r in vehicles]
    counts = [0] * max(per_vehicle)
    for s in steps:
        counts[s["step"]] += 1
    assert counts == [sum(n > k for n in per_vehicle) for k in range(len(counts))], counts
    city_return = sum(s["reward_city"] for s in steps)
    assert abs(city_return - float(fleet_row["return_city"])) < 1e-6, (
        city_return, fleet_row["return_city"])


def render_frames(worlds, config, out):
    """render_mode="rgb_array": the animation's frame of each step. In SUMO, with the run's
    objects log written (out, objects=True), the last frame is the one goalcom.animation draws
    from those files step by step (what `goalcom plot --animate` draws)."""
    from goalcom.animation import Animation, DPI
    import csv
    import glob
    import os

    for world, kw in worlds.items():
        extra = {"out": out, "objects": True} if world == "sumo" else {"p_enter": 0.4}
        env = gym.make(env_id(world), agent="vehicle", render_mode="rgb_array", **kw, **extra)
        env.reset(seed=2)
        assert env.render() is None  # before the first step
        frames, done = [], False
        while not done:
            _, _, term, trunc, info = env.step(2)
            done = term or trunc
            frames.append(env.render())
        env.close()
        f = frames[-1]
        assert f.dtype == np.uint8 and f.shape == (480, 768, 3), (f.dtype, f.shape)
        assert len({fr.tobytes() for fr in frames[:20]}) > 1, "the frames do not change"
        if world != "sumo":
            continue
        stem = info["summary"]["trace"][len("trace_"):-len(".csv")]
        with open(os.path.join(out, f"objects_{stem}.json")) as fh:
            scene = json.load(fh)
        with open(os.path.join(out, f"trace_{stem}.csv")) as fh:
            trace = {int(r["step"]): r for r in csv.DictReader(fh)}
        steps = {}
        with open(os.path.join(out, f"objects_{stem}.csv")) as fh:
            for r in csv.DictReader(fh):
                steps.setdefault(int(r["step"]), []).append(r)
        anim = Animation(scene, trace, steps)
        anim.fig.set_dpi(DPI)
        for st in sorted(steps):
            anim.draw([st])
        anim.fig.canvas.draw()
        theirs = np.asarray(anim.fig.canvas.buffer_rgba())[..., :3]
        assert len(steps) == len(frames), (len(steps), len(frames))
        assert (theirs == f).all(), "the env's last frame is not the animation's"
        assert glob.glob(os.path.join(out, "objects_*.csv"))


def no_display_no_gui(config):
    """render_mode="human" without a display: one line, and no sumo-gui started."""
    import os

    saved = {k: os.environ.pop(k) for k in ("DISPLAY", "WAYLAND_DISPLAY") if k in os.environ}
    try:
        gym.make("goalcom/Sumo-v0", agent="vehicle", config=config, render_mode="human")
    except ValueError as e:
        assert "no display" in str(e) and "\n" not in str(e), e
    else:
        raise AssertionError("render_mode='human' started without a display")
    finally:
        os.environ.update(saved)


HUMAN = """
import json, sys, gymnasium as gym, goalcom
mode = None if sys.argv[2] == "None" else sys.argv[2]
env = gym.make("goalcom/Sumo-v0", agent="vehicle", config=sys.argv[1], render_mode=mode)
obs, _ = env.reset(seed=2); done = False
while not done:
    obs, _, te, tr, info = env.step([1, 0, 1, 2][obs]); done = te or tr
assert env.render() is None
env.close()
print(json.dumps(info["summary"]))
"""


def human_in_sumo_gui(config):
    """render_mode="human" under Xvfb: sumo-gui drives the same run as libsumo (where Xvfb is
    installed; said so where not)."""
    import shutil
    import subprocess

    if shutil.which("xvfb-run") is None:
        print("human_in_sumo_gui: skipped: Xvfb is not installed (apt-get install -y xvfb)")
        return
    rows = {}
    for mode, wrap in (("human", ["xvfb-run", "-a"]), ("None", [])):
        done = subprocess.run(wrap + [sys.executable, "-c", HUMAN, config, mode], timeout=300,
                              capture_output=True, text=True)
        assert done.returncode == 0, (mode, done.stderr[-2000:])
        rows[mode] = json.loads(done.stdout.strip().splitlines()[-1])
    keys = ("steps", "travel_time", "tx_bytes", "true_violations", "return_vehicle", "arrived")
    assert all(rows["human"][k] == rows["None"][k] for k in keys), rows


def main():
    config, fleet_config, policy, out, fleet_out, render_out, rich_out = sys.argv[1:8]
    warnings.simplefilter("ignore")  # PettingZoo's naming advice; the checks themselves assert
    worlds = {"grid": {}, "sumo": {"config": config}}
    api_checks(worlds)
    api_checks(worlds, "rich")
    timed("rich vehicle", lambda: rich_vehicle(worlds))
    timed("rich city", lambda: rich_city(config))
    timed("render", lambda: render_frames(worlds, config, render_out))
    no_display_no_gui(config)
    timed("human in sumo-gui", lambda: human_in_sumo_gui(config))
    rewards_add_up(worlds)
    timed("vector_env", lambda: vector(worlds))
    sumo_fails_under_way(config)
    timed("vector_env survives a crash", lambda: vector_survives_a_crash(config))
    timed("exit with an episode running", lambda: exits_with_an_episode_running(config))
    rows = greedy_runs(worlds, policy, out)
    fleet(fleet_config, policy, fleet_out)
    timed("rich callables", lambda: rich_callables(config, rich_out))
    timed("broadcast city hook", lambda: broadcast_hook(fleet_config, os.path.join(rich_out, "broadcast")))
    print(json.dumps({"timings": TIMINGS, "grid_row": rows["grid"]}))


if __name__ == "__main__":
    main()
