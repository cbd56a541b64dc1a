// SPDX-License-Identifier: MIT
// Instantiates the templates of the standard-library-only headers for every cell type, so the
// engine flags check (engine_flags.cmake) sees their bodies: a template is only checked for
// warnings once it is instantiated. Never run; -fsyntax-only.
#include <cstdint>
#include <sstream>
#include <vector>

#if defined(PATHFINDER_ENGINE_FLAGS_SINGLE_HEADER)
#include "pathfinder_search.hpp"
#else
#include "pathfinder/core.hpp"
#include "pathfinder/grid.hpp"
#include "pathfinder/schedule.hpp"
#include "pathfinder/search.hpp"
#endif

namespace pf = pathfinder;

namespace {

template<typename Cell>
void use_cell_type() {
    pf::basic_grid<Cell> map{10, 10};
    map.set_cost(2, 2, Cell{3});
    const std::vector<pf::point> path{{0, 0}, {1, 1}};
    for (const auto moves : {pf::connectivity::four, pf::connectivity::eight}) {
        pf::search_options options;
        options.moves.connectivity = moves;
        pf::basic_astar<Cell> astar{map, options};
        (void)astar.find_path({0, 0}, {9, 9});
        (void)astar.resume(10);
        (void)pf::find_path(map, {0, 0}, {9, 9}, options);
        (void)pf::path_cost(map, path, options.moves);
        (void)pf::dijkstra_distances(map, {0, 0}, options.moves);
    }
    pf::basic_jps<Cell> jps{map};
    (void)jps.find_path({0, 0}, {9, 9});
    (void)jps.resume(10);
    pf::basic_jps_plus<Cell> jps_plus{map};
    (void)jps_plus.find_path({0, 0}, {9, 9});
    (void)pf::bfs_distances(map, {0, 0});
    (void)pf::line_of_sight(map, {0, 0}, {3, 3});
    (void)pf::smooth_path(map, path);
    const pf::connected_components components{map};
    (void)components.current_for(map);
    (void)pf::scale_nearest(map, 5, 5);
    std::ostringstream out;
    pf::write_movingai_map(out, map);
}

} // namespace

/// Referenced so the instantiations are not discarded as unused.
void pathfinder_engine_flags_use() {
    use_cell_type<std::uint8_t>();
    use_cell_type<std::uint16_t>();
    use_cell_type<std::uint32_t>();
#if !defined(PATHFINDER_ENGINE_FLAGS_SINGLE_HEADER)
    const pf::schedule epsilon{};
    (void)epsilon(3);
    (void)epsilon.get_if<pf::constant_schedule>();
#endif
}
