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

/// Which channels an observation has. The layout is not stored in a weight file: the network's
/// input width tells the two apart (3 k^2 + 4 and 4 k^2 + 4 are never equal for k >= 1).
enum class observation_layout : std::uint8_t {
    standard, ///< Wall, hazard and goal planes, then the goal offset and direction: 3 k^2 + 4.
    /// The standard layout followed by a visit plane, the agent's own trail this episode:
    /// 4 k^2 + 4 floats (see build_visit_plane).
    visits,
};

/// Number of floats in a standard observation with a k x k window: 3 k^2 + 4.
[[nodiscard]] constexpr std::size_t observation_size(std::int32_t window) noexcept {
    return 3u * static_cast<std::size_t>(window) * static_cast<std::size_t>(window) + 4u;
}

/// Number of floats in an observation of `layout` with a k x k window: 3 k^2 + 4 (standard) or
/// 4 k^2 + 4 (visits).
[[nodiscard]] constexpr std::size_t observation_size(std::int32_t window,
                                                     observation_layout layout) noexcept {
    const std::size_t plane = static_cast<std::size_t>(window) * static_cast<std::size_t>(window);
    return observation_size(window) + (layout == observation_layout::visits ? plane : 0u);
}

/// Visit count at which the visit plane saturates: a cell visited n times reads
/// min(n, visit_saturation) / visit_saturation.
inline constexpr std::uint32_t visit_saturation = 4;

/// The visit plane's value for a cell the agent has been on `count` times this episode:
/// min(count, visit_saturation) / visit_saturation, so 0, 0.25, 0.5, 0.75, 1.
[[nodiscard]] constexpr float visit_value(std::uint32_t count) noexcept {
    return static_cast<float>(count < visit_saturation ? count : visit_saturation) /
           static_cast<float>(visit_saturation);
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

/// Fills `out` (window^2 floats, the caller's buffer; nothing is allocated) with the visit plane
/// around `agent`: at cell index c = (j + r) * k + (i + r), as in build_observation, the value
/// visit_value(visits[map.id(x, y)]) of the cell (x, y) = (agent.x + i, agent.y + j), and 0 off
/// the map. `visits` holds one count per cell id of `map`: the number of steps this episode
/// that ended on the cell, the start counting as the first (so the agent's own cell reads at
/// least 1 / visit_saturation, and a bump, which ends on the same cell, counts again).
/// Preconditions: window odd and >= 1; agent on the map.
template<typename Cell>
void build_visit_plane(const basic_grid<Cell> &map, point agent, std::int32_t window,
                       const std::uint8_t *visits, float *out) noexcept {
    PATHFINDER_ASSERT(window >= 1 && window % 2 == 1, "the observation window must be odd");
    PATHFINDER_ASSERT(map.contains(agent), "the agent must be on the map");
    const std::int32_t r = (window - 1) / 2;
    std::size_t c = 0;
    for (std::int32_t j = -r; j <= r; ++j) {
        const std::int32_t y = agent.y + j;
        for (std::int32_t i = -r; i <= r; ++i, ++c) {
            const std::int32_t x = agent.x + i;
            out[c] = map.contains(x, y) ? visit_value(visits[map.id(x, y)]) : 0.0f;
        }
    }
}

/// Fills `out` (observation_size(window, layout) floats; nothing is allocated) with the
/// observation of `layout`: build_observation's 3 k^2 + 4 floats and, for
/// observation_layout::visits, build_visit_plane's k^2 floats after them, at
/// [3 k^2 + 4, 4 k^2 + 4). `visits` (one count per cell id) is read only for the visits layout
/// and may be null for the standard one.
template<typename Cell>
void build_observation(const basic_grid<Cell> &map, point agent, point goal, std::int32_t window,
                       observation_layout layout, const std::uint8_t *visits, float *out) noexcept {
    build_observation(map, agent, goal, window, out);
    if (layout == observation_layout::visits) {
        PATHFINDER_ASSERT(visits != nullptr, "the visits layout needs the visit counts");
        build_visit_plane(map, agent, window, visits, out + observation_size(window));
    }
}

} // namespace pathfinder

#endif
