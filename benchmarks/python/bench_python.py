# SPDX-License-Identifier: MIT
"""The Python module's figures (issue 26), each next to a peer measured in the same run:

1. binding overhead: one A* query at a time from Python vs the same queries in a C++ loop (the
   module's own searcher, so the same compiled code) on a 512 x 512 MovingAI map;
2. a batch of 10,000 A* queries on 2 threads vs 1;
3. pathfinder's A* vs networkx.astar_path on the same grid graph and queries (octile heuristic,
   the same weights), with scipy.sparse.csgraph.dijkstra (one source per query) reported too;
4. VectorEnv with 64 environments and the standard observation, on one core, vs pure-numpy
   environments with the same rules written here: batched over the 64 environments, and one
   environment at a time (Gymnasium's SyncVectorEnv way), each checked to build pathfinder's
   observations first.

Run: PYTHONPATH=<build>/python /usr/bin/python3 benchmarks/python/bench_python.py
(scripts/benchmarks.sh does, on the release build). --smoke runs everything for a moment.
Rounds alternate between pathfinder and its peer; each figure is the best of the rounds.
"""

import argparse
import math
import os
import pathlib
import sys
import time

import numpy as np

import pathfinder as pf

ROOT = pathlib.Path(__file__).resolve().parents[2]


def movingai_map(name):
    for key in ("PATHFINDER_MOVINGAI_DIR", "PATHFINDER_MOVINGAI_DIR_DEFAULT"):
        if os.environ.get(key) and (pathlib.Path(os.environ[key]) / name).is_file():
            return pathlib.Path(os.environ[key]) / name
    default = ROOT.parent / "shared" / "data" / "movingai" / name
    return default if default.is_file() else None


def the_map():
    """random512-10-0 (512 x 512) from the MovingAI sample, else a random map of that size."""
    path = movingai_map("random512/random512-10-0.map")
    if path is not None:
        grid, _, _, _ = pf.load_map(str(path))
        return grid, "MovingAI random512-10-0 (512 x 512)"
    rng = np.random.default_rng(0)
    return pf.Grid(rng.random((512, 512)) > 0.1), "a random 512 x 512 map (10 % walls, seed 0)"


def queries(grid, count, seed, min_distance=0):
    """count (start, goal) pairs of free cells, uniform, from default_rng(seed); pairs in
    different components are kept (every peer answers them)."""
    rng = np.random.default_rng(seed)
    cells = grid.to_numpy()
    free = np.argwhere(cells != 0)[:, ::-1].astype(np.int64)  # (x, y)
    starts = free[rng.integers(0, len(free), count)]
    goals = free[rng.integers(0, len(free), count)]
    if min_distance:
        far = np.abs(starts - goals).sum(axis=1) >= min_distance
        starts, goals = starts[far], goals[far]
    return starts, goals


def best(fn, rounds):
    return min(fn() for _ in range(rounds))


def near_queries(grid, count, seed, radius=8):
    """count pairs whose goal is a free cell within `radius` cells of the start in x and y: short
    searches, where a fixed cost per call weighs the most."""
    rng = np.random.default_rng(seed)
    cells = grid.to_numpy()
    h, w = cells.shape
    free = np.argwhere(cells != 0)[:, ::-1].astype(np.int64)
    starts, goals = [], []
    while len(starts) < count:
        s = free[rng.integers(0, len(free))]
        g = np.clip(s + rng.integers(-radius, radius + 1, 2), 0, [w - 1, h - 1])
        if cells[g[1], g[0]]:
            starts.append(s)
            goals.append(g)
    return np.array(starts), np.array(goals)


