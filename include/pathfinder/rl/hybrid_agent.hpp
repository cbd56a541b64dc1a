// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_HYBRID_AGENT_HPP
#define PATHFINDER_RL_HYBRID_AGENT_HPP

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../grid/grid.hpp"
#include "../search/astar.hpp"
#include "../search/jps.hpp"
#include "../search/jps_plus.hpp"
#include "../search/unknown_terrain.hpp"
#include "dynamic_environment.hpp"
#include "fwd.hpp"
#include "hindsight_optimum.hpp"
#include "moving_obstacles.hpp"

namespace pathfinder {

/// The global planner of a hybrid agent.
enum class global_planner : std::uint8_t {
    none,            ///< No global plan: the local policy's target is the goal itself.
    a_star,          ///< 4-connected A* (the agent's own moves: its plan is walkable as it is).
    jump_point,      ///< Jump Point Search, 8-connected; a diagonal step is walked as two moves.
    jump_point_plus, ///< JPS+ (a jump table built from the known map, rebuilt after it changes).
};

/// The planner's name as the programs spell it: "none", "astar", "jps", "jps-plus".
[[nodiscard]] constexpr const char *global_planner_name(global_planner planner) noexcept {
    switch (planner) {
    case global_planner::none:
        return "none";
    case global_planner::a_star:
        return "astar";
    case global_planner::jump_point:
        return "jps";
    case global_planner::jump_point_plus:
        return "jps-plus";
    }
    return "astar";
}

/// How a hybrid agent plans and follows.
struct hybrid_config {
    global_planner planner{global_planner::a_star}; ///< The global planner.
    /// 0: the agent knows the whole static map and sees every obstacle. r >= 1: it knows only
    /// the walls its sensor (Chebyshev radius r, search/unknown_terrain.hpp) has shown, plans
    /// under the free-space assumption, and sees the obstacles within r.
    std::int32_t sensor_radius{0};
    /// The local target is the path cell `lookahead` cells past the furthest path cell reached
    /// (the goal at the end). At least 1.
    std::int32_t lookahead{2};
    /// The stuck rule: when the furthest path cell reached has not advanced for this many
    /// decisions, the agent plans globally again from where it stands. At least 1.
    std::uint32_t stuck_steps{8};
    /// Most global-search expansions in one decision; a longer (re)plan goes on over the next
    /// decisions while the agent follows the old plan. 0: a plan always finishes in the decision
    /// that needs it. The first plan is made in begin(), whole.
    std::uint64_t slice_expansions{512};
};

/// What a hybrid agent did in an episode.
struct hybrid_stats {
    std::uint64_t decisions{0};       ///< decide() calls.
    std::uint64_t global_plans{0};    ///< Global searches finished (the first one included).
    std::uint64_t sensed_replans{0};  ///< Replans because a revealed wall touched the plan.
    std::uint64_t stuck_replans{0};   ///< Replans by the stuck rule.
    std::uint64_t global_expanded{0}; ///< Expansions of every global search.
    double first_plan_micros{0.0};    ///< Time of begin() (the first global plan).
    bool unreachable{false};          ///< The known map has no path to the goal.
};

/// What a local policy sees at one decision: the static map as the agent knows it, the
/// obstacles it sees, where it is, its target (the next waypoint) and the goal. Valid during
/// the decide() call it is passed to.
template<typename Cell>
class local_situation {
  public:
    /// A situation; `stamps` holds `stamp` on the cells where a seen obstacle stands.
    local_situation(const basic_grid<Cell> &map, point agent, point target, point goal,
                    const std::vector<point> &obstacles, const std::uint32_t *stamps,
                    std::uint32_t stamp) noexcept
        : map_{&map}, agent_{agent}, target_{target}, goal_{goal},
          obstacles_{&obstacles}, stamps_{stamps}, stamp_{stamp} {}

    /// The static map as known.
    [[nodiscard]] const basic_grid<Cell> &map() const noexcept { return *map_; }
    /// The agent's cell.
    [[nodiscard]] point agent() const noexcept { return agent_; }
    /// The next waypoint (the goal when there is no plan).
    [[nodiscard]] point target() const noexcept { return target_; }
    /// The goal.
    [[nodiscard]] point goal() const noexcept { return goal_; }
    /// The cells of the obstacles seen (may repeat a cell).
    [[nodiscard]] const std::vector<point> &obstacles() const noexcept { return *obstacles_; }
    /// True when a seen obstacle stands on `p` (false off the map). O(1).
    [[nodiscard]] bool obstacle_at(point p) const noexcept {
        return map_->contains(p) && stamps_[map_->id(p)] == stamp_;
    }
    /// True when `p` is free of walls (as known) and of seen obstacles.
    [[nodiscard]] bool clear(point p) const noexcept {
        return map_->passable(p) && !obstacle_at(p);
    }

