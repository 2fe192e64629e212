"""The cost of a SUMO episode through the Python environment against `goalcom sumo`'s run of
the same request (same config, seed and policies: optimal city, the Table 1 vehicle, played
from Python), best of 3 each, all in one run of this script:

- the episode in a process that has the environment open (libsumo imported once): `reset`
  (SUMO's start included) to the last `step`;
- the same with `observation="rich"` (the vehicle's 8 object slots);
- a fresh `python` process that imports goalcom, makes the env and runs the episode;
- `goalcom sumo -c CONFIG --policy optimal --seed S` as a process.

    python python/examples/speed.py [--goalcom target/release/goalcom] [--seed 1] [CONFIG ...]

The CLI runs with GOALCOM_VENV set to this interpreter's prefix (its libsumo). docs/python.md
has the numbers.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import gymnasium as gym

import goalcom  # noqa: F401

TABLE1 = [1, 0, 1, 2]  # S0 slow, S1 idle, S2 slow, S3 fast
ONE = """
import sys, gymnasium as gym, goalcom
env = gym.make("goalcom/Sumo-v0", agent="vehicle", city="optimal", config=sys.argv[1])
obs, _ = env.reset(seed=int(sys.argv[2])); done = False
while not done:
    obs, _, te, tr, _ = env.step([1, 0, 1, 2][obs]); done = te or tr
env.close()
"""


def episode(env, seed):
    """The Table 1 vehicle's episode: its time, its actions."""
    t = time.perf_counter()
    obs, _ = env.reset(seed=seed)
    done, actions = False, []
    while not done:
        actions.append(TABLE1[obs])
        obs, _, terminated, truncated, _ = env.step(actions[-1])
        done = terminated or truncated
    return time.perf_counter() - t, actions


def replay(env, seed, actions):
    """The same actions on another observation (the same run: same seed, same moves)."""
    t = time.perf_counter()
    env.reset(seed=seed)
    for k, action in enumerate(actions):
        _, _, terminated, truncated, _ = env.step(action)
        assert (terminated or truncated) == (k == len(actions) - 1)
    return time.perf_counter() - t


def best(f, n=3):
    return min(f() for _ in range(n))


def timed(cmd, env=None):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env)
    return time.perf_counter() - t


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--goalcom", default="target/release/goalcom")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("configs", nargs="*",
                   default=["sumo/default/normal.sumocfg", "sumo/default/dense.sumocfg"])
    a = p.parse_args()
    cli_env = dict(os.environ, GOALCOM_VENV=sys.prefix)
    out = tempfile.mkdtemp()
    print("| scenario | steps | episode in an open env | same, rich | fresh `python` process "
          "| `goalcom sumo` process | ratio (episode / CLI) | ratio (process / CLI) |")
    print("|---|---|---|---|---|---|---|---|")
    for cfg in a.configs:
        env = gym.make("goalcom/Sumo-v0", agent="vehicle", city="optimal", config=cfg)
        env.reset(seed=99)  # libsumo is imported once per process
        runs = [episode(env, a.seed) for _ in range(3)]
        py, actions = min(r[0] for r in runs), runs[0][1]
        steps = len(actions)
        env.close()
        rich = gym.make("goalcom/Sumo-v0", agent="vehicle", city="optimal", config=cfg,
                        observation="rich")
        rich.reset(seed=99)
        rich_t = min(replay(rich, a.seed, actions) for _ in range(3))
        rich.close()
        proc = best(lambda: timed([sys.executable, "-c", ONE, cfg, str(a.seed)]))
        cli = best(lambda: timed([a.goalcom, "sumo", "-c", cfg, "--policy", "optimal",
                                  "--seed", str(a.seed), "--out", out], cli_env))
        print(f"| `{cfg}` | {steps} | {py:.3f} s | {rich_t:.3f} s | {proc:.3f} s | {cli:.3f} s "
              f"| {py / cli:.2f} | {proc / cli:.2f} |")


if __name__ == "__main__":
    main()
