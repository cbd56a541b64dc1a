// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_EXPECTED_SARSA_HPP
#define PATHFINDER_RL_EXPECTED_SARSA_HPP

#include <cstddef>
#include <cstdint>

#include "fwd.hpp"
#include "learner.hpp"
#include "policy.hpp"

namespace pathfinder {

/// Expected SARSA: the target is the expectation of Q(s1, .) under the behaviour policy,
/// r + gamma * (epsilon * mean_a Q(s1, a) + (1 - epsilon) * max_a Q(s1, a)) (see
/// epsilon_greedy::expected_value). The learner is built with a reference to the epsilon_greedy
/// policy that behaves (as in AI-Toolbox), reads its epsilon at each update and keeps none of
/// its own; pass the same policy to `train`, which sets its epsilon every episode.
template<typename Scalar>
class basic_expected_sarsa : public detail::tabular_learner<Scalar> {
    using base = detail::tabular_learner<Scalar>;

  public:
    /// The learner reads the behaviour policy it was built with.
    static constexpr bool needs_policy = true;

    /// A learner over `states` states whose targets follow `policy` (which must outlive it).
    basic_expected_sarsa(std::size_t states, const epsilon_greedy &policy,
                         const learner_params &params = {})
        : base{states, params}, policy_{&policy} {}

    /// The behaviour policy the targets follow.
    [[nodiscard]] const epsilon_greedy &policy() const noexcept { return *policy_; }

    /// One update from (s, a, r, s1); `terminated`: s1 is terminal.
    void update(std::uint32_t s, std::uint32_t a, Scalar r, std::uint32_t s1,
                bool terminated) noexcept {
        Scalar target = r;
        if (!terminated) { target += this->gamma_ * policy_->expected_value(this->table_.row(s1)); }
        this->move_toward(this->table_, s, a, target);
    }

  private:
    const epsilon_greedy *policy_;
};

} // namespace pathfinder

#endif