def bench_overhead(grid, rounds, count):
    searcher = pf.AStar(grid)
    ratios = []
    for label, (starts, goals) in (("uniform pairs", queries(grid, count, seed=1)),
                                   ("pairs within 8 cells", near_queries(grid, count, seed=4))):
        def from_python():
            t0 = time.perf_counter()
            for s, g in zip(starts.tolist(), goals.tolist()):
                searcher.find_path(s, g)
            return time.perf_counter() - t0

        def in_cpp():
            return searcher._time_queries(starts, goals)

        py_times, cpp_times = [], []
        for _ in range(rounds):  # alternating rounds
            py_times.append(from_python())
            cpp_times.append(in_cpp())
        py_t, cpp_t = min(py_times), min(cpp_times)
        expanded = pf.find_paths(grid, starts, goals).expanded.mean()
        print("A* one query at a time, %d %s (mean %.0f expansions):" % (count, label, expanded))
        print("  C++ loop (same searcher)   %9.2f us/query" % (1e6 * cpp_t / count))
        print("  Python find_path           %9.2f us/query" % (1e6 * py_t / count))
        print("  binding overhead           %+9.2f %%  (%.2f us/query; target <= 10 %%)"
              % (100 * (py_t / cpp_t - 1), 1e6 * (py_t - cpp_t) / count))
        ratios.append(py_t / cpp_t - 1)
    return ratios


def bench_threads(grid, rounds, count):
    starts, goals = queries(grid, count, seed=2)
    searcher = pf.AStar(grid)
    times = {1: [], 2: []}
    for _ in range(rounds):
        for threads in (1, 2):
            t0 = time.perf_counter()
            searcher.find_paths(starts, goals, threads=threads)
            times[threads].append(time.perf_counter() - t0)
    one, two = min(times[1]), min(times[2])
    print("find_paths, %d A* queries (cores available: %d):" % (count, os.cpu_count()))
    print("  1 thread                   %9.3f s" % one)
    print("  2 threads                  %9.3f s" % two)
    print("  speed-up                   %9.2fx  (target >= 1.8x)" % (one / two))
    return one / two


def grid_graph_edges(cells):
    """The 8-connected, no-corner-cutting grid graph with the library's weights (entering a cell
    costs its value, diagonals sqrt(2) times that), as arrays of (from, to, weight) ids."""
    h, w = cells.shape
    free = cells != 0
    ids = np.arange(h * w).reshape(h, w)
    src, dst, wt = [], [], []
    for dx, dy in [(0, -1), (1, 0), (0, 1), (-1, 0), (1, -1), (1, 1), (-1, 1), (-1, -1)]:
        ys, xs = np.nonzero(free)
        nx, ny = xs + dx, ys + dy
        ok = (nx >= 0) & (nx < w) & (ny >= 0) & (ny < h)
        xs, ys, nx, ny = xs[ok], ys[ok], nx[ok], ny[ok]
        ok = free[ny, nx]
        if dx and dy:
            ok &= free[ys, nx] & free[ny, xs]
        xs, ys, nx, ny = xs[ok], ys[ok], nx[ok], ny[ok]
        step = cells[ny, nx].astype(np.float64) * (math.sqrt(2.0) if dx and dy else 1.0)
        src.append(ids[ys, xs])
        dst.append(ids[ny, nx])
        wt.append(step)
    return np.concatenate(src), np.concatenate(dst), np.concatenate(wt)


