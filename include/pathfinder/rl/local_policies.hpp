// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_LOCAL_POLICIES_HPP
#define PATHFINDER_RL_LOCAL_POLICIES_HPP

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../core/random.hpp"
#include "../grid/generate.hpp"
#include "../grid/grid.hpp"
#include "../schedule/schedules.hpp"
#include "../search/astar.hpp"
#include "../search/distance_field.hpp"
#include "dynamic_environment.hpp"
#include "fwd.hpp"
#include "hybrid_agent.hpp"
#include "moving_obstacles.hpp"

namespace pathfinder {

namespace detail {

/// Of the five actions, the one whose cell is clear (no known wall, no seen obstacle) and
/// nearest the target (Manhattan), waiting on ties with a move that gets no nearer; waiting
/// when nothing is clear.
template<typename Cell>
[[nodiscard]] std::uint32_t nearest_clear_action(const local_situation<Cell> &s) noexcept {
    const point a = s.agent(), t = s.target();
    const auto distance = [t](point p) noexcept {
        return std::abs(p.x - t.x) + std::abs(p.y - t.y);
    };
    std::uint32_t best = dynamic_action::wait;
    std::int32_t best_distance = distance(a);
    for (std::uint32_t action = 0; action < 4; ++action) {
        const point p = action_target(a, action);
        if (s.clear(p) && distance(p) < best_distance) {
            best = action;
            best_distance = distance(p);
        }
    }
    return best;
}

} // namespace detail

/// The planners' answer as a local policy: every decision, 4-connected A* from the agent to its
/// target on the known map with the cells of the obstacles it sees blocked, and the first move
/// of that path. Without a path within `expansion_limit` (the target itself occupied, or walled
/// off by obstacles) it takes the clear move nearest the target, or waits. It knows where the
/// obstacles are, never where they go. With the hybrid agent's planner `none` the target is the
/// goal and this is "A* replanning every step", the benchmark's peer. Memory: a copy of the
/// known map (1 byte a cell) and A*'s state (16 bytes a cell).
template<typename Cell>
class basic_astar_local_policy {
  public:
    /// A policy whose searches stop after `expansion_limit` expansions.
    explicit basic_astar_local_policy(std::uint64_t expansion_limit = unlimited_expansions)
        : limit_{expansion_limit} {}
    basic_astar_local_policy(const basic_astar_local_policy &) = delete;
    basic_astar_local_policy &operator=(const basic_astar_local_policy &) = delete;

    /// A new episode on `known` (copied; it must outlive the episode for cells_changed).
    void begin(const basic_grid<Cell> &known, point /*start*/, point /*goal*/) {
        known_ = &known;
        work_ = known;
        if (!search_) {
            search_options options;
            options.moves.connectivity = connectivity::four;
            options.expansion_limit = limit_;
            search_.emplace(work_, options);
        }
    }
    /// Copies the changed known cells.
    void cells_changed(const std::vector<point> &cells) noexcept {
        for (const point p : cells) {
            work_.set_cost(p.x, p.y, known_->cost(p));
        }
    }
    /// The first move of A* to the target with the seen obstacles blocked.
    std::uint32_t decide(const local_situation<Cell> &s) {
        const point a = s.agent();
        for (const point o : s.obstacles()) {
            if (o != a) { work_.set_blocked(o.x, o.y); }
        }
        const search_result &r = search_->find_path(a, s.target());
        const bool found = r.found() && r.path.size() >= 2;
        const point next = found ? r.path[1] : a;
        for (const point o : s.obstacles()) {
            work_.set_cost(o.x, o.y, known_->cost(o));
        }
        expanded_ += r.expanded;
        return found ? action_towards(a, next) : detail::nearest_clear_action(s);
    }
    /// Expansions of all searches so far.
    [[nodiscard]] std::uint64_t expanded() const noexcept { return expanded_; }

