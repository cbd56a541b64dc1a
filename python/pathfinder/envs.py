# SPDX-License-Identifier: MIT
"""VectorEnv: n grid-world environments stepped in C++ with Gymnasium's vector API.

Autoreset is *same-step* (Gymnasium 0.29's SyncVectorEnv convention): when an episode of
environment i ends at a step, that step's obs[i] is already the first observation of the next
episode, the last observation of the finished one is info["final_observation"][i], and
info["_final_observation"][i] is True. The returned arrays are buffers the environment reuses:
copy what you keep beyond the next step.
"""

import numpy as _np

from . import _pathfinder as _ext

try:  # optional: the module never needs gymnasium
    import gymnasium as _gym
except ImportError:  # pragma: no cover - exercised when gymnasium is absent
    _gym = None


class Box:
    """A stand-in for gymnasium.spaces.Box when gymnasium is not installed."""

    def __init__(self, low, high, shape, dtype):
        self.low, self.high, self.shape, self.dtype = low, high, tuple(shape), _np.dtype(dtype)

    def contains(self, x):
        x = _np.asarray(x)
        return x.shape == self.shape and bool(_np.all((x >= self.low) & (x <= self.high)))

    def __repr__(self):
        return "Box(%s, %s, %s, %s)" % (self.low, self.high, self.shape, self.dtype)


class Discrete:
    """A stand-in for gymnasium.spaces.Discrete when gymnasium is not installed."""

    def __init__(self, n):
        self.n, self.shape, self.dtype = n, (), _np.dtype(_np.int64)

    def contains(self, x):
        return int(x) == x and 0 <= x < self.n

    def __repr__(self):
        return "Discrete(%d)" % self.n


class MultiDiscrete:
    """A stand-in for gymnasium.spaces.MultiDiscrete when gymnasium is not installed."""

    def __init__(self, nvec):
        self.nvec = _np.asarray(nvec, dtype=_np.int64)
        self.shape, self.dtype = self.nvec.shape, _np.dtype(_np.int64)

    def contains(self, x):
        x = _np.asarray(x)
        return x.shape == self.shape and bool(_np.all((x >= 0) & (x < self.nvec)))

    def __repr__(self):
        return "MultiDiscrete(%s)" % self.nvec.tolist()


def _spaces(n, width):
    if _gym is not None:
        spaces = _gym.spaces
        single_obs = spaces.Box(-1.0, 1.0, (width,), _np.float32)
        return (single_obs, spaces.Discrete(4), spaces.Box(-1.0, 1.0, (n, width), _np.float32),
                spaces.MultiDiscrete(_np.full(n, 4)))
    return (Box(-1.0, 1.0, (width,), _np.float32), Discrete(4),
            Box(-1.0, 1.0, (n, width), _np.float32), MultiDiscrete(_np.full(n, 4)))


class VectorEnv:
    """n grid-world environments over one map set (the DQN's multi-map environment).

    maps: a list of Grid (each episode draws one uniformly, then a connected start and goal at
    least min_distance BFS steps apart); without maps, generate_map_set(family, side, count,
    map_seed) makes them. Observations: (n, observation_size(window, layout)) float32, the
    egocentric window of rl/observation.hpp. Actions: (n,) integers 0 up, 1 right, 2 down,
    3 left. Rewards (n,) float64: by default goal +1, step -0.01, bump -0.05, hazard -1
    (terminates); a dict as Environment's rewards overrides fields. Episodes are truncated at
    max_steps. seed seeds environment i with derive_seed(seed, i); reset(seed=s) reseeds all.
    """

    metadata = {"autoreset_mode": "same-step", "render_modes": []}

    def __init__(self, n, maps=None, *, family="random", side=10, count=10, map_seed=0,
                 window=9, layout="standard", max_steps=200, min_distance=1, rewards=None,
                 shaping=0.0, shaping_gamma=0.99, seed=0):
        if maps is None:
            maps = [m["grid"] for m in _ext.generate_map_set(family, side, count, map_seed)]
        maps = list(maps)
        for m in maps:
            if not isinstance(m, _ext.Grid):
                raise TypeError("VectorEnv: maps must be pathfinder.Grid objects, got %s"
                                % type(m).__name__)
        self._env = _ext._VectorEnv(n, maps, window=window, layout=layout, max_steps=max_steps,
                                    min_distance=min_distance, rewards=rewards, shaping=shaping,
                                    shaping_gamma=shaping_gamma, seed=seed)
        if type(self).step is VectorEnv.step:  # not overridden: one Python call less a step
            self.step = self._env.step
        self.num_envs = self._env.num_envs
        self.window, self.layout = window, layout
        (self.single_observation_space, self.single_action_space, self.observation_space,
         self.action_space) = _spaces(self.num_envs, self._env.observation_width)

    def reset(self, *, seed=None, options=None):
        """(obs, info). options={"tasks": (n, 5 or 6) ints} starts env i on task i: map, start
        x, y, goal x, y (see draw_tasks)."""
        return self._env.reset(seed=seed, options=options)

    def step(self, actions):
        """(obs, reward, terminated, truncated, info); same-step autoreset (module docstring).
        info: final_observation (n, D) float32, _final_observation (n,) bool, success (n,) bool
        (the goal was entered), episode_return (n,) float64 and episode_steps (n,) int32 of the
        episodes that ended (0 elsewhere)."""
        return self._env.step(actions)

    def draw_tasks(self, count, seed=0):
        """count fixed evaluation tasks, (count, 6) int32: map, start x, y, goal x, y, optimal
        steps (library draw_tasks)."""
        return self._env.draw_tasks(count, seed)

    @property
    def maps(self):
        """The map set, a list of Grid."""
        return self._env.maps

    @property
    def tasks(self):
        """The current episodes' tasks, (n, 6) int32 as draw_tasks."""
        return self._env.tasks

    @property
    def positions(self):
        """The agents' cells, (n, 2) int32 (x, y)."""
        return self._env.positions

    @property
    def unwrapped(self):
        return self

    def close(self):
        pass

    def __repr__(self):
        return "<pathfinder.VectorEnv %d envs, %d maps, window %d, %s>" % (
            self.num_envs, len(self.maps), self.window, self.layout)


class GridWorldEnv:
    """One environment of VectorEnv as a single Gymnasium-style env (no autoreset)."""

    metadata = {"render_modes": []}

    def __init__(self, maps=None, **kwargs):
        self._vec = VectorEnv(1, maps, **kwargs)
        self.observation_space = self._vec.single_observation_space
        self.action_space = self._vec.single_action_space

    def reset(self, *, seed=None, options=None):
        obs, info = self._vec.reset(seed=seed, options=options)
        return obs[0].copy(), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self._vec.step(_np.array([action]))
        last = info["final_observation"][0] if info["_final_observation"][0] else obs[0]
        return (last.copy(), float(reward[0]), bool(terminated[0]), bool(truncated[0]),
                {"success": bool(info["success"][0])})

    def close(self):
        pass


def _register():
    if _gym is None:
        return
    env_id = "pathfinder/GridWorld-v0"
    if env_id in _gym.registry:
        return
    kwargs = {"id": env_id, "entry_point": "pathfinder.envs:GridWorldEnv"}
    try:
        _gym.register(vector_entry_point="pathfinder.envs:VectorEnv", **kwargs)
    except TypeError:  # gymnasium without vector entry points
        _gym.register(**kwargs)


_register()
