// SPDX-License-Identifier: MIT
// Question 5 of the study (#25): runs every method on the same episodes, then aggregates once;
// the writers below only format what the aggregation computed.
#include "question5.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "pathfinder/config/version.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/grid/map_file.hpp"
#include "pathfinder/rl/dynamic_episodes.hpp"
#include "pathfinder/rl/environment.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "pathfinder/schedule/schedules.hpp"
#include "pathfinder/search/distance_field.hpp"
#include "pathfinder/stats/bootstrap.hpp"
#include "pathfinder/stats/proportion.hpp"
#include "svg/line_chart.hpp"
#include "walkers.hpp"

namespace pathfinder::question5 {
namespace {

// ---------------------------------------------------------------------------------------------
// What is compared

enum class method : std::uint8_t {
    repeated_astar,   // plans on walls only, replans when the known map changes on its path
    dstar_lite,       // the same, one D* Lite search repaired
    replanning_astar, // A* to the goal every step, seen obstacles blocked
    hybrid_astar,     // global A* + A* local policy
    hybrid_q,         // global A* + tabular Q-learning local policy (learned)
    tabular_q,        // the paper's agent: Q-learning on the map's static grid (learned)
};
constexpr method methods[] = {method::repeated_astar, method::dstar_lite, method::replanning_astar,
                              method::hybrid_astar,   method::hybrid_q,   method::tabular_q};
constexpr std::size_t method_count = std::size(methods);

constexpr const char *method_name(method m) noexcept {
    switch (m) {
    case method::repeated_astar:
        return "repeated-astar";
    case method::dstar_lite:
        return "dstar-lite";
    case method::replanning_astar:
        return "replanning-astar";
    case method::hybrid_astar:
        return "hybrid-astar";
    case method::hybrid_q:
        return "hybrid-q";
    case method::tabular_q:
        return "tabular-q";
    }
    return "?";
}

constexpr bool learned(method m) noexcept {
    return m == method::hybrid_q || m == method::tabular_q;
}

constexpr std::int32_t sensors[] = {0, 3}; // 0: the whole static map known, every obstacle seen
constexpr std::size_t sensor_count = std::size(sensors);
constexpr const char *level_names[] = {"none", "few", "many"};
constexpr std::size_t level_count = std::size(level_names);
// K as a share of a map's free cells: few 1 %, many 5 %.
constexpr double level_share[] = {0.0, 0.01, 0.05};

std::string sensor_text(std::int32_t r) { return r == 0 ? "unlimited" : std::to_string(r); }

// ---------------------------------------------------------------------------------------------
// Maps and episodes

struct study_map {
    std::string name;
    std::string group; // "generated 20 x 20", "generated 32 x 32", "MovingAI"
    grid map;
    point start{}, goal{};
    std::int32_t static_steps{0};
    std::uint32_t counts[level_count]{}; // K per level
    std::uint32_t max_steps{0};
    // The paper's agent on this map.
    std::optional<q_learning> table{};
    std::uint64_t table_episodes{0};
    bool table_greedy_success{false};
    std::uint32_t table_greedy_steps{0};
};

struct episode_row {
    bool success{false};
    std::uint32_t steps{0};
    std::uint32_t collisions{0};
    std::uint64_t expanded{0};
    double excess{std::numeric_limits<double>::quiet_NaN()}; // steps / optimum - 1
    std::vector<double> micros{};
};

/// The rows of one (map, level) job: [sensor][method][episode].
struct cell_rows {
    std::vector<episode_row> rows[sensor_count][method_count];
    std::size_t optimum_found{0};
    std::size_t episodes{0};
};

void finish_map(study_map &m) {
    m.static_steps = bfs_distances(m.map, m.start)[m.map.id(m.goal)];
    const std::size_t free = m.map.passable_count() - 2;
    for (std::size_t l = 0; l < level_count; ++l) {
        const auto k = static_cast<std::uint32_t>(std::lround(level_share[l] * free));
        m.counts[l] = l == 0 ? 0u : std::max<std::uint32_t>(k, m.counts[l - 1] + 1);
    }
    m.max_steps = static_cast<std::uint32_t>(4 * m.static_steps + 50);
}

std::vector<study_map> make_maps(const settings &s, std::vector<std::string> &skipped) {
    std::vector<study_map> maps;
    for (const std::int32_t side : {20, 32}) {
        const int count = s.quick ? 1 : 4;
        for (int i = 0; i < count; ++i) {
            obstacle_map_spec spec;
            spec.width = spec.height = side;
            spec.density = 0.2;
            spec.start = {0, 0};
            spec.goal = {side - 1, side - 1};
            spec.seed = derive_seed(s.seed, static_cast<std::uint64_t>(100 * side + i));
            study_map m;
            m.name = fmt::format("generated-{}x{}-{}", side, side, i);
            m.group = fmt::format("generated {} x {}", side, side);
            m.map = random_obstacle_map(spec);
            m.start = spec.start;
            m.goal = spec.goal;
            finish_map(m);
            maps.push_back(std::move(m));
        }
    }
    const std::vector<std::string> files =
        s.quick ? std::vector<std::string>{"dao/arena.map"}
                : std::vector<std::string>{"dao/arena.map", "dao/den312d.map",
                                           "gppc-maze/maze-100-1.map"};
    if (s.movingai.empty()) {
        skipped.push_back("MovingAI maps skipped: no directory given (--movingai DIR or "
                          "PATHFINDER_MOVINGAI_DIR)");
        return maps;
    }
    for (std::size_t j = 0; j < files.size(); ++j) {
        const std::filesystem::path path = std::filesystem::path{s.movingai} / files[j];
        if (!std::filesystem::exists(path)) {
            skipped.push_back(fmt::format("{} skipped: not in the MovingAI directory", files[j]));
            continue;
        }
        study_map m;
        m.name = std::filesystem::path{files[j]}.stem().string();
        m.group = "MovingAI";
        m.map = load_map(path).map;
        // One start-goal pair a map (the paper's setting: the agent learns one goal), at least
        // 40 steps apart.
        const std::vector<dynamic_task> pair =
            draw_dynamic_tasks(m.map, 1, 40, moving_obstacles_config{},
                               derive_seed(s.seed, 200 + static_cast<std::uint64_t>(j)));
        if (pair.empty()) {
            throw std::runtime_error{files[j] + ": no two free cells joined by a path"};
        }
        m.start = pair.front().start;
        m.goal = pair.front().goal;
        finish_map(m);
        maps.push_back(std::move(m));
    }
    return maps;
}

/// The paper's agent on map `m`: Q-learning (alpha 0.1, gamma 0.99, Q = 0, cost rewards,
/// epsilon from 0.3 halving at the midpoint, the trainer's greedy stopping) on its static grid.
void train_table(study_map &m, std::uint64_t episodes, std::uint64_t seed) {
    environment_config config;
    config.max_steps = std::max<std::uint32_t>(1000, 4 * m.map.size() / 10);
    const environment env{m.map, m.start, m.goal, config};
    q_learning learner{env.states(), learner_params{0.1, 0.99, 0.0}};
    train_config training;
    training.episodes = episodes;
    training.epsilon = exponential_schedule::halving_at_midpoint(0.3, episodes);
    training.seed = seed;
    training.record_episodes = false;
    training.optimal_steps = m.static_steps;
    const train_result trained = train(learner, env, training);
    m.table_episodes = trained.episodes_trained;
    const greedy_result greedy = evaluate_greedy(learner, env, seed);
    m.table_greedy_success = greedy.success;
    m.table_greedy_steps = greedy.steps;
    m.table.emplace(std::move(learner));
}

template<typename Agent>
episode_row run_episode(dynamic_environment &env, Agent &agent, const hindsight_result &optimum,
                        bool keep_micros) {
    dynamic_episode_result r = run_dynamic_episode(env, agent);
    episode_row row;
    row.success = r.success;
    row.steps = r.steps;
    row.collisions = r.collisions;
    row.expanded = r.agent.global_expanded;
    if (r.success && optimum.found && optimum.steps > 0) {
        row.excess = static_cast<double>(r.steps) / static_cast<double>(optimum.steps) - 1.0;
    }
    if (keep_micros) { row.micros = std::move(r.decision_micros); }
    return row;
}

episode_row run_method(method m, dynamic_environment &env, const study_map &map,
                       std::int32_t radius, const q_local_policy &trained_local,
                       const hindsight_result &optimum, std::uint64_t seed, bool keep_micros) {
    hybrid_config agent;
    agent.sensor_radius = radius;
    switch (m) {
    case method::repeated_astar: {
        search_options options;
        options.moves.connectivity = connectivity::four;
        planner_walker<repeated_astar> walker{map.map, radius, options};
        return run_episode(env, walker, optimum, keep_micros);
    }
    case method::dstar_lite: {
        incremental_options options;
        options.moves.connectivity = connectivity::four;
        planner_walker<dstar_lite_planner> walker{map.map, radius, options};
        return run_episode(env, walker, optimum, keep_micros);
    }
    case method::replanning_astar:
    case method::hybrid_astar: {
        if (m == method::replanning_astar) { agent.planner = global_planner::none; }
        astar_local_policy local{m == method::replanning_astar ? unlimited_expansions : 256};
        basic_hybrid_agent<std::uint8_t, astar_local_policy> hybrid{map.map, local, agent};
        episode_row row = run_episode(env, hybrid, optimum, keep_micros);
        row.expanded += local.expanded(); // the local searches (a fresh policy each episode)
        return row;
    }
    case method::hybrid_q: {
        q_local_policy local = trained_local; // its tie generator is the episode's own
        local.set_learning(false);
        basic_hybrid_agent<std::uint8_t, q_local_policy> hybrid{map.map, local, agent};
        return run_episode(env, hybrid, optimum, keep_micros);
    }
    case method::tabular_q:
    default: {
        table_walker walker{*map.table, map.map.width(), seed};
        return run_episode(env, walker, optimum, keep_micros);
    }
    }
}

/// Runs `jobs` calls of `work(i)` on `threads` threads (work items taken in order), calling
/// `poll()` on this thread about every 200 ms; rethrows the first exception.
template<typename Work, typename Poll>
void parallel_for(std::size_t jobs, std::size_t threads, Work work, Poll poll) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto worker = [&] {
        for (std::size_t i; !failed && (i = next++) < jobs;) {
            try {
                work(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock{error_mutex};
                if (!error) { error = std::current_exception(); }
                failed = true;
            }
        }
    };
    std::vector<std::thread> pool;
    const std::size_t n = std::max<std::size_t>(1, std::min(threads, jobs));
    for (std::size_t t = 0; t < n; ++t) {
        pool.emplace_back(worker);
    }
    std::atomic<bool> finished{false};
    std::thread joiner{[&] {
        for (std::thread &t : pool) {
            t.join();
        }
        finished = true;
    }};
    while (!finished) {
        std::this_thread::sleep_for(std::chrono::milliseconds{200});
        poll();
    }
    joiner.join();
    if (error) { std::rethrow_exception(error); }
}

// ---------------------------------------------------------------------------------------------
// Aggregation

struct interval {
    double estimate{std::numeric_limits<double>::quiet_NaN()};
    double low{std::numeric_limits<double>::quiet_NaN()};
    double high{std::numeric_limits<double>::quiet_NaN()};
};

/// Mean of the units and its percentile interval by the two-level bootstrap over the clusters
/// (maps; a single cluster is the ordinary bootstrap over its units); empty clusters dropped.
interval bootstrap_mean(std::vector<std::vector<double>> clusters, std::uint64_t seed,
                        std::size_t replicates) {
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [](const std::vector<double> &c) { return c.empty(); }),
                   clusters.end());
    if (clusters.empty()) { return {}; }
    stats::cluster_bootstrap_options options;
    options.replicates = replicates;
    options.seed = seed;
    const stats::bootstrap_interval b = stats::cluster_bootstrap_mean(clusters, options);
    return {b.estimate, b.low, b.high};
}

