// SPDX-License-Identifier: MIT
// The program every consumer project builds: one A* query on a small map, checked against the
// known optimum, so "it links" also means "it works".
#include <cstdio>

#if defined(PATHFINDER_CONSUMER_SINGLE_HEADER)
#include "pathfinder_search.hpp"
#elif defined(PATHFINDER_CONSUMER_ENGINE)
// An engine vendoring the source tree takes the standard-library-only modules it uses.
#include <pathfinder/config/version.hpp>
#include <pathfinder/grid.hpp>
#include <pathfinder/search.hpp>
#else
#include <pathfinder/pathfinder.hpp>
#endif

int main() {
    const auto map = pathfinder::parse_ascii_map("S.#.\n..#.\n...G\n");
    const auto result = pathfinder::find_path(map.map, *map.start, *map.goal);
    std::printf("pathfinder %s: cost %.6f\n", PATHFINDER_VERSION_STRING, result.cost);
    // 8-connected, no corner cutting: (0,0) -> (1,1) diagonally, then (1,2), (2,2), (3,2): the
    // diagonal (1,1) -> (2,2) would cut the wall at (2,1). Cost sqrt(2) + 3.
    const double expected = 1.4142135623730951 + 3;
    return result.found() && result.cost > expected - 1e-9 && result.cost < expected + 1e-9 ? 0 : 1;
}
