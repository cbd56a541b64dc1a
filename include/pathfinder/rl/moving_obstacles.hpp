// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_MOVING_OBSTACLES_HPP
#define PATHFINDER_RL_MOVING_OBSTACLES_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <unordered_map>
#include <utility>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../core/random.hpp"
#include "../grid/grid.hpp"
#include "fwd.hpp"

namespace pathfinder {

/// How generated moving obstacles move.
enum class obstacle_motion : std::uint8_t {
    /// Each step one of five equally likely choices: up, right, down, left or stay; a move into
    /// a wall or off the map stays.
    random_walk,
    /// Back and forth along a fixed route of 4-adjacent free cells, one cell a step, turning at
    /// its ends.
    patrol,
};

/// The name of a motion as the programs spell it: "random-walk", "patrol".
[[nodiscard]] constexpr const char *obstacle_motion_name(obstacle_motion motion) noexcept {
    return motion == obstacle_motion::patrol ? "patrol" : "random-walk";
}

/// K generated moving obstacles.
struct moving_obstacles_config {
    std::uint32_t count{0};                               ///< K, the number of obstacles.
    obstacle_motion motion{obstacle_motion::random_walk}; ///< How they move.
    /// Seed: obstacle i draws its cell, its route and its walk from rng(derive_seed(seed, i)),
    /// so adding obstacles leaves the others' motion unchanged.
    std::uint64_t seed{0};
    /// Cells of a generated patrol route (at least 2): a shortest 4-connected path from the
    /// obstacle's first cell to a random cell patrol_length - 1 steps away (fewer where the
    /// free space around it is smaller).
    std::int32_t patrol_length{8};
};

/// True when an agent moving from `from` to `to` collides with obstacles moving from `before`
/// to `after` (same order, one cell each) in the same step: it ends the step on an obstacle's
/// cell (entering it, or standing where one arrives) or swaps places with one. An agent may
/// enter a cell an obstacle has just left.
[[nodiscard]] inline bool collides(point from, point to, const std::vector<point> &before,
                                   const std::vector<point> &after) noexcept {
    PATHFINDER_ASSERT(before.size() == after.size(), "obstacle lists of different sizes");
    for (std::size_t i = 0; i < after.size(); ++i) {
        if (after[i] == to || (before[i] == to && after[i] == from)) { return true; }
    }
    return false;
}

/// K obstacles moving on the free cells of a static map, never inside walls, one move per time
/// step, independent of any agent (so their future is a function of the seed alone, which is
/// what the hindsight optimum rests on). Obstacles may share a cell. Generated obstacles start on
/// free cells drawn uniformly, avoiding the cells given to keep clear (an agent's start and
/// goal); explicit routes start on their first cell. Memory: 8 bytes an obstacle plus its route
/// (8 bytes a cell); the map is not kept.
template<typename Cell>
class basic_moving_obstacles {
  public:
    /// No obstacles.
    basic_moving_obstacles() = default;

    /// `config.count` generated obstacles on `map`, none starting on a cell of `keep_clear`.
    /// Preconditions: patrol_length >= 2; when count > 0, the map has a free cell outside
    /// keep_clear.
    basic_moving_obstacles(const basic_grid<Cell> &map, const moving_obstacles_config &config,
                           const std::vector<point> &keep_clear = {})
        : width_{map.width()}, height_{map.height()} {
        PATHFINDER_ASSERT(config.patrol_length >= 2, "patrol routes need at least 2 cells");
        if (config.count == 0) { return; }
        std::vector<cell_id> free;
        for (cell_id c = 0; c < map.size(); ++c) {
            const point p = map.position(c);
            if (map.passable(p) &&
                std::find(keep_clear.begin(), keep_clear.end(), p) == keep_clear.end()) {
                free.push_back(c);
            }
        }
        PATHFINDER_ASSERT(!free.empty(), "no free cell to place an obstacle on");
        if (free.empty()) { return; }
        passable_.assign(map.size(), 0);
        for (cell_id c = 0; c < map.size(); ++c) {
            passable_[c] = map.passable(c) ? 1 : 0;
        }
        for (std::uint32_t i = 0; i < config.count; ++i) {
            obstacle o;
            o.generator = rng{derive_seed(config.seed, i)};
            o.first = map.position(
                free[o.generator.uniform_below(static_cast<std::uint32_t>(free.size()))]);
            if (config.motion == obstacle_motion::patrol) {
                o.route = generate_route(map, o.first, config.patrol_length, o.generator);
            }
            o.walker_seed = o.generator();
            obstacles_.push_back(std::move(o));
        }
        if (config.motion == obstacle_motion::patrol) { passable_.clear(); }
        reset();
    }

