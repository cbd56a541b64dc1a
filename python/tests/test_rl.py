# SPDX-License-Identifier: MIT
"""The tabular environment and learners against closed forms and BFS, VectorEnv against a
plain-Python reference of its rules, and determinism under a seed. Randomized with fixed seeds."""

import numpy as np
import pytest

import pathfinder as pf
import oracle

ACTIONS = [(0, -1), (1, 0), (0, 1), (-1, 0)]  # up, right, down, left


def corridor(width=6):
    return pf.Grid(np.ones((1, width), dtype=bool))


def test_environment_steps_follow_the_rules():
    cells = np.array([[1, 1, 0], [1, 1, 1]], dtype=np.uint8)
    env = pf.Environment(pf.Grid(cells), (0, 0), (2, 1), max_steps=3)
    assert env.reset() == (0, {})
    s, r, terminated, truncated, info = env.step(0)  # up: off the map, a bump
    assert (s, r, terminated, truncated, info["outcome"]) == (0, -1.0, False, False, "bumped")
    s, r, terminated, truncated, info = env.step(2)  # down to (0, 1)
    assert (s, info["outcome"]) == (3, "moved")
    s, r, terminated, truncated, info = env.step(0)  # back up: the third step truncates
    assert (s, terminated, truncated) == (0, False, True)
    env.reset()
    for a in (1, 2, 1):  # (1, 0), (1, 1), (2, 1) = goal
        s, r, terminated, truncated, info = env.step(a)
    assert (s, r, terminated, info["outcome"]) == (5, 0.0, True, "goal")


@pytest.mark.parametrize("gamma", [0.9, 0.99])
def test_value_iteration_equals_the_closed_form(gamma):
    # Cost model: d - 1 moves at -1, then the move into the goal at 0 (rewards replace each
    # other), so V*(s) = -(1 + gamma + ... + gamma^(d-2)) = -(1 - gamma^(d-1)) / (1 - gamma).
    grid = pf.generate_map_set("detour", side=9, count=1, seed=3)[0]["grid"]
    steps = pf.distance_field(grid, (8, 8), kind="steps", connectivity=4)
    assert steps[0, 0] > 0
    env = pf.Environment(grid, (0, 0), (8, 8))
    result = pf.value_iteration(env, gamma=gamma)
    assert result["converged"]
    v = result["v"].reshape(9, 9)
    reachable = steps > 0
    expected = -(1 - gamma ** (steps[reachable] - 1.0)) / (1 - gamma)
    np.testing.assert_allclose(v[reachable], expected, rtol=1e-9)
    np.testing.assert_allclose(result["q"].max(axis=1), result["v"])


@pytest.mark.parametrize("learner_type", [pf.QLearning, pf.SARSA, pf.ExpectedSARSA,
                                          pf.DoubleQLearning])
def test_learners_find_the_shortest_path(learner_type):
    maps = pf.generate_map_set("random", side=8, count=1, seed=4)
    m = maps[0]
    env = pf.Environment(m["grid"], m["start"], m["goal"], max_steps=200)
    learner = learner_type(env.states, alpha=0.5, seed=1)
    result = pf.train(learner, env, episodes=3000, seed=2, optimal_steps=m["optimum"])
    greedy = pf.evaluate(learner, env, seed=0)
    assert greedy["success"] and greedy["steps"] == m["optimum"] == env.optimal_steps()
    assert result["episodes_to_optimal"] is not None
    assert greedy["path"].shape == (greedy["steps"] + 1, 2)
    assert result["returns"].shape == (result["episodes_trained"],)


def test_training_is_deterministic_under_a_seed():
    m = pf.generate_map_set("detour", side=10, count=1, seed=2)[0]
    env = pf.Environment(m["grid"], m["start"], m["goal"], slip=0.1)
    runs = []
    for _ in range(2):
        learner = pf.QLearning(env.states)
        runs.append((pf.train(learner, env, episodes=200, seed=9), learner.q.copy()))
    np.testing.assert_array_equal(runs[0][0]["returns"], runs[1][0]["returns"])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    other = pf.QLearning(env.states)
    different = pf.train(other, env, episodes=200, seed=10)
    assert not np.array_equal(runs[0][0]["returns"], different["returns"])


