// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DYNAMIC_ENVIRONMENT_HPP
#define PATHFINDER_RL_DYNAMIC_ENVIRONMENT_HPP

#include <cstdint>
#include <utility>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../grid/grid.hpp"
#include "fwd.hpp"
#include "moving_obstacles.hpp"

namespace pathfinder {

/// What follows a collision with a moving obstacle.
enum class collision_mode : std::uint8_t {
    penalise,  ///< The move happens, the collision is counted and charged; the episode goes on.
    terminate, ///< The collision is counted and the episode ends there, a failure.
};

/// Action ids of the dynamic world: the grid world's four moves (rl/environment.hpp's
/// `action`) and a fifth, waiting in place. A move into a wall or off the map also leaves the
/// agent in place (a bump), so the agent's move set is the four moves and staying.
namespace dynamic_action {
inline constexpr std::uint32_t up = 0;    ///< y - 1.
inline constexpr std::uint32_t right = 1; ///< x + 1.
inline constexpr std::uint32_t down = 2;  ///< y + 1.
inline constexpr std::uint32_t left = 3;  ///< x - 1.
inline constexpr std::uint32_t wait = 4;  ///< Stay in place for one step.
inline constexpr std::uint32_t count = 5; ///< Number of actions.
} // namespace dynamic_action

/// The cell an action leads to from `at` when nothing is in the way (wait: `at`).
[[nodiscard]] constexpr point action_target(point at, std::uint32_t action) noexcept {
    switch (action) {
    case dynamic_action::up:
        return point{at.x, at.y - 1};
    case dynamic_action::right:
        return point{at.x + 1, at.y};
    case dynamic_action::down:
        return point{at.x, at.y + 1};
    case dynamic_action::left:
        return point{at.x - 1, at.y};
    default:
        return at;
    }
}

/// The action that moves from `from` to the 4-adjacent (or equal: wait) cell `to`.
[[nodiscard]] constexpr std::uint32_t action_towards(point from, point to) noexcept {
    return to.y < from.y   ? dynamic_action::up
           : to.x > from.x ? dynamic_action::right
           : to.y > from.y ? dynamic_action::down
           : to.x < from.x ? dynamic_action::left
                           : dynamic_action::wait;
}

/// Everything that defines a dynamic world besides the map and the obstacles.
struct dynamic_environment_config {
    collision_mode on_collision{collision_mode::penalise}; ///< Penalise or end the episode.
    double step_reward{-1.0}; ///< Every step (moves, waits, bumps) but the one into the goal.
    double goal_reward{0.0};  ///< The step into the goal, instead of step_reward.
    double collision_penalty{-10.0}; ///< Added to a step's reward when it collides.
    std::uint32_t max_steps{1000};   ///< Step cap: the episode is truncated there. At least 1.
};

/// What one step of the dynamic world did.
struct dynamic_step_result {
    point agent{};          ///< Where the agent is after the step.
    double reward{0.0};     ///< Reward of the step.
    bool collided{false};   ///< The step collided with an obstacle (see `collides`).
    bool bumped{false};     ///< The move hit a wall or the map edge.
    bool reached{false};    ///< The agent entered the goal (a success unless it collided while
                            ///< collisions terminate).
    bool terminated{false}; ///< The goal was reached or a terminating collision happened.
    bool truncated{false};  ///< The step cap was reached first.

    /// True when the episode is over.
    [[nodiscard]] constexpr bool done() const noexcept { return terminated || truncated; }
};

/// The grid world with K moving obstacles: each step the agent acts (one of the five
/// dynamic_action ids) and every obstacle moves once, at the same time; the step collides when
/// the agent ends it on an obstacle's cell or swaps places with one (`collides`). Collisions are
/// counted (a step counts once whatever the number of obstacles involved) and, by
/// configuration, charged or ending the episode. Entering the goal ends the episode. The map
/// must outlive the environment; the obstacles are its own (reset with it).
template<typename Cell>
class basic_dynamic_environment {
  public:
    /// A world on `map` from `start` to `goal` with `obstacles`. Preconditions: start and goal
    /// free cells; max_steps >= 1.
    basic_dynamic_environment(const basic_grid<Cell> &map, point start, point goal,
                              basic_moving_obstacles<Cell> obstacles,
                              dynamic_environment_config config = {})
        : map_{&map}, start_{start}, goal_{goal}, obstacles_{std::move(obstacles)}, config_{
                                                                                        config} {
        PATHFINDER_ASSERT(map.passable(start) && map.passable(goal),
                          "start and goal must be free cells");
        PATHFINDER_ASSERT(config.max_steps >= 1, "max_steps must be at least 1");
        reset();
    }

    /// Starts an episode: the agent on the start, the obstacles at time 0, counters at 0.
    void reset() {
        obstacles_.reset();
        agent_ = start_;
        steps_ = 0;
        collisions_ = 0;
        done_ = start_ == goal_;
        success_ = done_;
    }

    /// One step with `action` (< dynamic_action::count). Precondition: the episode is not over.
    dynamic_step_result step(std::uint32_t action) {
        PATHFINDER_ASSERT(action < dynamic_action::count, "action out of range");
        PATHFINDER_ASSERT(!done_, "step after the end of the episode");
        dynamic_step_result r;
        const point from = agent_;
        point to = action_target(from, action);
        if (!map_->passable(to)) {
            r.bumped = true;
            to = from;
        }
        obstacles_.step();
        r.collided = collides(from, to, obstacles_.previous(), obstacles_.positions());
        agent_ = to;
        ++steps_;
        r.agent = to;
        r.reached = to == goal_;
        r.reward = r.reached ? config_.goal_reward : config_.step_reward;
        if (r.collided) {
            ++collisions_;
            r.reward += config_.collision_penalty;
        }
        const bool fatal = r.collided && config_.on_collision == collision_mode::terminate;
        r.terminated = r.reached || fatal;
        r.truncated = !r.terminated && steps_ >= config_.max_steps;
        success_ = r.reached && !fatal;
        done_ = r.done();
        return r;
    }

    /// The static map.
    [[nodiscard]] const basic_grid<Cell> &map() const noexcept { return *map_; }
    /// The start cell.
    [[nodiscard]] point start() const noexcept { return start_; }
    /// The goal cell.
    [[nodiscard]] point goal() const noexcept { return goal_; }
    /// The configuration.
    [[nodiscard]] const dynamic_environment_config &config() const noexcept { return config_; }
    /// The obstacles, at the current time.
    [[nodiscard]] const basic_moving_obstacles<Cell> &obstacles() const noexcept {
        return obstacles_;
    }
    /// Where the agent is.
    [[nodiscard]] point agent() const noexcept { return agent_; }
    /// Steps since reset.
    [[nodiscard]] std::uint32_t steps() const noexcept { return steps_; }
    /// Collisions since reset.
    [[nodiscard]] std::uint32_t collisions() const noexcept { return collisions_; }
    /// True when the episode is over.
    [[nodiscard]] bool done() const noexcept { return done_; }
    /// True when the episode ended on the goal (and not by a terminating collision there).
    [[nodiscard]] bool success() const noexcept { return success_; }

  private:
    const basic_grid<Cell> *map_;
    point start_;
    point goal_;
    basic_moving_obstacles<Cell> obstacles_;
    dynamic_environment_config config_;
    point agent_{};
    std::uint32_t steps_{0};
    std::uint32_t collisions_{0};
    bool done_{false};
    bool success_{false};
};

/// The dynamic world on the default one-byte grid.
using dynamic_environment = basic_dynamic_environment<std::uint8_t>;

} // namespace pathfinder

#endif