struct summary_row {
    std::string scope;       // a map's name, a group's, or "all maps"
    std::string interval_by; // "episodes" (one map) or "maps"
    std::size_t maps{0};
    std::size_t level{0};
    std::string obstacles; // K, or its range over the maps
    std::size_t sensor{0};
    method what{};
    std::size_t episodes{0};
    std::size_t successes{0};
    stats::proportion_interval success{};
    interval collisions{};
    interval excess{};
    std::size_t excess_episodes{0};
    decision_time_summary decisions{};
    double expansions_per_step{0};
};

struct run_data {
    std::vector<study_map> maps;
    std::vector<cell_rows> cells; // [map * level_count + level]
    std::size_t replicates{2000};
    std::uint64_t seed{0};
    bool timing{true};
};

summary_row summarize(const run_data &d, const std::vector<std::size_t> &map_ids, std::size_t level,
                      std::size_t sensor, method m, std::string scope) {
    summary_row row;
    row.scope = std::move(scope);
    row.interval_by = map_ids.size() == 1 ? "episodes" : "maps";
    row.maps = map_ids.size();
    row.level = level;
    row.sensor = sensor;
    row.what = m;
    std::uint32_t k_low = std::numeric_limits<std::uint32_t>::max(), k_high = 0;
    std::vector<std::vector<double>> collisions, excess;
    std::vector<double> micros;
    std::uint64_t expanded = 0, steps = 0;
    for (const std::size_t id : map_ids) {
        k_low = std::min(k_low, d.maps[id].counts[level]);
        k_high = std::max(k_high, d.maps[id].counts[level]);
        const auto &rows = d.cells[id * level_count + level].rows[sensor][static_cast<int>(m)];
        collisions.emplace_back();
        excess.emplace_back();
        for (const episode_row &r : rows) {
            ++row.episodes;
            row.successes += r.success ? 1 : 0;
            collisions.back().push_back(r.collisions);
            if (!std::isnan(r.excess)) { excess.back().push_back(r.excess); }
            expanded += r.expanded;
            steps += r.steps;
            micros.insert(micros.end(), r.micros.begin(), r.micros.end());
        }
        row.excess_episodes += excess.back().size();
    }
    row.obstacles = k_low == k_high ? std::to_string(k_low) : fmt::format("{}-{}", k_low, k_high);
    if (map_ids.size() == 1) { // one map: the bootstrap is over its episodes
        std::vector<std::vector<double>> by_episode;
        for (const double c : collisions.front()) {
            by_episode.push_back({c});
        }
        collisions = std::move(by_episode);
        by_episode.clear();
        for (const double e : excess.front()) {
            by_episode.push_back({e});
        }
        excess = std::move(by_episode);
    }
    row.success = stats::wilson_interval(row.successes, row.episodes);
    row.collisions = bootstrap_mean(collisions, d.seed, d.replicates);
    row.excess = bootstrap_mean(excess, d.seed, d.replicates);
    if (d.timing) { row.decisions = summarize_decisions(std::move(micros)); }
    row.expansions_per_step = steps == 0 ? 0.0 : static_cast<double>(expanded) / steps;
    return row;
}

