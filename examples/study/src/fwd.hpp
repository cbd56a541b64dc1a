// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_FWD_HPP
#define PATHFINDER_STUDY_FWD_HPP

#include <cstdint>

namespace pathfinder::study {

enum class algorithm : std::uint8_t;
enum class epsilon_decay : std::uint8_t;
enum class run_kind : std::uint8_t;
struct study_settings;
struct run_spec;
struct study_plan;
struct shard;
struct study_map;
struct curve_block;
struct run_result;
struct astar_result;
struct policy_snapshot;
struct run_options;
struct study_data;
struct study_summary;
struct study_findings;
struct figure_file;
struct robustness_row;
struct adaptation_row;
struct stop_rule_row;

} // namespace pathfinder::study

#endif