  private:
    const basic_grid<Cell> *map_;
    point agent_;
    point target_;
    point goal_;
    const std::vector<point> *obstacles_;
    const std::uint32_t *stamps_;
    std::uint32_t stamp_;
};

/// Fills `out` (window^2 floats, the caller's; nothing is allocated) with the obstacle plane of
/// a situation: 1 where a seen obstacle stands, 0 elsewhere, at build_observation's cell index
/// c = (j + r) * k + (i + r) for the cell (agent.x + i, agent.y + j). With build_observation
/// (rl/observation.hpp) of the known map, the agent and the target as the goal, it is the input
/// of a learned (DQN) local policy. Precondition: window odd and >= 1.
template<typename Cell>
void build_obstacle_plane(const local_situation<Cell> &situation, std::int32_t window,
                          float *out) noexcept {
    PATHFINDER_ASSERT(window >= 1 && window % 2 == 1, "the observation window must be odd");
    const std::int32_t r = (window - 1) / 2;
    std::size_t c = 0;
    const point a = situation.agent();
    for (std::int32_t j = -r; j <= r; ++j) {
        for (std::int32_t i = -r; i <= r; ++i, ++c) {
            out[c] = situation.obstacle_at(point{a.x + i, a.y + j}) ? 1.0f : 0.0f;
        }
    }
}

/// The hybrid agent of the paper's section IX.A: a global path on the static map as known (A*,
/// JPS or JPS+) and a local policy that heads for the next waypoint and steps around what the
/// plan did not know (moving obstacles, walls the sensor reveals). Each decision:
/// 1. sense (sensor_radius >= 1): reveal walls; a revealed wall on the rest of the plan asks
///    for a global replan; tell the local policy which known cells changed;
/// 2. progress: the furthest path cell the agent has stood on (the agent may rejoin the path
///    further on); the stuck rule (hybrid_config::stuck_steps) asks for a replan when it has
///    not advanced;
/// 3. global search: a requested replan starts from the agent's cell, and runs at most
///    slice_expansions expansions a decision; a finished plan is adopted when every cell is
///    still free on the known map (else searched again);
/// 4. target: the first path cell at least `lookahead` past the furthest reached that is not
///    a known wall (the goal without a plan, or when the known map has no path);
/// 5. the local policy's action for that situation.
///
/// The local policy is a type with
///
///     void begin(const basic_grid<Cell> &known, point start, point goal);  // a new episode
///     void cells_changed(const std::vector<point> &cells);  // known cells that changed
///     std::uint32_t decide(const local_situation<Cell> &s);  // a dynamic_action id
///
/// (rl/local_policies.hpp has A* replanning with obstacles blocked and tabular Q-learning over
/// an egocentric state; a learned DQN policy is a third such type). The true map and the
/// local policy must outlive the agent, which is neither copied nor moved (its searchers point
/// into it). Memory: 8 bytes a cell (path marks and obstacle stamps), the known map (1 byte a
/// cell, with a sensor) and the global searcher's state (A*: 16 bytes a cell).
template<typename Cell, typename Local>
class basic_hybrid_agent {
  public:
    /// An agent on `truth` deciding with `local`. Preconditions: lookahead >= 1,
    /// stuck_steps >= 1, sensor_radius >= 0; JPS and JPS+ need a uniform-cost map.
    basic_hybrid_agent(const basic_grid<Cell> &truth, Local &local, hybrid_config config = {})
        : truth_{&truth}, local_{&local}, config_{config}, marks_(truth.size(), 0),
          stamps_(truth.size(), 0) {
        PATHFINDER_ASSERT(config.lookahead >= 1, "lookahead must be at least 1");
        PATHFINDER_ASSERT(config.stuck_steps >= 1, "stuck_steps must be at least 1");
        PATHFINDER_ASSERT(config.sensor_radius >= 0, "sensor radius must be >= 0");
        if (config.sensor_radius > 0) { known_.emplace(truth, sensor{config.sensor_radius}); }
        const basic_grid<Cell> &map = known();
        const std::uint64_t limit =
            config.slice_expansions == 0 ? unlimited_expansions : config.slice_expansions;
        switch (config.planner) {
        case global_planner::none:
            break;
        case global_planner::a_star: {
            search_options options;
            options.moves.connectivity = connectivity::four;
            options.expansion_limit = limit;
            astar_.emplace(map, options);
            break;
        }
        case global_planner::jump_point:
            jps_.emplace(map, jps_options{true, limit});
            break;
        case global_planner::jump_point_plus: {
            jps_plus_options options;
            options.expand_path = true;
            options.expansion_limit = limit;
            jps_plus_.emplace(map, options);
            break;
        }
        }
    }
    basic_hybrid_agent(const basic_hybrid_agent &) = delete;
    basic_hybrid_agent &operator=(const basic_hybrid_agent &) = delete;