def bench_peers(grid, rounds, count):
    import networkx as nx
    import scipy
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    cells = grid.to_numpy()
    h, w = cells.shape
    src, dst, wt = grid_graph_edges(cells)
    graph = nx.DiGraph()
    graph.add_weighted_edges_from(zip(src.tolist(), dst.tolist(), wt.tolist()))
    matrix = csr_matrix((wt, (src, dst)), shape=(h * w, h * w))
    starts, goals = queries(grid, count, seed=3)
    starts, goals = [tuple(s) for s in starts.tolist()], [tuple(g) for g in goals.tolist()]
    searcher = pf.AStar(grid)
    sqrt2m1 = math.sqrt(2.0) - 1.0

    def octile(a, b):
        dx, dy = abs(a % w - b % w), abs(a // w - b // w)
        return max(dx, dy) + sqrt2m1 * min(dx, dy)

    ours, theirs, csgraph = [], [], []
    for _ in range(rounds):
        t0 = time.perf_counter()
        mine = [searcher.find_path(s, g).cost for s, g in zip(starts, goals)]
        ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        nx_costs = []
        for s, g in zip(starts, goals):
            try:
                path = nx.astar_path(graph, s[1] * w + s[0], g[1] * w + g[0], heuristic=octile,
                                     weight="weight")
                nx_costs.append(nx.path_weight(graph, path, weight="weight"))
            except nx.NetworkXNoPath:
                nx_costs.append(math.inf)
        theirs.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        cs_costs = [dijkstra(matrix, indices=s[1] * w + s[0])[g[1] * w + g[0]]
                    for s, g in zip(starts, goals)]
        csgraph.append(time.perf_counter() - t0)
    np.testing.assert_allclose(mine, nx_costs, rtol=1e-9)  # the same answers
    np.testing.assert_allclose(mine, cs_costs, rtol=1e-9)
    ours_t, nx_t, cs_t = min(ours), min(theirs), min(csgraph)
    print("The same %d queries on the same grid graph (networkx %s, scipy %s):"
          % (count, nx.__version__, scipy.__version__))
    print("  pathfinder AStar           %9.3f ms/query" % (1e3 * ours_t / count))
    print("  networkx astar_path        %9.3f ms/query  -> pathfinder %.0fx faster (target >= 100x)"
          % (1e3 * nx_t / count, nx_t / ours_t))
    print("  scipy csgraph.dijkstra     %9.3f ms/query  -> pathfinder %.0fx faster"
          % (1e3 * cs_t / count, cs_t / ours_t))
    return nx_t / ours_t, cs_t / ours_t


# ---- the pure-numpy environments: the same rules as VectorEnv (rl/multi_map_environment.hpp) --
GOAL, STEP, BUMP = 1.0, -0.01, -0.05
MOVES = np.array([[0, -1], [1, 0], [0, 1], [-1, 0]])  # up, right, down, left


def bfs_steps(free, source):
    h, w = free.shape
    dist = np.full((h, w), -1, dtype=np.int32)
    dist[source[1], source[0]] = 0
    frontier = [source]
    while frontier:
        nxt = []
        for x, y in frontier:
            for dx, dy in MOVES.tolist():
                a, b = x + dx, y + dy
                if 0 <= a < w and 0 <= b < h and free[b, a] and dist[b, a] < 0:
                    dist[b, a] = dist[y, x] + 1
                    nxt.append((a, b))
        frontier = nxt
    return dist


class NumpyMaps:
    """The map set padded by r walls, its free cells, and the BFS steps between them."""

    def __init__(self, maps, window):
        self.r = window // 2
        self.free = [m.to_numpy() != 0 for m in maps]
        self.padded = [np.pad(f, self.r, constant_values=False) for f in self.free]
        self.cells = [np.argwhere(f)[:, ::-1] for f in self.free]
        self.steps = [{(int(x), int(y)): bfs_steps(f, (int(x), int(y))) for x, y in c}
                      for f, c in zip(self.free, self.cells)]

    def draw(self, rng):
        """A map, a start uniform over its free cells, a goal uniform over those reachable from
        it (draw_pair's rule with min_distance 1)."""
        while True:
            m = int(rng.integers(len(self.free)))
            start = tuple(int(v) for v in self.cells[m][rng.integers(len(self.cells[m]))])
            reach = np.argwhere(self.steps[m][start] > 0)
            if len(reach):
                gy, gx = reach[rng.integers(len(reach))]
                return m, start, (int(gx), int(gy))


def numpy_observation(maps, m, agent, goal, k):
    """The standard layout: wall, hazard (none here) and goal planes, then offset and direction."""
    r = maps.r
    x, y = agent
    window = maps.padded[m][y:y + k, x:x + k]
    goal_plane = np.zeros((k, k), np.float32)
    gx, gy = goal[0] - x + r, goal[1] - y + r
    if 0 <= gx < k and 0 <= gy < k:
        goal_plane[gy, gx] = 1
    h, w = maps.free[m].shape
    dx, dy = np.float32(goal[0] - x), np.float32(goal[1] - y)
    length = np.sqrt(dx * dx + dy * dy)
    tail = np.array([dx / w, dy / h, dx / length if length else 0, dy / length if length else 0],
                    np.float32)
    return np.concatenate([(~window).ravel().astype(np.float32), np.zeros(k * k, np.float32),
                           goal_plane.ravel(), tail])


class NumpySingleEnv:
    """One environment, stepped one at a time (as SyncVectorEnv steps Gymnasium envs), written
    as a numpy user would: the agent's state in Python scalars, each map's wall plane padded by
    r once (so a window row is a slice), one preallocated observation filled in place."""

    def __init__(self, maps, window, max_steps, seed):
        self.maps, self.k, self.max_steps = maps, window, max_steps
        self.rng = np.random.default_rng(seed)
        self.walls = [(~padded).astype(np.float32) for padded in maps.padded]
        self.free = [f.tolist() for f in maps.free]  # Python lists: fast scalar lookups
        self.obs = np.zeros(3 * window * window + 4, np.float32)
        self.moves = MOVES.tolist()

    def _observe(self):
        k, kk, r, obs = self.k, self.k * self.k, self.maps.r, self.obs
        x, y = self.agent
        obs[:kk] = self.walls[self.m][y:y + k, x:x + k].ravel()  # hazard plane stays 0
        obs[2 * kk:3 * kk] = 0.0
        gx, gy = self.goal[0] - x + r, self.goal[1] - y + r
        if 0 <= gx < k and 0 <= gy < k:
            obs[2 * kk + gy * k + gx] = 1.0
        h, w = len(self.free[self.m]), len(self.free[self.m][0])
        dx, dy = self.goal[0] - x, self.goal[1] - y
        length = math.sqrt(dx * dx + dy * dy)
        obs[3 * kk:] = (dx / w, dy / h, dx / length if length else 0.0,
                        dy / length if length else 0.0)
        return obs

    def reset(self):
        self.m, self.agent, self.goal = self.maps.draw(self.rng)
        self.steps = 0
        return self._observe()

    def step(self, action):
        self.steps += 1
        dx, dy = self.moves[action]
        x, y = self.agent[0] + dx, self.agent[1] + dy
        free = self.free[self.m]
        terminated = False
        if 0 <= y < len(free) and 0 <= x < len(free[0]) and free[y][x]:
            self.agent = (x, y)
            terminated = self.agent == self.goal
            reward = GOAL if terminated else STEP
        else:
            reward = BUMP
        truncated = not terminated and self.steps >= self.max_steps
        return self._observe(), reward, terminated, truncated


def check_numpy_observations(env, maps, window, steps=500):
    """The numpy environments' observations are pathfinder.observation's on the states they
    visit (the direction floats to 1e-6: numpy rounds them from float64, the library in
    float32), so the peers do the same work."""
    single = NumpySingleEnv(maps, window, 200, seed=1)
    batched = NumpyBatchedEnv(1, maps, window, 200, seed=1)
    single.reset()
    batched.reset()
    for a in np.random.default_rng(1).integers(0, 4, steps).tolist():
        obs, _, terminated, truncated = single.step(a)
        batched_obs = batched.step(np.array([a]))[0][0]  # autoreset: the next episode's
        for got, m, agent, goal in ((obs, single.m, single.agent, single.goal),
                                    (batched_obs, batched.m[0], batched.agent[0],
                                     batched.goal[0])):
            want = pf.observation(env.maps[int(m)], tuple(int(v) for v in agent),
                                  tuple(int(v) for v in goal), window=window)
            np.testing.assert_allclose(got, want, rtol=1e-6, atol=0)
        if terminated or truncated:
            single.reset()


class NumpySyncVectorEnv:
    def __init__(self, n, maps, window, max_steps, seed):
        self.envs = [NumpySingleEnv(maps, window, max_steps, seed + i) for i in range(n)]
        self.obs = np.zeros((n, 3 * window * window + 4), np.float32)

    def reset(self):
        for i, e in enumerate(self.envs):
            self.obs[i] = e.reset()
        return self.obs

    def step(self, actions):
        reward = np.zeros(len(self.envs))
        terminated = np.zeros(len(self.envs), bool)
        truncated = np.zeros(len(self.envs), bool)
        for i, (e, a) in enumerate(zip(self.envs, actions.tolist())):
            self.obs[i], reward[i], terminated[i], truncated[i] = e.step(a)
            if terminated[i] or truncated[i]:
                self.obs[i] = e.reset()
        return self.obs, reward, terminated, truncated, {}


class NumpyBatchedEnv:
    """All n environments as arrays: one numpy expression per rule for the whole batch, into one
    preallocated observation array (reused, as VectorEnv's is)."""

    def __init__(self, n, maps, window, max_steps, seed):
        self.maps, self.n, self.k, self.max_steps = maps, n, window, max_steps
        self.rng = np.random.default_rng(seed)
        # The maps' wall planes as floats, padded by r (the sample's maps are all one size).
        self.walls = (~np.stack(maps.padded)).astype(np.float32)
        self.free = np.stack(maps.free)
        self.h, self.w = self.free.shape[1:]
        self.m = np.zeros(n, np.int64)
        self.agent = np.zeros((n, 2), np.int64)
        self.goal = np.zeros((n, 2), np.int64)
        self.steps = np.zeros(n, np.int64)
        off = np.arange(window)
        self.oy, self.ox = np.meshgrid(off, off, indexing="ij")
        self.obs = np.zeros((n, 3 * window * window + 4), np.float32)  # filled in place

    def _reset(self, which):
        for i in np.nonzero(which)[0]:
            m, start, goal = self.maps.draw(self.rng)
            self.m[i], self.agent[i], self.goal[i], self.steps[i] = m, start, goal, 0

    def _observe(self):
        k, r = self.k, self.maps.r
        ys = self.agent[:, 1, None, None] + self.oy
        xs = self.agent[:, 0, None, None] + self.ox
        kk, obs = k * k, self.obs
        obs[:, :kk] = self.walls[self.m[:, None, None], ys, xs].reshape(self.n, kk)
        gx = self.goal[:, 0, None, None] - self.agent[:, 0, None, None] + r
        gy = self.goal[:, 1, None, None] - self.agent[:, 1, None, None] + r
        goal_plane = (self.ox == gx) & (self.oy == gy)
        d = (self.goal - self.agent).astype(np.float32)
        length = np.sqrt((d * d).sum(axis=1))
        safe = np.where(length > 0, length, 1)
        obs[:, 2 * kk:3 * kk] = goal_plane.reshape(self.n, kk)  # the hazard plane stays 0
        obs[:, 3 * kk:3 * kk + 2] = d / np.array([self.w, self.h], np.float32)
        obs[:, 3 * kk + 2:] = d / safe[:, None] * (length > 0)[:, None]
        return obs

    def reset(self):
        self._reset(np.ones(self.n, bool))
        return self._observe()

    def step(self, actions):
        self.steps += 1
        nxt = self.agent + MOVES[actions]
        inside = (nxt[:, 0] >= 0) & (nxt[:, 0] < self.w) & (nxt[:, 1] >= 0) & (nxt[:, 1] < self.h)
        clipped = np.clip(nxt, 0, [self.w - 1, self.h - 1])
        moves = inside & self.free[self.m, clipped[:, 1], clipped[:, 0]]
        self.agent = np.where(moves[:, None], nxt, self.agent)
        terminated = moves & (self.agent == self.goal).all(axis=1)
        reward = np.where(moves, np.where(terminated, GOAL, STEP), BUMP)
        truncated = ~terminated & (self.steps >= self.max_steps)
        done = terminated | truncated
        if done.any():
            self._reset(done)
        return self._observe(), reward, terminated, truncated, {}


def bench_vector_env(rounds, steps):
    try:
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
        pinned = "pinned to one core"
    except (AttributeError, OSError):
        pinned = "not pinned"
    n, window, max_steps = 64, 9, 200
    env = pf.VectorEnv(n, side=10, count=10, max_steps=max_steps, seed=0)
    maps = NumpyMaps(env.maps, window)
    check_numpy_observations(env, maps, window)
    batched = NumpyBatchedEnv(n, maps, window, max_steps, seed=0)
    sync = NumpySyncVectorEnv(n, maps, window, max_steps, seed=0)
    actions = np.random.default_rng(0).integers(0, 4, size=(steps, n))

    def run(e, count):
        """(steps per second of wall time, of this thread's CPU time): on a loaded machine
        the second is what one core does while it runs this process."""
        e.reset() if not isinstance(e, pf.VectorEnv) else e.reset(seed=0)
        t0, c0 = time.perf_counter(), time.thread_time()
        for a in actions[:count]:
            e.step(a)
        wall, cpu = time.perf_counter() - t0, time.thread_time() - c0
        return count * n / wall, count * n / max(cpu, 1e-9)

    rates = {"ours": [], "fast": [], "slow": []}
    for _ in range(rounds):  # alternating rounds
        rates["ours"].append(run(env, steps))
        rates["fast"].append(run(batched, max(1, steps // 10)))
        rates["slow"].append(run(sync, max(1, steps // 20)))
    print("VectorEnv, %d environments, 10 x 10 maps, standard %d x %d observation (%d floats), "
          "random actions, %s:" % (n, window, window, env.single_observation_space.shape[0], pinned))
    results = []
    for clock, column in (("wall time", 0), ("CPU time", 1)):
        ours, fast, slow = (max(r[column] for r in rates[key]) for key in ("ours", "fast", "slow"))
        print("  by %s (best of %d rounds):" % (clock, rounds))
        print("    pathfinder VectorEnv     %12.0f steps/s  (target >= 500,000)" % ours)
        print("    numpy, batched           %12.0f steps/s  -> pathfinder %.1fx" % (fast, ours / fast))
        print("    numpy, one env at a time %12.0f steps/s  -> pathfinder %.1fx  (target >= 50x)"
              % (slow, ours / slow))
        results.append((ours, ours / fast, ours / slow))
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--smoke", action="store_true", help="a moment of each (a test)")
    parser.add_argument("--only", choices=["overhead", "threads", "peers", "env"])
    args = parser.parse_args()
    rounds = 1 if args.smoke else args.rounds
    print("pathfinder %s, Python %s, numpy %s, module %s" % (
        pf.__version__, sys.version.split()[0], np.__version__, pf._ext.__file__))
    grid, name = the_map()
    if args.smoke:  # a corner of the map, so the peers' graphs build in a moment
        grid = pf.Grid(np.ascontiguousarray(grid.to_numpy()[:128, :128]))
        name += ", its top-left 128 x 128 corner (--smoke)"
    print("map: %s" % name)
    if args.only in (None, "overhead"):
        bench_overhead(grid, rounds, 20 if args.smoke else 2000)
    if args.only in (None, "threads"):
        bench_threads(grid, rounds, 200 if args.smoke else 10000)
    if args.only in (None, "peers"):
        bench_peers(grid, rounds, 2 if args.smoke else 20)
    if args.only in (None, "env"):
        bench_vector_env(rounds, 20 if args.smoke else 5000)


if __name__ == "__main__":
    main()
