// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_MULTI_MAP_ENVIRONMENT_HPP
#define PATHFINDER_RL_MULTI_MAP_ENVIRONMENT_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../core/random.hpp"
#include "../grid/grid.hpp"
#include "../search/distance_field.hpp"
#include "environment.hpp"
#include "fwd.hpp"
#include "observation.hpp"

namespace pathfinder {

/// One episode's task: a map of the set, a start and a goal, and the fewest steps between them.
struct episode_task {
    std::size_t map{0}; ///< Index into the environment's map set.
    point start{};      ///< Start cell.
    point goal{};       ///< Goal cell.
    std::int32_t optimal_steps{
        0}; ///< BFS distance from start to goal (the optimal episode length).
};

/// Settings of a multi_map_environment.
struct multi_map_config {
    /// Rewards: hazards always terminate here. The defaults are for the DQN: goal +1, step
    /// -0.01, a bump -0.05 (a wasted move: the step plus an extra -0.04), hazard -1.
    reward_config rewards{1.0, -0.01, -0.04, -1.0, hazard_mode::terminate, 0.0};
    std::uint32_t max_steps{200}; ///< Step cap: an episode that reaches it is truncated.
    std::int32_t min_distance{1}; ///< Fewest steps between a drawn start and goal.
    std::int32_t window{default_observation_window}; ///< Side k of the observation window.
    /// Channels of the observations: standard (3 k^2 + 4 floats), with the agent's visit plane
    /// (4 k^2 + 4; see build_visit_plane), or with the visit plane and four lookahead values
    /// (4 k^2 + 8, k >= 3; see build_lookahead_values).
    observation_layout layout{observation_layout::standard};
    /// Potential-based shaping (Ng, Harada and Russell 1999) with the potential
    /// phi(s) = -shaping * |s - goal|_1 (the Manhattan distance, which the agent can compute
    /// from its observation): every move adds shaping_gamma * phi(s') - phi(s) to its reward
    /// (about +shaping towards the goal, -shaping away from it). With shaping_gamma equal to the
    /// agent's discount the optimal policies are unchanged. 0 switches it off.
    double shaping{0.0};
    double shaping_gamma{0.99}; ///< The discount the shaping term uses (set it to the agent's).
};

namespace detail {

/// draw_pair's working storage: a BFS field and its queue over a map's padded layout (see
/// basic_grid::padded_index), sized once for the largest map so a draw allocates nothing.
struct pair_draw_scratch {
    std::vector<std::int32_t> steps;     ///< BFS steps by padded index, -1 where unreached.
    std::vector<std::uint32_t> frontier; ///< The BFS queue, padded indices.

