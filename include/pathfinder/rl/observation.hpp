// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_OBSERVATION_HPP
#define PATHFINDER_RL_OBSERVATION_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../grid/grid.hpp"

namespace pathfinder {

/// Default side k of the egocentric window.
inline constexpr std::int32_t default_observation_window = 9;

/// Which channels an observation has. A weights file names its layout and window in its
/// header (see rl/dqn/encoder.hpp), so nothing is decoded from a network's input width.
enum class observation_layout : std::uint8_t {
    standard, ///< Wall, hazard and goal planes, then the goal offset and direction: 3 k^2 + 4.
    /// The standard layout followed by a visit plane, the agent's own trail this episode:
    /// 4 k^2 + 4 floats (see build_visit_plane).
    visits,
    /// The visits layout followed by four lookahead values, one per action (see
    /// build_lookahead_values): whether the move shortens the distance to the goal estimated by
    /// a breadth-first search over the cells the window shows (unseen cells assumed free), for
    /// 4 k^2 + 8 floats. A planner's conclusion handed to the network, not something it learns.
    /// Needs k >= 3.
    lookahead,
};

/// Number of floats in a standard observation with a k x k window: 3 k^2 + 4.
[[nodiscard]] constexpr std::size_t observation_size(std::int32_t window) noexcept {
    return 3u * static_cast<std::size_t>(window) * static_cast<std::size_t>(window) + 4u;
}

/// Number of floats in an observation of `layout` with a k x k window: 3 k^2 + 4 (standard),
/// 4 k^2 + 4 (visits) or 4 k^2 + 8 (lookahead).
[[nodiscard]] constexpr std::size_t observation_size(std::int32_t window,
                                                     observation_layout layout) noexcept {
    const std::size_t plane = static_cast<std::size_t>(window) * static_cast<std::size_t>(window);
    const std::size_t extra_planes = layout == observation_layout::standard ? 0u : 1u;
    const std::size_t lookahead_values = layout == observation_layout::lookahead ? 4u : 0u;
    return observation_size(window) + extra_planes * plane + lookahead_values;
}

/// True when observations of `layout` carry the visit plane at [3 k^2 + 4, 4 k^2 + 4).
[[nodiscard]] constexpr bool has_visit_plane(observation_layout layout) noexcept {
    return layout != observation_layout::standard;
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

namespace detail {

/// The columns of a window of radius r around `agent` that lie on the map: window column i
/// (0-based, i in [0, 2 r]) is map column left + i, on the map for i in [first, last).
struct window_columns {
    std::int32_t left;  ///< Map column of window column 0 (may be negative).
    std::int32_t first; ///< First window column on the map.
    std::int32_t last;  ///< One past the last window column on the map.
};

/// window_columns of the window of radius r around `agent`. Precondition: agent on the map (so
/// first <= r < last).
template<typename Cell>
[[nodiscard]] window_columns window_columns_on(const basic_grid<Cell> &map, point agent,
                                               std::int32_t r) noexcept {
    const std::int32_t left = agent.x - r;
    return {left, std::max(0, -left), std::min(2 * r + 1, map.width() - left)};
}

} // namespace detail

namespace detail {

/// The wall plane of build_observation (the first k^2 floats of `out`), row by row over the
/// window's columns that are on the map, [first, last); the rest of a row is off the map.
template<typename Cell>
void fill_wall_plane(const basic_grid<Cell> &map, point agent, std::int32_t window,
                     float *out) noexcept {
    const std::int32_t r = (window - 1) / 2;
    const auto k = static_cast<std::size_t>(window);
    constexpr float wall_of[2] = {0.0f, 1.0f}; // a load, not a branch the agent's moves upset
    const window_columns columns = window_columns_on(map, agent, r);
    for (std::int32_t j = 0; j < window; ++j) {
        const std::int32_t y = agent.y - r + j;
        float *row = out + static_cast<std::size_t>(j) * k;
        if (y < 0 || y >= map.height()) {
            std::fill(row, row + k, 1.0f);
            continue;
        }
        std::fill(row, row + columns.first, 1.0f);
        const Cell *cells = map.padded_data() + map.padded_index(columns.left + columns.first, y);
        float *on_map = row + columns.first;
        const auto count = static_cast<std::size_t>(columns.last - columns.first);
        for (std::size_t i = 0; i < count; ++i) {
            on_map[i] = wall_of[cells[i] == basic_grid<Cell>::blocked];
        }
        std::fill(row + columns.last, row + k, 1.0f);
    }
}

/// Everything of build_observation after the wall plane: the hazard and goal planes (zero but
/// for a few cells, so cleared whole and then marked) and the goal offset and direction.
template<typename Cell>
void fill_hazard_goal_and_tail(const basic_grid<Cell> &map, point agent, point goal,
                               std::int32_t window, float *out) noexcept {
    const std::int32_t r = (window - 1) / 2;
    const auto k = static_cast<std::size_t>(window);
    const std::size_t plane = k * k;
    float *hazard = out + plane;
    float *goal_plane = out + 2 * plane;
    std::fill(hazard, hazard + 2 * plane, 0.0f);
    const window_columns columns = window_columns_on(map, agent, r);
    if (map.has_hazards()) {
        for (std::int32_t j = 0; j < window; ++j) {
            const std::int32_t y = agent.y - r + j;
            if (y < 0 || y >= map.height()) { continue; }
            float *row = hazard + static_cast<std::size_t>(j) * k;
            for (std::int32_t i = columns.first; i < columns.last; ++i) {
                row[i] = map.hazard(columns.left + i, y) ? 1.0f : 0.0f;
            }
        }
    }
    const std::int32_t goal_i = goal.x - columns.left;
    const std::int32_t goal_j = goal.y - (agent.y - r);
    if (goal_i >= 0 && goal_i < window && goal_j >= 0 && goal_j < window) {
        goal_plane[static_cast<std::size_t>(goal_j) * k + static_cast<std::size_t>(goal_i)] = 1.0f;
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

} // namespace detail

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
    detail::fill_wall_plane(map, agent, window, out);
    detail::fill_hazard_goal_and_tail(map, agent, goal, window, out);
}

/// A map's wall plane laid out for copying: the wall value (1 blocked, 0 passable) of every cell
/// of the map and of an r-cell band of off-map cells around it (1), row-major, so the k floats
/// of a k x k window's row (k = 2 r + 1) are one contiguous run. An environment that observes
/// the same map many times builds one per map it switches to (see basic_multi_map_environment)
/// and hands it to build_observation, whose wall rows then are copies instead of cell tests; the
/// observation is the same, float for float.
class wall_image {
  public:
    /// An empty image (assign before use).
    wall_image() = default;

    /// Room for maps of up to `width` x `height` cells and windows of radius `radius`, so that
    /// later assigns within it allocate nothing.
    void reserve(std::int32_t width, std::int32_t height, std::int32_t radius) {
        values_.reserve(static_cast<std::size_t>(width + 2 * radius) *
                        static_cast<std::size_t>(height + 2 * radius));
    }

    /// Rebuilds the image for `map` and windows of radius `radius` (>= 0). Allocates only beyond
    /// what reserve or an earlier assign made room for.
    template<typename Cell>
    void assign(const basic_grid<Cell> &map, std::int32_t radius) {
        PATHFINDER_ASSERT(radius >= 0, "the radius must not be negative");
        radius_ = radius;
        width_ = map.width();
        height_ = map.height();
        stride_ = static_cast<std::size_t>(width_ + 2 * radius);
        values_.assign(stride_ * static_cast<std::size_t>(height_ + 2 * radius), 1.0f);
        for (std::int32_t y = 0; y < height_; ++y) {
            float *row = values_.data() + index(0, y);
            const Cell *cells = map.padded_data() + map.padded_index(0, y);
            for (std::int32_t x = 0; x < width_; ++x) {
                row[x] = cells[x] == basic_grid<Cell>::blocked ? 1.0f : 0.0f;
            }
        }
    }

    /// The radius the image was built for.
    [[nodiscard]] std::int32_t radius() const noexcept { return radius_; }
    /// True when the image is of a map of `map`'s size built for windows of radius `radius`.
    template<typename Cell>
    [[nodiscard]] bool fits(const basic_grid<Cell> &map, std::int32_t radius) const noexcept {
        return radius == radius_ && map.width() == width_ && map.height() == height_ &&
               !values_.empty();
    }
    /// The wall value of (x, y) and those after it on its row: valid for -radius <= x, y and
    /// x < width + radius, y < height + radius.
    [[nodiscard]] const float *at(std::int32_t x, std::int32_t y) const noexcept {
        return values_.data() + index(x, y);
    }

  private:
    [[nodiscard]] std::size_t index(std::int32_t x, std::int32_t y) const noexcept {
        return static_cast<std::size_t>(y + radius_) * stride_ +
               static_cast<std::size_t>(x + radius_);
    }

    std::vector<float> values_{};
    std::size_t stride_{0};
    std::int32_t radius_{0};
    std::int32_t width_{0};
    std::int32_t height_{0};
};

/// build_observation with the wall plane copied from `walls`, an image of `map` built for this
/// window's radius (window - 1) / 2: the same floats, faster when observing one map often.
/// Preconditions: as build_observation; walls.fits(map, (window - 1) / 2).
template<typename Cell>
void build_observation(const basic_grid<Cell> &map, const wall_image &walls, point agent,
                       point goal, std::int32_t window, float *out) noexcept {
    PATHFINDER_ASSERT(window >= 1 && window % 2 == 1, "the observation window must be odd");
    PATHFINDER_ASSERT(map.contains(agent), "the agent must be on the map");
    const std::int32_t r = (window - 1) / 2;
    PATHFINDER_ASSERT(walls.fits(map, r), "the wall image is not of this map and window");
    const auto k = static_cast<std::size_t>(window);
    for (std::int32_t j = 0; j < window; ++j) {
        std::memcpy(out + static_cast<std::size_t>(j) * k, walls.at(agent.x - r, agent.y - r + j),
                    k * sizeof(float));
    }
    detail::fill_hazard_goal_and_tail(map, agent, goal, window, out);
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
    const auto k = static_cast<std::size_t>(window);
    const detail::window_columns columns = detail::window_columns_on(map, agent, r);
    std::fill(out, out + k * k, 0.0f);
    for (std::int32_t j = 0; j < window; ++j) {
        const std::int32_t y = agent.y - r + j;
        if (y < 0 || y >= map.height()) { continue; }
        float *row = out + static_cast<std::size_t>(j) * k;
        const std::uint8_t *counts = visits + map.id(columns.left + columns.first, y);
        float *on_map = row + columns.first;
        const auto count = static_cast<std::size_t>(columns.last - columns.first);
        for (std::size_t i = 0; i < count; ++i) {
            on_map[i] = visit_value(counts[i]);
        }
    }
}

/// Lookahead value of a move into a blocked cell (a bump): that of a move away from the goal, below
/// any move that makes progress (the wall plane tells the two apart).
inline constexpr float blocked_lookahead_value = -1.0f;

/// Lower bound of the values build_lookahead_values leaves in its scratch for the cells without an
/// estimate (outside P, or reaching neither the goal nor an exit).
inline constexpr float no_lookahead_estimate = 1.0e30f;

/// Fills `out` (4 floats, one per action: 0 up, 1 right, 2 down, 3 left) with the lookahead values
/// of an agent on `agent` heading for `goal`, using `scratch` (window^2 floats of the caller's;
/// nothing is allocated). Over the window's cells (the k x k cells around the agent, as in
/// build_observation), with P the agent's own cell and the cells on the map that are passable
/// and not hazards (the goal counts even when it is marked a hazard: entering it ends the
/// episode as a success), the estimate of the steps to the goal from c in P is
///
///     h(c) = min( d(c, goal) if the goal is in the window,
///                 min over exits b of d(c, b) + |b.x - goal.x| + |b.y - goal.y| ),
///
/// d the steps through P inside the window, and the exits the cells of P on the window's edge
/// next to a cell of the map outside it (where the view ends, not the map). So h is the best
/// of the way to the goal inside the view and the best way out of the view plus the Manhattan
/// distance beyond it, as if the unseen cells were free; it never exceeds the true distance
/// through non-hazard cells (such a path either stays in view or leaves it through an exit).
/// This is value iteration over what the agent sees: the planning step an MLP does not learn
/// from a picture of its surroundings (see docs/dqn.md). The value of action a, moving to the
/// neighbour n, is h(agent) - h(n) when n is in P and reaches the goal or an exit: 1 (the move
/// makes progress) or -1, never 0, because every h(c) has the parity of c's Manhattan distance
/// to the goal. It is blocked_lookahead_value when n is blocked, a hazard, off the map or reaches
/// neither (which happens only when the goal cannot be reached from the agent through P). When
/// it can, some move has value 1. On return `scratch` holds h(c) at build_observation's cell
/// index c, and at least no_lookahead_estimate for the cells without an estimate. The inputs are
/// the view, the goal's offset in cells and which cells just beyond the view's edge are on the map:
/// nothing else beyond the window is read. Preconditions: window odd and >= 3; agent on the map.
template<typename Cell>
void build_lookahead_values(const basic_grid<Cell> &map, point agent, point goal,
                            std::int32_t window, float *scratch, float *out) noexcept {
    PATHFINDER_ASSERT(window >= 3 && window % 2 == 1, "lookahead values need an odd window >= 3");
    PATHFINDER_ASSERT(map.contains(agent), "the agent must be on the map");
    if (window < 3) { // no neighbour in view: nothing to plan (and no index to read out of range)
        std::fill(out, out + 4, blocked_lookahead_value);
        return;
    }
    const std::int32_t r = (window - 1) / 2;
    const auto k = static_cast<std::size_t>(window);
    // Cells outside P hold `blocked` and never relax; cells of P start at `unreached` (both far
    // above any estimate, which stays below 2^24 and so is exact in float).
    constexpr float blocked = 3.0e38f;
    constexpr float unreached = no_lookahead_estimate;
    const bool hazards = map.has_hazards();
    std::size_t c = 0;
    for (std::int32_t j = -r; j <= r; ++j) {
        const std::int32_t y = agent.y + j;
        for (std::int32_t i = -r; i <= r; ++i, ++c) {
            const std::int32_t x = agent.x + i;
            const bool is_goal = x == goal.x && y == goal.y;
            const bool in_plan =
                (i == 0 && j == 0) || (map.contains(x, y) && map.passable(x, y) &&
                                       (is_goal || !(hazards && map.hazard(x, y))));
            if (!in_plan) {
                scratch[c] = blocked;
                continue;
            }
            const bool exit =
                (j == -r && map.contains(x, y - 1)) || (j == r && map.contains(x, y + 1)) ||
                (i == -r && map.contains(x - 1, y)) || (i == r && map.contains(x + 1, y));
            scratch[c] = is_goal ? 0.0f
                         : exit  ? static_cast<float>(std::abs(goal.x - x) + std::abs(goal.y - y))
                                 : unreached;
        }
    }
    // Gauss-Seidel sweeps, forwards then backwards, until nothing changes: each relaxes h(c)
    // against its four neighbours. From these upper bounds the values only fall, to the least
    // fixed point, which is the minimum above (unreached + 1 rounds back to unreached).
    const std::size_t cells = k * k;
    const auto relax = [&](std::size_t cell) noexcept -> bool {
        if (scratch[cell] == blocked) { return false; }
        const std::size_t column = cell % k;
        float best = scratch[cell];
        if (cell >= k) { best = std::min(best, scratch[cell - k] + 1.0f); }
        if (cell + k < cells) { best = std::min(best, scratch[cell + k] + 1.0f); }
        if (column > 0) { best = std::min(best, scratch[cell - 1] + 1.0f); }
        if (column + 1 < k) { best = std::min(best, scratch[cell + 1] + 1.0f); }
        if (best < scratch[cell]) {
            scratch[cell] = best;
            return true;
        }
        return false;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t cell = 0; cell < cells; ++cell) {
            changed = relax(cell) || changed;
        }
        for (std::size_t cell = cells; cell-- > 0;) {
            changed = relax(cell) || changed;
        }
    }
    const std::size_t centre = static_cast<std::size_t>(r) * k + static_cast<std::size_t>(r);
    const std::size_t neighbour[4] = {centre - k, centre + 1, centre + k, centre - 1};
    for (std::size_t a = 0; a < 4; ++a) {
        const float h = scratch[neighbour[a]];
        out[a] = h >= unreached ? blocked_lookahead_value : scratch[centre] - h;
    }
}

namespace detail {

/// The channels of `layout` after the standard 3 k^2 + 4 floats of `out`: the visit plane and
/// the lookahead values (see the layout overload of build_observation).
template<typename Cell>
void fill_layout_channels(const basic_grid<Cell> &map, point agent, point goal, std::int32_t window,
                          observation_layout layout, const std::uint8_t *visits,
                          float *out) noexcept {
    float *visit_plane = out + observation_size(window);
    if (layout == observation_layout::lookahead) {
        // The visit plane's floats are the scratch, before the visit plane overwrites them.
        build_lookahead_values(map, agent, goal, window, visit_plane,
                               out + observation_size(window, observation_layout::visits));
    }
    if (has_visit_plane(layout)) {
        PATHFINDER_ASSERT(visits != nullptr, "the visits layout needs the visit counts");
        build_visit_plane(map, agent, window, visits, visit_plane);
    }
}

} // namespace detail

/// Fills `out` (observation_size(window, layout) floats; nothing is allocated) with the
/// observation of `layout`: build_observation's 3 k^2 + 4 floats; for the visits and lookahead
/// layouts build_visit_plane's k^2 floats after them, at [3 k^2 + 4, 4 k^2 + 4); for the
/// lookahead layout build_lookahead_values's 4 floats at [4 k^2 + 4, 4 k^2 + 8). `visits` (one
/// count per cell id) is read only by the layouts with a visit plane and may be null for the
/// standard one.
template<typename Cell>
void build_observation(const basic_grid<Cell> &map, point agent, point goal, std::int32_t window,
                       observation_layout layout, const std::uint8_t *visits, float *out) noexcept {
    build_observation(map, agent, goal, window, out);
    detail::fill_layout_channels(map, agent, goal, window, layout, visits, out);
}

/// The observation of `layout` (as the overload without `walls`) with the wall plane copied
/// from `walls`: the same floats. Preconditions: as that overload; walls.fits(map, (window - 1)
/// / 2).
template<typename Cell>
void build_observation(const basic_grid<Cell> &map, const wall_image &walls, point agent,
                       point goal, std::int32_t window, observation_layout layout,
                       const std::uint8_t *visits, float *out) noexcept {
    build_observation(map, walls, agent, goal, window, out);
    detail::fill_layout_channels(map, agent, goal, window, layout, visits, out);
}

} // namespace pathfinder

#endif
