// SPDX-License-Identifier: MIT
// The runner: a run depends on its seed alone, results do not depend on the thread count, the
// stop flag and max_runs stop taking runs, and runs.csv reads back to the same results.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "adaptation.hpp"
#include "figures.hpp"
#include "journal.hpp"
#include "pathfinder/search/distance_field.hpp"
#include "results_file.hpp"
#include "robustness.hpp"
#include "runner.hpp"
#include "study.hpp"
#include "study_file.hpp"
#include "summary.hpp"
#include "svg.hpp"
#include "xml_check.hpp"

#include "catch.hpp"

namespace {

using namespace pathfinder;
using namespace pathfinder::study;

study_data small_study() {
    study_settings s =
        load_study(std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/quick.toml");
    return prepare_study(s, false);
}

std::vector<std::size_t> all_of(const study_data &d) {
    std::vector<std::size_t> todo;
    for (const auto &r : d.runs) {
        todo.push_back(r.index);
    }
    return todo;
}

} // namespace

TEST_CASE("runner: 1 and 3 threads give the same results, and successful paths are never shorter "
          "than A*'s",
          "[study]") {
    study_data one = small_study();
    study_data three = small_study();
    run_options o;
    o.threads = 1;
    CHECK(run_runs(one.settings, one.maps, one.runs, all_of(one), one.results, o) ==
          one.runs.size());
    o.threads = 3;
    CHECK(run_runs(three.settings, three.maps, three.runs, all_of(three), three.results, o) ==
          three.runs.size());
    CHECK(runs_csv(one) == runs_csv(three));
    CHECK(curves_by_run_csv(one) == curves_by_run_csv(three));
    for (std::size_t f = 0; f < run_file_count; ++f) {
        CHECK(run_file_text(one, static_cast<run_file>(f)) ==
              run_file_text(three, static_cast<run_file>(f)));
    }
    std::size_t successes = 0, main_runs = 0;
    for (const run_spec &r : one.runs) {
        const run_result &x = one.results[r.index];
        REQUIRE(x.done);
        if (r.kind != run_kind::main) { continue; }
        ++main_runs;
        if (x.success) {
            ++successes;
            CHECK(x.deviation() >= 0);
        }
        std::uint64_t episodes = 0;
        for (const auto &b : x.curve) {
            episodes += b.episodes;
        }
        CHECK(episodes == x.episodes_trained);
    }
    CHECK(successes > main_runs / 2);
}

TEST_CASE("runner: a run is reproduced exactly by itself", "[study]") {
    const study_data d = small_study();
    const run_spec &r = d.runs[d.count(run_kind::main) - 1]; // the last main run
    const environment env{d.maps[1].cells, d.maps[1].start, d.maps[1].goal,
                          study_environment(d.settings, r.rewards)};
    const run_result a = execute_run(d.settings, r, env, d.maps[1].optimal_steps());
    const run_result b = execute_run(d.settings, r, env, d.maps[1].optimal_steps());
    CHECK(a.steps == b.steps);
    CHECK(a.training_steps == b.training_steps);
    CHECK(a.episodes_trained == b.episodes_trained);
    CHECK(a.snapshot == b.snapshot);
    // The last run is double-q, not the first algorithm: it keeps no snapshot.
    CHECK(r.learner == algorithm::double_q);
    CHECK(a.snapshot.empty());
}

TEST_CASE("runner: a sensitivity run is its main run trained on to the budget (fixed seeds)",
          "[study][plan]") {
    study_data d = small_study();
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    // The same runs trained by a study whose settings turn the stopping rules off: an
    // independent way to the counterfactual the sensitivity kind computes.
    study_settings unstopped = d.settings;
    unstopped.early_stop.window = 0;
    unstopped.greedy_stop.patience = 0;
    std::size_t pairs = 0, stopped = 0;
    for (const run_spec &full : d.runs) {
        if (full.kind != run_kind::sensitivity) { continue; }
        const run_result &y = d.results[full.index];
        const auto main = std::find_if(d.runs.begin(), d.runs.end(), [&](const run_spec &r) {
            return r.kind == run_kind::main &&
                   main_key(d.settings, r) == main_key(d.settings, full);
        });
        REQUIRE(main != d.runs.end());
        const run_result &x = d.results[main->index];
        ++pairs;
        CHECK(y.episodes_trained == full.episodes);
        CHECK_FALSE(y.stopped_early);
        CHECK(y.curve.empty());
        CHECK(y.checks.empty());
        CHECK(y.snapshot.empty());
        stopped += x.stopped_early ? 1 : 0;
        // Up to the main run's stop both train the same episodes: a greedy success or optimum
        // the main run saw, the sensitivity run saw at the same check.
        if (!x.to_success.censored) { CHECK(y.to_success.episodes == x.to_success.episodes); }
        if (!x.to_optimal.censored) { CHECK(y.to_optimal.episodes == x.to_optimal.episodes); }
        run_spec as_main = full;
        as_main.kind = run_kind::main;
        const study_map &m = d.maps[full.map];
        const environment env{m.cells, m.start, m.goal, study_environment(unstopped, full.rewards)};
        const run_result z = execute_run(unstopped, as_main, env, m.optimal_steps());
        CHECK(z.success == y.success);
        CHECK(z.steps == y.steps);
        CHECK(z.training_steps == y.training_steps);
        CHECK(z.to_optimal.episodes == y.to_optimal.episodes);
    }
    // quick.toml: 2 maps x 2 learners x 2 reward presets x 2 gammas x 4 seeds at the largest
    // budget.
    CHECK(pairs == 2 * 2 * 2 * 2 * 4);
    CHECK(stopped > 0); // the plateau rule stops some, so the pairs can differ
    // The findings pair them per size and reward model, then over all sizes.
    const study_summary sum = summarise_study(d);
    REQUIRE_FALSE(sum.findings.stop_rule.empty());
    std::size_t all_pairs = 0;
    for (const stop_rule_row &r : sum.findings.stop_rule) {
        CHECK(r.stopped_longer + r.stopped_failed <= r.stopped);
        CHECK(r.found_on <= r.stopped_longer);
        if (r.size == "all") { all_pairs += r.pairs; }
    }
    CHECK(all_pairs == pairs);
}

TEST_CASE("runner: the run files of every kind read back to the same texts; a bad protocol row "
          "is refused with its file and line",
          "[study][plan]") {
    study_data d = small_study();
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    const auto dir = std::filesystem::temp_directory_path() / "pathfinder_test_study_kinds";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    study_data back = small_study();
    CHECK(read_run_files(dir, back).loaded == d.runs.size());
    for (std::size_t f = 0; f < run_file_count; ++f) {
        INFO(run_file_names[f]);
        CHECK(run_file_text(back, static_cast<run_file>(f)) ==
              run_file_text(d, static_cast<run_file>(f)));
    }
    CHECK(summarise_study(back).robustness.size() == summarise_study(d).robustness.size());
    // More successes than executions in the first robustness row.
    std::string text = read_file(dir / "robustness_by_run.csv");
    const std::size_t row = text.find('\n') + 1;
    std::size_t at = row;
    for (int comma = 0; comma < 5; ++comma) {
        at = text.find(',', at) + 1;
    }
    text.replace(at, text.find(',', at) - at, "101");
    {
        std::ofstream out{dir / "robustness_by_run.csv", std::ios::binary | std::ios::trunc};
        out << text;
    }
    study_data bad = small_study();
    try {
        (void)read_run_files(dir, bad);
        FAIL("a robustness row with 101 successes of 100 was accepted");
    } catch (const parse_error &e) {
        const std::string message = e.what();
        INFO(message);
        CHECK(message.find("robustness_by_run.csv:2") != std::string::npos);
        CHECK(message.find("successes") != std::string::npos);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("runner: the stop flag and max_runs stop taking runs", "[study]") {
    study_data d = small_study();
    run_options o;
    o.threads = 2;
    o.max_runs = 5;
    CHECK(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == 5);
    CHECK(d.done() == 5);
    std::atomic<bool> stop{true};
    study_data e = small_study();
    o.max_runs = UINT64_MAX;
    o.stop = &stop;
    CHECK(run_runs(e.settings, e.maps, e.runs, all_of(e), e.results, o) == 0);
}

TEST_CASE("runner: runs.csv and curves_by_run.csv read back to the same files", "[study]") {
    study_data d = small_study();
    run_options o;
    o.threads = 2;
    o.max_runs = 40;
    (void)run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o);
    const auto dir = std::filesystem::temp_directory_path() / "pathfinder_test_study_roundtrip";
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    study_data back = small_study();
    const read_summary got = read_run_files(dir, back);
    CHECK(got.loaded == 40);
    CHECK(got.foreign == 0);
    CHECK(runs_csv(back) == runs_csv(d));
    CHECK(curves_by_run_csv(back) == curves_by_run_csv(d));
    // Reading the same files again is fine (the same runs twice agree).
    CHECK(read_run_files(dir, back).loaded == 0);
    std::filesystem::remove_all(dir);
}

TEST_CASE("runner: the docs/study.md snippet runs a study and writes every output", "[study]") {
    namespace ex = pathfinder::study;
    const auto dir = std::filesystem::temp_directory_path() / "pathfinder_test_study_snippet";
    std::filesystem::remove_all(dir);
    // From docs/study.md, "Using the library directly", with a small study.
    ex::study_settings settings =
        ex::load_study(std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/quick.toml");
    ex::study_data data = ex::prepare_study(settings);
    std::vector<std::size_t> todo(data.runs.size());
    std::iota(todo.begin(), todo.end(), 0);
    ex::run_options options;
    options.threads = 2;
    ex::run_runs(data.settings, data.maps, data.runs, todo, data.results, options);
    ex::write_study_outputs(dir, data, ex::run_info{});
    for (const char *file :
         {"runs.csv", "curves_by_run.csv", "curves.csv", "summary.csv", "success_by_config.csv",
          "table_summary.tex", "stats.csv", "stats.md", "report.md", "manifest.json", "study.toml",
          "figures/steps_box_6x4.svg", "figures/steps_box_10x10.dat", "figures/paths_tiny.svg",
          "figures/q_heatmap_study_10x10.svg", "figures/curve_return_150_tiny.svg",
          "snapshots_by_run.csv", "figures/adaptation.svg", "figures/success_vs_episodes.svg"}) {
        INFO(file);
        CHECK(std::filesystem::exists(dir / file));
    }
    // The resolved settings read back to the same study.
    CHECK(ex::to_study_text(ex::load_study(dir / "study.toml")) == ex::to_study_text(settings));
    std::filesystem::remove_all(dir);
}

TEST_CASE("runner: greedy early stopping ends a run once 5 checks agree, at an optimal path",
          "[study]") {
    // tiny.txt: 6 x 4, BFS optimum 8 steps (hand count, see the file). Cost rewards, one run of
    // budget 5000: the greedy rule must stop it long before the budget, on a check episode.
    study_settings s;
    s.maps = {std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/tiny.txt"};
    s.reward_models = {model_of(reward_preset::cost)};
    s.episodes = {5000};
    s.seeds = 1;
    const study_data d = prepare_study(s, false);
    REQUIRE(d.maps[0].optimal_steps() == 8);
    const run_spec &r = d.runs[0];
    const environment env{d.maps[0].cells, d.maps[0].start, d.maps[0].goal,
                          study_environment(s, r.rewards)};
    const run_result x = execute_run(s, r, env, d.maps[0].optimal_steps());
    CHECK(x.reason == stop_reason::greedy_stable);
    CHECK(x.stopped_early);
    CHECK(x.episodes_trained < 5000);
    CHECK(x.episodes_trained % 50 == 0);
    REQUIRE(x.checks.size() == x.episodes_trained / 50);
    REQUIRE(x.checks.size() >= 5);
    for (std::size_t k = x.checks.size() - 5; k < x.checks.size(); ++k) {
        CHECK(x.checks[k].episode == 50 * (k + 1));
        CHECK(x.checks[k].success);
        CHECK(x.checks[k].steps == x.checks.back().steps);
    }
    // Without slip the final greedy rollout is the last check's, and it is optimal here.
    CHECK(x.success);
    CHECK(x.steps == x.checks.back().steps);
    CHECK(x.steps == 8);
    CHECK_FALSE(x.to_success.censored);
    CHECK_FALSE(x.to_optimal.censored);
    CHECK(x.to_success.episodes <= x.to_optimal.episodes);
    CHECK(x.to_optimal.episodes <= x.episodes_trained - 4 * 50);
    CHECK(x.coverage > 0.0);
    CHECK(x.coverage <= 1.0);

    SECTION("with the rule off the run uses its whole budget") {
        study_settings off = s;
        off.greedy_stop = greedy_stopping{50, 0};
        const run_result y = execute_run(off, r, env, d.maps[0].optimal_steps());
        CHECK(y.episodes_trained == 5000);
        CHECK(y.reason == stop_reason::budget);
        CHECK(y.checks.size() == 100);
        // The checks draw from their own generators: the first checks are the same bits.
        for (std::size_t k = 0; k < x.checks.size(); ++k) {
            CHECK(y.checks[k].success == x.checks[k].success);
            CHECK(y.checks[k].steps == x.checks[k].steps);
        }
    }
}

TEST_CASE("runner: the reward check refuses rewards whose optimal policy never reaches the goal",
          "[study]") {
    const std::string file =
        std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/bad_cost_rewards.toml";
    const study_settings s = load_study(file);
    REQUIRE(s.reward_models.size() == 1);
    CHECK(s.reward_models[0].rewards.bump() == 0.0); // the old absolute bump reward, kept
    try {
        (void)prepare_study(s, false);
        FAIL("prepare_study accepted rewards that make bumping forever optimal");
    } catch (const parse_error &e) {
        const std::string what = e.what();
        INFO(what);
        CHECK(what.find("tiny.txt") != std::string::npos);
        CHECK(what.find("never reaches the goal") != std::string::npos);
        CHECK(what.find("bump 0") != std::string::npos);
    }
    study_settings fixed = s;
    fixed.reward_models = {model_of(reward_preset::cost)}; // a bump costs a step: solvable
    CHECK_NOTHROW(prepare_study(fixed, false));
}

TEST_CASE("robustness: the slip baselines as the study runs them", "[study]") {
    // Two maps (a paper-like map and a detour map), the protocol as the study runs it.
    study_settings s;
    s.maps = {std::string{PATHFINDER_SOURCE_DIR} + "/data/maps/study_10x10.txt",
              std::string{PATHFINDER_SOURCE_DIR} + "/data/maps/detour_10x10_00.txt"};
    s.episodes = {3000};
    s.seeds = 1;
    study_data d = prepare_study(s, false);
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    const std::vector<robustness_row> rows = summarise_study(d).robustness;
    REQUIRE(rows.size() == 2 * 3 * 4);
    const auto find = [&](std::size_t map, double slip,
                          std::size_t policy) -> const robustness_row & {
        for (const auto &r : rows) {
            if (r.map == map && r.slip == slip && r.policy == policy) { return r; }
        }
        FAIL("missing robustness row");
        return rows.front();
    };
    for (std::size_t m = 0; m < 2; ++m) {
        INFO("map " << d.maps[m].name);
        const double optimum = d.maps[m].optimal_steps();
        // Without slip every policy is deterministic and optimal: R successes of optimum steps.
        for (std::size_t p = 0; p < 4; ++p) {
            const robustness_row &r = find(m, 0.0, p);
            CHECK(r.runs == robustness_executions);
            CHECK(r.successes == r.runs);
            CHECK(r.mean_steps == optimum);
        }
        for (const double slip : {0.1, 0.2}) {
            const robustness_row &open = find(m, slip, 1), &replan = find(m, slip, 2),
                                 &vi = find(m, slip, 3);
            // Replanning recovers from every slip (the goal stays reachable); the open-loop plan
            // cannot, and beyond its own length it gives up.
            CHECK(replan.successes == replan.runs);
            CHECK(open.successes < replan.successes);
            CHECK(vi.successes == vi.runs);
            // The VI optimum maximises the expected discounted return: no policy beats it by more
            // than the sampling noise of R = 100 executions of returns within [-100, 0].
            CHECK(vi.mean_discounted >= open.mean_discounted);
            CHECK(vi.mean_discounted >= replan.mean_discounted - 1.0);
            // A slip can only lengthen a path.
            CHECK(replan.mean_steps >= optimum);
        }
    }
}

TEST_CASE("adaptation: the protocol as the study runs it", "[study]") {
    study_settings s;
    s.maps = {std::string{PATHFINDER_SOURCE_DIR} + "/data/maps/detour_10x10_00.txt",
              std::string{PATHFINDER_SOURCE_DIR} + "/data/maps/study_15x15.txt"};
    s.episodes = {3000};
    s.seeds = 1;
    study_data d = prepare_study(s, false);
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    const std::vector<adaptation_row> rows = summarise_study(d).adaptation;
    REQUIRE(rows.size() == 4);
    for (const adaptation_row &r : rows) {
        INFO(d.maps[r.map].name << " " << adaptation_changes[r.change]);
        CHECK(r.old_optimum == d.maps[r.map].optimal_steps());
        if (!r.found) { continue; }
        // The changed map, rebuilt here, and BFS on it as the oracle of the new optimum.
        grid changed = d.maps[r.map].cells;
        CHECK(changed.passable(r.cell) ==
              (r.change == 0)); // blocked cells were free, opened cells walls
        changed.set_blocked(r.cell.x, r.cell.y, r.change == 0);
        const std::int32_t bfs =
            bfs_distances(changed, d.maps[r.map].start)[changed.id(d.maps[r.map].goal)];
        CHECK(r.new_optimum == bfs);
        CHECK(r.astar_steps == static_cast<std::uint32_t>(bfs));
        CHECK(r.astar_us == 0.0); // untimed study
        if (r.change == 0) {
            CHECK(r.new_optimum >= r.old_optimum);
        } else {
            CHECK(r.new_optimum < r.old_optimum);
            // The shortcut did not exist in training: the old greedy path cannot use it.
            CHECK_FALSE(
                (r.before_success && r.before_steps == static_cast<std::uint32_t>(r.new_optimum)));
        }
        // Fine-tuning counts are censored at the episodes it ran, and optimal comes after success.
        CHECK(r.to_success.episodes <= r.fine_tuned);
        CHECK(r.to_optimal.episodes <= r.fine_tuned);
        if (!r.to_optimal.censored) {
            CHECK_FALSE(r.to_success.censored);
            CHECK(r.to_success.episodes <= r.to_optimal.episodes);
        }
        CHECK(r.fine_tuned % 50 == 0);
    }
    // The blocked corridor is always found on these maps (a path remains around any one cell).
    CHECK(rows[0].found);
    CHECK(rows[2].found);
}

namespace {

/// Every run of the small study, run on two threads.
study_data finished_study() {
    study_data d = small_study();
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    return d;
}

/// The files of the figures that draw a chosen run (heat maps and paths), by name.
std::vector<std::pair<std::string, std::string>> run_figures(const std::filesystem::path &dir,
                                                             const study_data &d) {
    std::filesystem::remove_all(dir);
    (void)write_figures(dir, d, summarise_study(d));
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto &entry : std::filesystem::directory_iterator{dir / "figures"}) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("q_heatmap_", 0) == 0 || name.rfind("paths_", 0) == 0) {
            files.emplace_back(name, read_file(entry.path()));
        }
    }
    std::sort(files.begin(), files.end());
    std::filesystem::remove_all(dir);
    return files;
}

} // namespace

TEST_CASE("summary: configurations are grouped by identity, not by run order", "[study]") {
    const study_data d = finished_study();
    const study_summary a = summarise_study(d);
    // Oracle: a configuration is every run with the same key but the seed, one run per seed index.
    const auto identity = [&](const run_spec &r) {
        const std::string key = run_key(d.settings, r);
        return key.substr(0, key.rfind(','));
    };
    std::size_t runs = 0;
    for (const config_group &c : a.configs) {
        REQUIRE(c.runs.size() == d.settings.seeds);
        for (std::size_t k = 0; k < c.runs.size(); ++k) {
            CHECK(c.runs[k]->seed_index == k);
            CHECK(identity(*c.runs[k]) == identity(*c.first));
        }
        CHECK(c.g.runs == d.settings.seeds);
        runs += c.runs.size();
    }
    CHECK(runs == d.count(run_kind::main));
    CHECK(a.configs.size() == d.count(run_kind::main) / d.settings.seeds);

    // The same runs in another order (a fixed-seed Fisher-Yates shuffle): the same summary.
    study_data shuffled = d;
    rng generator{2026};
    for (std::size_t i = shuffled.runs.size(); i > 1; --i) {
        std::swap(shuffled.runs[i - 1],
                  shuffled.runs[generator.uniform_below(static_cast<std::uint32_t>(i))]);
    }
    REQUIRE(shuffled.runs.front().index != 0); // the shuffle moved something
    const study_summary b = summarise_study(shuffled);
    REQUIRE(b.configs.size() == a.configs.size());
    for (std::size_t i = 0; i < a.configs.size(); ++i) {
        CHECK(a.configs[i].first->index == b.configs[i].first->index);
        CHECK(a.configs[i].g.steps == b.configs[i].g.steps);
    }
    REQUIRE(a.best.size() == b.best.size());
    for (std::size_t m = 0; m < a.best.size(); ++m) {
        REQUIRE(a.best[m] != nullptr);
        REQUIRE(b.best[m] != nullptr);
        CHECK(a.best[m]->index == b.best[m]->index);
    }
    CHECK(curves_csv(d, a) == curves_csv(shuffled, b));
    CHECK(summary_csv(a) == summary_csv(b));
    CHECK(success_by_config_csv(d, a) == success_by_config_csv(shuffled, b));
    CHECK(stats_csv(d, a) == stats_csv(shuffled, b));
    CHECK(stats_md(d, a) == stats_md(shuffled, b));
    CHECK(sample_complexity_csv(d, a.findings) == sample_complexity_csv(shuffled, b.findings));
    CHECK(convergence_csv(d, a.findings) == convergence_csv(shuffled, b.findings));
    CHECK(coverage_csv(d, a.findings) == coverage_csv(shuffled, b.findings));
    CHECK(sensitivity_csv(d, a.quality) == sensitivity_csv(shuffled, b.quality));
    CHECK(report_md(d, a, {}, run_info{}) == report_md(shuffled, b, {}, run_info{}));
}

TEST_CASE("summary: the best run of a map follows its rule", "[study]") {
    const study_data d = finished_study();
    const study_summary sum = summarise_study(d);
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const run_spec *best = sum.best[m];
        REQUIRE(best != nullptr);
        CHECK(best->map == m);
        CHECK(best->learner == d.settings.algorithms.front());
        // Brute force over the first learner's runs of the map: no configuration has a higher
        // success rate, and none of the chosen configuration's successful seeds is shorter.
        const auto same_config = [&](const run_spec &x, const run_spec &y) {
            return x.map == y.map && x.learner == y.learner && x.rewards == y.rewards &&
                   x.q_init == y.q_init && x.alpha == y.alpha && x.gamma == y.gamma &&
                   x.epsilon0 == y.epsilon0 && x.episodes == y.episodes;
        };
        const auto rate = [&](const run_spec &c) {
            double n = 0, ok = 0;
            for (const run_spec &r : d.runs) {
                if (r.kind != run_kind::main) { continue; } // the main runs' tables
                if (same_config(r, c)) {
                    n += 1;
                    ok += d.results[r.index].success ? 1 : 0;
                }
            }
            return ok / n;
        };
        for (const run_spec &r : d.runs) {
            if (r.kind != run_kind::main) { continue; } // the main runs' tables
            if (r.map == m && r.learner == best->learner) { CHECK(rate(r) <= rate(*best)); }
            if (same_config(r, *best) && d.results[r.index].success) {
                CHECK(d.results[best->index].success);
                CHECK(d.results[best->index].steps <= d.results[r.index].steps);
            }
        }
    }
}

