// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_OBSERVATION_HPP
#define PATHFINDER_RL_OBSERVATION_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../grid/grid.hpp"

namespace pathfinder {

/// Default side k of the egocentric window.
inline constexpr std::int32_t default_observation_window = 9;

/// Number of floats in an observation with a k x k window: 3 k^2 + 4.
[[nodiscard]] constexpr std::size_t observation_size(std::int32_t window) noexcept {
    return 3u * static_cast<std::size_t>(window) * static_cast<std::size_t>(window) + 4u;
}

/// Fills `out` (observation_size(window) floats, the caller's buffer; nothing is allocated)
/// with the egocentric observation of an agent on `agent` heading for `goal` on `map`.
///
/// Layout, with k = window (odd), r = (k - 1) / 2 and cell index c = (j + r) * k + (i + r) for
/// the cell at offset (i, j) = (x - agent.x, y - agent.y), i, j in [-r, r] (row-major, rows
/// top to bottom as on the map, the agent at the centre c = r * k + r):
///
/// | floats                  | channel                                                        |
/// |-------------------------|----------------------------------------------------------------|
/// | [0, k^2)                | wall: 1 for a blocked cell and for a cell off the map, else 0  |
/// | [k^2, 2 k^2)            | hazard: 1 for a hazard-marked cell, else 0                     |
/// | [2 k^2, 3 k^2)          | goal: 1 on the goal cell when it lies inside the window        |
/// | 3 k^2, 3 k^2 + 1        | goal offset (goal.x - agent.x) / width, (goal.y - agent.y) / height
/// | | 3 k^2 + 2, 3 k^2 + 3    | goal direction: the offset in cells divided by its Euclidean
/// length (0, 0 on the goal) |
///
/// So the observation depends only on the neighbourhood and the goal offset, never on the cell
/// index: it transfers between maps of any size. Preconditions: window odd and >= 1; agent on
/// the map.
template<typename Cell>
void build_observation(const basic_grid<Cell> &map, point agent, point goal, std::int32_t window,
                       float *out) noexcept {
    PATHFINDER_ASSERT(window >= 1 && window % 2 == 1, "the observation window must be odd");
    PATHFINDER_ASSERT(map.contains(agent), "the agent must be on the map");
    const std::int32_t r = (window - 1) / 2;
    const std::size_t plane = static_cast<std::size_t>(window) * static_cast<std::size_t>(window);
    float *wall = out;
    float *hazard = out + plane;
    float *goal_plane = out + 2 * plane;
    const bool hazards = map.has_hazards();
    std::size_t c = 0;
    for (std::int32_t j = -r; j <= r; ++j) {
        const std::int32_t y = agent.y + j;
        for (std::int32_t i = -r; i <= r; ++i, ++c) {
            const std::int32_t x = agent.x + i;
            const bool on_map = map.contains(x, y);
            wall[c] = on_map && map.passable(x, y) ? 0.0f : 1.0f;
            hazard[c] = hazards && on_map && map.hazard(x, y) ? 1.0f : 0.0f;
            goal_plane[c] = x == goal.x && y == goal.y ? 1.0f : 0.0f;
        }
    }
    const auto dx = static_cast<float>(goal.x - agent.x);
    const auto dy = static_cast<float>(goal.y - agent.y);
    float *tail = out + 3 * plane;
    tail[0] = dx / static_cast<float>(map.width());
    tail[1] = dy / static_cast<float>(map.height());
    const float length = std::sqrt(dx * dx + dy * dy);
    tail[2] = length > 0.0f ? dx / length : 0.0f;
    tail[3] = length > 0.0f ? dy / length : 0.0f;
}

} // namespace pathfinder

#endif
