"""A Stable-Baselines3 DQN vehicle against a tabular Q-learned one, each beside the optimal
city, on the grid or in SUMO; both learn the same number of steps from the same seeds, and
both are evaluated greedily on the same runs, with the paper's Table 1 vehicle beside them.

- DQN: SB3's `DQN("MlpPolicy")` on `observation="rich"` (8 object slots: the vehicle's own
  speed, the channel's load, then present, s, d, speed, heading, age of the nearest objects
  it knows of; docs/python.md), the paper's rewards;
- tabular: Q-learning on the Table 1 state (`observation="table1"`) with the core's learner
  settings (ε from 1 by 0.9995 per step to 0.001, α 0.01, γ 0.5, optimistic Q 50);
- Table 1: the paper's rule (S0 slow, S1 idle, S2 slow, S3 fast).

    pip install '.[examples]'      # stable-baselines3, torch (CPU is enough), matplotlib
    python python/examples/dqn.py --world grid [--steps 60000] [--seed 1]
    python python/examples/dqn.py --world sumo --config sumo/default/normal.sumocfg [--steps 20000]

Evaluation: the grid at P_enter 0.35 and 0.45, seeds 1..10; SUMO seeds 1..10 of the config.
Prints one markdown row per policy: mean travel time (s), true violations, bytes sent, and
the learning's wall time. docs/python.md has the numbers.
"""

import argparse
import time

import gymnasium as gym
import numpy as np

import goalcom  # noqa: F401  (registers goalcom/Grid-v0 and goalcom/Sumo-v0)

TABLE1 = [1, 0, 1, 2]  # S0 slow, S1 idle, S2 slow, S3 fast


def make(world, config, observation, seed):
    kw = {"config": config} if config else {}
    env_id = "goalcom/Grid-v0" if world == "grid" else "goalcom/Sumo-v0"
    return gym.make(env_id, agent="vehicle", city="optimal", observation=observation,
                    seed=seed, **kw)


def runs(world):
    """The evaluation's runs: (seed, reset options)."""
    if world == "grid":
        return [(s, {"p_enter": p}) for p in (0.35, 0.45) for s in range(1, 11)]
    return [(s, {}) for s in range(1, 11)]


def evaluate(env, act, world):
    rows = []
    for seed, options in runs(world):
        obs, _ = env.reset(seed=seed, options=options)
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(act(obs))
            done = terminated or truncated
        rows.append(info["summary"])
    env.close()
    mean = lambda k: float(np.mean([r[k] for r in rows]))  # noqa: E731
    return mean("travel_time"), mean("true_violations"), mean("tx_bytes")


def tabular(env, steps, seed, eps=1.0, decay=0.9995, eps_min=0.001, alpha=0.01, gamma=0.5):
    """Q-learning on the Table 1 state for `steps` steps; the greedy table."""
    rng = np.random.default_rng(seed)
    q = np.full((env.observation_space.n, env.action_space.n), 50.0)
    obs, _ = env.reset(seed=seed * 100_000)
    episode = 0
    for _ in range(steps):
        a = int(rng.integers(q.shape[1])) if rng.random() < eps else int(np.argmax(q[obs]))
        eps = max(eps * decay, eps_min)
        nxt, r, terminated, truncated, _ = env.step(a)
        future = 0.0 if terminated else gamma * q[nxt].max()
        if not truncated:  # a truncated run's last step is not learned (as the core does)
            q[obs, a] += alpha * (r + future - q[obs, a])
        obs = nxt
        if terminated or truncated:
            episode += 1
            obs, _ = env.reset(seed=seed * 100_000 + episode)
    env.close()
    return q.argmax(axis=1)


class TrainingSeeds(gym.Wrapper):
    """SB3 seeds its env with `seed` (episodes seed, seed+1, …): learn on seed·100,000 on,
    never on the evaluation's seeds, as the tabular learner does."""

    def reset(self, *, seed=None, options=None):
        return self.env.reset(seed=None if seed is None else seed * 100_000, options=options)


def dqn(env, steps, seed):
    import torch
    from stable_baselines3 import DQN

    torch.set_num_threads(1)
    env = TrainingSeeds(env)
    model = DQN("MlpPolicy", env, seed=seed, learning_rate=5e-4, buffer_size=50_000,
                learning_starts=1_000, batch_size=64, gamma=0.9, train_freq=4,
                target_update_interval=1_000, exploration_fraction=0.3,
                exploration_final_eps=0.02, policy_kwargs={"net_arch": [64, 64]}, verbose=0)
    model.learn(total_timesteps=steps)
    model.get_env().close()  # its episode's SUMO (libsumo runs one simulation per process)
    return model


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--world", choices=("grid", "sumo"), default="grid")
    p.add_argument("--config", help="grid: a config TOML; sumo: the .sumocfg")
    p.add_argument("--steps", type=int, help="learning steps (default: grid 60000, sumo 20000)")
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    if a.world == "sumo" and not a.config:
        p.error("--world sumo needs --config (a .sumocfg)")
    steps = a.steps or (60_000 if a.world == "grid" else 20_000)

    t = time.perf_counter()
    model = dqn(make(a.world, a.config, "rich", a.seed), steps, a.seed)
    t_dqn = time.perf_counter() - t
    t = time.perf_counter()
    table = tabular(make(a.world, a.config, "table1", a.seed), steps, a.seed)
    t_tab = time.perf_counter() - t

    def greedy(obs):
        return int(model.predict(obs, deterministic=True)[0])

    rows = [
        (f"DQN (SB3, rich observation, {steps} steps)",
         evaluate(make(a.world, a.config, "rich", a.seed), greedy, a.world), t_dqn),
        (f"tabular Q-learning (Table 1 state, {steps} steps)",
         evaluate(make(a.world, a.config, "table1", a.seed), lambda o: int(table[o]), a.world),
         t_tab),
        ("Table 1 (the paper's rule)",
         evaluate(make(a.world, a.config, "table1", a.seed), lambda o: TABLE1[o], a.world),
         None),
    ]
    names = make(a.world, a.config, "table1", a.seed).unwrapped.names
    learned = {s: names["vehicle_actions"][int(x)] for s, x in zip(names["vehicle_states"], table)}
    print(f"tabular greedy: {learned}")
    print("| vehicle (beside the optimal city) | travel time (s) | true violations | bytes sent "
          "| learning time |")
    print("|---|---|---|---|---|")
    for name, (tt, viol, tx), secs in rows:
        learn = "-" if secs is None else f"{secs:.0f} s"
        print(f"| {name} | {tt:.1f} | {viol:.2f} | {tx:.1f} | {learn} |")


if __name__ == "__main__":
    main()
