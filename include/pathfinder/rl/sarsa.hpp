// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_SARSA_HPP
#define PATHFINDER_RL_SARSA_HPP

#include <cstddef>
#include <cstdint>

#include "fwd.hpp"
#include "learner.hpp"

namespace pathfinder {

/// SARSA (on-policy): Q(s, a) += alpha * (r + gamma * Q(s1, a1) - Q(s, a)), where a1 is the
/// action the behaviour policy takes next in s1; without the gamma term when s1 is terminal.
template<typename Scalar>
class basic_sarsa : public detail::tabular_learner<Scalar> {
    using base = detail::tabular_learner<Scalar>;

  public:
    /// The trainer chooses a1 before the update and passes it.
    static constexpr bool needs_next_action = true;

    /// A learner over `states` states: (states, learner_params = {}).
    using base::base;

    /// One update from (s, a, r, s1, a1); `terminated`: s1 is terminal (a1 is then ignored).
    void update(std::uint32_t s, std::uint32_t a, Scalar r, std::uint32_t s1, std::uint32_t a1,
                bool terminated) noexcept {
        const Scalar target = terminated ? r : r + this->gamma_ * this->table_(s1, a1);
        this->move_toward(this->table_, s, a, target);
    }
};

} // namespace pathfinder

#endif
