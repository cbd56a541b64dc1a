// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_HINDSIGHT_OPTIMUM_HPP
#define PATHFINDER_RL_HINDSIGHT_OPTIMUM_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "../core/point.hpp"
#include "../grid/grid.hpp"
#include "../search/distance_field.hpp"
#include "fwd.hpp"
#include "moving_obstacles.hpp"

namespace pathfinder {

/// The fewest steps from a start to a goal through a world of moving obstacles whose every
/// future position is known (the reference the dynamic-world agents are measured against).
struct hindsight_result {
    bool found{false};         ///< A collision-free walk reaches the goal within the horizon.
    std::int64_t steps{-1};    ///< Its steps (moves and waits), -1 when not found.
    std::vector<point> path{}; ///< The agent's cell at times 0..steps (waits repeat a cell).
    std::uint64_t expanded{0}; ///< Space-time states expanded.
    bool limit_reached{false}; ///< The search stopped at max_expanded without an answer.
};

/// Space-time A*: a search over (cell, time) states, knowing the obstacles' cells at every time
/// (`timeline`), for the fewest steps from `start` at time 0 to `goal` without a collision. The
/// agent's move set is the dynamic world's: the four moves and waiting (a bump stays, as a wait
/// does), each a step of cost 1; a step from (c, t) to (c', t + 1) is allowed when c' is free and
/// the step does not collide (obstacle_timeline::collides, the environment's rule). The
/// heuristic is `goal_steps`, the 4-connected step distance to the goal on the static map
/// (bfs_distances from the goal), which is exact without obstacles and consistent (a step changes
/// it by at most 1 and costs 1), so the first goal state expanded is optimal; ties on f go to the
/// larger time. Walks longer than timeline.horizon() are not considered. Memory: 16 bytes per
/// generated state (the parent map) plus the open list; at most `max_expanded` expansions.
template<typename Cell>
[[nodiscard]] hindsight_result
hindsight_optimum(const basic_grid<Cell> &map, point start, point goal,
                  const obstacle_timeline &timeline, const std::vector<std::int32_t> &goal_steps,
                  std::uint64_t max_expanded = std::uint64_t{1} << 24) {
    hindsight_result result;
    if (!map.passable(start) || !map.passable(goal) || goal_steps[map.id(start)] < 0) {
        return result;
    }
    const std::uint64_t cells = map.size();
    const auto key = [cells](cell_id c, std::uint64_t t) noexcept { return t * cells + c; };
    // (f, -t, key): the smallest f first, then the larger t.
    using entry = std::tuple<std::int64_t, std::int64_t, std::uint64_t>;
    std::priority_queue<entry, std::vector<entry>, std::greater<>> open;
    std::unordered_map<std::uint64_t, std::uint64_t> parent; // generated state -> its parent
    const cell_id s = map.id(start);
    const cell_id g = map.id(goal);
    parent.emplace(key(s, 0), key(s, 0));
    open.emplace(goal_steps[s], 0, key(s, 0));
    std::unordered_set<std::uint64_t> closed;
    while (!open.empty()) {
        const auto [f, minus_t, k] = open.top();
        open.pop();
        (void)f;
        if (!closed.insert(k).second) { continue; }
        const auto t = static_cast<std::uint64_t>(-minus_t);
        const auto c = static_cast<cell_id>(k % cells);
        if (c == g) {
            result.found = true;
            result.steps = static_cast<std::int64_t>(t);
            result.path.resize(static_cast<std::size_t>(t) + 1);
            for (std::uint64_t at = k;; at = parent[at]) {
                result.path[static_cast<std::size_t>(at / cells)] =
                    map.position(static_cast<cell_id>(at % cells));
                if (at / cells == 0) { break; }
            }
            return result;
        }
        if (++result.expanded > max_expanded) {
            result.limit_reached = true;
            return result;
        }
        if (t >= timeline.horizon()) { continue; }
        const point p = map.position(c);
        const point next[5] = {p, {p.x, p.y - 1}, {p.x + 1, p.y}, {p.x, p.y + 1}, {p.x - 1, p.y}};
        for (const point q : next) {
            if (!map.passable(q)) { continue; }
            const cell_id n = map.id(q);
            if (goal_steps[n] < 0 || timeline.collides(c, n, t)) { continue; }
            const std::uint64_t nk = key(n, t + 1);
            if (!parent.emplace(nk, k).second) { continue; } // reached before at the same time
            open.emplace(static_cast<std::int64_t>(t + 1) + goal_steps[n],
                         -static_cast<std::int64_t>(t + 1), nk);
        }
    }
    return result;
}

/// hindsight_optimum with the step distances computed here (bfs_distances from the goal,
/// 4 bytes a cell).
template<typename Cell>
[[nodiscard]] hindsight_result hindsight_optimum(const basic_grid<Cell> &map, point start,
                                                 point goal, const obstacle_timeline &timeline) {
    if (!map.passable(goal)) { return hindsight_result{}; }
    return hindsight_optimum(map, start, goal, timeline, bfs_distances(map, goal));
}

} // namespace pathfinder

#endif