    /// The static map as the agent knows it.
    [[nodiscard]] const basic_grid<Cell> &known() const noexcept {
        return known_ ? known_->map() : *truth_;
    }
    /// The configuration.
    [[nodiscard]] const hybrid_config &config() const noexcept { return config_; }
    /// What the agent did since begin().
    [[nodiscard]] const hybrid_stats &stats() const noexcept { return stats_; }
    /// The current global path (empty without one), its start first.
    [[nodiscard]] const std::vector<point> &path() const noexcept { return path_; }

    /// A new episode from `start` to `goal`: forgets what the sensor showed, senses at the
    /// start and makes the first global plan (whole, timed in stats().first_plan_micros).
    void begin(point start, point goal) {
        const auto t0 = clock::now();
        goal_ = goal;
        stats_ = hybrid_stats{};
        clear_path();
        searching_ = false;
        if (known_) {
            known_->forget();
            (void)known_->sense(start);
        }
        local_->begin(known(), start, goal);
        if (config_.planner != global_planner::none) {
            start_search(start);
            while (searching_) {
                advance_search(unlimited_expansions);
            }
        }
        stats_.first_plan_micros = micros_since(t0);
    }

    /// One decision for an agent on `at` with the obstacles on `obstacles` (all of them: the
    /// agent keeps those its sensor sees). Returns a dynamic_action id.
    std::uint32_t decide(point at, const std::vector<point> &obstacles) {
        ++stats_.decisions;
        if (known_) {
            const std::vector<point> &changed = known_->sense(at);
            if (!changed.empty()) {
                local_->cells_changed(changed);
                for (const point p : changed) {
                    const std::uint32_t mark = marks_[truth_->id(p)];
                    if (mark != 0 && mark - 1 >= reached_ && !known().passable(p)) {
                        replan_ = true;
                        ++stats_.sensed_replans;
                        break;
                    }
                }
            }
        }
        if (!path_.empty()) {
            const std::uint32_t mark = marks_[truth_->id(at)];
            if (mark != 0 && mark - 1 > reached_) {
                reached_ = mark - 1;
                since_progress_ = 0;
            } else if (++since_progress_ >= config_.stuck_steps && !searching_ && !replan_) {
                replan_ = true;
                since_progress_ = 0;
                ++stats_.stuck_replans;
            }
        }
        if (config_.planner != global_planner::none) {
            if (replan_ && !searching_) { start_search(at); }
            if (searching_) {
                advance_search(config_.slice_expansions == 0 ? unlimited_expansions
                                                             : config_.slice_expansions);
            }
        }
        // The obstacles seen, stamped for O(1) lookups.
        if (++stamp_ == 0) {
            std::fill(stamps_.begin(), stamps_.end(), 0u);
            stamp_ = 1;
        }
        seen_.clear();
        const std::int32_t r = config_.sensor_radius;
        for (const point o : obstacles) {
            if (r == 0 || (std::abs(o.x - at.x) <= r && std::abs(o.y - at.y) <= r)) {
                seen_.push_back(o);
                stamps_[truth_->id(o)] = stamp_;
            }
        }
        const local_situation<Cell> situation{known(),        at,    target(), goal_, seen_,
                                              stamps_.data(), stamp_};
        return local_->decide(situation);
    }

  private:
    using clock = std::chrono::steady_clock;
    [[nodiscard]] static double micros_since(clock::time_point t0) noexcept {
        return std::chrono::duration<double, std::micro>(clock::now() - t0).count();
    }

    /// The waypoint: see the class comment, step 4.
    [[nodiscard]] point target() const noexcept {
        if (path_.empty()) { return goal_; }
        std::size_t i = std::min<std::size_t>(
            reached_ + static_cast<std::size_t>(config_.lookahead), path_.size() - 1);
        while (i + 1 < path_.size() && !known().passable(path_[i])) {
            ++i;
        }
        return path_[i];
    }

    void start_search(point from) {
        replan_ = false;
        searching_ = true;
        const search_result &r = astar_ ? astar_->find_path(from, goal_)
                                 : jps_ ? jps_->find_path(from, goal_)
                                        : jps_plus_->find_path(from, goal_);
        finish_if_done(r);
    }

    void advance_search(std::uint64_t budget) {
        const search_result &r = astar_ ? astar_->resume(budget)
                                 : jps_ ? jps_->resume(budget)
                                        : jps_plus_->resume(budget);
        finish_if_done(r);
    }

    /// Expansions are counted when a search ends (resume() reports the running total).
    void finish_if_done(const search_result &r) {
        if (r.status == search_status::limit_reached) { return; }
        searching_ = false;
        stats_.global_expanded += r.expanded;
        ++stats_.global_plans;
        if (!r.found()) {
            stats_.unreachable = true;
            clear_path();
            return;
        }
        stats_.unreachable = false;
        for (const point p : r.path) {
            if (!known().passable(p)) { // the map changed under a sliced search
                replan_ = true;
                return;
            }
        }
        adopt(r.path);
    }

