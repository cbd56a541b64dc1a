// SPDX-License-Identifier: MIT
// A fixed random batch for the network tests (mlp.cpp, conv_front.cpp).
#ifndef PATHFINDER_TESTS_RL_DQN_RANDOM_BATCH_HPP
#define PATHFINDER_TESTS_RL_DQN_RANDOM_BATCH_HPP

#include <cstdint>

#include <Eigen/Core>

#include "pathfinder/core/random.hpp"

namespace pathfinder::test {

/// A rows x cols matrix of doubles uniform in [-1, 1] from rng(seed), column by column.
inline Eigen::MatrixXd random_batch(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
    rng random{seed};
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c) {
        for (Eigen::Index r = 0; r < rows; ++r) {
            m(r, c) = 2.0 * random.uniform01() - 1.0;
        }
    }
    return m;
}

} // namespace pathfinder::test

#endif
