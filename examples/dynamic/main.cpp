// SPDX-License-Identifier: MIT
// pathfinder_dynamic: runs an agent through a map with K moving obstacles over a set of seeded
// episodes (#25) and prints success, collisions, steps over the hindsight optimum (space-time A*
// knowing every future obstacle cell) and the decision time per step.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#if defined(_WIN32)
#include <io.h>
#define PATHFINDER_ISATTY _isatty
#define PATHFINDER_FILENO _fileno
#else
#include <unistd.h>
#define PATHFINDER_ISATTY isatty
#define PATHFINDER_FILENO fileno
#endif

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "pathfinder/grid/map_file.hpp"
#include "pathfinder/rl/dynamic_episodes.hpp"
#include "question5.hpp"

namespace {

using namespace pathfinder;

constexpr const char *description =
    "Runs an agent from a start to a goal through a map with K moving obstacles (random walkers "
    "or patrollers, seeded), one episode per obstacle seed, and compares each walk with the "
    "hindsight optimum: the fewest steps without a collision knowing every future obstacle "
    "cell (space-time A*). A collision is ending a step on an obstacle's cell or swapping "
    "places with one. Agents: hybrid-astar (a global A*, JPS or JPS+ path on the known map and "
    "a local A* to the next waypoint with the obstacles' cells blocked), hybrid-q (the same "
    "global path and a tabular Q-learning local policy over an egocentric state, trained first "
    "on generated maps), replanning-astar (A* to the goal every step with the obstacles' cells "
    "blocked). Without --start/--goal the map's S and G are used, or, when it has none, every "
    "episode draws its own pair at least --min-steps apart. Actions: four moves and waiting. "
    "`pathfinder_dynamic study` runs question 5 of the study (see its --help).";

constexpr const char *study_description =
    "Question 5 of the study, \"Dynamic obstacles and partial observation\": repeated A*, D* "
    "Lite, A* replanning every step, the hybrid agent with the A* and with the tabular "
    "Q-learning local policy, and the paper's per-map tabular Q-learning, on the same episodes "
    "(generated 20 x 20 and 32 x 32 maps and three MovingAI maps; no, few and many random "
    "walkers; sensor unlimited and radius 3). Writes report.md (with the verdict on the "
    "paper's claim that learning becomes indispensable), dynamic.csv, success.svg, "
    "collisions.svg and manifest.json into --out, atomically.";

struct settings {
    std::string map_file;
    std::optional<point> start, goal;
    std::string agent{"hybrid-astar"};
    std::string planner{"astar"};
    std::string motion{"random-walk"};
    std::string collision{"penalise"};
    std::uint64_t episodes{10};
    std::uint64_t obstacles{10};
    std::uint64_t patrol_length{8};
    std::uint64_t sensor{0};
    std::uint64_t max_steps{2000};
    std::uint64_t min_steps{20};
    std::uint64_t lookahead{2};
    std::uint64_t stuck_steps{8};
    std::uint64_t slice{512};
    std::uint64_t train_episodes{4000};
    std::uint64_t train_seed{1};
    std::uint64_t seed{1};
    bool json{false};
    read_options limits{};
    cli::memory_budget memory{};
};

/// What a map cell may cost: the grid and its reading (2), the agent's marks and stamps (8), the
/// known map (1), A*'s state twice (global and local: 32), the local copy of the map (1), the
/// distance field of the hindsight optimum and of drawing tasks (12): 64 bytes, rounded up.
constexpr std::uint64_t bytes_per_cell = 64;

void add_flags(CLI::App &app, settings &s) {
    app.add_option("--map", s.map_file, "an ASCII or MovingAI map")->required();
    cli::add_point(app, "--start", s.start, "start cell (default: the map's S, else drawn)");
    cli::add_point(app, "--goal", s.goal, "goal cell (default: the map's G, else drawn)");
    app.add_option("--agent", s.agent, "hybrid-astar, hybrid-q or replanning-astar")
        ->check(cli::one_of({"hybrid-astar", "hybrid-q", "replanning-astar"}, "agent"))
        ->capture_default_str();
    app.add_option("--planner", s.planner, "the hybrid's global planner: astar, jps, jps-plus")
        ->check(cli::one_of({"astar", "jps", "jps-plus"}, "planner"))
        ->capture_default_str();
    app.add_option("--obstacles", s.obstacles, "K, moving obstacles per episode")
        ->check(cli::count_in(0, 1000000))
        ->capture_default_str();
    app.add_option("--motion", s.motion, "random-walk or patrol")
        ->check(cli::one_of({"random-walk", "patrol"}, "motion"))
        ->capture_default_str();
    app.add_option("--patrol-length", s.patrol_length, "cells of a generated patrol route")
        ->check(cli::count_in(2, 100000))
        ->capture_default_str();
    app.add_option("--sensor", s.sensor,
                   "sensor radius R: walls and obstacles seen within Chebyshev R (0: all)")
        ->check(cli::count_in(0, 1024))
        ->capture_default_str();
    app.add_option("--collision", s.collision, "penalise (count and go on) or terminate")
        ->check(cli::one_of({"penalise", "terminate"}, "collision mode"))
        ->capture_default_str();
    app.add_option("--episodes", s.episodes, "episodes (obstacle seeds)")
        ->check(cli::count_in(1, 100000))
        ->capture_default_str();
    app.add_option("--max-steps", s.max_steps, "step cap of an episode")
        ->check(cli::count_in(1, 10000000))
        ->capture_default_str();
    app.add_option("--min-steps", s.min_steps, "least start-goal steps when pairs are drawn")
        ->check(cli::count_in(1, 100000))
        ->capture_default_str();
    app.add_option("--lookahead", s.lookahead, "waypoint: path cells past the furthest reached")
        ->check(cli::count_in(1, 1000))
        ->capture_default_str();
    app.add_option("--stuck-steps", s.stuck_steps, "decisions without progress before a replan")
        ->check(cli::count_in(1, 1000000))
        ->capture_default_str();
    app.add_option("--slice", s.slice, "global-search expansions per decision (0: unlimited)")
        ->check(cli::count_in(0, std::uint64_t{1} << 40))
        ->capture_default_str();
    app.add_option("--train-episodes", s.train_episodes, "hybrid-q: training episodes")
        ->check(cli::count_in(1, 10000000))
        ->capture_default_str();
    app.add_option("--train-seed", s.train_seed, "hybrid-q: training seed")->capture_default_str();
    app.add_option("--seed", s.seed, "episode seed")->capture_default_str();
    cli::once(app.add_flag("--json", s.json, "print one JSON object"));
    cli::add_memory_budget(app, s.memory);
}

void finish(settings &s) {
    s.limits = cells_within(s.limits, s.memory.bytes, bytes_per_cell,
                            "--max-memory at 64 bytes a cell", "--max-cells");
    if (s.planner == "jps-plus" && s.sensor > 0) {
        throw cli::usage_error{"--planner jps-plus: refused with --sensor (its jump table would be "
                               "rebuilt at every wall the sensor reveals); use astar or jps"};
    }
    // The hindsight optimum's timeline: 12 bytes per obstacle and step.
    s.memory.check(fmt::format("--obstacles {} with --max-steps {}", s.obstacles, s.max_steps),
                   12.0 * static_cast<double>(s.obstacles) * static_cast<double>(s.max_steps + 1));
}

global_planner planner_of(const std::string &name) {
    return name == "jps"        ? global_planner::jump_point
           : name == "jps-plus" ? global_planner::jump_point_plus
                                : global_planner::a_star;
}

dynamic_agent_kind agent_of(const std::string &name) {
    return name == "hybrid-q"           ? dynamic_agent_kind::hybrid_q
           : name == "replanning-astar" ? dynamic_agent_kind::replanning_astar
                                        : dynamic_agent_kind::hybrid_astar;
}

double rounded(double v, double scale) { return std::round(v * scale) / scale; }

int run(const settings &s) {
    const loaded_map loaded = load_map(s.map_file, {}, s.limits);
    const grid &map = loaded.map;
    const std::optional<point> start = s.start ? s.start : loaded.start;
    const std::optional<point> goal = s.goal ? s.goal : loaded.goal;
    if (start.has_value() != goal.has_value()) {
        throw cli::usage_error{
            fmt::format("{}: give both a start and a goal, or neither", s.map_file)};
    }
    for (const auto &[name, p] : {std::pair{"--start", start}, std::pair{"--goal", goal}}) {
        if (!p) { continue; }
        if (!map.contains(*p)) {
            throw cli::usage_error{fmt::format("{}: ({}, {}) is outside the {} x {} map", name,
                                               p->x, p->y, map.width(), map.height())};
        }
        if (!map.passable(*p)) {
            throw cli::usage_error{fmt::format("{}: ({}, {}) is blocked", name, p->x, p->y)};
        }
    }
    if (s.planner != "astar" && map.weighted()) {
        throw cli::usage_error{"--planner " + s.planner + ": needs a uniform-cost map"};
    }
    if (s.obstacles > 0 && map.passable_count() <= (start ? 2u : 0u)) {
        throw cli::usage_error{s.map_file + ": no free cell to place an obstacle on"};
    }

    moving_obstacles_config moving;
    moving.count = static_cast<std::uint32_t>(s.obstacles);
    moving.motion = s.motion == "patrol" ? obstacle_motion::patrol : obstacle_motion::random_walk;
    moving.patrol_length = static_cast<std::int32_t>(s.patrol_length);
    std::vector<dynamic_task> tasks =
        draw_dynamic_tasks(map, static_cast<std::uint32_t>(s.episodes),
                           static_cast<std::int32_t>(s.min_steps), moving, s.seed);
    if (tasks.empty()) {
        throw cli::usage_error{s.map_file + ": no two free cells joined by a path"};
    }
    if (start) {
        for (dynamic_task &task : tasks) {
            task.start = *start;
            task.goal = *goal;
        }
    }
    dynamic_environment_config world;
    world.max_steps = static_cast<std::uint32_t>(s.max_steps);
    world.on_collision =
        s.collision == "terminate" ? collision_mode::terminate : collision_mode::penalise;
    hybrid_config agent;
    agent.planner = planner_of(s.planner);
    agent.sensor_radius = static_cast<std::int32_t>(s.sensor);
    agent.lookahead = static_cast<std::int32_t>(s.lookahead);
    agent.stuck_steps = static_cast<std::uint32_t>(s.stuck_steps);
    agent.slice_expansions = s.slice;
    const dynamic_agent_kind kind = agent_of(s.agent);

    q_local_policy learned{s.train_seed};
    if (kind == dynamic_agent_kind::hybrid_q) {
        q_local_training training;
        training.episodes = s.train_episodes;
        training.lookahead = agent.lookahead;
        training.seed = s.train_seed;
        (void)train_q_local_policy(learned, training);
    }
    dynamic_set_accumulator set;
    std::size_t optimum_found = 0;
    for (const dynamic_task &task : tasks) {
        dynamic_environment env = task_environment(map, task, world);
        const hindsight_result optimum = hindsight_optimum(env);
        optimum_found += optimum.found ? 1 : 0;
        set.add(run_dynamic_agent(env, kind, agent, &learned), optimum);
    }
    const dynamic_set_summary r = set.summary();
    const std::string sensor = s.sensor == 0 ? "unlimited" : std::to_string(s.sensor);
    if (s.json) {
        nlohmann::ordered_json j;
        j["map"] = s.map_file;
        j["agent"] = s.agent;
        j["planner"] = kind == dynamic_agent_kind::replanning_astar ? "none" : s.planner;
        j["obstacles"] = s.obstacles;
        j["motion"] = s.motion;
        j["sensor"] = s.sensor;
        j["episodes"] = r.episodes;
        j["successes"] = r.successes;
        j["success_rate"] = cli::json_number(
            rounded(static_cast<double>(r.successes) / static_cast<double>(r.episodes), 1e4));
        j["episodes_with_collision"] = r.collided;
        j["collisions"] = r.collisions;
        j["steps_over_optimum"] = cli::json_number(rounded(r.mean_excess, 1e4));
        j["optimum_found"] = optimum_found;
        j["steps"] = r.steps;
        j["decision_median_us"] = cli::json_number(rounded(r.decisions.median_micros, 1e3));
        j["decision_p99_us"] = cli::json_number(rounded(r.decisions.p99_micros, 1e3));
        j["decision_max_us"] = cli::json_number(rounded(r.decisions.max_micros, 1e3));
        j["first_plan_max_us"] = cli::json_number(rounded(r.max_first_plan_micros, 1e3));
        j["global_plans"] = r.global_plans;
        j["stuck_replans"] = r.stuck_replans;
        j["sensed_replans"] = r.sensed_replans;
        fmt::print("{}\n", cli::json_line(j));
        return 0;
    }
    fmt::print("map              {} ({} x {})\n", s.map_file, map.width(), map.height());
    fmt::print("agent            {} (planner {}, lookahead {}, stuck after {}, slice {})\n",
               s.agent, kind == dynamic_agent_kind::replanning_astar ? "none" : s.planner,
               s.lookahead, s.stuck_steps, s.slice);
    fmt::print("obstacles        {} ({}), sensor {}, collisions {}\n", s.obstacles, s.motion,
               sensor, s.collision);
    fmt::print("success          {} of {} episodes\n", r.successes, r.episodes);
    fmt::print("collisions       {} ({} episodes with one)\n", r.collisions, r.collided);
    fmt::print("over optimum     {:.2f} % (mean steps / hindsight optimum - 1, {} successes; "
               "optimum found in {} episodes)\n",
               100.0 * r.mean_excess, r.excess_episodes, optimum_found);
    fmt::print("decision us      median {:.2f}, p99 {:.2f}, max {:.1f} ({} decisions; first "
               "plan at most {:.0f} us)\n",
               r.decisions.median_micros, r.decisions.p99_micros, r.decisions.max_micros,
               r.decisions.decisions, r.max_first_plan_micros);
    fmt::print("global plans     {} ({} after being stuck, {} after a revealed wall)\n",
               r.global_plans, r.stuck_replans, r.sensed_replans);
    return 0;
}

/// "[#####.....] 120/4752 episodes, 3 s left" on one terminal line.
void draw_progress(std::size_t done, std::size_t total, double elapsed) {
    constexpr std::size_t width = 30;
    const double fraction =
        total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
    std::string bar(static_cast<std::size_t>(fraction * width), '#');
    bar.resize(width, '.');
    const double left =
        done == 0 ? 0.0 : elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    fmt::print("\r[{}] {}/{} episodes, {} left   ", bar, done, total,
               done == 0 ? std::string{"--"} : fmt::format("{:.0f} s", left));
    std::fflush(stdout);
}

int study_main(int argc, char **argv) {
    CLI::App app{study_description, "pathfinder_dynamic study"};
    cli::configure(app);
    question5::settings s;
    std::string out{"results/question5"};
    std::uint64_t threads = 1;
    app.add_option("--out", out, "output directory")->capture_default_str();
    cli::once(app.add_flag("--quick", s.quick,
                           "a smoke run: one generated map a size, two "
                           "episodes a cell (a few seconds)"));
    app.add_option("--threads", threads, "worker threads (the files do not depend on it)")
        ->check(cli::count_in(1, 256))
        ->capture_default_str();
    app.add_option("--seed", s.seed, "root seed")->capture_default_str();
    cli::once(app.add_flag("--no-timing", s.no_timing,
                           "blank the decision times, so the files repeat exactly"));
    app.add_option("--movingai", s.movingai,
                   "MovingAI directory (dao/arena.map, dao/den312d.map, gppc-maze/maze-100-1.map; "
                   "default: $PATHFINDER_MOVINGAI_DIR, else skipped)");
    return cli::run(app, argc, argv, [&]() {
        if (s.movingai.empty()) {
            if (const char *dir = std::getenv("PATHFINDER_MOVINGAI_DIR")) { s.movingai = dir; }
        } else if (!std::filesystem::is_directory(s.movingai)) {
            throw cli::usage_error{"--movingai: '" + cli::clip(s.movingai) +
                                   "' is not a directory"};
        }
        s.threads = static_cast<std::size_t>(threads);
        s.command = "pathfinder_dynamic study";
        for (int i = 1; i < argc; ++i) {
            s.command += std::string{" "} + argv[i];
        }
        std::error_code ec;
        std::filesystem::create_directories(out, ec);
        if (ec) {
            throw std::runtime_error{"--out: cannot create '" + cli::clip(out) + "' (" +
                                     ec.message() + ")"};
        }
        const auto started = std::chrono::steady_clock::now();
        std::function<void(std::size_t, std::size_t)> progress;
        const bool terminal = PATHFINDER_ISATTY(PATHFINDER_FILENO(stdout)) != 0;
        if (terminal) {
            progress = [started](std::size_t done, std::size_t total) {
                draw_progress(
                    done, total,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started)
                        .count());
            };
        }
        const std::vector<question5::output_file> files = question5::run(s, progress);
        if (terminal) { fmt::print("\n"); }
        for (const question5::output_file &f : files) {
            const std::string error =
                try_write_file_atomically(std::filesystem::path{out} / f.name, f.contents);
            if (!error.empty()) { throw std::runtime_error{error}; }
        }
        fmt::print(
            "question 5: wrote {} files into {} ({:.1f} s)\n", files.size(), out,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        return 0;
    });
}

} // namespace

int main(int argc, char **argv) {
    if (argc >= 2 && std::string_view{argv[1]} == "study") {
        return study_main(argc - 1, argv + 1);
    }
    CLI::App app{description, "pathfinder_dynamic"};
    cli::configure(app);
    settings s;
    add_flags(app, s);
    return cli::run(app, argc, argv, [&]() {
        finish(s);
        return run(s);
    });
}