  private:
    std::uint64_t limit_;
    const basic_grid<Cell> *known_{nullptr};
    basic_grid<Cell> work_{};
    std::optional<basic_astar<Cell>> search_{};
    std::uint64_t expanded_{0};
};

/// q_local_policy's learning parameters.
struct q_local_learning {
    double alpha{0.1};              ///< Step size in (0, 1].
    double gamma{0.9};              ///< Discount in [0, 1].
    double collision_penalty{-5.0}; ///< Added to the progress reward of a colliding step.
};

/// States of q_local_policy's egocentric encoding: 9 target directions x 4^4 neighbour codes x
/// 2 (own cell threatened or not).
inline constexpr std::uint32_t q_local_states = 9 * 256 * 2;

/// Tabular Q-learning as a local policy (the paper's learner, Watkins' update with
/// epsilon-greedy exploration) over a small egocentric state, with the dynamic world's five
/// actions (the four moves and waiting). The state, 4608 values:
/// - the target's direction: the signs of its x and y offsets from the agent (9 values);
/// - for each of the four neighbouring cells: 0 clear, 1 a known wall or off the map, 2 a seen
///   obstacle on it, 3 a seen obstacle next to it (4-adjacent), so one that may step onto it;
/// - whether a seen obstacle is next to the agent's own cell (it may step onto a waiting agent).
/// Why this state: an obstacle moves at most one cell a step, so these cells are exactly the
/// ones that decide whether each of the five actions can collide this step, and the direction
/// says which moves make progress; nothing in it names a cell of the map, so what is learned on
/// small generated maps carries over to any map (the paper's table, one row per cell, is
/// learned per map and forgets nothing about obstacles, which move). Learning reward (see
/// feedback): the decrease of the Manhattan distance to the target the step started with
/// (+1 towards, 0 waiting, -1 away) plus collision_penalty on a collision. Memory: the table,
/// 4608 x 5 doubles (184 kB). Ties and exploration draw from a generator reseeded at begin()
/// from the seed, the start and the goal, so an episode reproduces whatever ran before it.
class q_local_policy {
  public:
    /// A policy with a zero table; `seed` for its tie-breaking and exploration.
    explicit q_local_policy(std::uint64_t seed = 0)
        : table_(static_cast<std::size_t>(q_local_states) * dynamic_action::count, 0.0),
          seed_{seed} {}

    /// Switches learning on with exploration rate `epsilon` (decide() then explores and
    /// updates; the caller reports every step's outcome through feedback()), or off.
    void set_learning(bool on, double epsilon = 0.0, q_local_learning params = {}) noexcept {
        learning_ = on;
        epsilon_ = epsilon;
        params_ = params;
    }