TEST_CASE("runner: a run's snapshot is the library's greedy picture of it", "[study]") {
    const study_data d = finished_study();
    std::size_t kept = 0;
    for (const run_spec &r : d.runs) {
        if (r.kind != run_kind::main) { continue; } // the main runs' tables
        const run_result &x = d.results[r.index];
        if (r.learner != d.settings.algorithms.front()) {
            CHECK(x.snapshot.empty());
            continue;
        }
        ++kept;
        const policy_snapshot &snap = x.snapshot;
        const grid &cells = d.maps[r.map].cells;
        REQUIRE(snap.max_q.size() == cells.size());
        REQUIRE(snap.arrows.size() == cells.size());
        REQUIRE(snap.path.size() == x.steps + 1); // the greedy rollout, start included
        CHECK(snap.path.front() == d.maps[r.map].start);
        // The training visits: one counter per cell, none on a wall, summing to the episodes
        // plus the steps trained (each episode's start, then each step's end cell).
        REQUIRE(snap.visits.size() == cells.size());
        std::uint64_t visits = 0;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            visits += snap.visits[i];
            if (!cells.passable(cells.position(static_cast<cell_id>(i)))) {
                CHECK(snap.visits[i] == 0);
            }
        }
        CHECK(visits == x.episodes_trained + x.training_steps);
        CHECK(snap.visits[cells.id(d.maps[r.map].start)] >= x.episodes_trained);
        CHECK((snap.path.back() == d.maps[r.map].goal) == x.success);
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const point p = cells.position(static_cast<cell_id>(i));
            const bool open = cells.passable(p.x, p.y);
            CHECK(std::isnan(snap.max_q[i]) == !open);
            CHECK((snap.arrows[i] == -1) == (!open || p == d.maps[r.map].goal));
        }
        // The arrow of the start is the first move of the greedy rollout (same rule, same tie
        // generator; no slip in this study), unless that move bumped into a wall.
        const point a = snap.path[0], b = snap.path[1];
        const int expected = b.y < a.y ? 0 : b.x > a.x ? 1 : b.y > a.y ? 2 : b.x < a.x ? 3 : -1;
        if (expected >= 0) { CHECK(snap.arrows[cells.id(a)] == expected); }
    }
    CHECK(kept == d.count(run_kind::main) / 2);
}