    /// Room for maps of up to `padded_cells` padded cells.
    void reserve(std::size_t padded_cells) {
        steps.resize(std::max(steps.size(), padded_cells));
        frontier.resize(std::max(frontier.size(), padded_cells));
    }
};

/// The `n`-th passable cell of `map` in cell-id order. Precondition: n < the passable count.
template<typename Cell>
[[nodiscard]] point nth_passable(const basic_grid<Cell> &map, std::uint32_t n) noexcept {
    for (std::int32_t y = 0; y < map.height(); ++y) {
        const Cell *row = map.padded_data() + map.padded_index(0, y);
        for (std::int32_t x = 0; x < map.width(); ++x) {
            // Branch-free but for the one exit: walls are too irregular to predict.
            const bool open = row[x] != basic_grid<Cell>::blocked;
            if (open & (n == 0)) { return {x, y}; }
            n -= static_cast<std::uint32_t>(open);
        }
    }
    PATHFINDER_ASSERT(false, "nth_passable: n is not below the passable count");
    return {};
}

/// 4-connected BFS steps from the passable `source` into scratch.steps by padded index (the
/// distances bfs_distances gives): the padded layout's blocked border stands in for bounds
/// checks. Precondition: scratch reserved for map.padded_size().
template<typename Cell>
void padded_bfs_steps(const basic_grid<Cell> &map, point source,
                      pair_draw_scratch &scratch) noexcept {
    std::int32_t *steps = scratch.steps.data();
    std::uint32_t *frontier = scratch.frontier.data();
    std::fill(steps, steps + map.padded_size(), std::int32_t{-1});
    const Cell *cells = map.padded_data();
    const auto stride = static_cast<std::uint32_t>(map.padded_width());
    const auto origin = static_cast<std::uint32_t>(map.padded_index(source.x, source.y));
    steps[origin] = 0;
    frontier[0] = origin;
    std::size_t tail = 1;
    for (std::size_t head = 0; head < tail; ++head) {
        const std::uint32_t current = frontier[head];
        const std::int32_t next_steps = steps[current] + 1;
        const std::uint32_t neighbours[4] = {current - stride, current + 1, current + stride,
                                             current - 1};
        for (const std::uint32_t next : neighbours) {
            // Branch-free (a select and a conditional count): which neighbours are new is as
            // irregular as the walls, and mispredicted branches were most of a draw's time.
            const bool fresh = (cells[next] != basic_grid<Cell>::blocked) & (steps[next] < 0);
            steps[next] = fresh ? next_steps : steps[next];
            frontier[tail] = next;
            tail += static_cast<std::size_t>(fresh);
        }
    }
}

/// Draws a start and a goal on `map`: the start uniform over the passable cells, the goal
/// uniform over the cells at BFS distance >= min_distance from it (each in cell-id order). Up
/// to 64 starts are tried; then the farthest reachable pair seen is used. Returns false when
/// the map has fewer than two connected passable cells. `passable` is map.passable_count();
/// `scratch` must be reserved for map.padded_size(); nothing is allocated.
template<typename Cell>
bool draw_pair(const basic_grid<Cell> &map, std::int32_t min_distance, rng &generator,
               episode_task &task, std::size_t passable, pair_draw_scratch &scratch) noexcept {
    if (passable < 2) { return false; }
    episode_task best{task.map, {}, {}, 0};
    const std::int32_t *steps = scratch.steps.data();
    // Cell (x, y)'s steps, or -1: rows of the padded field, read in cell-id order.
    const auto row_of = [&](std::int32_t y) noexcept { return steps + map.padded_index(0, y); };
    for (int attempt = 0; attempt < 64; ++attempt) {
        const point start =
            nth_passable(map, generator.uniform_below(static_cast<std::uint32_t>(passable)));
        padded_bfs_steps(map, start, scratch);
        std::uint32_t candidates = 0;
        for (std::int32_t y = 0; y < map.height(); ++y) {
            const std::int32_t *row = row_of(y);
            for (std::int32_t x = 0; x < map.width(); ++x) {
                candidates += static_cast<std::uint32_t>((row[x] >= min_distance) & (row[x] > 0));
                if (row[x] > best.optimal_steps) {
                    best = episode_task{task.map, start, point{x, y}, row[x]};
                }
            }
        }
        if (candidates == 0) { continue; }
        std::uint32_t pick = generator.uniform_below(candidates);
        for (std::int32_t y = 0; y < map.height(); ++y) {
            const std::int32_t *row = row_of(y);
            for (std::int32_t x = 0; x < map.width(); ++x) {
                const bool candidate = (row[x] >= min_distance) & (row[x] > 0);
                if (candidate & (pick == 0)) {
                    task = episode_task{task.map, start, point{x, y}, row[x]};
                    return true;
                }
                pick -= static_cast<std::uint32_t>(candidate);
            }
        }
    }
    if (best.optimal_steps == 0) { return false; }
    task = best;
    return true;
}

/// draw_pair with storage of its own (for one-off draws).
template<typename Cell>
bool draw_pair(const basic_grid<Cell> &map, std::int32_t min_distance, rng &generator,
               episode_task &task) {
    pair_draw_scratch scratch;
    scratch.reserve(map.padded_size());
    return draw_pair(map, min_distance, generator, task, map.passable_count(), scratch);
}

} // namespace detail

/// `count` episode tasks on `maps`, each on a map drawn uniformly, with a start and goal pair
/// at least `min_distance` apart and connected (see multi_map_environment::reset), all drawn
/// from rng(seed): the fixed evaluation episodes of a study. Maps where no pair exists are
/// skipped. Precondition: some map has two connected passable cells.
template<typename Cell>
[[nodiscard]] std::vector<episode_task> draw_tasks(const std::vector<basic_grid<Cell>> &maps,
                                                   std::size_t count, std::int32_t min_distance,
                                                   std::uint64_t seed) {
    rng generator{seed};
    std::vector<episode_task> tasks;
    std::vector<std::size_t> passable;
    detail::pair_draw_scratch scratch;
    for (const basic_grid<Cell> &map : maps) {
        passable.push_back(map.passable_count());
        scratch.reserve(map.padded_size());
    }
    std::size_t failures = 0;
    while (tasks.size() < count && failures < 64 * count + 64) {
        episode_task task;
        task.map = generator.uniform_below(static_cast<std::uint32_t>(maps.size()));
        if (detail::draw_pair(maps[task.map], min_distance, generator, task, passable[task.map],
                              scratch)) {
            tasks.push_back(task);
        } else {
            ++failures;
        }
    }
    return tasks;
}

/// A grid world over a set of maps, for agents that learn from observations rather than cell
/// ids: each `reset` draws a map uniformly from the set and a connected start and goal pair at
/// least config.min_distance steps apart (BFS), so one agent trains across maps. Actions are the
/// tabular environment's (0 up, 1 right, 2 down, 3 left), moves deterministic; a move into a
/// wall or off the map bumps (the agent stays), entering the goal or a hazard terminates,
/// reaching max_steps otherwise truncates (step_result::terminated vs truncated, as in
/// basic_environment). Observations are build_observation's layout (config.layout). The
/// environment keeps the episode's trail, a visit count per cell (the start counts once, every
/// step adds one to the cell it ends on, saturating at 255), and the working storage of the
/// resets' draws (a BFS field and queue, 8 bytes a cell) and the current map's wall_image (4
/// bytes a cell of the map padded by the window's radius), all sized once at construction for
/// the largest map, so steps, observations and resets allocate nothing.
template<typename Cell>
class basic_multi_map_environment {
  public:
    /// The map type.
    using grid_type = basic_grid<Cell>;