/// A paired comparison of a learned method with a planner on the same episodes: the mean
/// per-episode differences (learned - planner) of success and of collisions, intervals by the
/// bootstrap over maps.
struct paired_difference {
    method learner{}, planner{};
    interval success{}, collisions{};
};

paired_difference compare(const run_data &d, const std::vector<std::size_t> &map_ids,
                          std::size_t level, std::size_t sensor, method learner, method planner) {
    std::vector<std::vector<double>> success, collisions;
    for (const std::size_t id : map_ids) {
        const cell_rows &c = d.cells[id * level_count + level];
        const auto &a = c.rows[sensor][static_cast<int>(learner)];
        const auto &b = c.rows[sensor][static_cast<int>(planner)];
        success.emplace_back();
        collisions.emplace_back();
        for (std::size_t e = 0; e < a.size(); ++e) {
            success.back().push_back((a[e].success ? 1.0 : 0.0) - (b[e].success ? 1.0 : 0.0));
            collisions.back().push_back(static_cast<double>(a[e].collisions) -
                                        static_cast<double>(b[e].collisions));
        }
    }
    return {learner, planner, bootstrap_mean(success, d.seed, d.replicates),
            bootstrap_mean(collisions, d.seed, d.replicates)};
}

/// Better on success, then on fewer collisions per episode.
bool better(const summary_row &a, const summary_row &b) {
    if (a.successes != b.successes) { return a.successes > b.successes; }
    return a.collisions.estimate < b.collisions.estimate;
}

