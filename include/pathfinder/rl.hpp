// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_HPP
#define PATHFINDER_RL_HPP

/// The rl module: the grid-world environment, the Q-table, the four tabular learners, the
/// trainer, value iteration and the reward check, policy execution under slip and the
/// adaptation protocol (needs Eigen). rl/planner_policies.hpp (A* baselines, includes search/) is
/// not included here.
#include "rl/fwd.hpp"
#include "rl/environment.hpp"
#include "rl/q_table.hpp"
#include "rl/policy.hpp"
#include "rl/learner.hpp"
#include "rl/q_learning.hpp"
#include "rl/sarsa.hpp"
#include "rl/expected_sarsa.hpp"
#include "rl/double_q_learning.hpp"
#include "rl/trainer.hpp"
#include "rl/value_iteration.hpp"
#include "rl/robustness.hpp"
#include "rl/adaptation.hpp"

#endif