    /// A new episode (the map is not needed: the state is egocentric).
    template<typename Cell>
    void begin(const basic_grid<Cell> & /*known*/, point start, point goal) noexcept {
        const auto key = [](point p) noexcept {
            return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(p.x)) << 32) |
                   static_cast<std::uint32_t>(p.y);
        };
        generator_.reseed(derive_seed(derive_seed(seed_, key(start)), key(goal)));
        has_previous_ = false;
    }
    /// Nothing to do: the state reads the known map at each decision.
    void cells_changed(const std::vector<point> & /*cells*/) noexcept {}

    /// The state of a situation (see the class comment).
    template<typename Cell>
    [[nodiscard]] static std::uint32_t state_of(const local_situation<Cell> &s) noexcept {
        const point a = s.agent(), t = s.target();
        const auto sign = [](std::int32_t v) noexcept { return v > 0 ? 2u : v < 0 ? 0u : 1u; };
        std::uint32_t code = sign(t.x - a.x) * 3 + sign(t.y - a.y);
        const auto threatened = [&s](point p) noexcept {
            return s.obstacle_at({p.x, p.y - 1}) || s.obstacle_at({p.x + 1, p.y}) ||
                   s.obstacle_at({p.x, p.y + 1}) || s.obstacle_at({p.x - 1, p.y});
        };
        for (std::uint32_t action = 0; action < 4; ++action) {
            const point n = action_target(a, action);
            const std::uint32_t status = !s.map().passable(n) ? 1u
                                         : s.obstacle_at(n)   ? 2u
                                         : threatened(n)      ? 3u
                                                              : 0u;
            code = code * 4 + status;
        }
        return code * 2 + (threatened(a) ? 1u : 0u);
    }

    /// The action for a situation: greedy (ties at random), or epsilon-greedy while learning,
    /// after the update of the previous step when learning.
    template<typename Cell>
    std::uint32_t decide(const local_situation<Cell> &s) noexcept {
        const std::uint32_t state = state_of(s);
        if (learning_ && has_previous_) { update(state); }
        std::uint32_t action;
        if (learning_ && generator_.bernoulli(epsilon_)) {
            action = generator_.uniform_below(dynamic_action::count);
        } else {
            action = greedy(state);
        }
        previous_state_ = state;
        previous_action_ = action;
        previous_agent_ = s.agent();
        previous_target_ = s.target();
        has_previous_ = true;
        return action;
    }

    /// While learning: the outcome of the step that followed the last decision (its reward is
    /// computed from it and learned from at the next decision). The last step of an episode is
    /// not learned from: following waypoints is a task that goes on past any one goal, and
    /// treating the goal as terminal (no bootstrap) left the values of the states before it
    /// small and their order noise: with random start-goal pairs on the 24 x 24 training maps
    /// the greedy action of a "target straight down, wall on the left" state was the bump into
    /// the wall (Q 3.160 against 3.157 for moving down).
    void feedback(const dynamic_step_result &step) noexcept {
        if (!learning_ || !has_previous_) { return; }
        const point t = previous_target_;
        const std::int32_t before =
            std::abs(previous_agent_.x - t.x) + std::abs(previous_agent_.y - t.y);
        const std::int32_t after = std::abs(step.agent.x - t.x) + std::abs(step.agent.y - t.y);
        previous_reward_ =
            static_cast<double>(before - after) + (step.collided ? params_.collision_penalty : 0.0);
        if (step.done()) { has_previous_ = false; }
    }

    /// Q(s, a).
    [[nodiscard]] double value(std::uint32_t state, std::uint32_t action) const noexcept {
        return table_[static_cast<std::size_t>(state) * dynamic_action::count + action];
    }
    /// States whose row has been updated at least once.
    [[nodiscard]] std::size_t states_visited() const noexcept {
        std::size_t n = 0;
        for (std::size_t s = 0; s < q_local_states; ++s) {
            for (std::uint32_t a = 0; a < dynamic_action::count; ++a) {
                if (table_[s * dynamic_action::count + a] != 0.0) {
                    ++n;
                    break;
                }
            }
        }
        return n;
    }

  private:
    [[nodiscard]] std::uint32_t greedy(std::uint32_t state) noexcept {
        const double *row = &table_[static_cast<std::size_t>(state) * dynamic_action::count];
        double best = row[0];
        std::uint32_t ties[dynamic_action::count] = {0};
        std::uint32_t n = 1;
        for (std::uint32_t a = 1; a < dynamic_action::count; ++a) {
            if (row[a] > best) {
                best = row[a];
                ties[0] = a;
                n = 1;
            } else if (row[a] == best) {
                ties[n++] = a;
            }
        }
        return n == 1 ? ties[0] : ties[generator_.uniform_below(n)];
    }

    void update(std::uint32_t next_state) noexcept {
        const double *row = &table_[static_cast<std::size_t>(next_state) * dynamic_action::count];
        double best = row[0];
        for (std::uint32_t a = 1; a < dynamic_action::count; ++a) {
            best = row[a] > best ? row[a] : best;
        }
        const double target = previous_reward_ + params_.gamma * best;
        double &q = table_[static_cast<std::size_t>(previous_state_) * dynamic_action::count +
                           previous_action_];
        q += params_.alpha * (target - q);
    }

    std::vector<double> table_;
    std::uint64_t seed_;
    rng generator_{0};
    bool learning_{false};
    double epsilon_{0.0};
    q_local_learning params_{};
    bool has_previous_{false};
    std::uint32_t previous_state_{0};
    std::uint32_t previous_action_{0};
    double previous_reward_{0.0};
    point previous_agent_{};
    point previous_target_{};
};

/// How train_q_local_policy trains.
struct q_local_training {
    std::uint64_t episodes{4000}; ///< Training episodes.
    /// Exploration rate per episode; empty: exponential_schedule::halving_at_midpoint(1,
    /// episodes), the study's.
    std::optional<schedule> epsilon{};
    q_local_learning params{};    ///< alpha 0.1, gamma 0.9, collision penalty -5.
    std::uint32_t maps{16};       ///< Generated training maps, used in turn.
    std::int32_t map_side{24};    ///< Their side.
    double density{0.2};          ///< Their wall density (random_obstacle_map).
    std::uint32_t obstacles{12};  ///< K per episode; random walkers and patrollers alternate.
    std::uint32_t max_steps{400}; ///< Step cap per episode.
    std::int32_t lookahead{2};    ///< The hybrid agent's lookahead while training.
    /// Root seed: map m from derive_seed(seed, m); episode e's start, goal and obstacles from
    /// derive_seed(seed, 1000000 + e). Keep it apart from the seeds of the evaluation episodes.
    std::uint64_t seed{0};
};