    void clear_path() {
        for (const point p : path_) {
            marks_[truth_->id(p)] = 0;
        }
        path_.clear();
        reached_ = 0;
        since_progress_ = 0;
    }

    void adopt(const std::vector<point> &path) {
        clear_path();
        path_ = path;
        for (std::size_t i = 0; i < path_.size(); ++i) {
            marks_[truth_->id(path_[i])] = static_cast<std::uint32_t>(i + 1);
        }
    }

    const basic_grid<Cell> *truth_;
    Local *local_;
    hybrid_config config_;
    std::optional<basic_known_map<Cell>> known_{};
    std::optional<basic_astar<Cell>> astar_{};
    std::optional<basic_jps<Cell>> jps_{};
    std::optional<basic_jps_plus<Cell>> jps_plus_{};
    std::vector<std::uint32_t> marks_;  // path index + 1 on the cells of the current path
    std::vector<std::uint32_t> stamps_; // stamp_ where a seen obstacle stands
    std::uint32_t stamp_{0};
    std::vector<point> seen_{};
    std::vector<point> path_{};
    std::size_t reached_{0};
    std::uint32_t since_progress_{0};
    bool replan_{false};
    bool searching_{false};
    point goal_{};
    hybrid_stats stats_{};
};

/// The median, 99th percentile and largest of a set of decision times (nearest rank: the
/// value at rank ceil(q n) of the sorted times; 0 for an empty set).
struct decision_time_summary {
    double median_micros{0.0}; ///< 50th percentile.
    double p99_micros{0.0};    ///< 99th percentile.
    double max_micros{0.0};    ///< Largest.
    std::size_t decisions{0};  ///< How many.
};

/// The summary of `micros` (copied and sorted).
[[nodiscard]] inline decision_time_summary summarize_decisions(std::vector<double> micros) {
    decision_time_summary s;
    s.decisions = micros.size();
    if (micros.empty()) { return s; }
    std::sort(micros.begin(), micros.end());
    const auto rank = [&micros](double q) {
        const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(micros.size())));
        return micros[std::max<std::size_t>(k, 1) - 1];
    };
    s.median_micros = rank(0.5);
    s.p99_micros = rank(0.99);
    s.max_micros = micros.back();
    return s;
}

/// What one episode of an agent in a dynamic world did.
struct dynamic_episode_result {
    bool success{false};         ///< Reached the goal (and not by a terminating collision).
    bool truncated{false};       ///< Stopped by the step cap.
    std::uint32_t steps{0};      ///< Steps taken.
    std::uint32_t collisions{0}; ///< Steps that collided.
    std::vector<point> walk{};   ///< The agent's cell at times 0..steps.
    std::vector<double> decision_micros{}; ///< Each decide() call's time.
    hybrid_stats agent{};                  ///< The agent's own counts (begin()'s time among them).
};

/// Runs one episode of `agent` (a basic_hybrid_agent, or any type with its begin, decide and
/// stats) in `env` (reset first): begin(start, goal), then decide / step until the episode
/// ends. Every decision is timed (steady_clock).
template<typename Cell, typename Agent>
[[nodiscard]] dynamic_episode_result run_dynamic_episode(basic_dynamic_environment<Cell> &env,
                                                         Agent &agent) {
    using clock = std::chrono::steady_clock;
    env.reset();
    dynamic_episode_result result;
    result.walk.push_back(env.agent());
    agent.begin(env.start(), env.goal());
    result.decision_micros.reserve(env.config().max_steps);
    while (!env.done()) {
        const auto t0 = clock::now();
        const std::uint32_t action = agent.decide(env.agent(), env.obstacles().positions());
        result.decision_micros.push_back(
            std::chrono::duration<double, std::micro>(clock::now() - t0).count());
        const dynamic_step_result step = env.step(action);
        result.walk.push_back(step.agent);
        result.truncated = step.truncated;
    }
    result.success = env.success();
    result.steps = env.steps();
    result.collisions = env.collisions();
    result.agent = agent.stats();
    return result;
}

/// The hindsight optimum of an episode of `env`: hindsight_optimum over the obstacles' cells at
/// times 0..max_steps (a copy of env's obstacles, reset). Walks longer than the step cap count
/// as no walk.
template<typename Cell>
[[nodiscard]] hindsight_result hindsight_optimum(const basic_dynamic_environment<Cell> &env) {
    const obstacle_timeline timeline{env.map(), env.obstacles(), env.config().max_steps};
    return hindsight_optimum(env.map(), env.start(), env.goal(), timeline);
}

} // namespace pathfinder

#endif
