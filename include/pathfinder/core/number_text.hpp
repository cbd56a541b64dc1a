// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_CORE_NUMBER_TEXT_HPP
#define PATHFINDER_CORE_NUMBER_TEXT_HPP

#include <cstdio>
#include <cstdlib>
#include <string>

#include "../config/config.hpp"

namespace pathfinder::detail {

/// The shortest decimal that reads back as `x` ("0.2", "0.173", "1e+20"), like fmt's "{}".
/// Zero of either sign is "0": "-0" would read back in TOML as the integer 0, so writing it
/// would not round-trip a study file (found by the study-file fuzzer). Non-finite values give
/// printf's "inf"/"nan"; callers that write files refuse those first.
[[nodiscard]] inline std::string shortest_decimal(double x) {
    if (x == 0.0) { return "0"; }
    char buffer[40];
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
        if (std::strtod(buffer, nullptr) == x) { break; }
    }
    return buffer;
}

} // namespace pathfinder::detail

#endif