TEST_CASE("runner: snapshots written to the files and the journal read back to the same figures",
          "[study]") {
    const study_data d = finished_study();
    const auto tmp = std::filesystem::temp_directory_path();
    const auto figures = run_figures(tmp / "pathfinder_test_snapshot_figures", d);
    REQUIRE(figures.size() ==
            4 * d.maps.size()); // a heat map and a path figure per map, svg and dat each

    // Through runs.csv and its companions (merge, --resume of finished files).
    const auto dir = tmp / "pathfinder_test_snapshot_files";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    study_data from_files = small_study();
    CHECK(read_run_files(dir, from_files).loaded == d.runs.size());
    for (const run_spec &r : d.runs) {
        CHECK(from_files.results[r.index].snapshot == d.results[r.index].snapshot);
    }
    CHECK(run_figures(tmp / "pathfinder_test_snapshot_figures", from_files) == figures);

    // Through the journal (--resume after an interruption).
    const auto out = tmp / "pathfinder_test_snapshot_journal";
    std::filesystem::remove_all(out);
    {
        run_journal journal{out};
        for (const run_spec &r : d.runs) {
            REQUIRE(journal.append(r.index, run_rows(d, r)).empty());
        }
    }
    study_data from_journal = small_study();
    CHECK(read_journal(out, from_journal).loaded == d.runs.size());
    CHECK(run_figures(tmp / "pathfinder_test_snapshot_figures", from_journal) == figures);

    // A damaged snapshot row is refused with the file, the line and what is wrong.
    std::string text = read_file(dir / "snapshots_by_run.csv");
    const auto second_line = text.find('\n') + 1;
    const auto row_end =
        text.find('\n', second_line); // the row: ...,max_q,greedy_action,greedy_path,visits
    const auto visits_comma = text.rfind(',', row_end);
    const auto path_comma = text.rfind(',', visits_comma - 1);
    const auto action_comma = text.rfind(',', path_comma - 1);
    text[action_comma + 1] = 'x';
    write_file_atomically(dir / "snapshots_by_run.csv", text);
    study_data damaged = small_study();
    CHECK_THROWS_WITH(read_run_files(dir, damaged),
                      Catch::Contains("snapshots_by_run.csv:2") &&
                          Catch::Contains("greedy_action: 'x' is not 0-3 or -"));
    std::filesystem::remove_all(dir);
    std::filesystem::remove_all(out);
}