    /// Obstacles patrolling the given routes (each a list of 4-adjacent cells; a route of one
    /// cell stands still), starting on their first cells. The map is not read: the caller
    /// checks the routes (valid_route).
    explicit basic_moving_obstacles(const std::vector<std::vector<point>> &routes) {
        for (const auto &route : routes) {
            PATHFINDER_ASSERT(!route.empty(), "an empty patrol route");
            obstacle o;
            o.first = route.front();
            o.route = route;
            obstacles_.push_back(std::move(o));
        }
        reset();
    }

    /// True when `route` is a patrol route on `map`: non-empty, every cell free, consecutive
    /// cells 4-adjacent.
    [[nodiscard]] static bool valid_route(const basic_grid<Cell> &map,
                                          const std::vector<point> &route) noexcept {
        for (std::size_t i = 0; i < route.size(); ++i) {
            if (!map.passable(route[i])) { return false; }
            if (i > 0 &&
                std::abs(route[i].x - route[i - 1].x) + std::abs(route[i].y - route[i - 1].y) !=
                    1) {
                return false;
            }
        }
        return !route.empty();
    }

    /// K.
    [[nodiscard]] std::size_t size() const noexcept { return obstacles_.size(); }
    /// Where the obstacles are now, obstacle i at index i.
    [[nodiscard]] const std::vector<point> &positions() const noexcept { return positions_; }
    /// Where they were one step before (equal to positions() at time 0).
    [[nodiscard]] const std::vector<point> &previous() const noexcept { return previous_; }
    /// Steps since the last reset.
    [[nodiscard]] std::uint64_t time() const noexcept { return time_; }
    /// The route of obstacle i (empty for a random walker).
    [[nodiscard]] const std::vector<point> &route(std::size_t i) const noexcept {
        return obstacles_[i].route;
    }

    /// Back to time 0: every obstacle on its first cell, every walk restarted from its seed.
    void reset() {
        time_ = 0;
        positions_.clear();
        for (obstacle &o : obstacles_) {
            o.walker = rng{o.walker_seed};
            positions_.push_back(o.first);
        }
        previous_ = positions_;
    }

    /// One time step: every obstacle moves (or stays) once.
    void step() {
        previous_ = positions_;
        ++time_;
        for (std::size_t i = 0; i < obstacles_.size(); ++i) {
            obstacle &o = obstacles_[i];
            if (!o.route.empty()) {
                positions_[i] = o.route[patrol_index(o.route.size(), time_)];
                continue;
            }
            constexpr std::int32_t dx[5] = {0, 1, 0, -1, 0};
            constexpr std::int32_t dy[5] = {-1, 0, 1, 0, 0};
            const std::uint32_t d = o.walker.uniform_below(5);
            const point next{positions_[i].x + dx[d], positions_[i].y + dy[d]};
            if (next.x >= 0 && next.y >= 0 && next.x < width_ && next.y < height_ &&
                passable_[static_cast<std::size_t>(next.y) * static_cast<std::size_t>(width_) +
                          static_cast<std::size_t>(next.x)] != 0) {
                positions_[i] = next;
            }
        }
    }

    /// The route index of a patroller at time t on a route of n cells: 0, 1, .., n - 1, n - 2,
    /// .., 0, 1, ... (always 0 for n = 1).
    [[nodiscard]] static constexpr std::size_t patrol_index(std::size_t n,
                                                            std::uint64_t t) noexcept {
        if (n <= 1) { return 0; }
        const std::uint64_t period = 2 * (n - 1);
        const auto phase = static_cast<std::size_t>(t % period);
        return phase < n ? phase : period - phase;
    }

  private:
    struct obstacle {
        point first{};
        std::vector<point> route{};
        rng generator{0};
        std::uint64_t walker_seed{0};
        rng walker{0};
    };

    /// A shortest 4-connected path from `from` to a cell drawn uniformly among the farthest
    /// reached by a breadth-first search of depth length - 1.
    static std::vector<point> generate_route(const basic_grid<Cell> &map, point from,
                                             std::int32_t length, rng &generator) {
        std::unordered_map<cell_id, cell_id> parent;
        std::vector<cell_id> layer{map.id(from)}, next;
        parent.emplace(map.id(from), map.id(from));
        for (std::int32_t depth = 1; depth < length; ++depth) {
            next.clear();
            for (const cell_id c : layer) {
                const point p = map.position(c);
                const point n[4] = {{p.x, p.y - 1}, {p.x + 1, p.y}, {p.x, p.y + 1}, {p.x - 1, p.y}};
                for (const point q : n) {
                    if (map.passable(q) && parent.emplace(map.id(q), c).second) {
                        next.push_back(map.id(q));
                    }
                }
            }
            if (next.empty()) { break; }
            layer.swap(next);
        }
        cell_id at = layer[generator.uniform_below(static_cast<std::uint32_t>(layer.size()))];
        std::vector<point> route{map.position(at)};
        while (at != map.id(from)) {
            at = parent[at];
            route.push_back(map.position(at));
        }
        std::reverse(route.begin(), route.end());
        return route;
    }

