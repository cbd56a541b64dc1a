// SPDX-License-Identifier: MIT
// Data and a comparison shared by the statistics tests (one definition, so the test files can
// also be compiled together as one unity translation unit).
#ifndef PATHFINDER_TESTS_STATS_TEST_DATA_HPP
#define PATHFINDER_TESTS_STATS_TEST_DATA_HPP

#include <algorithm>
#include <cmath>
#include <vector>

namespace stats_test {

/// R datasets::sleep, extra hours of sleep for groups 1 and 2 (Cushny and Peebles 1905).
inline const std::vector<double> sleep1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
/// The second group of R datasets::sleep.
inline const std::vector<double> sleep2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

/// |a - b| within `rel` of the larger magnitude.
[[nodiscard]] inline bool close(double a, double b, double rel) {
    return std::fabs(a - b) <= rel * std::max(std::fabs(a), std::fabs(b));
}

} // namespace stats_test

#endif
