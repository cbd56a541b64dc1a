// SPDX-License-Identifier: MIT
// The whole of pathfinder. The config, core, grid, search and schedule modules need only the
// standard library; rl needs Eigen, stats Boost.Math. Include a module header
// (pathfinder/search.hpp, ...) instead to pay only for what you use.
#ifndef PATHFINDER_PATHFINDER_HPP
#define PATHFINDER_PATHFINDER_HPP

#include "core.hpp"
#include "grid.hpp"
#include "rl.hpp"
#include "schedule.hpp"
#include "search.hpp"
#include "stats.hpp"

#endif
