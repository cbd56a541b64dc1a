// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_Q_LEARNING_HPP
#define PATHFINDER_RL_Q_LEARNING_HPP

#include <cstddef>
#include <cstdint>

#include "fwd.hpp"
#include "learner.hpp"

namespace pathfinder {

/// Watkins' Q-learning (the study's learner):
/// Q(s, a) += alpha * (r + gamma * max_a' Q(s1, a') - Q(s, a)), without the gamma term when s1
/// is terminal.
template<typename Scalar>
class basic_q_learning : public detail::tabular_learner<Scalar> {
    using base = detail::tabular_learner<Scalar>;

  public:
    /// A learner over `states` states: (states, learner_params = {}).
    using base::base;

    /// One update from the transition (s, a, r, s1); `terminated`: s1 is terminal.
    void update(std::uint32_t s, std::uint32_t a, Scalar r, std::uint32_t s1,
                bool terminated) noexcept {
        const Scalar target = terminated ? r : r + this->gamma_ * this->table_.max(s1);
        this->move_toward(this->table_, s, a, target);
    }
};

} // namespace pathfinder

#endif
