// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DOUBLE_Q_LEARNING_HPP
#define PATHFINDER_RL_DOUBLE_Q_LEARNING_HPP

#include <cstddef>
#include <cstdint>

#include "../core/random.hpp"
#include "fwd.hpp"
#include "learner.hpp"

namespace pathfinder {

/// Double Q-learning (van Hasselt 2010): two tables A and B; each update picks one at random
/// (a fair coin from the learner's own generator) and moves it toward r + gamma * other(s1,
/// argmax_a this(s1, a)), the argmax ties broken at random by the same generator. The behaviour
/// and greedy policies use A + B; `table()` is (A + B) / 2.
template<typename Scalar>
class basic_double_q_learning : public detail::tabular_learner<Scalar> {
    using base = detail::tabular_learner<Scalar>;

  public:
    /// The Q-table type.
    using table_type = typename base::table_type;

    /// A learner over `states` states; `seed` seeds the coin and the target's tie-breaking (the
    /// trainer does not touch it: runs before this interface change reseeded it with
    /// derive_seed(train seed, 2), so pass that to reproduce them).
    explicit basic_double_q_learning(std::size_t states, const learner_params &params = {},
                                     std::uint64_t seed = 0)
        : base{states, params}, table_b_{this->table_}, rng_{seed} {}

    /// One update from (s, a, r, s1); `terminated`: s1 is terminal.
    void update(std::uint32_t s, std::uint32_t a, Scalar r, std::uint32_t s1,
                bool terminated) noexcept {
        const bool update_a = (rng_() >> 63) == 0;
        table_type &self = update_a ? this->table_ : table_b_;
        const table_type &other = update_a ? table_b_ : this->table_;
        Scalar target = r;
        if (!terminated) { target += this->gamma_ * other(s1, self.greedy(s1, rng_)); }
        this->move_toward(self, s, a, target);
    }

    /// Greedy action of A + B in s, ties broken uniformly at random by `generator`.
    [[nodiscard]] std::uint32_t greedy(std::uint32_t s, rng &generator) const noexcept {
        const Scalar *a = this->table_.row(s);
        const Scalar *b = table_b_.row(s);
        const Scalar sum[4] = {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]};
        return detail::greedy4(sum, generator);
    }

    /// (A + B) / 2, computed on each call.
    [[nodiscard]] table_type table() const {
        return table_type{typename table_type::matrix_type{
            (this->table_.matrix() + table_b_.matrix()) / Scalar{2}}};
    }
    /// Table A.
    [[nodiscard]] const table_type &table_a() const noexcept { return this->table_; }
    /// Table A.
    [[nodiscard]] table_type &table_a() noexcept { return this->table_; }
    /// Table B.
    [[nodiscard]] const table_type &table_b() const noexcept { return table_b_; }
    /// Table B.
    [[nodiscard]] table_type &table_b() noexcept { return table_b_; }
    /// Sets both tables to `table`. Precondition: same state count.
    void assign(const table_type &table) {
        base::assign(table);
        table_b_ = table;
    }

  private:
    table_type table_b_;
    rng rng_;
};

} // namespace pathfinder

#endif
