// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_SEARCH_DISTANCE_FIELD_HPP
#define PATHFINDER_SEARCH_DISTANCE_FIELD_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "../core/point.hpp"
#include "../grid/grid.hpp"
#include "options.hpp"

namespace pathfinder {

/// Marks an unreachable cell in a step-count field.
inline constexpr std::int32_t unreachable_steps = -1;

/// bfs_distances into caller storage: writes the field into `steps` (map.size() entries) and
/// uses `frontier` (map.size() entries) as the queue, so it allocates nothing. For callers that
/// recompute a field often, such as an environment's distance-to-goal potential.
template<typename Cell>
void fill_bfs_distances(const basic_grid<Cell> &map, point source, std::int32_t *steps,
                        cell_id *frontier) noexcept {
    std::fill(steps, steps + map.size(), unreachable_steps);
    if (!map.passable(source)) { return; }
    std::size_t tail = 0;
    steps[map.id(source)] = 0;
    frontier[tail++] = map.id(source);
    constexpr std::int32_t dx[4] = {0, 1, 0, -1};
    constexpr std::int32_t dy[4] = {-1, 0, 1, 0};
    for (std::size_t head = 0; head < tail; ++head) {
        const cell_id current = frontier[head];
        const point p = map.position(current);
        for (int direction = 0; direction < 4; ++direction) {
            const std::int32_t nx = p.x + dx[direction];
            const std::int32_t ny = p.y + dy[direction];
            if (!map.passable(nx, ny)) { continue; }
            const cell_id next = map.id(nx, ny);
            if (steps[next] != unreachable_steps) { continue; }
            steps[next] = steps[current] + 1;
            frontier[tail++] = next;
        }
    }
}

/// Fewest 4-connected unit steps from `source` to every cell, ignoring cell costs (the optimal
/// step count of the learning environment); unreachable_steps where no path exists. Indexed by
/// dense id y * width + x. A blocked or off-map source gives a field of unreachable_steps.
template<typename Cell>
[[nodiscard]] std::vector<std::int32_t> bfs_distances(const basic_grid<Cell> &map, point source) {
    std::vector<std::int32_t> steps(map.size());
    std::vector<cell_id> frontier(map.size());
    fill_bfs_distances(map, source, steps.data(), frontier.data());
    return steps;
}

/// Least path cost from `source` to every cell under `moves`, with cell costs (entering a cell
/// costs its value, diagonals sqrt(2) times that); +infinity where unreachable. A plain
/// Dijkstra over a std::priority_queue, written for clarity: it is the oracle the tests hold
/// A* and JPS to, so it shares no code with them.
template<typename Cell>
[[nodiscard]] std::vector<double> dijkstra_distances(const basic_grid<Cell> &map, point source,
                                                     move_model moves = {}) {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    std::vector<double> dist(map.size(), infinity);
    if (!map.passable(source)) { return dist; }
    using entry = std::pair<double, cell_id>;
    std::priority_queue<entry, std::vector<entry>, std::greater<entry>> open;
    dist[map.id(source)] = 0.0;
    open.push({0.0, map.id(source)});
    const int directions = moves.connectivity == connectivity::four ? 4 : 8;
    // Orthogonal moves first, then the diagonals.
    constexpr std::int32_t dx[8] = {0, 1, 0, -1, 1, 1, -1, -1};
    constexpr std::int32_t dy[8] = {-1, 0, 1, 0, -1, 1, 1, -1};
    while (!open.empty()) {
        const auto [d, current] = open.top();
        open.pop();
        if (d > dist[current]) { continue; }
        const point p = map.position(current);
        for (int direction = 0; direction < directions; ++direction) {
            const std::int32_t nx = p.x + dx[direction];
            const std::int32_t ny = p.y + dy[direction];
            if (!map.passable(nx, ny)) { continue; }
            double step = static_cast<double>(map.cost(nx, ny));
            if (direction >= 4) {
                const bool side_a = map.passable(nx, p.y);
                const bool side_b = map.passable(p.x, ny);
                const bool allowed = moves.corners == corner_rule::no_cutting ? (side_a && side_b)
                                                                              : (side_a || side_b);
                if (!allowed) { continue; }
                step *= sqrt2;
            }
            const cell_id next = map.id(nx, ny);
            if (d + step < dist[next]) {
                dist[next] = d + step;
                open.push({dist[next], next});
            }
        }
    }
    return dist;
}

} // namespace pathfinder

#endif
