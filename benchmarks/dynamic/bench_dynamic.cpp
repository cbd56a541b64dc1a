// SPDX-License-Identifier: MIT
// bench_dynamic: the hybrid agent of the paper's IX.A (#25's target) in a world of moving
// obstacles on a 512 x 512 map: its decision time per step (median, 99th percentile, largest;
// global replans included, the first plan of an episode reported apart), success, collisions
// and steps over the hindsight optimum, with the A* local policy and the trained tabular
// Q-learning one, against A* replanning every step (to the goal, the obstacles' current cells
// blocked), the planners' own answer, on the same episodes in the same run.
//
//   bench_dynamic [--dir DIR] [--episodes N] [--obstacles K] [--motion random-walk|patrol|both]
//                 [--sensor R] [--min-steps S] [--max-steps S] [--slice E] [--lookahead L]
//                 [--train-episodes N] [--seed N] [--repeats R] [--markdown FILE]
//
// The map: DIR/random512/random512-10-0.map (DIR: $PATHFINDER_MOVINGAI_DIR, else the configured
// PATHFINDER_MOVINGAI_DIR), else a generated 512 x 512 map with 10 % walls (seed 2026). The
// episodes (draw_dynamic_tasks, seed --seed, default 2026): a random start and a goal at least
// S steps away (default 400), K obstacles (default 400), random walkers and patrollers in turn
// with `both` (the default). The Q-learning local policy is trained first on generated 24 x 24
// maps (train_q_local_policy, its own seed 1): none of the evaluation's maps or episodes. The
// agents run one episode after another, alternating, so a load on the shared machine falls on
// all alike; each runs every episode R times (default 3) and a decision's time is the least of
// its R runs (the walks are identical), so preemption on a loaded machine does not count.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "../search/movingai_sample.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/grid/movingai.hpp"
#include "pathfinder/rl/dynamic_episodes.hpp"

namespace pf = pathfinder;

namespace {

std::string fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return buffer;
}

bool parse_count(const char *text, std::uint64_t &out) {
    char *end = nullptr;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (end == text || *end != 0 || text[0] == '-') { return false; }
    out = v;
    return true;
}

} // namespace