def test_the_q_view_is_the_learners_table():
    grid = corridor()
    env = pf.Environment(grid, (0, 0), (5, 0))
    learner = pf.QLearning(env.states)
    vi = pf.value_iteration(env)
    learner.q[:] = vi["q"]  # written through the view, read by the C++ greedy rollout
    greedy = pf.evaluate(learner, env)
    assert greedy["success"] and greedy["steps"] == 5
    assert learner.q.dtype == np.float64 and learner.q.shape == (6, 4)


def test_map_set_is_the_studys():
    maps = pf.generate_map_set("random", side=10, count=5, seed=0)
    again = pf.generate_map_set("random", side=10, count=5, seed=0)
    for a, b in zip(maps, again):
        assert a["grid"] == b["grid"] and a["seed"] == b["seed"]
    for m in maps:
        assert (m["start"], m["goal"]) == ((0, 0), (9, 9))
        assert 0.15 <= m["density"] <= 0.25
        cells = m["grid"].to_numpy()
        unit = oracle.distances((cells != 0).astype(np.uint8), (0, 0), connectivity=4)
        assert round(unit[(9, 9)]) == m["optimum"]


def reference_observation(cells, agent, goal, k=9):
    """The standard layout (rl/observation.hpp) written out in numpy for the test."""
    h, w = cells.shape
    r = k // 2
    wall = np.ones((k, k), np.float32)
    goal_plane = np.zeros((k, k), np.float32)
    for j in range(-r, r + 1):
        for i in range(-r, r + 1):
            x, y = agent[0] + i, agent[1] + j
            if 0 <= x < w and 0 <= y < h and cells[y, x]:
                wall[j + r, i + r] = 0
            if (x, y) == tuple(goal):
                goal_plane[j + r, i + r] = 1
    f = np.float32  # the library computes the tail in float
    dx, dy = f(goal[0] - agent[0]), f(goal[1] - agent[1])
    length = np.sqrt(dx * dx + dy * dy)
    tail = [dx / f(w), dy / f(h), dx / length if length else 0, dy / length if length else 0]
    return np.concatenate([wall.ravel(), np.zeros(k * k, np.float32), goal_plane.ravel(),
                           np.array(tail, np.float32)])


def reference_step(cells, agent, goal, action, steps, max_steps):
    """The VectorEnv rules in plain Python: (agent, reward, terminated, truncated)."""
    h, w = cells.shape
    x, y = agent[0] + ACTIONS[action][0], agent[1] + ACTIONS[action][1]
    if not (0 <= x < w and 0 <= y < h and cells[y, x]):
        reward, terminated, agent = -0.05, False, agent
    elif (x, y) == tuple(goal):
        reward, terminated, agent = 1.0, True, (x, y)
    else:
        reward, terminated, agent = -0.01, False, (x, y)
    return agent, reward, terminated, (not terminated) and steps >= max_steps


def test_vector_env_equals_a_reference_of_its_rules():
    env = pf.VectorEnv(16, side=8, count=4, max_steps=25, seed=0)
    obs, info = env.reset(seed=11)
    assert obs.shape == (16, pf.observation_size(9)) == (16, 247) and obs.dtype == np.float32
    cells = [m.to_numpy() for m in env.maps]
    tasks = env.tasks.copy()
    agents = [tuple(t[1:3]) for t in tasks]
    steps = np.zeros(16, dtype=int)
    rng = np.random.default_rng(0)  # fixed seed: the same actions every run
    for i in range(16):
        np.testing.assert_array_equal(
            obs[i], reference_observation(cells[tasks[i, 0]], agents[i], tasks[i, 3:5]))
    finished = 0
    for _ in range(200):
        actions = rng.integers(0, 4, size=16)
        obs, reward, terminated, truncated, info = env.step(actions)
        for i in range(16):
            steps[i] += 1
            agent, r, te, tr = reference_step(cells[tasks[i, 0]], agents[i], tasks[i, 3:5],
                                              actions[i], steps[i], 25)
            assert (reward[i], terminated[i], truncated[i]) == (pytest.approx(r), te, tr)
            assert info["_final_observation"][i] == (te or tr)
            if te or tr:
                finished += 1
                np.testing.assert_array_equal(
                    info["final_observation"][i],
                    reference_observation(cells[tasks[i, 0]], agent, tasks[i, 3:5]))
                assert info["episode_steps"][i] == steps[i]
                assert info["success"][i] == te
                tasks[i] = env.tasks[i]  # the autoreset's new episode
                agent, steps[i] = tuple(tasks[i, 1:3]), 0
            agents[i] = agent
            np.testing.assert_array_equal(
                obs[i], reference_observation(cells[tasks[i, 0]], agents[i], tasks[i, 3:5]))
    assert finished > 16


