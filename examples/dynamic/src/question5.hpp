// SPDX-License-Identifier: MIT
// Question 5 of the study, "Dynamic obstacles and partial observation" (#25): the planners, the
// hybrid agent of the paper's section IX.A with each local policy and the paper's per-map
// tabular Q-learning, on the same episodes among moving obstacles, with and without a sensor.
// A preset of its own (`pathfinder_dynamic study`), kept apart from the default study's 60 s.
#ifndef PATHFINDER_EXAMPLES_DYNAMIC_QUESTION5_HPP
#define PATHFINDER_EXAMPLES_DYNAMIC_QUESTION5_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pathfinder::question5 {

/// What a question 5 run does.
struct settings {
    std::uint64_t seed{5};  ///< Root seed of the maps, episodes, training and bootstrap.
    bool quick{false};      ///< One generated map a size, two episodes a cell: a smoke run.
    std::size_t threads{1}; ///< Worker threads (the files do not depend on it).
    bool no_timing{false};  ///< Blank every time column, so the files repeat exactly.
    std::string movingai{}; ///< Directory of the MovingAI maps; empty: none (skipped visibly).
    std::string command{};  ///< The command line, as the manifest records it.
};

/// The files of a run, by name ("report.md", "dynamic.csv", ...), in the order written.
struct output_file {
    std::string name;     ///< File name inside the output directory.
    std::string contents; ///< Its bytes.
};

/// Runs question 5 and returns its files. `progress(done, total)` (may be empty) is called on
/// the calling thread as episodes finish. Throws std::runtime_error for a map that cannot be
/// read.
[[nodiscard]] std::vector<output_file>
run(const settings &s, const std::function<void(std::size_t, std::size_t)> &progress = {});

} // namespace pathfinder::question5

#endif
