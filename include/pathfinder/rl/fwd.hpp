// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_FWD_HPP
#define PATHFINDER_RL_FWD_HPP

#include <cstdint>

namespace pathfinder {

enum class hazard_mode : std::uint8_t;
enum class step_outcome : std::uint8_t;
struct reward_config;
enum class reward_preset : std::uint8_t;
class epsilon_greedy;
template<typename Scalar>
class table_policy;
template<typename Values>
class greedy_policy;
struct environment_config;
struct transition;
struct step_result;
template<typename Cell = std::uint8_t>
class basic_environment;
/// The environment over the default one-byte grid.
using environment = basic_environment<>;

template<typename Scalar = double>
class basic_q_table;
/// A Q-table of doubles.
using q_table = basic_q_table<>;

struct learner_params;
template<typename Scalar = double>
class basic_q_learning;
template<typename Scalar = double>
class basic_sarsa;
template<typename Scalar = double>
class basic_expected_sarsa;
template<typename Scalar = double>
class basic_double_q_learning;
/// Q-learning on doubles (the study's learner).
using q_learning = basic_q_learning<>;
/// SARSA on doubles.
using sarsa = basic_sarsa<>;
/// Expected SARSA on doubles.
using expected_sarsa = basic_expected_sarsa<>;
/// Double Q-learning on doubles.
using double_q_learning = basic_double_q_learning<>;

struct early_stopping;
struct greedy_stopping;
struct greedy_check;
struct censored_count;
enum class stop_reason : std::uint8_t;
struct coverage_result;
struct train_config;
struct episode_record;
struct train_result;
struct greedy_result;

struct value_iteration_config;
struct value_iteration_result;
struct reward_check;
struct execution_config;
struct execution_stats;
class open_loop_policy;
struct environment_optimum_result;
struct adaptation_result;

struct episode_task;
struct multi_map_config;
template<typename Cell = std::uint8_t>
class basic_multi_map_environment;
/// The multi-map environment over one-byte grids.
using multi_map_environment = basic_multi_map_environment<>;

template<typename Scalar = float>
class basic_mlp;
template<typename Scalar = float>
class basic_adam;
/// The float network the DQN uses.
using mlp = basic_mlp<float>;
/// Adam for the float network.
using adam = basic_adam<float>;
struct adam_config;

class replay_buffer;
class observation_encoder;
struct q_network_config;
struct q_network_tag;
class q_network;
struct q_network_weights;
template<typename Scalar>
class basic_conv_front;
/// The float convolutional front the DQN uses.
using conv_front = basic_conv_front<float>;
struct double_dqn_config;
class double_dqn;
struct dqn_cost;
template<typename QSource>
class greedy_q_policy;
template<typename QSource>
class loop_breaking_q_policy;
template<typename Policy>
class epsilon_greedy_q_policy;
class lookahead_rule;
struct dqn_episode;
struct dqn_rollout;
template<typename Behaviour, typename Learner, typename Cell>
class dqn_training_loop;

enum class obstacle_motion : std::uint8_t;
struct moving_obstacles_config;
template<typename Cell = std::uint8_t>
class basic_moving_obstacles;
class obstacle_timeline;
enum class collision_mode : std::uint8_t;
struct dynamic_environment_config;
struct dynamic_step_result;
template<typename Cell = std::uint8_t>
class basic_dynamic_environment;
struct hindsight_result;
enum class global_planner : std::uint8_t;
struct hybrid_config;
struct hybrid_stats;
template<typename Cell>
class local_situation;
template<typename Cell, typename Local>
class basic_hybrid_agent;
struct decision_time_summary;
struct dynamic_episode_result;
template<typename Cell = std::uint8_t>
class basic_astar_local_policy;
struct q_local_learning;
class q_local_policy;
struct q_local_training;
struct q_local_training_result;
enum class dynamic_agent_kind : std::uint8_t;
struct dynamic_task;
struct dynamic_set_summary;
class dynamic_set_accumulator;

struct curriculum_stage;
struct curriculum_config;
struct curriculum_evaluation;
struct curriculum_result;

} // namespace pathfinder

#endif
