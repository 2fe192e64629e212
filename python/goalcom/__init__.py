"""goalcom from Python: Gymnasium and PettingZoo environments over goalcom's Rust core (the
semantic grid and SUMO through libsumo), stepped by the same code as the ``goalcom`` CLI.

- ``gymnasium.make("goalcom/Grid-v0", agent="vehicle"|"city", ...)`` and
  ``gymnasium.make("goalcom/Sumo-v0", agent=..., config=PATH, ...)``;
- ``goalcom.parallel_env(world="grid"|"sumo", ...)`` (PettingZoo ParallelEnv) and
  ``goalcom.env(...)`` (AEC);
- ``goalcom.vector_env(n, ...)``: n of them in n processes.

See docs/python.md.
"""

# numpy before the core: the core's SUMO runtime keeps numpy out of a process that has not
# imported it (a lean libsumo start), which would hide it from the environments.
import numpy as _np  # noqa: F401
import gymnasium as _gym

from . import _core
from .envs import GoalcomEnv
from .vector import vector_env

__version__ = _core.__version__


def env(world: str = "sumo", **kwargs):
    """The PettingZoo AEC environment (see ``goalcom.pz``)."""
    from .pz import GoalcomAEC

    return GoalcomAEC(world=world, **kwargs)


def parallel_env(world: str = "sumo", **kwargs):
    """The PettingZoo parallel environment (see ``goalcom.pz``)."""
    from .pz import GoalcomParallel

    return GoalcomParallel(world=world, **kwargs)


def __getattr__(name):
    # PettingZoo is imported only where it is used (a Gymnasium-only process starts faster).
    if name in ("GoalcomAEC", "GoalcomParallel"):
        from . import pz

        return getattr(pz, name)
    raise AttributeError(f"module 'goalcom' has no attribute {name!r}")


for _id, _world in (("goalcom/Grid-v0", "grid"), ("goalcom/Sumo-v0", "sumo")):
    if _id not in _gym.registry:
        _gym.register(id=_id, entry_point="goalcom.envs:GoalcomEnv", kwargs={"world": _world})

__all__ = ["GoalcomEnv", "GoalcomAEC", "GoalcomParallel", "env", "parallel_env", "vector_env"]
