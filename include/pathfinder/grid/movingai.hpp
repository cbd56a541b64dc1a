// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_GRID_MOVINGAI_HPP
#define PATHFINDER_GRID_MOVINGAI_HPP

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "../config/config.hpp"
#include "../core/error.hpp"
#include "../core/point.hpp"
#include "grid.hpp"
#include "text_reader.hpp"

namespace pathfinder {

/// How MovingAI terrain letters are read.
struct movingai_options {
    /// `S` (swamp) is passable by default, as the format page says; some tools treat it as
    /// blocked.
    bool swamp_passable{true};
};

/// Reads a MovingAI `.map` without throwing.
///
/// Header: `type octile`, then `height H` and `width W` (either order), then `map`, then H rows
/// of W characters. `.` and `G` are passable, `@ O T W` blocked, `S` as configured. Declared
/// sizes above max_grid_side, or more than max_grid_cells cells, are refused before allocating.
[[nodiscard]] inline parse_result<grid> try_read_movingai_map(std::istream &in,
                                                              std::string_view file = "<stream>",
                                                              movingai_options options = {}) {
    detail::line_reader reader{in, file};
    std::string line;
    std::int64_t width = -1, height = -1;
    bool have_type = false;
    for (;;) {
        if (!reader.next(line)) {
            return reader.fail_at(reader.line(), 0, "the header ends before the `map` line");
        }
        const auto fields = detail::split_fields(line);
        if (fields.empty()) { continue; }
        const std::string_view key = fields[0].text;
        if (key == "map" && fields.size() == 1) { break; }
        if (fields.size() != 2) {
            return reader.fail("header line must be `type octile`, `height H`, `width W` or `map`", 1);
        }
        if (key == "type") {
            if (fields[1].text != "octile") {
                return reader.fail("unsupported map type '" + std::string{fields[1].text} +
                                       "' (only octile)",
                                   fields[1].column);
            }
            have_type = true;
        } else if (key == "height" || key == "width") {
            const auto value = detail::parse_integer(fields[1].text);
            if (!value || *value <= 0) {
                return reader.fail(std::string{key} + " must be a positive integer", fields[1].column);
            }
            if (*value > max_grid_side) {
                return reader.fail(std::string{key} + " " + std::string{fields[1].text} +
                                       " exceeds the limit of " + std::to_string(max_grid_side),
                                   fields[1].column);
            }
            (key == "height" ? height : width) = *value;
        } else {
            return reader.fail("unknown header key '" + std::string{key} + "'", 1);
        }
    }
    if (!have_type) { return reader.fail("header has no `type octile` line"); }
    if (width < 0 || height < 0) { return reader.fail("header lacks `height` or `width`"); }
    if (width * height > max_grid_cells) {
        return reader.fail("declared size " + std::to_string(width) + " x " + std::to_string(height) +
                           " exceeds the limit of " + std::to_string(max_grid_cells) + " cells");
    }
    grid map{static_cast<std::int32_t>(width), static_cast<std::int32_t>(height)};
    std::int32_t y = 0;
    while (reader.next(line)) {
        if (y == height) {
            if (line.find_first_not_of(" \t") == std::string::npos) { continue; }
            return reader.fail("more rows than the header's height " + std::to_string(height));
        }
        if (static_cast<std::int64_t>(line.size()) != width) {
            return reader.fail("row has " + std::to_string(line.size()) +
                                   " characters, the header says width " + std::to_string(width),
                               std::min<std::size_t>(line.size(), static_cast<std::size_t>(width)) + 1);
        }
        for (std::int32_t x = 0; x < width; ++x) {
            switch (line[static_cast<std::size_t>(x)]) {
            case '.':
            case 'G': break;
            case '@':
            case 'O':
            case 'T':
            case 'W': map.set_blocked(x, y); break;
            case 'S':
                if (!options.swamp_passable) { map.set_blocked(x, y); }
                break;
            default:
                return reader.fail("unknown terrain character " +
                                       detail::quote_char(line[static_cast<std::size_t>(x)]) +
                                       " (expected . G @ O T W S)",
                                   static_cast<std::size_t>(x) + 1);
            }
        }
        ++y;
    }
    if (y != height) {
        return reader.fail_at(reader.line(), 0,
                              "the header says height " + std::to_string(height) + " but the file has " +
                                  std::to_string(y) + " rows");
    }
    return map;
}

/// Loads a MovingAI `.map` file without throwing.
[[nodiscard]] inline parse_result<grid> try_load_movingai_map(const std::filesystem::path &path,
                                                              movingai_options options = {}) {
    auto in = detail::open_input(path);
    if (!in) { return in.error(); }
    return try_read_movingai_map(in.value(), path.string(), options);
}

/// One problem of a MovingAI `.scen` file.
struct scenario_problem {
    std::int32_t bucket{0};       ///< Difficulty bucket.
    std::string map;              ///< Map file name as written in the scenario.
    std::int32_t map_width{0};    ///< Width the scenario expects (the `.scen` gives width first).
    std::int32_t map_height{0};   ///< Height the scenario expects.
    point start;                  ///< Start cell.
    point goal;                   ///< Goal cell.
    double optimal_length{0.0};   ///< Optimal 8-connected length, sqrt(2) diagonals, no corner cutting.
    std::size_t line{0};          ///< 1-based line of the problem in its file, for messages.
};

/// A MovingAI `.scen` file.
struct scenario {
    std::string version;                    ///< "1" or "1.0".
    std::vector<scenario_problem> problems; ///< In file order.
};

/// Reads a `.scen` (`version 1` or `version 1.0`; fields separated by tabs or spaces) without
/// throwing. Columns: bucket, map, width, height, start x, start y, goal x, goal y, optimal length.
[[nodiscard]] inline parse_result<scenario> try_read_scenario(std::istream &in,
                                                              std::string_view file = "<stream>") {
    detail::line_reader reader{in, file};
    std::string line;
    scenario result;
    while (reader.next(line)) {
        const auto fields = detail::split_fields(line);
        if (fields.empty()) { continue; }
        if (result.version.empty()) {
            if (fields.size() != 2 || fields[0].text != "version" ||
                (fields[1].text != "1" && fields[1].text != "1.0")) {
                return reader.fail("the first line must be `version 1` or `version 1.0`", 1);
            }
            result.version = std::string{fields[1].text};
            continue;
        }
        if (fields.size() != 9) {
            return reader.fail("expected 9 fields (bucket map width height start_x start_y goal_x "
                               "goal_y optimal_length), found " +
                                   std::to_string(fields.size()),
                               1);
        }
        scenario_problem problem;
        problem.map = std::string{fields[1].text};
        std::int64_t numbers[7] = {};
        const std::size_t integer_fields[7] = {0, 2, 3, 4, 5, 6, 7};
        static constexpr const char *names[7] = {"bucket", "width", "height", "start x",
                                                 "start y", "goal x", "goal y"};
        for (int i = 0; i < 7; ++i) {
            const auto &field = fields[integer_fields[i]];
            const auto value = detail::parse_integer(field.text);
            if (!value || *value < 0 || *value > max_grid_side) {
                return reader.fail(std::string{names[i]} + " '" + std::string{field.text} +
                                       "' is not an integer in 0.." + std::to_string(max_grid_side),
                                   field.column);
            }
            numbers[i] = *value;
        }
        problem.bucket = static_cast<std::int32_t>(numbers[0]);
        problem.map_width = static_cast<std::int32_t>(numbers[1]);
        problem.map_height = static_cast<std::int32_t>(numbers[2]);
        problem.start = point{static_cast<std::int32_t>(numbers[3]), static_cast<std::int32_t>(numbers[4])};
        problem.goal = point{static_cast<std::int32_t>(numbers[5]), static_cast<std::int32_t>(numbers[6])};
        if (static_cast<std::int64_t>(problem.map_width) * problem.map_height > max_grid_cells) {
            return reader.fail("scenario map size " + std::to_string(problem.map_width) + " x " +
                                   std::to_string(problem.map_height) + " exceeds the limit of " +
                                   std::to_string(max_grid_cells) + " cells",
                               fields[2].column);
        }
        if (problem.start.x >= problem.map_width || problem.start.y >= problem.map_height ||
            problem.goal.x >= problem.map_width || problem.goal.y >= problem.map_height) {
            return reader.fail("start or goal lies outside the scenario's " +
                                   std::to_string(problem.map_width) + " x " +
                                   std::to_string(problem.map_height) + " map",
                               fields[4].column);
        }
        const auto length = detail::parse_finite(fields[8].text);
        if (!length || *length < 0) {
            return reader.fail("optimal length '" + std::string{fields[8].text} +
                                   "' is not a finite non-negative number",
                               fields[8].column);
        }
        problem.optimal_length = *length;
        problem.line = reader.line();
        result.problems.push_back(std::move(problem));
    }
    if (result.version.empty()) { return parse_failure{std::string{file}, 0, 0, "empty scenario file"}; }
    return result;
}

/// Loads a `.scen` file without throwing.
[[nodiscard]] inline parse_result<scenario> try_load_scenario(const std::filesystem::path &path) {
    auto in = detail::open_input(path);
    if (!in) { return in.error(); }
    return try_read_scenario(in.value(), path.string());
}

/// Where the map of the scenario file `scen_path` is: `X.map` beside `X.map.scen` when it
/// exists, else the file name the scenario's first problem gives, looked up beside the `.scen`
/// (scenarios often carry a path from another machine, such as `maps/dao/arena.map`).
[[nodiscard]] inline std::filesystem::path scenario_map_path(const std::filesystem::path &scen_path,
                                                             const scenario &scen) {
    std::filesystem::path beside = scen_path;
    beside.replace_extension();
    std::error_code ec;
    if (beside.extension() == ".map" && std::filesystem::is_regular_file(beside, ec)) { return beside; }
    if (!scen.problems.empty()) {
        return scen_path.parent_path() / std::filesystem::path{scen.problems.front().map}.filename();
    }
    return beside;
}

/// Nearest-neighbour scaling of `map` to `width` x `height`: target cell (x, y) copies source
/// cell (floor(x * W / width), floor(y * H / height)). The format asks for this when a
/// scenario's size differs from its map file.
template<typename Cell>
[[nodiscard]] basic_grid<Cell> scale_nearest(const basic_grid<Cell> &map, std::int32_t width,
                                             std::int32_t height) {
    basic_grid<Cell> scaled{width, height};
    for (std::int32_t y = 0; y < height; ++y) {
        const auto sy = static_cast<std::int32_t>(static_cast<std::int64_t>(y) * map.height() / height);
        for (std::int32_t x = 0; x < width; ++x) {
            const auto sx = static_cast<std::int32_t>(static_cast<std::int64_t>(x) * map.width() / width);
            scaled.set_cost(x, y, map.cost(sx, sy));
            if (map.hazard(sx, sy)) { scaled.set_hazard(x, y); }
        }
    }
    return scaled;
}

/// `map` at the size `problem` expects: itself when the sizes agree, scaled otherwise.
template<typename Cell>
[[nodiscard]] basic_grid<Cell> fit_to_scenario(const basic_grid<Cell> &map, const scenario_problem &problem) {
    if (map.width() == problem.map_width && map.height() == problem.map_height) { return map; }
    return scale_nearest(map, problem.map_width, problem.map_height);
}

#if PATHFINDER_HAS_EXCEPTIONS
/// Reads a MovingAI `.map`; throws parse_error.
[[nodiscard]] inline grid read_movingai_map(std::istream &in, std::string_view file = "<stream>",
                                            movingai_options options = {}) {
    auto result = try_read_movingai_map(in, file, options);
    if (!result) { throw parse_error{result.error()}; }
    return std::move(result).value();
}
/// Loads a MovingAI `.map` file; throws parse_error.
[[nodiscard]] inline grid load_movingai_map(const std::filesystem::path &path, movingai_options options = {}) {
    auto result = try_load_movingai_map(path, options);
    if (!result) { throw parse_error{result.error()}; }
    return std::move(result).value();
}
/// Reads a `.scen`; throws parse_error.
[[nodiscard]] inline scenario read_scenario(std::istream &in, std::string_view file = "<stream>") {
    auto result = try_read_scenario(in, file);
    if (!result) { throw parse_error{result.error()}; }
    return std::move(result).value();
}
/// Loads a `.scen` file; throws parse_error.
[[nodiscard]] inline scenario load_scenario(const std::filesystem::path &path) {
    auto result = try_load_scenario(path);
    if (!result) { throw parse_error{result.error()}; }
    return std::move(result).value();
}
#endif

/// Writes `map` as a MovingAI `.map` (`.` passable, `@` blocked; costs and hazards are not part
/// of the format and are dropped).
template<typename Cell>
void write_movingai_map(std::ostream &out, const basic_grid<Cell> &map) {
    out << "type octile\nheight " << map.height() << "\nwidth " << map.width() << "\nmap\n";
    for (std::int32_t y = 0; y < map.height(); ++y) {
        for (std::int32_t x = 0; x < map.width(); ++x) { out << (map.passable(x, y) ? '.' : '@'); }
        out << '\n';
    }
}

} // namespace pathfinder

#endif