    /// An environment over `maps` (copied). Preconditions: at least one map with two connected
    /// passable cells; config.max_steps >= 1; config.window odd (and >= 3 for the lookahead
    /// layout).
    basic_multi_map_environment(std::vector<grid_type> maps, multi_map_config config = {})
        : maps_{std::move(maps)}, config_{config} {
        PATHFINDER_ASSERT(!maps_.empty(), "the map set is empty");
        std::size_t cells = 0;
        std::int32_t width = 0;
        std::int32_t height = 0;
        for (const grid_type &m : maps_) {
            cells = std::max(cells, static_cast<std::size_t>(m.size()));
            width = std::max(width, m.width());
            height = std::max(height, m.height());
            passable_.push_back(m.passable_count());
            scratch_.reserve(m.padded_size());
        }
        walls_.reserve(width, height, (config_.window - 1) / 2);
        visits_.assign(cells, 0);
        PATHFINDER_ASSERT(config_.max_steps >= 1, "max_steps must be at least 1");
        PATHFINDER_ASSERT(config_.window >= 1 && config_.window % 2 == 1, "the window must be odd");
        PATHFINDER_ASSERT(config_.layout != observation_layout::lookahead || config_.window >= 3,
                          "the lookahead layout needs a window of at least 3");
    }

    /// The map set.
    [[nodiscard]] const std::vector<grid_type> &maps() const noexcept { return maps_; }
    /// The settings.
    [[nodiscard]] const multi_map_config &config() const noexcept { return config_; }
    /// Floats per observation.
    [[nodiscard]] std::size_t observation_width() const noexcept {
        return observation_size(config_.window, config_.layout);
    }
    /// The current episode's task.
    [[nodiscard]] const episode_task &task() const noexcept { return task_; }
    /// The current map.
    [[nodiscard]] const grid_type &map() const noexcept { return maps_[task_.map]; }
    /// The agent's cell.
    [[nodiscard]] point position() const noexcept { return agent_; }
    /// Steps since the last reset.
    [[nodiscard]] std::uint32_t steps() const noexcept { return steps_; }
    /// Steps of this episode that ended on `p` (the start counts as one), saturating at 255; 0
    /// off the map.
    [[nodiscard]] std::uint32_t visits(point p) const noexcept {
        return map().contains(p) ? visits_[static_cast<std::size_t>(map().id(p))] : 0u;
    }
    /// The visit counts of the current map by cell id (see visits).
    [[nodiscard]] const std::uint8_t *visit_counts() const noexcept { return visits_.data(); }

