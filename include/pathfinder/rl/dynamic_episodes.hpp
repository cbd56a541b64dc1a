// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DYNAMIC_EPISODES_HPP
#define PATHFINDER_RL_DYNAMIC_EPISODES_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../core/random.hpp"
#include "../grid/grid.hpp"
#include "../search/distance_field.hpp"
#include "dynamic_environment.hpp"
#include "fwd.hpp"
#include "hindsight_optimum.hpp"
#include "hybrid_agent.hpp"
#include "local_policies.hpp"
#include "moving_obstacles.hpp"

namespace pathfinder {

/// The agents an episode set compares.
enum class dynamic_agent_kind : std::uint8_t {
    hybrid_astar,     ///< The hybrid agent with the A* local policy.
    hybrid_q,         ///< The hybrid agent with the trained tabular Q-learning local policy.
    replanning_astar, ///< No global plan, A* to the goal every step (the planners' answer).
};

/// The name as the programs spell it: "hybrid-astar", "hybrid-q", "replanning-astar".
[[nodiscard]] constexpr const char *dynamic_agent_name(dynamic_agent_kind kind) noexcept {
    switch (kind) {
    case dynamic_agent_kind::hybrid_astar:
        return "hybrid-astar";
    case dynamic_agent_kind::hybrid_q:
        return "hybrid-q";
    case dynamic_agent_kind::replanning_astar:
        return "replanning-astar";
    }
    return "hybrid-astar";
}

/// One episode of a set: where the agent starts, where it goes, and its obstacles.
struct dynamic_task {
    point start{};                     ///< Start cell.
    point goal{};                      ///< Goal cell.
    moving_obstacles_config obstacles; ///< K, motion and the episode's own seed.
};

/// `count` tasks on `map`: task e draws from rng(derive_seed(seed, e)) a start among the free
/// cells and a goal among the cells at least `min_steps` 4-connected steps from it (the
/// farthest reachable cell when none is that far; redrawn from another start when the start
/// reaches nothing), and its obstacles get `obstacles` with seed derive_seed(seed, e) + 1.
/// Precondition: the map has two 4-adjacent free cells.
template<typename Cell>
[[nodiscard]] std::vector<dynamic_task>
draw_dynamic_tasks(const basic_grid<Cell> &map, std::uint32_t count, std::int32_t min_steps,
                   moving_obstacles_config obstacles, std::uint64_t seed) {
    std::vector<cell_id> free;
    for (cell_id c = 0; c < map.size(); ++c) {
        if (map.passable(c)) { free.push_back(c); }
    }
    std::vector<dynamic_task> tasks;
    if (free.empty()) { return tasks; }
    std::vector<std::int32_t> steps(map.size());
    std::vector<cell_id> frontier(map.size());
    for (std::uint32_t e = 0; e < count; ++e) {
        rng draw{derive_seed(seed, e)};
        for (int attempt = 0; attempt < 1000; ++attempt) {
            const point start =
                map.position(free[draw.uniform_below(static_cast<std::uint32_t>(free.size()))]);
            fill_bfs_distances(map, start, steps.data(), frontier.data());
            std::vector<cell_id> far;
            cell_id farthest = map.id(start);
            for (const cell_id c : free) {
                if (steps[c] >= min_steps) { far.push_back(c); }
                if (steps[c] > steps[farthest]) { farthest = c; }
            }
            if (farthest == map.id(start)) { continue; }
            const cell_id goal =
                far.empty() ? farthest
                            : far[draw.uniform_below(static_cast<std::uint32_t>(far.size()))];
            dynamic_task task{start, map.position(goal), obstacles};
            task.obstacles.seed = derive_seed(seed, e) + 1;
            tasks.push_back(task);
            break;
        }
    }
    return tasks;
}

/// The world of a task: `map` (which must outlive it), its obstacles (kept off the start and
/// the goal) and `world`.
template<typename Cell>
[[nodiscard]] basic_dynamic_environment<Cell>
task_environment(const basic_grid<Cell> &map, const dynamic_task &task,
                 const dynamic_environment_config &world) {
    return basic_dynamic_environment<Cell>{
        map, task.start, task.goal,
        basic_moving_obstacles<Cell>{map, task.obstacles, {task.start, task.goal}}, world};
}

/// Runs `kind` on `env` (one episode, run_dynamic_episode) with the hybrid settings `agent`
/// (the planner is ignored for replanning_astar, which has none). `learned` is the trained
/// Q-learning local policy, required for hybrid_q and used read-only (set_learning(false)).
/// `local_expansions` bounds the A* local policy's search (the replanning agent's is
/// unbounded).
template<typename Cell>
[[nodiscard]] dynamic_episode_result run_dynamic_agent(basic_dynamic_environment<Cell> &env,
                                                       dynamic_agent_kind kind, hybrid_config agent,
                                                       q_local_policy *learned = nullptr,
                                                       std::uint64_t local_expansions = 256) {
    switch (kind) {
    case dynamic_agent_kind::hybrid_q: {
        PATHFINDER_ASSERT(learned != nullptr, "hybrid_q needs the trained local policy");
        basic_hybrid_agent<Cell, q_local_policy> hybrid{env.map(), *learned, agent};
        return run_dynamic_episode(env, hybrid);
    }
    case dynamic_agent_kind::replanning_astar: {
        agent.planner = global_planner::none;
        basic_astar_local_policy<Cell> local{unlimited_expansions};
        basic_hybrid_agent<Cell, basic_astar_local_policy<Cell>> replanner{env.map(), local, agent};
        return run_dynamic_episode(env, replanner);
    }
    case dynamic_agent_kind::hybrid_astar:
    default: {
        basic_astar_local_policy<Cell> local{local_expansions};
        basic_hybrid_agent<Cell, basic_astar_local_policy<Cell>> hybrid{env.map(), local, agent};
        return run_dynamic_episode(env, hybrid);
    }
    }
}

/// What an agent did over an episode set.
struct dynamic_set_summary {
    std::size_t episodes{0};     ///< Episodes run.
    std::size_t successes{0};    ///< Episodes that reached the goal.
    std::size_t collided{0};     ///< Episodes with at least one collision.
    std::uint64_t collisions{0}; ///< Collisions over all episodes.
    std::uint64_t steps{0};      ///< Steps over all episodes.
    /// Over the successful episodes whose hindsight optimum was found: the mean of
    /// steps / optimum - 1 (0 when there are none), and how many.
    double mean_excess{0.0};
    std::size_t excess_episodes{0};    ///< Episodes in mean_excess.
    std::uint64_t global_plans{0};     ///< Global searches finished.
    std::uint64_t stuck_replans{0};    ///< Replans by the stuck rule.
    std::uint64_t sensed_replans{0};   ///< Replans after revealed walls.
    double max_first_plan_micros{0.0}; ///< Slowest begin() (the first global plan).
    decision_time_summary decisions{}; ///< Every decision of every episode.
};

/// Accumulates episodes into a dynamic_set_summary.
class dynamic_set_accumulator {
  public:
    /// Adds one episode and its task's hindsight optimum.
    void add(const dynamic_episode_result &r, const hindsight_result &optimum) {
        ++s_.episodes;
        s_.successes += r.success ? 1 : 0;
        s_.collided += r.collisions > 0 ? 1 : 0;
        s_.collisions += r.collisions;
        s_.steps += r.steps;
        if (r.success && optimum.found && optimum.steps > 0) {
            excess_ += static_cast<double>(r.steps) / static_cast<double>(optimum.steps) - 1.0;
            ++s_.excess_episodes;
        }
        s_.global_plans += r.agent.global_plans;
        s_.stuck_replans += r.agent.stuck_replans;
        s_.sensed_replans += r.agent.sensed_replans;
        s_.max_first_plan_micros = std::max(s_.max_first_plan_micros, r.agent.first_plan_micros);
        micros_.insert(micros_.end(), r.decision_micros.begin(), r.decision_micros.end());
    }
    /// The summary so far.
    [[nodiscard]] dynamic_set_summary summary() const {
        dynamic_set_summary s = s_;
        s.mean_excess =
            s.excess_episodes > 0 ? excess_ / static_cast<double>(s.excess_episodes) : 0.0;
        s.decisions = summarize_decisions(micros_);
        return s;
    }

  private:
    dynamic_set_summary s_{};
    double excess_{0.0};
    std::vector<double> micros_{};
};

} // namespace pathfinder

#endif