int main(int argc, char **argv) {
    std::filesystem::path dir = pf::bench::default_movingai_dir();
    std::uint64_t episodes = 20, obstacles = 400, sensor = 0, min_steps = 400, max_steps = 4000,
                  slice = 512, lookahead = 2, train_episodes = 4000, seed = 2026, repeats = 3;
    std::string motion = "both", markdown;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool has_value = i + 1 < argc;
        std::uint64_t *count = arg == "--episodes"         ? &episodes
                               : arg == "--obstacles"      ? &obstacles
                               : arg == "--sensor"         ? &sensor
                               : arg == "--min-steps"      ? &min_steps
                               : arg == "--max-steps"      ? &max_steps
                               : arg == "--slice"          ? &slice
                               : arg == "--lookahead"      ? &lookahead
                               : arg == "--train-episodes" ? &train_episodes
                               : arg == "--seed"           ? &seed
                               : arg == "--repeats"        ? &repeats
                                                           : nullptr;
        if (count != nullptr && has_value) {
            if (!parse_count(argv[++i], *count)) {
                std::fprintf(stderr, "bench_dynamic: %s: '%s' is not a count\n", arg.c_str(),
                             argv[i]);
                return 2;
            }
        } else if (arg == "--dir" && has_value) {
            dir = argv[++i];
        } else if (arg == "--motion" && has_value) {
            motion = argv[++i];
            if (motion != "random-walk" && motion != "patrol" && motion != "both") {
                std::fprintf(stderr, "bench_dynamic: --motion: random-walk, patrol or both\n");
                return 2;
            }
        } else if (arg == "--markdown" && has_value) {
            markdown = argv[++i];
        } else {
            std::fprintf(stderr, "bench_dynamic: unknown or incomplete argument '%s'\n",
                         arg.c_str());
            return 2;
        }
    }
    if (max_steps == 0 || max_steps > 1000000 || lookahead == 0 || lookahead > 1000 ||
        episodes == 0 || repeats == 0 || repeats > 100 || obstacles > 1000000 || sensor > 1000 ||
        min_steps > 1000000) {
        std::fprintf(stderr, "bench_dynamic: a count out of range\n");
        return 2;
    }

    const std::filesystem::path file = dir / "random512" / "random512-10-0.map";
    pf::grid map;
    std::string map_name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec)) {
        map = pf::load_movingai_map(file);
        map_name = "MovingAI random512-10-0 (" + file.string() + ")";
    } else {
        pf::obstacle_map_spec spec;
        spec.width = spec.height = 512;
        spec.density = 0.1;
        spec.goal = {511, 511};
        spec.seed = 2026;
        map = pf::random_obstacle_map(spec);
        map_name = "generated 512 x 512, 10 % walls, seed 2026 (no MovingAI sample at " +
                   dir.string() + ")";
    }

    const auto t_train = std::chrono::steady_clock::now();
    pf::q_local_policy learned{1};
    pf::q_local_training training;
    training.episodes = train_episodes;
    training.lookahead = static_cast<std::int32_t>(lookahead);
    training.seed = 1;
    const pf::q_local_training_result trained = pf::train_q_local_policy(learned, training);
    const double train_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_train).count();

    pf::moving_obstacles_config moving;
    moving.count = static_cast<std::uint32_t>(obstacles);
    moving.motion =
        motion == "patrol" ? pf::obstacle_motion::patrol : pf::obstacle_motion::random_walk;
    std::vector<pf::dynamic_task> tasks =
        pf::draw_dynamic_tasks(map, static_cast<std::uint32_t>(episodes),
                               static_cast<std::int32_t>(min_steps), moving, seed);
    if (motion == "both") {
        for (std::size_t e = 0; e < tasks.size(); ++e) {
            tasks[e].obstacles.motion =
                e % 2 == 0 ? pf::obstacle_motion::random_walk : pf::obstacle_motion::patrol;
        }
    }
    pf::dynamic_environment_config world;
    world.max_steps = static_cast<std::uint32_t>(max_steps);
    pf::hybrid_config agent;
    agent.sensor_radius = static_cast<std::int32_t>(sensor);
    agent.slice_expansions = slice;
    agent.lookahead = static_cast<std::int32_t>(lookahead);

    constexpr pf::dynamic_agent_kind kinds[3] = {pf::dynamic_agent_kind::hybrid_astar,
                                                 pf::dynamic_agent_kind::hybrid_q,
                                                 pf::dynamic_agent_kind::replanning_astar};
    constexpr const char *names[3] = {"hybrid, A* local policy", "hybrid, Q-learning local policy",
                                      "A* replanning every step (peer)"};
    pf::dynamic_set_accumulator sets[3];
    double optimum_steps = 0.0;
    for (const pf::dynamic_task &task : tasks) {
        pf::dynamic_environment env = pf::task_environment(map, task, world);
        const pf::hindsight_result optimum = pf::hindsight_optimum(env);
        optimum_steps += static_cast<double>(optimum.steps);
        // Each agent runs the episode `repeats` times, the agents in turn; the walks are the
        // same every time (checked), so decision i is the same work in each run, and its time
        // is the least of the runs: what the decision costs, without the preemptions of a
        // shared machine (which the first runs of this benchmark, at load 10, showed as an
        // 8 ms p99 of the peer).
        pf::dynamic_episode_result best[3];
        for (std::uint64_t rep = 0; rep < repeats; ++rep) {
            for (int k = 0; k < 3; ++k) {
                pf::dynamic_episode_result r =
                    pf::run_dynamic_agent(env, kinds[k], agent, &learned);
                if (rep == 0) {
                    best[k] = std::move(r);
                    continue;
                }
                if (r.walk != best[k].walk) {
                    std::fprintf(stderr, "bench_dynamic: %s walked differently on a rerun\n",
                                 names[k]);
                    return 1;
                }
                for (std::size_t i = 0; i < r.decision_micros.size(); ++i) {
                    best[k].decision_micros[i] =
                        std::min(best[k].decision_micros[i], r.decision_micros[i]);
                }
                best[k].agent.first_plan_micros =
                    std::min(best[k].agent.first_plan_micros, r.agent.first_plan_micros);
            }
        }
        for (int k = 0; k < 3; ++k) {
            sets[k].add(best[k], optimum);
        }
    }

    std::string out =
        "bench_dynamic: " + map_name + "\n" + std::to_string(tasks.size()) + " episodes, " +
        std::to_string(obstacles) + " obstacles (" + motion + "), sensor " +
        (sensor == 0 ? std::string{"unlimited"} : std::to_string(sensor)) +
        ", start-goal >= " + std::to_string(min_steps) + " steps (mean hindsight optimum " +
        fixed(optimum_steps / static_cast<double>(std::max<std::size_t>(1, tasks.size())), 0) +
        "), cap " + std::to_string(max_steps) + ", global slice " + std::to_string(slice) +
        " expansions, lookahead " + std::to_string(lookahead) + ", episode seed " +
        std::to_string(seed) + "\n";
    out += "Q-learning local policy: trained " + std::to_string(trained.episodes) + " episodes (" +
           std::to_string(trained.steps) + " steps, " + fixed(train_seconds, 2) +
           " s) on 16 generated 24 x 24 maps, seed 1; " + std::to_string(learned.states_visited()) +
           " of " + std::to_string(pf::q_local_states) + " states visited\n\n";
    out += "| agent | episodes | success | episodes with a collision | collisions | steps over "
           "hindsight optimum | decision median us | p99 us | max us | first plan max us | global "
           "plans | stuck replans | sensed replans |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|"
           "---:|---:|---:|---:|\n";
    pf::dynamic_set_summary summary[3];
    for (int k = 0; k < 3; ++k) {
        const pf::dynamic_set_summary &s = summary[k] = sets[k].summary();
        out += std::string{"| "} + names[k] + " | " + std::to_string(s.episodes) + " | " +
               std::to_string(s.successes) + " | " + std::to_string(s.collided) + " | " +
               std::to_string(s.collisions) + " | " + fixed(100.0 * s.mean_excess, 2) + " % | " +
               fixed(s.decisions.median_micros, 2) + " | " + fixed(s.decisions.p99_micros, 2) +
               " | " + fixed(s.decisions.max_micros, 0) + " | " +
               fixed(s.max_first_plan_micros, 0) + " | " + std::to_string(s.global_plans) + " | " +
               std::to_string(s.stuck_replans) + " | " + std::to_string(s.sensed_replans) + " |\n";
    }
    const auto ratio = [&](int k) {
        return summary[k].decisions.p99_micros > 0.0
                   ? fixed(summary[2].decisions.p99_micros / summary[k].decisions.p99_micros, 1)
                   : std::string{"-"};
    };
    out += "\nreplanning A* p99 / hybrid (A* local) p99: " + ratio(0) +
           "x; / hybrid (Q-learning local) p99: " + ratio(1) + "x\n";
    out += "target p99 <= 50 us: hybrid A* local " +
           std::string{summary[0].decisions.p99_micros <= 50.0 ? "met" : "NOT met"} +
           ", hybrid Q-learning local " +
           std::string{summary[1].decisions.p99_micros <= 50.0 ? "met" : "NOT met"} + "\n";
    std::fputs(out.c_str(), stdout);
    if (!markdown.empty()) {
        const std::string error = pf::try_write_file_atomically(markdown, out);
        if (!error.empty()) {
            std::fprintf(stderr, "bench_dynamic: %s\n", error.c_str());
            return 1;
        }
    }
    return 0;
}
