// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_LEARNER_HPP
#define PATHFINDER_RL_LEARNER_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "../core/random.hpp"
#include "fwd.hpp"
#include "q_table.hpp"

namespace pathfinder {

/// Step size, discount and initial value of a tabular learner.
struct learner_params {
    double alpha{0.1};  ///< Step size in (0, 1]; the trainer may override it per episode.
    double gamma{0.99}; ///< Discount in [0, 1].
    /// Initial value of every Q entry. With the default (cost) rewards every true value is at
    /// most 0, so 0 is optimistic: untried actions look better than tried ones and the agent
    /// explores until it finds the goal (see reward_config). With the `success` preset every
    /// true value is at least 0, so 0 is pessimistic there.
    double q_init{0.0};
};

namespace detail {

/// What the four learners share: the table, alpha, gamma and the greedy choice.
///
/// The learner interface, used by `train` without virtual calls (each learner is a concrete
/// type, the trainer a template):
/// - `update(s, a, r, s1, terminated)` (SARSA: `update(s, a, r, s1, a1, terminated)`, and
///   `needs_next_action` is true); `terminated` means s1 is terminal and is not bootstrapped
///   from; a truncated step passes false.
/// - `greedy(s, generator)`: the greedy action of the learner's value estimate, ties broken
///   uniformly at random.
/// - `table()`: the Q-table (Double Q-learning: the mean of its two tables, by value).
/// - `set_alpha`, `set_gamma`.
/// - `needs_policy`: true for a learner built with a reference to the behaviour policy (an
///   `epsilon_greedy`, Expected SARSA), whose `policy()` returns it; `train` then requires that
///   same policy object. The learners hold no exploration rate and no generator of the trainer:
///   epsilon lives in the policy, and Double Q-learning's own coin is seeded at construction.
template<typename Scalar>
class tabular_learner {
  public:
    /// float or double.
    using scalar_type = Scalar;
    /// The Q-table type.
    using table_type = basic_q_table<Scalar>;
    /// True for learners whose update needs the next action (SARSA).
    static constexpr bool needs_next_action = false;
    /// True for learners built with a reference to the behaviour policy (Expected SARSA).
    static constexpr bool needs_policy = false;

    /// A table of `states` rows, every entry params.q_init. The learners inherit it.
    explicit tabular_learner(std::size_t states, const learner_params &params = {})
        : table_{states, static_cast<Scalar>(params.q_init)},
          alpha_{static_cast<Scalar>(params.alpha)}, gamma_{static_cast<Scalar>(params.gamma)} {}

    /// The Q-table.
    [[nodiscard]] const table_type &table() const noexcept { return table_; }
    /// The Q-table.
    [[nodiscard]] table_type &table() noexcept { return table_; }
    /// Replaces the Q-table (e.g. by one loaded from a file). Precondition: same state count.
    void assign(const table_type &table) {
        PATHFINDER_ASSERT(table.states() == table_.states(), "Q-table of the wrong shape");
        table_ = table;
    }
    /// Greedy action in s, ties broken uniformly at random by `generator`.
    [[nodiscard]] std::uint32_t greedy(std::uint32_t s, rng &generator) const noexcept {
        return table_.greedy(s, generator);
    }

    /// Step size.
    [[nodiscard]] Scalar alpha() const noexcept { return alpha_; }
    /// Sets the step size.
    void set_alpha(double alpha) noexcept { alpha_ = static_cast<Scalar>(alpha); }
    /// Discount.
    [[nodiscard]] Scalar gamma() const noexcept { return gamma_; }
    /// Sets the discount.
    void set_gamma(double gamma) noexcept { gamma_ = static_cast<Scalar>(gamma); }

  protected:
    /// The update every tabular learner shares: Q(s, a) += alpha * (target - Q(s, a)) in `table`
    /// (the learner's own, or Double Q-learning's second table).
    void move_toward(table_type &table, std::uint32_t s, std::uint32_t a,
                     Scalar target) const noexcept {
        Scalar &q = table(s, a);
        q += alpha_ * (target - q);
        PATHFINDER_ASSERT(std::isfinite(static_cast<double>(q)),
                          "a Q-value became non-finite: the rewards or gamma are out of range");
    }

    table_type table_; // NOLINT: shared with the derived learners
    Scalar alpha_;     // NOLINT
    Scalar gamma_;     // NOLINT
};

} // namespace detail

} // namespace pathfinder

#endif
