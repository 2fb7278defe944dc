"""tandem: two quadrupeds carrying a bar (docs/python.md).

    import tandem
    env = tandem.VecEnv(num_envs=8, seed=0)          # configs/paper.yaml, the training curriculum
    obs = env.reset()                                # (8, obs_dim) float32
    obs, reward, terminated, truncated, infos = env.step(actions)   # actions (8, 6) float32

Arrays returned by reset() and step() are read-only views of the env's C++ buffers: the next step() or reset()
overwrites them. Copy (np.array(obs)) what you keep.
"""
import os as _os

# libgomp (behind libtorch) reads OMP_WAIT_POLICY once, when it loads; its default spin-waiting threads starve
# the env's worker threads (see app/main.cpp). Set before the native module loads libtorch, unless already set.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numpy as _np

from ._tandem import Policy, evaluate, load_policy, scripted_policy, _cpp_step_rate  # noqa: F401
from ._tandem import VecEnv as _NativeVecEnv

__all__ = ["Box", "VecEnv", "Policy", "load_policy", "scripted_policy", "evaluate"]


class Box:
    """A box-shaped space like gymnasium.spaces.Box: low, high, shape and dtype (no gymnasium import)."""

    def __init__(self, low, high, shape, dtype=_np.float32):
        self.shape = tuple(shape)
        self.dtype = _np.dtype(dtype)
        self.low = _np.broadcast_to(_np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = _np.broadcast_to(_np.asarray(high, dtype=self.dtype), self.shape).copy()

    def contains(self, x):
        x = _np.asarray(x)
        return x.shape == self.shape and bool(_np.all(x >= self.low) and _np.all(x <= self.high))

    def sample(self, rng=None):
        rng = rng if rng is not None else _np.random.default_rng()
        low = _np.where(_np.isfinite(self.low), self.low, -1.0)
        high = _np.where(_np.isfinite(self.high), self.high, 1.0)
        return rng.uniform(low, high).astype(self.dtype)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class VecEnv(_NativeVecEnv):
    """N carrying envs stepped in C++ with the GIL released (Gymnasium's vector-env shape, no gymnasium import).

    VecEnv(config="configs/paper.yaml", num_envs=8, seed=None, scenario=None, threads=None, overrides=[])
      config     the YAML config (relative paths resolve as the CLI's do: as given, else inside the repository);
                 its locomotion.model picks the fidelity (configs/full_body.yaml: the legged robots)
      seed       env i seeds its rng with seed + i (None: the config's seed); the curriculum terrain is the
                 config's (its seed), as in training
      scenario   a scenario file (configs/scenarios/boxes.yaml ...) instead of the training curriculum
      threads    worker threads (None: the config's num_threads)
      overrides  ["key=value", ...] as the CLI's --set

    step(actions) -> obs, reward, terminated, truncated, infos; finished envs reset themselves in the same
    step (obs is then the next episode's first observation). infos: reward_terms (n, terms) float32 (the step's
    weighted terms, zero for envs that just finished: their sums are in episodes), level (n,) int32, end_reason
    (n,) int8 indexing end_reason_names (0: not ended), success (n,) bool, episodes (a dict per episode ended
    this step: env_id, level, steps, return, progress, success, end_reason, contact_steps, term_sums).
    """

    def __init__(self, config="configs/paper.yaml", num_envs=8, seed=None, scenario=None, threads=None, overrides=()):
        self._constructed = False
        super().__init__(config=config, num_envs=num_envs, seed=seed, scenario=scenario, threads=threads,
                         overrides=list(overrides))
        self._constructed = True
        n, d, a = self.num_envs, self.obs_dim, self.action_dim
        self.single_observation_space = Box(-_np.inf, _np.inf, (d,), _np.float32)
        self.single_action_space = Box(self.action_low, self.action_high, (a,), _np.float32)
        self.observation_space = Box(-_np.inf, _np.inf, (n, d), _np.float32)
        self.action_space = Box(self.action_low, self.action_high, (n, a), _np.float32)

    def __repr__(self):
        if not getattr(self, "_constructed", False):  # its constructor failed (a traceback still shows it)
            return "tandem.VecEnv(not constructed)"
        kind = "full-body" if self.full_body else "reduced-order"
        return f"tandem.VecEnv({self.num_envs} {kind} envs, obs {self.obs_dim}, actions {self.action_dim})"
