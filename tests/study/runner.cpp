// SPDX-License-Identifier: MIT
// The runner: a run depends on its seed alone, results do not depend on the thread count, the
// stop flag and max_runs stop taking runs, and runs.csv reads back to the same results.
#include <atomic>
#include <filesystem>
#include <numeric>
#include <string>

#include "results_file.hpp"
#include "runner.hpp"
#include "study.hpp"
#include "study_file.hpp"

#include "catch.hpp"

namespace {

using namespace pathfinder;
using namespace pathfinder::experiment;

study_data small_study() {
    study_settings s = load_study(std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/quick.txt");
    return prepare_study(s, false);
}

std::vector<std::size_t> all_of(const study_data &d) {
    std::vector<std::size_t> todo;
    for (const auto &r : d.runs) { todo.push_back(r.index); }
    return todo;
}

} // namespace

TEST_CASE("runner: 1 and 3 threads give the same results, and successful paths are never shorter than A*'s", "[study]") {
    study_data one = small_study();
    study_data three = small_study();
    run_options o;
    o.threads = 1;
    CHECK(run_runs(one.settings, one.maps, one.runs, all_of(one), one.results, o) == one.runs.size());
    o.threads = 3;
    CHECK(run_runs(three.settings, three.maps, three.runs, all_of(three), three.results, o) == three.runs.size());
    CHECK(runs_csv(one) == runs_csv(three));
    CHECK(curves_by_run_csv(one) == curves_by_run_csv(three));
    std::size_t successes = 0;
    for (const auto &x : one.results) {
        REQUIRE(x.done);
        if (x.success) {
            ++successes;
            CHECK(x.deviation() >= 0);
        }
        std::uint64_t episodes = 0;
        for (const auto &b : x.curve) { episodes += b.episodes; }
        CHECK(episodes == x.episodes_trained);
    }
    CHECK(successes > one.runs.size() / 2);
}

TEST_CASE("runner: a run is reproduced exactly by itself", "[study]") {
    const study_data d = small_study();
    const run_spec &r = d.runs[d.runs.size() - 1];
    const environment env{d.maps[1].cells, d.maps[1].start, d.maps[1].goal, study_environment(d.settings, r.rewards)};
    policy_snapshot snap;
    const run_result a = execute_run(d.settings, r, env, d.maps[1].optimal_steps());
    const run_result b = execute_run(d.settings, r, env, d.maps[1].optimal_steps(), &snap);
    CHECK(a.steps == b.steps);
    CHECK(a.training_steps == b.training_steps);
    CHECK(a.episodes_trained == b.episodes_trained);
    CHECK(snap.result.steps == a.steps);
    CHECK(snap.path.size() == a.steps + 1);
    CHECK(snap.max_q.size() == env.states());
    CHECK(snap.arrows.size() == env.states());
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
    namespace ex = pathfinder::experiment;
    const auto dir = std::filesystem::temp_directory_path() / "pathfinder_test_study_snippet";
    std::filesystem::remove_all(dir);
    // From docs/study.md, "Using the library directly", with a small study.
    ex::study_settings settings = ex::load_study(std::string{PATHFINDER_SOURCE_DIR} + "/tests/study/data/quick.txt");
    ex::study_data data = ex::prepare_study(settings);
    std::vector<std::size_t> todo(data.runs.size());
    std::iota(todo.begin(), todo.end(), 0);
    ex::run_options options;
    options.threads = 2;
    ex::run_runs(data.settings, data.maps, data.runs, todo, data.results, options);
    ex::write_study_outputs(dir, data, ex::run_info{});
    for (const char *file : {"runs.csv", "curves_by_run.csv", "curves.csv", "summary.csv", "success_by_config.csv",
                             "table_summary.tex", "stats.csv", "stats.md", "report.md", "manifest.json", "study.toml",
                             "figures/steps_box.svg", "figures/steps_box.dat", "figures/paths_tiny.svg",
                             "figures/q_heatmap_study_10x10.svg", "figures/curve_return_150_tiny.svg"}) {
        INFO(file);
        CHECK(std::filesystem::exists(dir / file));
    }
    // The resolved settings read back to the same study.
    CHECK(ex::to_study_text(ex::load_study(dir / "study.toml")) == ex::to_study_text(settings));
    std::filesystem::remove_all(dir);
}