// ---------------------------------------------------------------------------------------------
// Writers

std::string number(double v, int digits) {
    if (!std::isfinite(v)) { return ""; }
    return fmt::format("{:.{}f}", v, digits);
}

std::string percent(double v) { return std::isfinite(v) ? fmt::format("{:.1f} %", 100 * v) : "-"; }

std::string ci_text(const interval &i, int digits, double scale = 1.0) {
    if (!std::isfinite(i.estimate)) { return "-"; }
    return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", scale * i.estimate, digits, scale * i.low,
                       digits, scale * i.high, digits);
}

std::string csv_text(const std::vector<summary_row> &rows, bool timing) {
    std::string out =
        "scope,interval_over,maps,obstacle_level,obstacles,sensor,method,episodes,successes,"
        "success_rate,success_low,success_high,collisions_per_episode,collisions_low,"
        "collisions_high,steps_over_optimum,steps_over_optimum_low,steps_over_optimum_high,"
        "excess_episodes,decision_median_us,decision_p99_us,expansions_per_step\n";
    for (const summary_row &r : rows) {
        out += fmt::format(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.scope,
            r.interval_by, r.maps, level_names[r.level], r.obstacles,
            sensor_text(sensors[r.sensor]), method_name(r.what), r.episodes, r.successes,
            number(r.success.estimate, 4), number(r.success.low, 4), number(r.success.high, 4),
            number(r.collisions.estimate, 4), number(r.collisions.low, 4),
            number(r.collisions.high, 4), number(r.excess.estimate, 4), number(r.excess.low, 4),
            number(r.excess.high, 4), r.excess_episodes,
            timing ? number(r.decisions.median_micros, 3) : "",
            timing ? number(r.decisions.p99_micros, 3) : "", number(r.expansions_per_step, 2));
    }
    return out;
}

std::string table_text(const std::vector<summary_row> &rows, bool timing) {
    std::string out = "| obstacles | sensor | method | success [95 % Wilson] | collisions / "
                      "episode [95 %] | steps over optimum [95 %] | decision us median / p99 "
                      "| expansions / step |\n|---|---|---|---|---|---|---|---|\n";
    for (const summary_row &r : rows) {
        out += fmt::format("| {} ({}) | {} | {} | {} [{:.1f}, {:.1f}] | {} | {} | {} | {} |\n",
                           level_names[r.level], r.obstacles, sensor_text(sensors[r.sensor]),
                           method_name(r.what), percent(r.success.estimate), 100 * r.success.low,
                           100 * r.success.high, ci_text(r.collisions, 2),
                           r.excess_episodes == 0 ? "-" : ci_text(r.excess, 1, 100) + " %",
                           timing ? fmt::format("{:.1f} / {:.1f}", r.decisions.median_micros,
                                                r.decisions.p99_micros)
                                  : "-",
                           number(r.expansions_per_step, 1));
    }
    return out;
}

