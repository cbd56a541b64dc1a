# SPDX-License-Identifier: MIT
"""A PyTorch DQN trained on pathfinder.VectorEnv, held to the tabular baseline: the success of
Q-learning trained on each evaluation task alone. Exit 1 if the DQN falls short of it.

    PYTHONPATH=build/test/python /usr/bin/python3 examples/python/dqn_vector_env.py [--short]
--short is CI's run (python/tests/test_examples.py): smaller maps and network, the same check.
"""
import argparse, copy, sys
import numpy as np
import pathfinder as pf

p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
p.add_argument("--steps", type=int, help="vector steps of training (15000; 8000 with --short)")
p.add_argument("--layout", default="visits", help="observation: standard or visits (+ trail)")
p.add_argument("--short", action="store_true", help="4 maps of 5 x 5, 16 envs, 64 hidden units")
p.add_argument("--seed", type=int, default=0)
args = p.parse_args()
try:
    import torch
except ImportError:
    sys.exit(print("SKIPPED: PyTorch is not installed (Debian: apt-get install python3-torch)"))
torch.manual_seed(args.seed)
torch.set_num_threads(1)
SIDE, MAPS, N, HIDDEN, BATCH, WARMUP = (5, 4, 16, 64, 64, 500) if args.short else \
    (6, 8, 32, 256, 256, 2000)
steps = args.steps or (8000 if args.short else 15000)
TASKS, MAX_STEPS, GAMMA = 64, 40, 0.95
env = pf.VectorEnv(N, side=SIDE, count=MAPS, map_seed=args.seed, max_steps=MAX_STEPS, seed=args.seed,
                   layout=args.layout, shaping=0.1, shaping_gamma=GAMMA)  # potential-based
width = env.single_observation_space.shape[0]
net = torch.nn.Sequential(torch.nn.Linear(width, HIDDEN), torch.nn.ReLU(),
                          torch.nn.Linear(HIDDEN, HIDDEN), torch.nn.ReLU(), torch.nn.Linear(HIDDEN, 4))
target = copy.deepcopy(net)
optimiser = torch.optim.Adam(net.parameters(), lr=5e-4)
capacity = 100_000  # replay buffer: observations are copied out of the env's reused buffers
buf_obs = np.zeros((capacity, width), np.float32)
buf_next = np.zeros((capacity, width), np.float32)
buf_act, buf_rew = np.zeros(capacity, np.int64), np.zeros(capacity, np.float32)
buf_done, size, at = np.zeros(capacity, np.float32), 0, 0
rng = np.random.default_rng(args.seed)
obs, _ = env.reset(seed=args.seed)
for t in range(steps):
    epsilon = max(0.05, 1.0 - t / (0.6 * steps))
    with torch.no_grad():
        greedy = net(torch.from_numpy(obs)).argmax(1).numpy()
    actions = np.where(rng.random(N) < epsilon, rng.integers(0, 4, N), greedy)
    before = obs.copy()
    obs, reward, terminated, truncated, info = env.step(actions)
    # Same-step autoreset: where an episode ended, the true next observation is in info.
    nxt = np.where(info["_final_observation"][:, None], info["final_observation"], obs)
    rows = (at + np.arange(N)) % capacity
    buf_obs[rows], buf_next[rows], buf_act[rows] = before, nxt, actions
    buf_rew[rows], buf_done[rows] = reward, terminated  # truncation bootstraps
    at, size = (at + N) % capacity, min(capacity, size + N)
    if size >= WARMUP:
        i = rng.integers(0, size, BATCH)
        o, o1 = torch.from_numpy(buf_obs[i]), torch.from_numpy(buf_next[i])
        with torch.no_grad():  # double DQN target
            a1 = net(o1).argmax(1, keepdim=True)
            y = torch.from_numpy(buf_rew[i]) + GAMMA * (1 - torch.from_numpy(buf_done[i])) \
                * target(o1).gather(1, a1).squeeze(1)
        q = net(o).gather(1, torch.from_numpy(buf_act[i])[:, None]).squeeze(1)
        loss = torch.nn.functional.smooth_l1_loss(q, y)
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    if t % 250 == 0:
        target.load_state_dict(net.state_dict())

# Greedy evaluation on fixed tasks: each environment runs its task's first episode only.
tasks = env.draw_tasks(TASKS, seed=1000 + args.seed)
evaluator = pf.VectorEnv(TASKS, maps=env.maps, max_steps=MAX_STEPS, layout=args.layout)
obs, _ = evaluator.reset(options={"tasks": tasks})
success, finished = np.zeros(TASKS, bool), np.zeros(TASKS, bool)
while not finished.all():
    with torch.no_grad():
        obs, _, terminated, truncated, info = evaluator.step(
            net(torch.from_numpy(obs)).argmax(1).numpy())
    success |= info["success"] & ~finished
    finished |= terminated | truncated
dqn = success.mean()

# The tabular baseline: Q-learning trained on each task's own environment, then run greedily.
maps, tabular = env.maps, []
for m, sx, sy, gx, gy, _ in tasks.tolist():
    task_env = pf.Environment(maps[m], (sx, sy), (gx, gy), max_steps=MAX_STEPS)
    learner = pf.QLearning(task_env.states, alpha=0.5)
    pf.train(learner, task_env, episodes=500, seed=args.seed)
    tabular.append(pf.evaluate(learner, task_env)["success"])
baseline = float(np.mean(tabular))
print("greedy success on %d fixed tasks: DQN %.3f (%d vector steps x %d envs), tabular "
      "Q-learning per task %.3f" % (TASKS, dqn, steps, N, baseline))
if dqn < baseline:
    sys.exit("the DQN falls short of the tabular baseline")
