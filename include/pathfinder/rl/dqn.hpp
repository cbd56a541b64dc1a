// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DQN_HPP
#define PATHFINDER_RL_DQN_HPP

/// The deep Q-network as small parts (rl/dqn/), which one training loop is templated on:
/// the observation encoder (named in the weights file), the Q-network (MLP, Adam, target
/// network, optionally behind a convolutional front over the observation's planes), the uniform
/// replay buffer, the Double-DQN learner, the policies over any Q source
/// (greedy, loop breaking, epsilon-greedy) and the lookahead rule, and the training loop with
/// its greedy evaluation. See docs/dqn.md.
#include "dqn/conv_front.hpp"
#include "dqn/double_dqn.hpp"
#include "dqn/encoder.hpp"
#include "dqn/epsilon_greedy_q_policy.hpp"
#include "dqn/greedy_q_policy.hpp"
#include "dqn/lookahead_rule.hpp"
#include "dqn/loop_breaking_q_policy.hpp"
#include "dqn/q_network.hpp"
#include "dqn/replay_buffer.hpp"
#include "dqn/training_loop.hpp"

#endif