    std::int32_t width_{0};
    std::int32_t height_{0};
    std::vector<std::uint8_t> passable_{}; // random walkers' copy of the walls, 1 byte a cell
    std::vector<obstacle> obstacles_{};
    std::vector<point> positions_{};
    std::vector<point> previous_{};
    std::uint64_t time_{0};
};

/// Every obstacle's cell at every time 0..horizon, recorded from a copy of the obstacles reset
/// to time 0: what a planner that knew the future would know. Memory: 12 bytes per obstacle and
/// time step (the cells, and a copy sorted by cell for the lookups).
class obstacle_timeline {
  public:
    /// The positions of `obstacles` (a copy is reset and stepped) at times 0..horizon.
    template<typename Cell>
    obstacle_timeline(const basic_grid<Cell> &map, basic_moving_obstacles<Cell> obstacles,
                      std::uint64_t horizon)
        : width_{map.width()}, count_{obstacles.size()}, horizon_{horizon} {
        obstacles.reset();
        const std::size_t k = count_;
        cells_.reserve(k * static_cast<std::size_t>(horizon + 1));
        for (std::uint64_t t = 0;; ++t) {
            for (const point p : obstacles.positions()) {
                cells_.push_back(map.id(p));
            }
            if (t == horizon) { break; }
            obstacles.step();
        }
        sorted_.resize(cells_.size());
        for (std::uint64_t t = 0; t <= horizon; ++t) {
            const std::size_t base = static_cast<std::size_t>(t) * k;
            for (std::size_t i = 0; i < k; ++i) {
                sorted_[base + i] = {cells_[base + i], static_cast<std::uint32_t>(i)};
            }
            std::sort(sorted_.begin() + static_cast<std::ptrdiff_t>(base),
                      sorted_.begin() + static_cast<std::ptrdiff_t>(base + k));
        }
    }

    /// The last time recorded.
    [[nodiscard]] std::uint64_t horizon() const noexcept { return horizon_; }
    /// K.
    [[nodiscard]] std::size_t obstacles() const noexcept { return count_; }
    /// The cell id (y * width + x) of obstacle i at time t <= horizon.
    [[nodiscard]] cell_id cell(std::size_t i, std::uint64_t t) const noexcept {
        return cells_[static_cast<std::size_t>(t) * count_ + i];
    }
    /// True when some obstacle is on cell `c` at time t <= horizon. O(log K).
    [[nodiscard]] bool occupied(cell_id c, std::uint64_t t) const noexcept {
        const auto [first, last] = range(c, t);
        return first != last;
    }
    /// `collides` for an agent moving from cell `from` at time t to cell `to` at t + 1
    /// (t + 1 <= horizon). O(log K).
    [[nodiscard]] bool collides(cell_id from, cell_id to, std::uint64_t t) const noexcept {
        if (occupied(to, t + 1)) { return true; }
        if (from == to) { return false; }
        const auto [first, last] = range(to, t);
        for (auto it = first; it != last; ++it) {
            if (cell(it->second, t + 1) == from) { return true; }
        }
        return false;
    }
    /// Bytes held.
    [[nodiscard]] std::size_t bytes() const noexcept {
        return cells_.capacity() * sizeof(cell_id) + sorted_.capacity() * sizeof(entry);
    }
    /// Width of the map the cell ids refer to.
    [[nodiscard]] std::int32_t width() const noexcept { return width_; }

  private:
    using entry = std::pair<cell_id, std::uint32_t>; // (cell, obstacle)
    [[nodiscard]] std::pair<std::vector<entry>::const_iterator, std::vector<entry>::const_iterator>
    range(cell_id c, std::uint64_t t) const noexcept {
        const auto base = sorted_.begin() + static_cast<std::ptrdiff_t>(t * count_);
        return std::equal_range(
            base, base + static_cast<std::ptrdiff_t>(count_), entry{c, 0u},
            [](const entry &a, const entry &b) noexcept { return a.first < b.first; });
    }

    std::int32_t width_;
    std::size_t count_;
    std::uint64_t horizon_;
    std::vector<cell_id> cells_{};
    std::vector<entry> sorted_{};
};

/// Moving obstacles on the default one-byte grid.
using moving_obstacles = basic_moving_obstacles<std::uint8_t>;

} // namespace pathfinder

#endif
