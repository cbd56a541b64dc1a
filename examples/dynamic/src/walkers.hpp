// SPDX-License-Identifier: MIT
// The agents of question 5 that are not the hybrid: a planner that walks its plan and replans
// only when the known static map changes under it (repeated A*, D* Lite; the obstacles are not
// in its plan), and the paper's per-map tabular Q-learning walked greedily. Both have the
// hybrid agent's begin / decide / stats, so run_dynamic_episode times them the same way.
#ifndef PATHFINDER_EXAMPLES_DYNAMIC_WALKERS_HPP
#define PATHFINDER_EXAMPLES_DYNAMIC_WALKERS_HPP

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "pathfinder/core/point.hpp"
#include "pathfinder/grid/grid.hpp"
#include "pathfinder/rl/dynamic_environment.hpp"
#include "pathfinder/rl/hybrid_agent.hpp"
#include "pathfinder/rl/policy.hpp"
#include "pathfinder/rl/q_learning.hpp"
#include "pathfinder/search/unknown_terrain.hpp"

namespace pathfinder::question5 {

/// A 4-connected planner (basic_repeated_astar or basic_dstar_lite_planner) walking its plan on
/// the static map as known: with a sensor (radius >= 1) it sees walls within the radius, tells
/// the planner every change and replans when a revealed wall lies on its path (the rule of
/// search/unknown_terrain.hpp's navigator); with radius 0 it knows the map and plans once. It
/// never looks at the moving obstacles: what "planning alone" does among them.
template<typename Planner>
class planner_walker {
  public:
    /// A walker on `truth` (which must outlive it); the planner is built on the known map with
    /// `options` (its move model must be 4-connected, the agent's moves).
    template<typename Options>
    planner_walker(const grid &truth, std::int32_t radius, Options options)
        : truth_{&truth}, marks_(truth.size(), 0) {
        if (radius > 0) { known_.emplace(truth, sensor{radius}); }
        planner_.emplace(known(), options);
    }
    planner_walker(const planner_walker &) = delete;
    planner_walker &operator=(const planner_walker &) = delete;

    /// The static map as known.
    [[nodiscard]] const grid &known() const noexcept { return known_ ? known_->map() : *truth_; }

    /// A new episode: forgets what was seen, senses at the start, plans.
    void begin(point start, point goal) {
        const auto t0 = std::chrono::steady_clock::now();
        stats_ = hybrid_stats{};
        if (known_) {
            known_->forget();
            (void)known_->sense(start);
        }
        planner_->begin(start, goal);
        plan(start);
        stats_.first_plan_micros =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count();
    }

    /// The next move of the plan (after a replan when the known map changed on it).
    std::uint32_t decide(point at, const std::vector<point> & /*obstacles*/) {
        ++stats_.decisions;
        bool replan = index_ >= path_.size() || path_[index_] != at;
        if (known_) {
            const std::vector<point> &changed = known_->sense(at);
            if (!changed.empty()) {
                planner_->cells_changed(changed);
                for (const point p : changed) {
                    if (marks_[truth_->id(p)] == serial_ && !known().passable(p)) {
                        replan = true;
                        ++stats_.sensed_replans;
                        break;
                    }
                }
            }
        }
        if (replan) { plan(at); }
        if (index_ + 1 >= path_.size()) { return dynamic_action::wait; }
        ++index_;
        return action_towards(at, path_[index_]);
    }

    /// Plans and expansions so far (hybrid_stats: global_plans, global_expanded,
    /// sensed_replans).
    [[nodiscard]] const hybrid_stats &stats() const noexcept { return stats_; }

  private:
    void plan(point from) {
        const search_result &r = planner_->plan(from);
        ++stats_.global_plans;
        stats_.global_expanded += r.expanded;
        stats_.unreachable = !r.found();
        if (++serial_ == 0) { // marks would be ambiguous: clear once every 2^32 plans
            std::fill(marks_.begin(), marks_.end(), 0u);
            serial_ = 1;
        }
        path_.clear();
        index_ = 0;
        if (!r.found()) { return; }
        path_ = r.path;
        for (const point p : path_) {
            marks_[truth_->id(p)] = serial_;
        }
    }

    const grid *truth_;
    std::optional<known_map> known_{};
    std::optional<Planner> planner_{};
    std::vector<std::uint32_t> marks_; // serial_ on the cells of the current plan
    std::uint32_t serial_{0};
    std::vector<point> path_{}; // the plan, the cell it started from first
    std::size_t index_{0};      // the agent's place on it
    hybrid_stats stats_{};
};

/// The paper's agent: the greedy policy of a Q-table learned on one map's static grid (state =
/// cell, y * width + x; the four moves, ids shared with dynamic_action), walked among the
/// obstacles it has never seen. Ties at random from rng(derive_seed(seed, 3)), reseeded at
/// every begin(), so an episode does not depend on the ones before it.
class table_walker {
  public:
    /// Reads `learner` (which must outlive the walker) for a map `width` cells wide.
    table_walker(const q_learning &learner, std::int32_t width, std::uint64_t seed) noexcept
        : learner_{&learner}, width_{width}, seed_{seed}, policy_{learner, seed} {}

    /// A new episode.
    void begin(point /*start*/, point /*goal*/) noexcept {
        stats_ = hybrid_stats{};
        policy_ = greedy_policy<q_learning>{*learner_, seed_};
    }
    /// The greedy action of the agent's cell.
    std::uint32_t decide(point at, const std::vector<point> & /*obstacles*/) noexcept {
        ++stats_.decisions;
        return policy_(static_cast<std::uint32_t>(at.y * width_ + at.x));
    }
    /// Decisions (it plans nothing).
    [[nodiscard]] const hybrid_stats &stats() const noexcept { return stats_; }

  private:
    const q_learning *learner_;
    std::int32_t width_;
    std::uint64_t seed_;
    greedy_policy<q_learning> policy_;
    hybrid_stats stats_{};
};

} // namespace pathfinder::question5

#endif
