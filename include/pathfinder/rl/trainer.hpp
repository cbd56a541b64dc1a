// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_TRAINER_HPP
#define PATHFINDER_RL_TRAINER_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <type_traits>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../core/random.hpp"
#include "../schedule/schedules.hpp"
#include "environment.hpp"
#include "fwd.hpp"
#include "learner.hpp"
#include "policy.hpp"

namespace pathfinder {

/// Early stopping on a plateau of the moving-average return.
///
/// The rule, checked after every episode: let k be the number of episodes trained so far,
/// W = window, and m(i, j) the mean return of episodes i .. j - 1 (0-based). Training stops
/// after episode k when
///
///     k >= max(2 W, min_episodes)  and  |m(k - W, k) - m(k - 2 W, k - W)| <= tolerance,
///
/// that is, when the mean return of the last W episodes differs from that of the W episodes
/// before them by at most `tolerance`. A window of 0 switches early stopping off. The sums are
/// recomputed in episode order each time (O(W) per episode, no running-sum drift), so the
/// decision is exactly reproducible.
///
/// What the rule measures depends on the rewards, because it watches the return of the
/// exploring episodes, not the greedy policy:
/// - `success` (goal +1, step 0): the return is 1 on success and 0 otherwise, so the rule fires
///   when the training success rate stops changing by more than `tolerance` (0.01: one
///   percentage point), typically long before the greedy path is short; a run whose first 2 W
///   episodes all fail also "plateaus" (at 0): use `min_episodes` or a larger window.
/// - `cost` (every move -1, goal 0): the return is minus the episode's steps, so the rule fires
///   when the mean episode length changes by at most `tolerance` steps (0.01: practically only
///   when the episodes repeat the same length, i.e. once exploration has died out).
/// - `cost_goal100`: the return is 100 * success - steps, a mix of both.
/// The greedy rule (greedy_stopping) is the study's criterion; this one stays for comparison.
struct early_stopping {
    std::uint32_t window{0};       ///< W, episodes per moving-average window; 0: off.
    double tolerance{0.01};        ///< Largest change of the moving average that counts as flat.
    std::uint64_t min_episodes{0}; ///< Never stop before this many episodes.

    /// True when the rule is switched on.
    [[nodiscard]] constexpr bool enabled() const noexcept { return window > 0; }

    /// True when training should stop after the episodes whose returns are `returns` (in
    /// order); false when the rule is off.
    [[nodiscard]] bool should_stop(const std::vector<double> &returns) const noexcept {
        return should_stop(returns, returns.size());
    }

    /// should_stop after `episodes` episodes of which `last` holds the returns of the last
    /// ones (at least the last 2 W, oldest first): what the trainer keeps, so the memory of a
    /// run does not grow with its episodes.
    [[nodiscard]] bool should_stop(const std::vector<double> &last,
                                   std::uint64_t episodes) const noexcept {
        const std::size_t k = last.size();
        const std::size_t w = window;
        if (w == 0 || k < 2 * w || episodes < 2 * static_cast<std::uint64_t>(w) ||
            episodes < min_episodes) {
            return false;
        }
        double recent = 0.0;
        double previous = 0.0;
        for (std::size_t i = k - 2 * w; i < k - w; ++i) {
            previous += last[i];
        }
        for (std::size_t i = k - w; i < k; ++i) {
            recent += last[i];
        }
        const double change = (recent - previous) / static_cast<double>(w);
        return std::abs(change) <= tolerance;
    }
};

/// Early stopping on the greedy policy: after every `every` episodes (K) the trainer runs one
/// greedy rollout without learning (evaluate_greedy with the fixed seed derive_seed(train seed,
/// 5), the same at every check, so an unchanged table gives an unchanged rollout even under
/// slip) and records it; training stops when the last `patience` (P) checks all reached the goal
/// with the same number of steps. every = 0: no checks; patience = 0: checks recorded, no stop.
/// The checks draw from their own generators, so the training episodes (and the table) up to
/// the stop are the same bits as with the rule off.
struct greedy_stopping {
    std::uint32_t every{50}; ///< K, episodes between two checks; 0: no checks.
    std::uint32_t patience{
        5}; ///< P, consecutive equal successful checks that stop training; 0: never.

