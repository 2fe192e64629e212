"""A city and a vehicle on the rich observation (docs/python.md), for the CLI and the
environments alike: ``goalcom sumo --vehicle python:rich_policy:vehicle --python-observation
rich`` (or ``--policy python:rich_policy:city``) calls them with the observation that
``observation="rich"`` gives a Python agent, and ``env.step(vehicle(obs))`` drives the same
run. The CLI imports the module from the current folder:

    cd python/examples && ../../target/release/goalcom sumo -c ../../sumo/default/normal.sumocfg \\
        --vehicle python:rich_policy:vehicle --python-observation rich --out /tmp/rich

Neither is learned: they are hand-written rules over the slots, to show the interface.
"""

import numpy as np

HEAD, PER_SLOT = 2, 6  # own speed, load; then present, s, d, speed, heading, age per slot
IDLE, SLOW, FAST = 0, 1, 2  # vehicle.actions


def slots(obs):
    """The observation's object slots, one row each."""
    return np.asarray(obs, dtype=np.float32)[HEAD:].reshape(-1, PER_SLOT)


def vehicle(obs):
    """Idle with someone less than 8 m ahead within 3 m of the path, slow within 25 m,
    fast otherwise."""
    s = slots(obs)
    ahead = (s[:, 0] == 1) & (s[:, 1] > 0) & (np.abs(s[:, 2]) < 3)
    if not ahead.any():
        return FAST
    nearest = float(s[ahead, 1].min())
    return IDLE if nearest < 8 else SLOW if nearest < 25 else FAST


def city(obs):
    """Send each object ahead of the EV that it has not sent for a second or more (a send
    mask, one 0/1 per slot)."""
    s = slots(obs)
    return ((s[:, 0] == 1) & (s[:, 1] > 0) & (s[:, 5] >= 1.0)).astype(np.int8)