/// What train_q_local_policy did.
struct q_local_training_result {
    std::uint64_t episodes{0};   ///< Episodes run.
    std::uint64_t steps{0};      ///< Steps over all episodes.
    std::uint64_t successes{0};  ///< Episodes that reached the goal.
    std::uint64_t collisions{0}; ///< Collisions over all episodes.
};

/// Trains `policy` inside the hybrid agent (4-connected A* global plan, full knowledge) on
/// generated maps with moving obstacles: each episode a random start and goal joined by a path
/// and K obstacles, collisions penalised, not ending the episode. Same training, same table.
inline q_local_training_result train_q_local_policy(q_local_policy &policy,
                                                    const q_local_training &training) {
    PATHFINDER_ASSERT(training.maps >= 1 && training.map_side >= 2, "no training maps");
    std::vector<grid> maps;
    for (std::uint32_t m = 0; m < training.maps; ++m) {
        obstacle_map_spec spec;
        spec.width = spec.height = training.map_side;
        spec.density = training.density;
        spec.start = {0, 0};
        spec.goal = {training.map_side - 1, training.map_side - 1};
        spec.seed = derive_seed(training.seed, m);
        maps.push_back(random_obstacle_map(spec));
    }
    std::vector<std::vector<point>> reachable(maps.size());
    for (std::size_t m = 0; m < maps.size(); ++m) {
        const std::vector<std::int32_t> steps = bfs_distances(maps[m], point{0, 0});
        for (cell_id c = 0; c < maps[m].size(); ++c) {
            if (steps[c] >= 0) { reachable[m].push_back(maps[m].position(c)); }
        }
    }
    // The default schedule is kept as its own type: copying an optional schedule's variant out
    // makes g++ -O2 warn of a maybe-uninitialised member.
    const exponential_schedule halving =
        exponential_schedule::halving_at_midpoint(1.0, training.episodes);
    hybrid_config config;
    config.lookahead = training.lookahead;
    config.slice_expansions = 0;
    q_local_training_result result;
    dynamic_environment_config world;
    world.max_steps = training.max_steps;
    for (std::uint64_t e = 0; e < training.episodes; ++e) {
        const std::size_t m = static_cast<std::size_t>(e % maps.size());
        const grid &map = maps[m];
        const std::vector<point> &cells = reachable[m];
        rng draw{derive_seed(training.seed, 1000000 + e)};
        const point start = cells[draw.uniform_below(static_cast<std::uint32_t>(cells.size()))];
        point goal = start;
        while (goal == start && cells.size() > 1) {
            goal = cells[draw.uniform_below(static_cast<std::uint32_t>(cells.size()))];
        }
        moving_obstacles_config motion;
        motion.count = training.obstacles;
        motion.motion = e % 2 == 0 ? obstacle_motion::random_walk : obstacle_motion::patrol;
        motion.seed = draw();
        basic_dynamic_environment<std::uint8_t> env{
            map, start, goal, moving_obstacles{map, motion, {start, goal}}, world};
        policy.set_learning(true, training.epsilon ? (*training.epsilon)(e) : halving(e),
                            training.params);
        basic_hybrid_agent<std::uint8_t, q_local_policy> agent{map, policy, config};
        agent.begin(start, goal);
        while (!env.done()) {
            const std::uint32_t action = agent.decide(env.agent(), env.obstacles().positions());
            policy.feedback(env.step(action));
        }
        ++result.episodes;
        result.steps += env.steps();
        result.collisions += env.collisions();
        result.successes += env.success() ? 1 : 0;
    }
    policy.set_learning(false);
    return result;
}

/// The A* local policy on the default one-byte grid.
using astar_local_policy = basic_astar_local_policy<std::uint8_t>;

} // namespace pathfinder

#endif