    /// Starts an episode on a map drawn from `generator` with a start and goal drawn as in
    /// draw_tasks. Maps without a valid pair are redrawn. Allocates nothing.
    void reset(rng &generator) noexcept {
        for (;;) {
            task_.map = generator.uniform_below(static_cast<std::uint32_t>(maps_.size()));
            if (detail::draw_pair(maps_[task_.map], config_.min_distance, generator, task_,
                                  passable_[task_.map], scratch_)) {
                break;
            }
        }
        begin_episode();
    }
    /// Starts the episode `task` (a fixed evaluation episode). Precondition: its cells passable.
    void reset(const episode_task &task) noexcept {
        PATHFINDER_ASSERT(task.map < maps_.size(), "task map out of range");
        task_ = task;
        begin_episode();
    }

    /// Writes the current observation into `out` (observation_width() floats). Allocates nothing.
    void observe(float *out) const noexcept {
        build_observation(map(), walls_, agent_, task_.goal, config_.window, config_.layout,
                          visits_.data(), out);
    }

    /// Takes `a` (0 up, 1 right, 2 down, 3 left). Allocates nothing.
    step_result step(std::uint32_t a) noexcept {
        PATHFINDER_ASSERT(a < action::count, "action out of range");
        constexpr std::int32_t dx[4] = {0, 1, 0, -1};
        constexpr std::int32_t dy[4] = {-1, 0, 1, 0};
        const grid_type &m = map();
        const reward_config &r = config_.rewards;
        const point next{agent_.x + dx[a], agent_.y + dy[a]};
        const point before = agent_;
        step_result result;
        result.action = a;
        ++steps_;
        if (!m.contains(next) || !m.passable(next)) {
            result.reward = r.bump();
            result.outcome = step_outcome::bumped;
        } else {
            agent_ = next;
            const double terrain = -r.terrain_weight * (static_cast<double>(m.cost(next)) - 1.0);
            if (next == task_.goal) {
                result.reward = r.goal + terrain;
                result.outcome = step_outcome::goal;
                result.terminated = true;
            } else if (m.hazard(next)) {
                result.reward = r.hazard + terrain;
                result.outcome = step_outcome::hazard;
                result.terminated = true;
            } else {
                result.reward = r.step + terrain;
                result.outcome = step_outcome::moved;
            }
        }
        if (config_.shaping != 0.0) {
            result.reward += config_.shaping * (goal_distance(before) -
                                                config_.shaping_gamma * goal_distance(agent_));
        }
        result.state = static_cast<std::uint32_t>(m.id(agent_));
        std::uint8_t &count = visits_[result.state];
        count = count == 255 ? count : static_cast<std::uint8_t>(count + 1);
        result.truncated = !result.terminated && steps_ >= config_.max_steps;
        return result;
    }

  private:
    /// Puts the agent on the task's start with a fresh trail (the start visited once).
    void begin_episode() noexcept {
        if (walls_of_ != task_.map) { // within the room reserved at construction
            walls_.assign(map(), (config_.window - 1) / 2);
            walls_of_ = task_.map;
        }
        agent_ = task_.start;
        steps_ = 0;
        std::fill(visits_.begin(), visits_.begin() + static_cast<std::ptrdiff_t>(map().size()),
                  std::uint8_t{0});
        visits_[static_cast<std::size_t>(map().id(agent_))] = 1;
    }

    /// d(p, goal) of the shaping potential: the Manhattan distance.
    [[nodiscard]] double goal_distance(point p) const noexcept {
        return static_cast<double>(std::abs(p.x - task_.goal.x) + std::abs(p.y - task_.goal.y));
    }

    std::vector<grid_type> maps_;
    multi_map_config config_;
    episode_task task_{};
    point agent_{};
    std::uint32_t steps_{0};
    std::vector<std::uint8_t> visits_{};
    std::vector<std::size_t> passable_{}; // passable cells of each map, for draw_pair
    detail::pair_draw_scratch scratch_{}; // draw_pair's BFS, sized for the largest map
    wall_image walls_{};                  // the current map's wall plane, for observe
    std::size_t walls_of_{static_cast<std::size_t>(-1)}; // the map walls_ shows
};

/// The multi-map environment over one-byte grids.
using multi_map_environment = basic_multi_map_environment<>;

} // namespace pathfinder

#endif