namespace {

/// The texts of every legend (<g class="legend"> ... </g>) of an SVG document, one list each.
std::vector<std::vector<std::string>> legends_of(const std::string &svg_text) {
    std::vector<std::vector<std::string>> legends;
    for (std::size_t at = svg_text.find("<g class=\"legend\">"); at != std::string::npos;
         at = svg_text.find("<g class=\"legend\">", at + 1)) {
        const std::size_t end = svg_text.find("</g>", at);
        legends.emplace_back();
        for (std::size_t t = svg_text.find("<text", at); t < end;
             t = svg_text.find("<text", t + 1)) {
            const std::size_t open = svg_text.find('>', t) + 1;
            legends.back().push_back(svg_text.substr(open, svg_text.find("</text>", open) - open));
        }
    }
    return legends;
}

std::string size_name(const study_map &m) {
    return std::to_string(m.cells.width()) + "x" + std::to_string(m.cells.height());
}

} // namespace

TEST_CASE("summary: success against the budget per reward model, map family and size, with Wilson "
          "intervals",
          "[study]") {
    const study_data d = finished_study();
    const study_summary sum = summarise_study(d);
    // quick.toml: 2 learners x 2 reward presets x 2 kinds of map (paper 6x4, paper 10x10) x 2
    // budgets.
    REQUIRE(sum.by_budget.size() == 16);
    std::size_t covered = 0;
    for (const budget_point &p : sum.by_budget) {
        // Brute force over the runs.
        std::size_t n = 0, k = 0;
        for (const run_spec &r : d.runs) {
            if (r.kind != run_kind::main) { continue; } // the main runs' tables
            if (r.learner == p.learner && r.rewards == p.rewards && r.episodes == p.episodes &&
                map_family_of(d.maps[r.map].name) == p.family &&
                size_name(d.maps[r.map]) == p.size) {
                ++n;
                k += d.results[r.index].success ? 1 : 0;
            }
        }
        CHECK(p.g.runs == n);
        CHECK(p.g.successes == k);
        covered += n;
        REQUIRE(n > 0);
        // Wilson's closed form with z = 1.959963984540054 (the normal quantile at 0.975), and its
        // exact ends at k = 0 and k = n.
        const double z = 1.959963984540054, nn = static_cast<double>(n),
                     q = static_cast<double>(k) / nn;
        const double centre = (q + z * z / (2 * nn)) / (1 + z * z / nn);
        const double half =
            z * std::sqrt(q * (1 - q) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
        CHECK(p.success.estimate == Approx(q));
        CHECK(p.success.low == Approx(k == 0 ? 0.0 : centre - half).margin(1e-12));
        CHECK(p.success.high == Approx(k == n ? 1.0 : centre + half).margin(1e-12));
    }
    CHECK(covered == d.count(run_kind::main)); // every main run in exactly one point
}

TEST_CASE("summary: a configuration's most_episodes is the most any of its runs trained",
          "[study]") {
    const study_data d = finished_study();
    const study_summary sum = summarise_study(d);
    std::size_t early = 0;
    for (const config_group &c : sum.configs) {
        std::uint64_t most = 0;
        for (const run_spec &r : d.runs) {
            if (r.kind != run_kind::main) { continue; } // the main runs' tables
            if (run_key(d.settings, r).substr(0, run_key(d.settings, r).rfind(',')) ==
                run_key(d.settings, *c.first).substr(0, run_key(d.settings, *c.first).rfind(','))) {
                most = std::max(most, d.results[r.index].episodes_trained);
            }
        }
        CHECK(c.most_episodes == most);
        early += most < c.first->episodes ? 1 : 0;
    }
    CHECK(early > 0); // quick.toml stops on a reward plateau: some configurations end early
}

TEST_CASE("figures: learning curves name what differs, mark early stops and A*'s optimum; one box "
          "plot a size",
          "[study]") {
    const study_data d = finished_study();
    const study_summary sum = summarise_study(d);
    const auto dir = std::filesystem::temp_directory_path() / "pathfinder_test_curve_figures";
    std::filesystem::remove_all(dir);
    (void)write_figures(dir, d, sum);
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        for (const std::uint64_t budget : {std::uint64_t{60}, std::uint64_t{150}}) {
            for (const char *kind : {"return", "steps"}) {
                const std::string name = std::string{"curve_"} + kind + "_" +
                                         std::to_string(budget) + "_" + d.maps[m].name + ".svg";
                INFO(name);
                const std::string text = read_file(dir / "figures" / name);
                // 2 learners x 2 presets x 2 gammas: 8 configurations, a panel per reward preset.
                CHECK(text.find(">(a) success rewards<") != std::string::npos);
                CHECK(text.find(">(b) cost rewards<") != std::string::npos);
                const auto legends = legends_of(text);
                // A legend a panel, or one for both when they say the same (docs/figures.md).
                CHECK((legends.size() == 2 || legends.size() == 1));
                for (const auto &legend : legends) {
                    // Four distinct entries a panel (the legend names learner and gamma, what
                    // differs in it).
                    std::vector<std::string> series;
                    for (const auto &t : legend) {
                        if (t.rfind("q-learning g=", 0) == 0 || t.rfind("double-q g=", 0) == 0) {
                            series.push_back(t);
                        }
                    }
                    CHECK(series.size() == 4);
                    std::sort(series.begin(), series.end());
                    CHECK(std::adjacent_find(series.begin(), series.end()) == series.end());
                }
                const bool steps = std::string{kind} == "steps";
                const std::string reference =
                    "A* optimum (" + std::to_string(d.astar[m].steps) + " steps)";
                CHECK((text.find(">" + reference + "<") != std::string::npos) == steps);
                for (const config_group &c : sum.configs) {
                    if (c.first->map != m || c.first->episodes != budget) { continue; }
                    const std::string stop =
                        "(stopped early at episode " + std::to_string(c.most_episodes) + ")";
                    if (c.most_episodes < budget) { CHECK(text.find(stop) != std::string::npos); }
                }
            }
        }
    }
    // One box plot per map size, holding that size's maps only.
    const std::string tiny = read_file(dir / "figures" / "steps_box_6x4.svg");
    const std::string ten = read_file(dir / "figures" / "steps_box_10x10.svg");
    // A* is a dashed mark per box, not a box; the group labels (one or two lines each) name
    // learner and map, and the title names the size, so study_10x10's label leaves it out.
    const auto labels = [](const std::string &svg_text) {
        std::string all;
        const std::regex label{"class=\"group-label\"[^>]*>([^<]*)</text>"};
        for (auto it = std::sregex_iterator(svg_text.begin(), svg_text.end(), label);
             it != std::sregex_iterator(); ++it) {
            all += " " + (*it)[1].str();
        }
        return all;
    };
    CHECK(tiny.find(">A* optimum of the map<") != std::string::npos);
    CHECK(labels(tiny).find("double-q tiny") != std::string::npos);
    CHECK(labels(tiny).find("study") == std::string::npos);
    CHECK(labels(ten).find("double-q study") != std::string::npos);
    CHECK(labels(ten).find("A*") == std::string::npos);
    CHECK(ten.find("tiny") == std::string::npos);
    CHECK(!std::filesystem::exists(dir / "figures" / "steps_box.svg"));
    std::filesystem::remove_all(dir);
}