std::string figure_text(const std::vector<summary_row> &all, bool success) {
    namespace svg = study::svg;
    svg::line_panels figure;
    figure.title = success ? "Question 5: success rate among moving obstacles (all maps)"
                           : "Question 5: collisions per episode among moving obstacles (all maps)";
    figure.columns = 2;
    figure.caption = success ? "Wilson 95 % intervals over the pooled episodes."
                             : "95 % intervals: bootstrap over maps.";
    const std::vector<method> planners = {method::repeated_astar, method::dstar_lite,
                                          method::replanning_astar, method::hybrid_astar};
    const std::vector<method> learners = {method::hybrid_q, method::tabular_q,
                                          method::replanning_astar};
    for (std::size_t s = 0; s < sensor_count; ++s) {
        for (const bool planning : {true, false}) {
            svg::line_chart panel;
            panel.title =
                fmt::format("{}, sensor {}", planning ? "planners" : "learned (and A* every step)",
                            sensor_text(sensors[s]));
            panel.x_label = "moving obstacles (% of free cells)";
            panel.y_label = success ? "success rate" : "collisions per episode";
            panel.connect_points = false;
            panel.intervals = svg::interval_style::error_bars;
            panel.y_margin = 0.05;
            if (success) {
                panel.y_min = 0.0;
                panel.y_max = 1.0;
            } else {
                panel.y_min = 0.0;
            }
            for (const method m : planning ? planners : learners) {
                svg::series line;
                line.label = method_name(m);
                for (const summary_row &r : all) {
                    if (r.sensor != s || r.what != m) { continue; }
                    line.x.push_back(100 * level_share[r.level]);
                    if (success) {
                        line.y.push_back(r.success.estimate);
                        line.low.push_back(r.success.low);
                        line.high.push_back(r.success.high);
                    } else {
                        line.y.push_back(r.collisions.estimate);
                        line.low.push_back(r.collisions.low);
                        line.high.push_back(r.collisions.high);
                    }
                }
                panel.lines.push_back(std::move(line));
            }
            figure.panels.push_back(std::move(panel));
        }
    }
    return svg::render(figure);
}

} // namespace

