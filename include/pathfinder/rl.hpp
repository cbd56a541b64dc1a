// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_HPP
#define PATHFINDER_RL_HPP

/// The rl module: the grid-world environment, the Q-table, the four tabular learners, the
/// trainer, value iteration and the reward check, the optimum of the environment as configured,
/// policy execution under slip and the A* baselines, evaluation and fine-tuning after a map
/// change, and the deep Q-network (observation, MLP, the DQN parts of rl/dqn/, multi-map
/// environment, curriculum), and the dynamic worlds (moving obstacles, the hindsight optimum,
/// the hybrid agent and its local policies); needs Eigen. rl builds on grid, schedule and search
/// (docs/rl.md, "Layering").
#include "rl/adaptation.hpp"
#include "rl/curriculum.hpp"
#include "rl/double_q_learning.hpp"
#include "rl/dqn.hpp"
#include "rl/dynamic_environment.hpp"
#include "rl/dynamic_episodes.hpp"
#include "rl/environment.hpp"
#include "rl/expected_sarsa.hpp"
#include "rl/fwd.hpp"
#include "rl/hindsight_optimum.hpp"
#include "rl/hybrid_agent.hpp"
#include "rl/learner.hpp"
#include "rl/local_policies.hpp"
#include "rl/mlp.hpp"
#include "rl/moving_obstacles.hpp"
#include "rl/multi_map_environment.hpp"
#include "rl/observation.hpp"
#include "rl/optimum.hpp"
#include "rl/planner_policies.hpp"
#include "rl/policy.hpp"
#include "rl/q_learning.hpp"
#include "rl/q_table.hpp"
#include "rl/robustness.hpp"
#include "rl/sarsa.hpp"
#include "rl/trainer.hpp"
#include "rl/value_iteration.hpp"

#endif