def test_vector_env_is_deterministic_under_a_seed():
    def rollout(seed):
        env = pf.VectorEnv(8, side=10, count=3, seed=123)
        obs, _ = env.reset(seed=seed)
        trace = [obs.copy()]
        rng = np.random.default_rng(1)  # fixed actions
        for _ in range(300):
            obs, reward, terminated, truncated, _ = env.step(rng.integers(0, 4, size=8))
            trace += [obs.copy(), reward.copy(), terminated.copy(), truncated.copy()]
        return trace

    a, b, c = rollout(5), rollout(5), rollout(6)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not all(np.array_equal(x, y) for x, y in zip(a, c))


def test_vector_env_takes_actions_of_any_integer_dtype_and_layout():
    """int64 C-contiguous actions are read in place; a strided view, other integer dtypes and a
    list are converted first: the same steps either way."""
    rng = np.random.default_rng(2)  # fixed actions
    plan = rng.integers(0, 4, size=(50, 6))
    forms = [lambda a: a, lambda a: np.repeat(a, 2)[::2], lambda a: a.astype(np.uint8),
             lambda a: a.astype(np.int32), lambda a: a.tolist()]
    traces = []
    for form in forms:
        env = pf.VectorEnv(6, side=8, count=2, seed=4)
        env.reset(seed=4)
        trace = []
        for actions in plan:
            obs, reward, _, _, _ = env.step(form(actions))
            trace += [obs.copy(), reward.copy()]
        traces.append(trace)
    for trace in traces[1:]:
        assert all(np.array_equal(x, y) for x, y in zip(traces[0], trace))


def test_vector_env_fixed_tasks_and_spaces():
    env = pf.VectorEnv(4, side=8, count=3)
    tasks = env.draw_tasks(4, seed=3)
    assert tasks.shape == (4, 6)
    obs, _ = env.reset(options={"tasks": tasks})
    np.testing.assert_array_equal(env.tasks, tasks)
    np.testing.assert_array_equal(env.positions, tasks[:, 1:3])
    assert env.single_action_space.n == 4
    assert env.observation_space.shape == (4, 247)
    assert env.single_observation_space.contains(obs[0])


def test_observation_binding_matches_the_reference():
    rng = np.random.default_rng(8)
    cells = (rng.random((7, 11)) > 0.3).astype(np.uint8)
    cells[3, 4] = cells[1, 9] = 1
    obs = pf.observation(pf.Grid(cells), (4, 3), (9, 1), window=9)
    np.testing.assert_array_equal(obs, reference_observation(cells, (4, 3), (9, 1)))
    visits = np.zeros((7, 11), np.uint8)
    visits[3, 4] = 2
    with_visits = pf.observation(pf.Grid(cells), (4, 3), (9, 1), layout="visits", visits=visits)
    assert with_visits.shape == (pf.observation_size(9, "visits"),) == (4 * 81 + 4,)
    assert with_visits[247 + 40] == 0.5  # the agent's cell, 2 of 4 visits


def test_lookahead_values_by_hand():
    # Open 9 x 9 map, agent (4, 4), goal (6, 4): only moving right shortens the way.
    cells = np.ones((9, 9), np.uint8)
    k = 9
    obs = pf.observation(pf.Grid(cells), (4, 4), (6, 4), window=k, layout="lookahead",
                         visits=np.zeros((9, 9), np.uint8))
    assert obs.shape == (pf.observation_size(k, "lookahead"),) == (4 * k * k + 8,)
    assert obs[-4:].tolist() == [-1.0, 1.0, -1.0, -1.0]  # up, right, down, left
    # A wall right of the agent: right is a bump; the way round (4 steps) starts up or down.
    cells[4, 5] = 0
    obs = pf.observation(pf.Grid(cells), (4, 4), (6, 4), window=k, layout="lookahead",
                         visits=np.zeros((9, 9), np.uint8))
    assert obs[-4:].tolist() == [1.0, -1.0, 1.0, -1.0]
    env = pf.VectorEnv(2, side=6, count=2, layout="lookahead", window=5)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (2, 4 * 25 + 8)
    with pytest.raises(ValueError, match="at least 3"):
        pf.VectorEnv(2, side=6, count=2, layout="lookahead", window=1)