std::vector<output_file> run(const settings &s,
                             const std::function<void(std::size_t, std::size_t)> &progress) {
    const auto started = std::chrono::steady_clock::now();
    run_data d;
    d.seed = derive_seed(s.seed, 9);
    d.timing = !s.no_timing;
    d.replicates = s.quick ? 200 : 2000;
    std::vector<std::string> skipped;
    d.maps = make_maps(s, skipped);
    const std::size_t episodes = s.quick ? 2 : 12;
    const std::uint64_t table_episodes = s.quick ? 300 : 5000;

    // Training: the Q-learning local policy once (the library's recipe, on its own generated
    // maps, seeds apart from every evaluation episode), the paper's agent once per map.
    q_local_policy local{derive_seed(s.seed, 77)};
    q_local_training local_training;
    local_training.seed = derive_seed(s.seed, 78);
    if (s.quick) { local_training.episodes = 500; }
    const auto noop = [] {};
    parallel_for(
        d.maps.size() + 1, s.threads,
        [&](std::size_t i) {
            if (i == d.maps.size()) {
                (void)train_q_local_policy(local, local_training);
            } else {
                train_table(d.maps[i], table_episodes, derive_seed(s.seed, 300 + i));
            }
        },
        noop);

    // The episodes: one job a (map, level); every method and sensor on the same tasks.
    d.cells.resize(d.maps.size() * level_count);
    const std::size_t total = d.cells.size() * episodes * sensor_count * method_count;
    std::atomic<std::size_t> done{0};
    parallel_for(
        d.cells.size(), s.threads,
        [&](std::size_t job) {
            const study_map &m = d.maps[job / level_count];
            const std::size_t level = job % level_count;
            moving_obstacles_config moving;
            moving.count = m.counts[level];
            moving.motion = obstacle_motion::random_walk;
            std::vector<dynamic_task> tasks =
                draw_dynamic_tasks(m.map, static_cast<std::uint32_t>(episodes), 1, moving,
                                   derive_seed(s.seed, 1000 + static_cast<std::uint64_t>(job)));
            dynamic_environment_config world;
            world.max_steps = m.max_steps;
            cell_rows &cell = d.cells[job];
            cell.episodes = tasks.size();
            for (std::size_t e = 0; e < tasks.size(); ++e) {
                tasks[e].start = m.start;
                tasks[e].goal = m.goal;
                dynamic_environment env = task_environment(m.map, tasks[e], world);
                const hindsight_result optimum = hindsight_optimum(env);
                cell.optimum_found += optimum.found ? 1 : 0;
                for (std::size_t sensor = 0; sensor < sensor_count; ++sensor) {
                    for (std::size_t k = 0; k < method_count; ++k) {
                        cell.rows[sensor][k].push_back(
                            run_method(methods[k], env, m, sensors[sensor], local, optimum,
                                       derive_seed(s.seed, 5000 + e), d.timing));
                        ++done;
                    }
                }
            }
        },
        [&] {
            if (progress) { progress(done.load(), total); }
        });
    if (progress) { progress(done.load(), total); }

    // Aggregate once.
    std::vector<std::size_t> all_ids(d.maps.size());
    for (std::size_t i = 0; i < all_ids.size(); ++i) {
        all_ids[i] = i;
    }
    std::vector<std::pair<std::string, std::vector<std::size_t>>> scopes;
    for (std::size_t i = 0; i < d.maps.size(); ++i) {
        auto it = std::find_if(scopes.begin(), scopes.end(),
                               [&](const auto &g) { return g.first == d.maps[i].group; });
        if (it == scopes.end()) {
            scopes.push_back({d.maps[i].group, {i}});
        } else {
            it->second.push_back(i);
        }
    }
    const std::size_t group_count = scopes.size();
    scopes.push_back({"all maps", all_ids});
    for (std::size_t i = 0; i < d.maps.size(); ++i) {
        scopes.push_back({d.maps[i].name, {i}});
    }
    std::vector<summary_row> rows;
    std::vector<std::vector<summary_row>> by_scope(scopes.size());
    for (std::size_t g = 0; g < scopes.size(); ++g) {
        for (std::size_t level = 0; level < level_count; ++level) {
            for (std::size_t sensor = 0; sensor < sensor_count; ++sensor) {
                for (const method m : methods) {
                    by_scope[g].push_back(
                        summarize(d, scopes[g].second, level, sensor, m, scopes[g].first));
                    rows.push_back(by_scope[g].back());
                }
            }
        }
    }
    const std::vector<summary_row> &all = by_scope[group_count];

    // The verdict: in each condition with obstacles, the best learned method against the best
    // planner, paired on the same episodes, over all maps.
    struct condition {
        std::size_t level, sensor;
        const summary_row *best_planner, *best_learner;
        paired_difference diff, q_vs_replanning;
    };
    std::vector<condition> conditions;
    for (std::size_t level = 1; level < level_count; ++level) {
        for (std::size_t sensor = 0; sensor < sensor_count; ++sensor) {
            condition c{level, sensor, nullptr, nullptr, {}, {}};
            for (const summary_row &r : all) {
                if (r.level != level || r.sensor != sensor) { continue; }
                const summary_row *&best = learned(r.what) ? c.best_learner : c.best_planner;
                if (best == nullptr || better(r, *best)) { best = &r; }
            }
            c.diff = compare(d, all_ids, level, sensor, c.best_learner->what, c.best_planner->what);
            c.q_vs_replanning =
                compare(d, all_ids, level, sensor, method::hybrid_q, method::replanning_astar);
            conditions.push_back(c);
        }
    }
    std::vector<std::string> beaten;
    for (const condition &c : conditions) {
        if (c.diff.success.low > 0.0 && c.diff.collisions.estimate <= 0.0) {
            beaten.push_back(fmt::format("{} obstacles, sensor {}", level_names[c.level],
                                         sensor_text(sensors[c.sensor])));
        }
    }
    const condition &hardest = conditions.back(); // many obstacles, the small sensor

    // report.md
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::string report = "# Question 5 of the study: dynamic obstacles and partial observation\n\n";
    report += fmt::format(
        "The paper's section IX.A claims that when \"the environment includes dynamic obstacles, "
        "partial observation, or non-deterministic movement\" the learning capacity of Q-learning "
        "\"becomes indispensable\", and recommends A* for the global path with a local "
        "Q-learning agent. This preset tests the first two cases on the same episodes for every "
        "method (`pathfinder_dynamic study`, a preset of its own: it does not fit the default "
        "study's 60 s).\n\n");
    report += "## Verdict\n\n";
    if (beaten.empty()) {
        report += fmt::format(
            "**Not supported.** In no condition with moving obstacles does a learned method reach "
            "a higher success rate than the best planner at no more collisions (paired on the "
            "same episodes, 95 % bootstrap intervals over the {} maps). In the hardest condition "
            "(many obstacles, sensor radius {}) the best planner, {}, reaches {} of episodes with "
            "{:.2f} collisions per episode; the best learned method, {}, differs by {} points of "
            "success [{:.1f}, {:.1f}] and {:+.2f} collisions per episode [{:+.2f}, {:+.2f}]. "
            "{}\n\n",
            d.maps.size(), sensors[hardest.sensor], method_name(hardest.best_planner->what),
            percent(hardest.best_planner->success.estimate),
            hardest.best_planner->collisions.estimate, method_name(hardest.best_learner->what),
            number(100 * hardest.diff.success.estimate, 1), 100 * hardest.diff.success.low,
            100 * hardest.diff.success.high, hardest.diff.collisions.estimate,
            hardest.diff.collisions.low, hardest.diff.collisions.high,
            hardest.diff.collisions.high < 0.0
                ? "The learned local policy collides less (its interval lies below 0) but reaches "
                  "no more goals: a trade-off, not a capability only learning has. On this "
                  "evidence learning is not indispensable."
                : "The planners' answer is as good on both counts: learning is not "
                  "indispensable here.");
    } else {
        std::string where;
        for (const std::string &b : beaten) {
            where += (where.empty() ? "" : "; ") + b;
        }
        report += fmt::format(
            "**Supported where obstacles are present in part of the conditions**: a learned "
            "method reaches a higher success rate than the best planner at no more collisions "
            "(paired, 95 % bootstrap interval over the {} maps above 0) in: {}. The differences "
            "are in the table below.\n\n",
            d.maps.size(), where);
    }
    report += "Best learned method against the best planner, per condition (learned - planner, "
              "mean per episode on the same episodes, 95 % bootstrap interval over maps); and "
              "the hybrid with the Q-learning local policy against A* replanning every step (the "
              "issue's target: fewer collisions at no lower success):\n\n"
              "| obstacles | sensor | best planner | best learned | success difference | "
              "collision difference | hybrid-q - replanning-astar: success | collisions |\n"
              "|---|---|---|---|---|---|---|---|\n";
    for (const condition &c : conditions) {
        report += fmt::format(
            "| {} | {} | {} ({}) | {} ({}) | {} | {} | {} | {} |\n", level_names[c.level],
            sensor_text(sensors[c.sensor]), method_name(c.best_planner->what),
            percent(c.best_planner->success.estimate), method_name(c.best_learner->what),
            percent(c.best_learner->success.estimate), ci_text(c.diff.success, 1, 100) + " pt",
            ci_text(c.diff.collisions, 2), ci_text(c.q_vs_replanning.success, 1, 100) + " pt",
            ci_text(c.q_vs_replanning.collisions, 2));
    }
    report += "\n## What was run\n\n";
    report += fmt::format("- Seed {}; {} episodes per map and obstacle count; {} maps{}.\n", s.seed,
                          episodes, d.maps.size(),
                          s.quick ? " (--quick: a smoke run, too small for conclusions)" : "");
    for (const std::string &line : skipped) {
        report += "- " + line + ".\n";
    }
    report += "- Obstacles: random walkers (rl/moving_obstacles.hpp), K = none, few (1 % of the "
              "map's free cells) or many (5 %), drawn per episode, never starting on the start or "
              "the goal; collisions (ending a step on an obstacle's cell or swapping with one) "
              "are counted and the episode goes on. Each map has one start and goal (the "
              "generated maps' corners; on a MovingAI map a pair drawn at least 40 steps apart), "
              "the paper's setting, so its tabular agent learns one goal; episodes differ by "
              "their obstacles. Step cap: 4 x the static shortest path + 50.\n";
    report += "- Sensor: unlimited (the whole static map known, every obstacle seen) or radius 3 "
              "(walls and obstacles within Chebyshev distance 3; the free-space assumption "
              "elsewhere).\n";
    report += fmt::format(
        "- Methods: **repeated-astar** (4-connected A* on the walls as known, from scratch when "
        "a revealed wall lies on its path; obstacles ignored), **dstar-lite** (the same with one "
        "D* Lite search repaired), **replanning-astar** (A* to the goal every step with the seen "
        "obstacles' cells blocked), **hybrid-astar** (the hybrid of IX.A: global A*, lookahead 2, "
        "stuck after 8, a local A* with the seen obstacles blocked), **hybrid-q** (the same "
        "global plan, the tabular Q-learning local policy of rl/local_policies.hpp, trained once "
        "with the library's recipe: {} episodes on 16 generated 24 x 24 maps with 12 obstacles, "
        "seed {}, none of them an evaluation map), **tabular-q** (the paper's agent: Q-learning "
        "on the map's static grid, alpha 0.1, gamma 0.99, epsilon 0.3 halving at the midpoint, "
        "at most {} episodes with greedy early stopping, then its greedy policy walked among the "
        "obstacles; it trains on the true map, so the sensor does not apply to it). No parameter "
        "was tuned on these episodes: every setting is a library default fixed before this "
        "preset.\n",
        local_training.episodes, local_training.seed, table_episodes);
    report += "- Left out: the DQN alone. `pathfinder_dqn train` with its defaults runs up to 10 "
              "CPU minutes on its own 20 x 20 maps, and its observation encoder reads a "
              "multi-map environment (rl/dqn/encoder.hpp), not a cell and a goal on these maps: "
              "walking it here needs an encoder entry point in rl/dqn/, which another engineer "
              "owns.\n";
    report += "- Steps over the optimum: steps / hindsight optimum - 1 over the successful "
              "episodes (space-time A* knowing every future obstacle cell, the fewest steps "
              "without a collision); a method that collides may beat it.\n";
    report += "\n| map | size | start -> goal | static steps | K few / many | tabular-q greedy on "
              "the static map |\n|---|---|---|---|---|---|\n";
    for (const study_map &m : d.maps) {
        report += fmt::format("| {} | {} x {} | ({}, {}) -> ({}, {}) | {} | {} / {} | {} |\n",
                              m.name, m.map.width(), m.map.height(), m.start.x, m.start.y, m.goal.x,
                              m.goal.y, m.static_steps, m.counts[1], m.counts[2],
                              m.table_greedy_success
                                  ? fmt::format("reached in {} steps ({} episodes)",
                                                m.table_greedy_steps, m.table_episodes)
                                  : fmt::format("did not reach ({} episodes)", m.table_episodes));
    }
    report += "\n## All maps\n\nIntervals: success by Wilson over the pooled episodes; "
              "collisions and steps over the optimum by the two-level bootstrap over maps "
              "(maps, then episodes within them).\n\n";
    report += table_text(all, d.timing);
    report += "\n![success](success.svg)\n\n![collisions](collisions.svg)\n";
    for (std::size_t g = 0; g < group_count; ++g) {
        report += fmt::format("\n## {} ({} maps)\n\n", scopes[g].first, scopes[g].second.size());
        report += table_text(by_scope[g], d.timing);
    }
    report += "\nEvery map's own rows are in `dynamic.csv` (there the intervals are over its "
              "episodes).\n\n## What depends on the machine\n\n";
    report += "Only the decision times (median and 99th percentile of each decision, "
              "microseconds, steady_clock, the first global plan apart) depend on the machine, "
              "its load and the thread count; `--no-timing` blanks them. Success, collisions, "
              "steps, expansions and every interval are functions of the seed alone: the same "
              "seed gives the same numbers whatever `--threads`.\n";
    if (d.timing) {
        report += fmt::format("\nThis run: {} threads, {:.1f} s of wall time.\n", s.threads, wall);
    }

    nlohmann::ordered_json manifest;
    manifest["question"] = 5;
    manifest["title"] = "Dynamic obstacles and partial observation";
    manifest["program"] = "pathfinder_dynamic study";
    manifest["version"] = PATHFINDER_VERSION_STRING;
    manifest["seed"] = s.seed;
    manifest["quick"] = s.quick;
    manifest["timing"] = d.timing;
    if (d.timing) {
        manifest["command"] = s.command;
        manifest["threads"] = s.threads;
        manifest["wall_seconds"] = std::round(wall * 100) / 100;
    }
    manifest["episodes_per_cell"] = episodes;
    manifest["sensors"] = nlohmann::ordered_json::array({0, 3});
    nlohmann::ordered_json method_list = nlohmann::ordered_json::array();
    for (const method m : methods) {
        method_list.push_back(method_name(m));
    }
    manifest["methods"] = method_list;
    manifest["q_local_training"] = {{"episodes", local_training.episodes},
                                    {"seed", local_training.seed}};
    nlohmann::ordered_json map_list = nlohmann::ordered_json::array();
    for (const study_map &m : d.maps) {
        map_list.push_back({{"name", m.name},
                            {"group", m.group},
                            {"width", m.map.width()},
                            {"height", m.map.height()},
                            {"start", {m.start.x, m.start.y}},
                            {"goal", {m.goal.x, m.goal.y}},
                            {"static_steps", m.static_steps},
                            {"obstacles", {m.counts[0], m.counts[1], m.counts[2]}},
                            {"max_steps", m.max_steps},
                            {"tabular_episodes", m.table_episodes},
                            {"tabular_greedy_reached", m.table_greedy_success}});
    }
    manifest["maps"] = map_list;
    manifest["skipped"] = skipped;
    manifest["verdict"] = beaten.empty() ? "not supported" : "supported in part";
    manifest["files"] = {"report.md", "dynamic.csv", "success.svg", "collisions.svg",
                         "manifest.json"};

    return {{"report.md", report},
            {"dynamic.csv", csv_text(rows, d.timing)},
            {"success.svg", figure_text(all, true)},
            {"collisions.svg", figure_text(all, false)},
            {"manifest.json", manifest.dump(2) + "\n"}};
}

} // namespace pathfinder::question5