TEST_CASE(
    "figures: sixteen configurations are grouped by reward model, then alpha, four to a panel",
    "[study]") {
    // tiny.txt, 2 presets x alpha {0.1, 0.2} x gamma {0.9, 0.99} x epsilon0 {0.3, 0.2}: 16
    // configurations of one map and budget. Rewards alone leave panels of 8, so alpha (the next
    // axis that varies; there is one learner) groups too: 4 panels of 4, named by both.
    study_settings s =
        load_study(std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/quick.toml");
    s.maps = {s.maps.front()};
    s.algorithms = {algorithm::q_learning};
    s.alphas = {0.1, 0.2};
    s.epsilons = {0.3, 0.2};
    s.episodes = {40};
    s.seeds = 2;
    study_data d = prepare_study(s, false);
    REQUIRE(d.maps.front().name == "tiny");
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    const auto dir = std::filesystem::temp_directory_path() / "pathfinder_test_grouped_curves";
    std::filesystem::remove_all(dir);
    (void)write_figures(dir, d, summarise_study(d));
    const std::string text = read_file(dir / "figures" / "curve_steps_40_tiny.svg");
    for (const char *title : {">(a) success rewards, a=0.1<", ">(b) success rewards, a=0.2<",
                              ">(c) cost rewards, a=0.1<", ">(d) cost rewards, a=0.2<"}) {
        INFO(title);
        CHECK(text.find(title) != std::string::npos);
    }
    const auto legends = legends_of(text);
    // A legend a panel, or one for all four when they say the same (docs/figures.md).
    REQUIRE((legends.size() == 4 || legends.size() == 1));
    for (const auto &legend : legends) {
        std::vector<std::string> series;
        for (const auto &t : legend) {
            if (t.rfind("g=", 0) == 0) { series.push_back(t.substr(0, t.find(" (stopped"))); }
        }
        std::sort(series.begin(), series.end());
        CHECK(series == std::vector<std::string>{"g=0.9 e0=0.2", "g=0.9 e0=0.3", "g=0.99 e0=0.2",
                                                 "g=0.99 e0=0.3"});
    }
    // Every figure of this study keeps its text on the canvas and off other text.
    for (const auto &entry : std::filesystem::directory_iterator{dir / "figures"}) {
        if (entry.path().extension() != ".svg") { continue; }
        INFO(entry.path().filename().string());
        CHECK(pathfinder::test::layout_error(read_file(entry.path()), svg::text_width).empty());
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("findings: table_coverage.tex has coverage.csv's rows, rounded, with their intervals",
          "[study]") {
    const study_data d = finished_study();
    const study_summary sum = summarise_study(d);
    const std::string tex = coverage_tex(d, sum.findings);
    const std::string csv = coverage_csv(d, sum.findings);
    REQUIRE(!sum.findings.coverage.empty());
    // Oracle: coverage.csv, line by line.
    std::istringstream lines{csv};
    std::string line;
    std::getline(lines, line); // header
    std::size_t rows = 0;
    while (std::getline(lines, line)) {
        std::vector<std::string> c;
        std::istringstream cells{line};
        for (std::string cell; std::getline(cells, cell, ',');) {
            c.push_back(cell);
        }
        REQUIRE(c.size() == 11); // size,rewards,episodes,maps,runs,coverage x3,excess x3
        // The row with this CSV line's key columns, then its six numbers against the CSV's (which
        // has 6 significant digits): within half a unit of the last decimal shown, plus that.
        const std::string prefix =
            fmt::format("{} & {} & {} & {} & {} & ", c[0], c[1], c[2], c[3], c[4]);
        const auto at = tex.find(prefix);
        REQUIRE(at != std::string::npos);
        std::string row = tex.substr(at + prefix.size(), tex.find('\\', at) - at - prefix.size());
        INFO(line << "\n" << row);
        for (char &ch : row) {
            ch = (ch == '[' || ch == ']' || ch == ',' || ch == '&') ? ' ' : ch;
        }
        std::istringstream numbers{row};
        for (const std::size_t first : {std::size_t{5}, std::size_t{8}}) {
            const double half_unit =
                first == 5 ? 0.05 : 0.005; // coverage 1 decimal, excess 2 (percent)
            if (c[first].empty()) {        // undefined in the CSV: an en dash in the table
                std::string dash;
                CHECK((numbers >> dash && dash == "--"));
                continue;
            }
            for (std::size_t k = first; k < first + 3; ++k) {
                double shown = 0.0;
                REQUIRE(numbers >> shown);
                const double value = 100.0 * std::stod(c[k]);
                CHECK(std::fabs(shown - value) <= half_unit + 1e-5 * std::fabs(value));
            }
        }
        ++rows;
    }
    CHECK(rows == sum.findings.coverage.size());
    CHECK(tex.find("\\begin{tabular}") != std::string::npos);
    CHECK(tex.find("\\end{tabular}") != std::string::npos);
}

TEST_CASE("findings: table_sample_complexity.tex shows sample_complexity.csv's Kaplan-Meier "
          "medians and censored counts, as report.md does",
          "[study]") {
    const study_data d = finished_study();
    const study_summary sum = summarise_study(d);
    const std::string tex = sample_complexity_tex(d, sum.findings);
    const std::string csv = sample_complexity_csv(d, sum.findings);
    REQUIRE(!sum.findings.complexity.empty());
    CHECK(tex.find("Kaplan-Meier") != std::string::npos);
    CHECK(tex.find(" t interval") == std::string::npos);
    // Oracle: sample_complexity.csv, found by column name.
    std::istringstream lines{csv};
    std::string line;
    std::getline(lines, line);
    const auto split = [](const std::string &text) {
        std::vector<std::string> c;
        std::istringstream cells{text};
        for (std::string cell; std::getline(cells, cell, ',');) {
            c.push_back(cell);
        }
        if (!text.empty() && text.back() == ',') { c.emplace_back(); }
        return c;
    };
    const std::vector<std::string> header = split(line);
    const auto column = [&header](const std::string &name) {
        const auto at = std::find(header.begin(), header.end(), name);
        REQUIRE(at != header.end());
        return static_cast<std::size_t>(at - header.begin());
    };
    const std::size_t median = column("to_optimal_km_median"), low = column("to_optimal_km_low"),
                      high = column("to_optimal_km_high"), censored = column("to_optimal_censored");
    std::size_t rows = 0;
    while (std::getline(lines, line)) {
        const std::vector<std::string> c = split(line);
        REQUIRE(c.size() == header.size());
        const auto bound = [](const std::string &v) {
            return v.empty() ? std::string{"--"} : fmt::format("{:.0f}", std::stod(v));
        };
        const std::string episodes = c[median].empty()
                                         ? std::string{"not reached"}
                                         : fmt::format("{:.0f} [{}, {}]", std::stod(c[median]),
                                                       bound(c[low]), bound(c[high]));
        const std::string prefix = fmt::format("{} & {} & {} & {} & ", c[0], c[1], c[2], c[3]);
        const auto at = tex.find(prefix);
        REQUIRE(at != std::string::npos);
        const std::string row = tex.substr(at, tex.find('\\', at) - at);
        INFO(line << "\n" << row);
        CHECK(row.find(fmt::format(" & {} ({}) & ", episodes, c[censored])) != std::string::npos);
        ++rows;
    }
    CHECK(rows == sum.findings.complexity.size());
}

TEST_CASE("journal: a journal file cut at every byte reads back only whole, consistent runs",
          "[study][journal]") {
    const study_data d = finished_study();
    const auto out = std::filesystem::temp_directory_path() / "pathfinder_test_journal_cuts";
    std::filesystem::remove_all(out);
    // Runs of every kind: main runs of the first and second algorithm (with and without a
    // snapshot), a sensitivity, two robustness (the learned policy's and a planner's) and an
    // adaptation run.
    std::vector<std::size_t> journaled{0, 1, 2};
    const std::size_t main_runs = d.count(run_kind::main);
    for (const std::size_t i : {main_runs - 2, main_runs - 1}) {
        journaled.push_back(i);
    }
    for (const run_kind k : {run_kind::sensitivity, run_kind::robustness, run_kind::adaptation}) {
        const auto first = std::find_if(d.runs.begin(), d.runs.end(),
                                        [k](const run_spec &r) { return r.kind == k; });
        REQUIRE(first != d.runs.end());
        journaled.push_back(first->index);
        if (k == run_kind::robustness) { journaled.push_back(first->index + 1); }
    }
    {
        run_journal journal{out};
        for (const std::size_t i : journaled) {
            REQUIRE(journal.append(i, run_rows(d, d.runs[i])).empty());
        }
    }
    study_data empty = d;
    for (auto &x : empty.results) {
        x = run_result{};
    }
    {
        study_data whole = empty;
        const journal_summary got = read_journal(out, whole);
        CHECK(got.loaded == journaled.size());
        CHECK(got.redone == 0);
    }
    const auto rows_of = [](const study_data &s, const run_spec &r) {
        std::string all;
        for (const std::string &rows : run_rows(s, r)) {
            all += rows;
        }
        return all;
    };
    const auto dir = out / journal_directory;
    // Where each run's pieces end in each file, from the commit records (an independent reading
    // of commits.csv: the byte offset and length of the run's rows in each data file), and where
    // each commit record's line ends: a cut at `at` keeps exactly the runs whose piece in the cut
    // file ends by `at`.
    const std::string commits = read_file(dir / "commits.csv");
    // ends[run]: commits.csv, then each run file in run_file order (the record's offset + length).
    std::vector<std::array<std::uint64_t, 1 + run_file_count>> ends;
    for (std::size_t begin = commits.find('\n') + 1; begin < commits.size();) {
        const std::size_t end = commits.find('\n', begin);
        std::vector<std::uint64_t> f;
        std::stringstream row{commits.substr(begin, end - begin)};
        for (std::string cell; std::getline(row, cell, ',') && f.size() < 1 + 2 * run_file_count;) {
            f.push_back(std::stoull(cell));
        }
        REQUIRE(f.size() == 1 + 2 * run_file_count);
        std::array<std::uint64_t, 1 + run_file_count> e{};
        e[0] = end + 1;
        for (std::size_t i = 0; i < run_file_count; ++i) {
            e[1 + i] = f[1 + 2 * i] + f[2 + 2 * i];
        }
        ends.push_back(e);
        begin = end + 1;
    }
    REQUIRE(ends.size() == journaled.size());
    std::size_t cuts = 0, file_index = 0;
    std::vector<std::string> names{"commits.csv"};
    for (const char *name : run_file_names) {
        names.emplace_back(name);
    }
    for (const std::string &name : names) {
        const std::string text = read_file(dir / name);
        const std::size_t which = file_index++;
        for (std::size_t at = 0; at <= text.size(); ++at) {
            {
                std::ofstream cut{dir / name, std::ios::binary | std::ios::trunc};
                cut.write(text.data(), static_cast<std::streamsize>(at));
            }
            study_data back = empty;
            const journal_summary got = read_journal(out, back);
            ++cuts;
            // Every run read back is the run as it was written, row for row; the others are redone.
            for (const run_spec &r : d.runs) {
                if (r.kind != run_kind::main) { continue; } // the main runs' tables
                if (back.results[r.index].done) { REQUIRE(rows_of(back, r) == rows_of(d, r)); }
            }
            REQUIRE(got.loaded + got.redone <= journaled.size());
            std::size_t expected = 0;
            for (const auto &e : ends) {
                expected += e[which] <= at ? 1 : 0;
            }
            INFO(name << " cut at " << at);
            REQUIRE(got.loaded == expected);
        }
        std::ofstream restore{dir / name, std::ios::binary | std::ios::trunc};
        restore.write(text.data(), static_cast<std::streamsize>(text.size()));
    }
    CHECK(cuts > 1000);
    std::filesystem::remove_all(out);
}

TEST_CASE("run files: a NUL or a huge token in a row is quoted escaped and clipped (#21 item 11)",
          "[study][journal]") {
    const study_data d = finished_study();
    const run_spec &r = d.runs[1];
    const std::string row = run_row(d, r);
    // The 12th field (success) replaced by a token holding a NUL, then by 100 000 bytes.
    const auto with_field = [&](const std::string &field) {
        std::string out;
        std::size_t column = 0, at = 0;
        for (; at < row.size() && column < 12; ++at) {
            column += row[at] == ',' ? 1 : 0;
        }
        const std::size_t end = row.find(',', at);
        return std::string{runs_csv_header} + row.substr(0, at) + field + row.substr(end);
    };
    for (const std::string &field : {std::string{"1\0junk", 6}, std::string(100000, '7')}) {
        run_texts texts{with_field(field), std::string{curves_by_run_header} + curve_rows(d, r),
                        std::string{checks_by_run_header} + check_rows(d, r),
                        std::string{snapshots_by_run_header} + snapshot_row(d, r)};
        study_data back = d;
        for (auto &x : back.results) {
            x = run_result{};
        }
        try {
            (void)read_run_texts(texts, "dir", back);
            FAIL("the row was accepted");
        } catch (const parse_error &e) {
            const std::string message = e.what();
            INFO(message);
            CHECK(message.find('\0') == std::string::npos);
            CHECK(message.size() < 200);
            CHECK(message.find("runs.csv:2") != std::string::npos);
        }
    }
}

TEST_CASE("quality: no TOST on fewer than 3 maps with successes, and no equivalence claimed",
          "[study]") {
    // Issue #23, item 4: with one map of successes, p was set to 0 and the row said "within
    // 5 %: yes". quick.toml has two maps, so no row has the three maps a TOST needs.
    study_data d = small_study();
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    const study_summary sum = summarise_study(d);
    REQUIRE_FALSE(sum.quality.empty());
    for (const quality_row &q : sum.quality) {
        CHECK(std::isnan(q.tost_p));
        CHECK(std::isnan(q.tost_p_holm));
        if (q.excess_maps > 0) { CHECK(q.note.find("TOST not run") != std::string::npos); }
    }
    const std::string md = quality_md(d, sum.quality);
    CHECK(md.find("| yes") == std::string::npos);
    CHECK(md.find("not shown") != std::string::npos);
}

TEST_CASE("report: Table II beside the paper's, per budget, on every map and the paper-like maps",
          "[study]") {
    // quick.toml with the paper's smallest budget: study_10x10 is a paper-like map, tiny is not.
    study_settings s =
        load_study(std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/quick.toml");
    s.episodes = {150, 500};
    study_data d = prepare_study(s, false);
    run_options o;
    o.threads = 2;
    REQUIRE(run_runs(d.settings, d.maps, d.runs, all_of(d), d.results, o) == d.runs.size());
    const study_summary sum = summarise_study(d);
    // Recomputed from the runs: the success rate of each (learner, rewards) at 500 episodes.
    for (const budget_point &p : sum.table2) {
        std::size_t runs = 0, successes = 0;
        for (const run_spec &r : d.runs) {
            if (r.kind != run_kind::main) { continue; } // the main runs' tables
            const bool in_scope = p.family == "all" || map_family_of(d.maps[r.map].name) == "paper";
            if (r.learner == p.learner && r.rewards == p.rewards && r.episodes == p.episodes &&
                in_scope) {
                ++runs;
                successes += d.results[r.index].success ? 1 : 0;
            }
        }
        CHECK(p.g.runs == runs);
        CHECK(p.g.successes == successes);
    }
    const std::string md = report_md(d, sum, {}, run_info{});
    const auto from = md.find("## Table II beside the paper's");
    REQUIRE(from != std::string::npos);
    const std::string section = md.substr(from, md.find("\n## ", from + 1) - from);
    CHECK(section.find("| every map | 500 | 78.4 |") != std::string::npos);
    CHECK(section.find("| the three paper-like maps | 500 | 78.4 |") != std::string::npos);
    CHECK(section.find("| 150 | ") == std::string::npos); // 150 is no budget of the paper's
}