    /// True when checks run.
    [[nodiscard]] constexpr bool checks() const noexcept { return every > 0; }
    /// True when the checks can stop training.
    [[nodiscard]] constexpr bool stops() const noexcept { return every > 0 && patience > 0; }
};

struct episode_record;

/// How `train` runs.
struct train_config {
    std::uint64_t episodes{1000}; ///< Episodes to train (fewer if early stopping fires).
    /// Exploration rate per episode (epsilon-greedy, evaluated once per episode). Empty: the
    /// study's exponential_schedule::halving_at_midpoint(1.0, episodes).
    std::optional<schedule> epsilon{};
    /// Step size per episode. Empty: the learner keeps the alpha it was built with.
    std::optional<schedule> alpha{};
    /// Root seed: the agent's generator (exploration and greedy ties) is rng(derive_seed(seed,
    /// 0)), the environment's (slip) rng(derive_seed(seed, 1)); the greedy checks use
    /// derive_seed(seed, 5). The learner is not reseeded (Double Q-learning's coin is seeded at
    /// construction). Same seed, same table, bit for bit.
    std::uint64_t seed{0};
    early_stopping early_stop{};   ///< The reward-plateau rule; off by default.
    greedy_stopping greedy_stop{}; ///< The greedy rule; on by default (K = 50, P = 5).
    /// The shortest path's length in steps (e.g. the BFS optimum), used to record when the
    /// greedy path first became optimal; negative: unknown, not recorded.
    std::int32_t optimal_steps{-1};
    bool record_episodes{true}; ///< Keep one episode_record per episode.
    /// Count the agent's visits per state in train_result::visits (where exploration went: a
    /// state never visited has its initial Q values). Off by default: it costs a vector of
    /// env.states() counters and one increment a step.
    bool count_visits{false};
    /// Called after every training episode with its record, whether or not it is kept: a
    /// caller that only aggregates (a learning curve in blocks) turns record_episodes off and
    /// keeps memory independent of the episodes trained. May be empty.
    std::function<void(const episode_record &)> on_episode{};
};

/// What one training episode did.
struct episode_record {
    double episode_return{0.0}; ///< Undiscounted sum of the rewards.
    std::uint32_t steps{0};     ///< Steps taken.
    double epsilon{0.0};        ///< Exploration rate used.
    bool success{false};        ///< Reached the goal.
    bool truncated{false};      ///< Stopped by the step cap.
};

/// One periodic greedy check (see greedy_stopping).
struct greedy_check {
    std::uint64_t episode{0}; ///< Episodes trained when the check ran (K, 2 K, ...).
    bool success{false};      ///< The greedy rollout reached the goal.
    std::uint32_t steps{0};   ///< Its steps (the step cap when it failed).
};

/// An episode count that may be censored: the event did not happen within the episodes trained.
struct censored_count {
    std::uint64_t episodes{
        0};              ///< Episodes trained when the event was first seen, else all trained.
    bool censored{true}; ///< True when the event never happened (episodes is then the total).
};

/// Why training ended.
enum class stop_reason : std::uint8_t {
    budget,        ///< All config.episodes ran.
    plateau,       ///< The reward-plateau rule (early_stopping) fired.
    greedy_stable, ///< The greedy rule (greedy_stopping) fired.
};

/// What `train` did.
struct train_result {
    std::vector<episode_record> episodes{};  ///< One per episode (when recorded).
    std::uint64_t training_steps{0};         ///< Environment steps over all episodes.
    std::uint64_t episodes_trained{0};       ///< Episodes run.
    bool stopped_early{false};               ///< Either stopping rule fired.
    stop_reason reason{stop_reason::budget}; ///< Which one, if any.
    std::vector<greedy_check> checks{};      ///< The periodic greedy checks, in order.
    /// Episodes to the first greedy check that reached the goal, censored at episodes_trained.
    /// Resolution: K episodes (the checks' period).
    censored_count to_success{};
    /// Episodes to the first greedy check whose path had config.optimal_steps steps, censored at
    /// episodes_trained (always censored when optimal_steps is unknown). Resolution: K episodes.
    censored_count to_optimal{};
    /// With config.count_visits, one counter per state (env.states()): the times a training
    /// episode was in the state, counting the start of each episode and the state each step ends
    /// in (a bump counts its cell again), so the counters sum to episodes_trained +
    /// training_steps. The greedy checks are not counted. Empty otherwise.
    std::vector<std::uint64_t> visits{};
};

/// One greedy rollout (epsilon = 0) under the environment's step cap.
struct greedy_result {
    bool success{false};        ///< Reached the goal.
    bool terminated{false};     ///< Ended by the goal or a terminating hazard.
    bool truncated{false};      ///< Stopped by the step cap.
    std::uint32_t steps{0};     ///< Steps taken.
    double episode_return{0.0}; ///< Undiscounted sum of the rewards.
    std::vector<point> path{};  ///< Cells visited, the start first (steps + 1 cells).
};

namespace detail {

/// Summary of one episode, before it becomes a record.
struct episode_summary {
    double episode_return;
    std::uint32_t steps;
    bool success;
    bool truncated;
};

/// The training inner loop: one episode of epsilon-greedy behaviour with `learner` updates.
/// Everything it touches is the Q-table, the transition table and two generators: no
/// allocation, no virtual call, epsilon fixed for the episode. `Slippery` false skips the slip
/// draw altogether (the caller checks that the slip is 0). `visits`, when not null, counts the
/// states the episode is in (train_result::visits).
template<bool Slippery, typename Learner, typename Cell>
episode_summary run_episode(Learner &learner, const basic_environment<Cell> &env,
                            const epsilon_greedy &policy, rng &agent, rng &world,
                            std::uint64_t *visits = nullptr) noexcept {
    using scalar = typename Learner::scalar_type;
    std::uint32_t s = env.start_state();
    if (visits != nullptr) { ++visits[s]; }
    if (env.terminal(s)) { return {0.0, 0, s == env.goal_state(), false}; }
    const auto choose = [&learner, &agent, &policy](std::uint32_t state) noexcept {
        return policy.choose(learner, state, agent);
    };
    const std::uint32_t cap = env.max_steps();
    double episode_return = 0.0;
    std::uint32_t steps = 0;
    std::uint32_t a = 0;
    if constexpr (Learner::needs_next_action) { a = choose(s); }
    for (;;) {
        if constexpr (!Learner::needs_next_action) { a = choose(s); }
        const transition &t = env.transition_of(s, Slippery ? env.slipped(a, world) : a);
        ++steps;
        episode_return += t.reward;
        const auto r = static_cast<scalar>(t.reward);
        if constexpr (Learner::needs_next_action) {
            const std::uint32_t a1 = t.terminal ? 0u : choose(t.next);
            learner.update(s, a, r, t.next, a1, t.terminal);
            a = a1;
        } else {
            learner.update(s, a, r, t.next, t.terminal);
        }
        s = t.next;
        if (visits != nullptr) { ++visits[s]; }
        if (t.terminal) { return {episode_return, steps, t.outcome == step_outcome::goal, false}; }
        if (steps >= cap) { return {episode_return, steps, false, true}; }
    }
}

} // namespace detail

namespace detail {

/// A greedy rollout from state `s` under env.max_steps() (see evaluate_greedy); `path` (when
/// not null) receives the cells visited, `s` first.
template<typename Policy, typename Cell>
greedy_result greedy_rollout(const Policy &policy, const basic_environment<Cell> &env,
                             std::uint32_t s, std::uint64_t seed, bool keep_path) {
    rng agent{derive_seed(seed, 3)};
    rng world{derive_seed(seed, 4)};
    greedy_result result;
    if (keep_path) { result.path.push_back(env.position(s)); }
    if (env.terminal(s)) {
        result.success = s == env.goal_state();
        result.terminated = true;
        return result;
    }
    while (result.steps < env.max_steps()) {
        const transition &t = env.transition_of(s, env.slipped(policy.greedy(s, agent), world));
        ++result.steps;
        result.episode_return += t.reward;
        s = t.next;
        if (keep_path) { result.path.push_back(env.position(s)); }
        if (t.terminal) {
            result.terminated = true;
            result.success = t.outcome == step_outcome::goal;
            return result;
        }
    }
    result.truncated = true;
    return result;
}

} // namespace detail

/// Trains `learner` on `env` for config.episodes episodes (or until a stopping rule fires),
/// choosing every training action through `behaviour` (its epsilon is set from the schedule
/// once per episode, at the episode's 0-based index). An episode starts on the start cell and
/// ends by termination (goal, terminating hazard: the last update does not bootstrap) or
/// truncation at env.max_steps() (the last update bootstraps). Alpha, if scheduled, is set the
/// same way. After every config.greedy_stop.every episodes a greedy check runs (see
/// greedy_stopping); the reward-plateau rule, when on, is checked after every episode.
/// Learner: q_learning, sarsa, expected_sarsa, double_q_learning (any Scalar), or any type with
/// their interface (see detail::tabular_learner). Preconditions: the learner's table has
/// env.states() rows; a learner with needs_policy was built with this same `behaviour`.
template<typename Learner, typename Cell>
train_result train(Learner &learner, const basic_environment<Cell> &env, const train_config &config,
                   epsilon_greedy &behaviour) {
    if constexpr (Learner::needs_policy) {
        PATHFINDER_ASSERT(&learner.policy() == &behaviour,
                          "the learner reads another behaviour policy");
    }
    // A reference, not a copy: copying the variant made g++ -O2 see an uninitialised member
    // (-Wmaybe-uninitialized, a false positive).
    const schedule fallback{exponential_schedule::halving_at_midpoint(1.0, config.episodes)};
    const schedule &epsilon = config.epsilon ? *config.epsilon : fallback;
    rng agent{derive_seed(config.seed, 0)};
    rng world{derive_seed(config.seed, 1)};
    const std::uint64_t check_seed = derive_seed(config.seed, 5);
    const greedy_stopping &greedy_rule = config.greedy_stop;
    train_result result;
    if (config.record_episodes) {
        result.episodes.reserve(
            static_cast<std::size_t>(std::min<std::uint64_t>(config.episodes, 1u << 20)));
    }
    std::vector<double> returns;
    if (config.count_visits) { result.visits.assign(env.states(), 0); }
    std::uint64_t *const visits = config.count_visits ? result.visits.data() : nullptr;
    std::uint32_t stable = 0;
    for (std::uint64_t episode = 0; episode < config.episodes; ++episode) {
        const double eps = epsilon(episode);
        behaviour.set_epsilon(eps);
        if (config.alpha) { learner.set_alpha((*config.alpha)(episode)); }
        const detail::episode_summary summary =
            env.slip() > 0.0
                ? detail::run_episode<true>(learner, env, behaviour, agent, world, visits)
                : detail::run_episode<false>(learner, env, behaviour, agent, world, visits);
        result.training_steps += summary.steps;
        ++result.episodes_trained;
        if (config.record_episodes || config.on_episode) {
            const episode_record record{summary.episode_return, summary.steps, eps, summary.success,
                                        summary.truncated};
            if (config.on_episode) { config.on_episode(record); }
            if (config.record_episodes) { result.episodes.push_back(record); }
        }
        if (greedy_rule.checks() && result.episodes_trained % greedy_rule.every == 0) {
            const greedy_result g =
                detail::greedy_rollout(learner, env, env.start_state(), check_seed, false);
            const greedy_check check{result.episodes_trained, g.success, g.steps};
            if (check.success && result.to_success.censored) {
                result.to_success = censored_count{check.episode, false};
            }
            if (check.success && config.optimal_steps >= 0 && result.to_optimal.censored &&
                check.steps == static_cast<std::uint32_t>(config.optimal_steps)) {
                result.to_optimal = censored_count{check.episode, false};
            }
            const bool same = check.success && !result.checks.empty() &&
                              result.checks.back().success &&
                              result.checks.back().steps == check.steps;
            stable = !check.success ? 0u : same ? stable + 1u : 1u;
            result.checks.push_back(check);
            if (greedy_rule.stops() && stable >= greedy_rule.patience) {
                result.stopped_early = true;
                result.reason = stop_reason::greedy_stable;
                break;
            }
        }
        if (config.early_stop.enabled()) {
            // Only the last 2 W returns matter: the oldest 2 W are dropped once 4 W are kept
            // (amortised O(1), and the sums see the same values in the same order).
            const std::size_t w = config.early_stop.window;
            if (returns.size() >= 4 * w) {
                returns.erase(returns.begin(),
                              returns.begin() + static_cast<std::ptrdiff_t>(2 * w));
            }
            returns.push_back(summary.episode_return);
            if (config.early_stop.should_stop(returns, result.episodes_trained)) {
                result.stopped_early = true;
                result.reason = stop_reason::plateau;
                break;
            }
        }
    }
    if (result.to_success.censored) { result.to_success.episodes = result.episodes_trained; }
    if (result.to_optimal.censored) { result.to_optimal.episodes = result.episodes_trained; }
    return result;
}

/// `train` with its own epsilon-greedy behaviour policy, for learners that do not read the
/// behaviour policy (all but Expected SARSA, which must be given the policy it was built with).
template<typename Learner, typename Cell>
train_result train(Learner &learner, const basic_environment<Cell> &env,
                   const train_config &config = {}) {
    static_assert(
        !Learner::needs_policy,
        "this learner reads the behaviour policy: pass the epsilon_greedy it was built with");
    epsilon_greedy behaviour;
    return train(learner, env, config, behaviour);
}

/// Builds a learner over `states` states: Expected SARSA gets `behaviour`, Double Q-learning
/// gets `seed` for its coin, the others ignore both. Lets generic code build any learner.
template<typename Learner>
[[nodiscard]] Learner make_learner(std::size_t states, const learner_params &params,
                                   const epsilon_greedy &behaviour, std::uint64_t seed = 0) {
    if constexpr (Learner::needs_policy) {
        return Learner{states, behaviour, params};
    } else if constexpr (std::is_constructible_v<Learner, std::size_t, const learner_params &,
                                                 std::uint64_t>) {
        return Learner{states, params, seed};
    } else {
        return Learner{states, params};
    }
}

/// One greedy rollout from the start under env.max_steps(): `policy.greedy(s, generator)` picks
/// each action (a learner or a basic_q_table; ties broken at random by rng(derive_seed(seed,
/// 3))), the environment slips as configured with rng(derive_seed(seed, 4)).
template<typename Policy, typename Cell>
[[nodiscard]] greedy_result
evaluate_greedy(const Policy &policy, const basic_environment<Cell> &env, std::uint64_t seed = 0) {
    return detail::greedy_rollout(policy, env, env.start_state(), seed, true);
}

/// How far the greedy policy reaches: see greedy_coverage.
struct coverage_result {
    std::size_t cells{0};    ///< Free non-terminal cells from which the goal can be reached.
    std::size_t reached{0};  ///< Those from which the greedy rollout reached the goal.
    double fraction{0.0};    ///< reached / cells (0 when cells is 0).
    double mean_excess{0.0}; ///< Mean over the reached cells of steps / shortest - 1.
};

/// Coverage of a greedy policy: from every free non-terminal cell from which the goal can be
/// reached (goal_distances >= 0), one greedy rollout as evaluate_greedy does from the start
/// (same seed for every cell); the fraction of cells whose rollout reached the goal and, over
/// those, the mean relative excess of its steps over the shortest path. It measures how good
/// the values are away from the start (the "noisy values in rarely visited areas").
template<typename Policy, typename Cell>
[[nodiscard]] coverage_result
greedy_coverage(const Policy &policy, const basic_environment<Cell> &env, std::uint64_t seed = 0) {
    const std::vector<std::int32_t> distance = goal_distances(env);
    coverage_result result;
    double excess = 0.0;
    for (std::uint32_t s = 0; s < env.states(); ++s) {
        if (!env.passable(s) || env.terminal(s) || distance[s] <= 0) { continue; }
        ++result.cells;
        const greedy_result g = detail::greedy_rollout(policy, env, s, seed, false);
        if (!g.success) { continue; }
        ++result.reached;
        excess += static_cast<double>(g.steps) / static_cast<double>(distance[s]) - 1.0;
    }
    if (result.cells > 0) {
        result.fraction = static_cast<double>(result.reached) / static_cast<double>(result.cells);
    }
    if (result.reached > 0) { result.mean_excess = excess / static_cast<double>(result.reached); }
    return result;
}

} // namespace pathfinder

#endif
