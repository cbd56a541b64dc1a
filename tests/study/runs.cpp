// SPDX-License-Identifier: MIT
// The run enumeration (order, count, seeds) and the shards (disjoint, covering, deterministic).
#include <filesystem>
#include <set>
#include <string>

#include "report.hpp"
#include "runner.hpp"
#include "runs.hpp"

#include "schema.hpp"

#include "catch.hpp"

namespace {

using namespace pathfinder;
using namespace pathfinder::study;

/// The paper's grid on its three maps with one reward model (the axes of data/studies/paper.toml).
study_settings paper_study() {
    study_settings s;
    for (const auto &m : default_maps(PATHFINDER_SOURCE_DIR)) {
        if (m.find("/study_") != std::string::npos) { s.maps.push_back(m); }
    }
    s.alphas = {0.05, 0.1};
    s.gammas = {0.9, 0.99};
    s.epsilons = {0.3, 0.2};
    s.seeds = 20;
    s.reward_models = {model_of(reward_preset::success)};
    return s;
}

} // namespace

TEST_CASE("runs: the paper's study has 3 x 2 x 2 x 2 x 4 x 20 runs in a fixed order", "[study]") {
    const study_settings s = paper_study();
    const auto runs = enumerate_runs(s);
    REQUIRE(runs.size() == 1920);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        REQUIRE(runs[i].index == i);
    }
    // The seed varies fastest, then episodes, epsilon0, gamma, alpha, algorithm, map.
    CHECK(runs[0].seed_index == 0);
    CHECK(runs[1].seed_index == 1);
    CHECK(runs[19].seed_index == 19);
    CHECK(runs[20].episodes == 1000);
    CHECK(runs[80].epsilon0 == 0.2);
    CHECK(runs[160].gamma == 0.99);
    CHECK(runs[320].alpha == 0.1);
    CHECK(runs[640].map == 1);
    CHECK(runs[1919].map == 2);
    CHECK(runs[1919].episodes == 5000);
    // A run's seed depends only on the root seed and the seed index.
    std::set<std::uint64_t> seeds;
    for (const auto &r : runs) {
        CHECK(r.seed == derive_seed(42, r.seed_index));
        seeds.insert(r.seed);
    }
    CHECK(seeds.size() == 20);
    // Keys are unique.
    std::set<std::string> keys;
    for (const auto &r : runs) {
        keys.insert(run_key(s, r));
    }
    CHECK(keys.size() == runs.size());
    CHECK(run_key(s, runs[0]) == "study_10x10,q-learning,success,0,0.05,0.9,0.3,500," +
                                     std::to_string(derive_seed(42, 0)));
}

TEST_CASE("runs: the default study is 33 maps x 2 reward presets x 4 budgets x 5 seeds",
          "[study]") {
    study_settings s;
    s.maps = default_maps(PATHFINDER_SOURCE_DIR);
    REQUIRE(s.maps.size() == 33);
    std::size_t random = 0, detour = 0, paper = 0;
    for (const auto &m : s.maps) {
        const std::string name = std::filesystem::path{m}.stem().string();
        const std::string family = map_family_of(name);
        random += family == "random" ? 1 : 0;
        detour += family == "detour" ? 1 : 0;
        paper += family == "paper" ? 1 : 0;
        CHECK(std::filesystem::is_regular_file(m));
    }
    CHECK(random == 15);
    CHECK(detour == 15);
    CHECK(paper == 3);
    const auto runs = enumerate_runs(s);
    REQUIRE(runs.size() == 33 * 2 * 4 * 5);
    // Order: map, algorithm, rewards, q_init, alpha, gamma, epsilon0, episodes, seed.
    CHECK(runs[5].episodes == 1000);
    CHECK(runs[19].rewards == 0);
    CHECK(runs[20].rewards == 1);
    CHECK(runs[40].map == 1);
    CHECK(run_key(s, runs[20]) == "random_10x10_00,q-learning,cost,0,0.1,0.99,0.3,500," +
                                      std::to_string(derive_seed(42, 0)));
}

TEST_CASE("runs: more seeds do not change the seeds of the first ones", "[study]") {
    study_settings s = paper_study();
    s.seeds = 3;
    const auto few = enumerate_runs(s);
    s.seeds = 30;
    const auto many = enumerate_runs(s);
    CHECK(few[2].seed == many[2].seed);
    CHECK(few[3].seed == many[30].seed);
}

TEST_CASE("runs: shards are disjoint, cover every run, and are the same each time", "[study]") {
    const auto runs = enumerate_runs(paper_study());
    for (const std::uint64_t n : {1u, 2u, 3u, 7u, 64u, 5000u}) {
        std::vector<int> owner(runs.size(), 0);
        for (std::uint64_t k = 1; k <= n; ++k) {
            const auto slice = select_shard(runs, shard{k, n});
            CHECK(slice.size() >= runs.size() / n);
            CHECK(slice.size() <= runs.size() / n + 1);
            for (const auto &r : slice) {
                ++owner[r.index];
            }
            const auto again = select_shard(runs, shard{k, n});
            REQUIRE(again.size() == slice.size());
            for (std::size_t i = 0; i < slice.size(); ++i) {
                CHECK(again[i].index == slice[i].index);
            }
        }
        for (const int o : owner) {
            REQUIRE(o == 1);
        }
    }
}

TEST_CASE("plan: one enumeration of every kind, budgets sorted, keys distinct, shards across "
          "kinds",
          "[study][plan]") {
    study_settings s = paper_study();
    s.seeds = 2;
    s.episodes = {2000, 500, 5000, 1000}; // out of order: the plan sorts its budgets
    const study_plan plan = make_plan(s);
    CHECK(plan.budgets == std::vector<std::uint64_t>{500, 1000, 2000, 5000});
    CHECK(plan.largest_budget == 5000);
    // Counted from the axes (3 maps, 2 x 2 x 2 configurations, 2 seeds), not from the code.
    const std::size_t main_runs = 3 * 1 * 1 * 1 * 2 * 2 * 2 * 4 * 2;
    CHECK(plan.count(run_kind::main) == main_runs);
    CHECK(plan.count(run_kind::sensitivity) == main_runs / 4);
    CHECK(plan.count(run_kind::robustness) == 3 * 3 * 4);
    CHECK(plan.count(run_kind::adaptation) == 3 * 2);
    REQUIRE(plan.runs.size() == main_runs + main_runs / 4 + 36 + 6);
    // The main runs are enumerate_runs', first and unchanged; index = position; keys distinct.
    const auto main = enumerate_runs(s);
    REQUIRE(main.size() == main_runs);
    std::set<std::string> keys;
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
        const run_spec &r = plan.runs[i];
        CHECK(r.index == i);
        CHECK(keys.insert(run_key(s, r)).second);
        if (i < main_runs) {
            CHECK(r.kind == run_kind::main);
            CHECK(run_key(s, r) == run_key(s, main[i]));
        }
    }
    // Each sensitivity run is a main run of the largest budget with the same key and seed.
    for (const run_spec &r : plan.runs) {
        if (r.kind != run_kind::sensitivity) { continue; }
        CHECK(r.episodes == 5000);
        CHECK(keys.count(main_key(s, r)) == 1);
        CHECK(run_key(s, r) == "sensitivity:" + main_key(s, r));
        CHECK(r.seed == run_seed(s.root_seed, r.seed_index));
    }
    // The protocol runs train the first configuration for the largest budget.
    for (const run_spec &r : plan.runs) {
        if (r.kind != run_kind::robustness && r.kind != run_kind::adaptation) { continue; }
        CHECK(r.episodes == 5000);
        CHECK(r.alpha == 0.05);
        CHECK(r.gamma == 0.9);
        CHECK(r.epsilon0 == 0.3);
    }
    // Each shard of 4 holds runs of every kind.
    for (std::uint64_t k = 1; k <= 4; ++k) {
        std::set<run_kind> kinds;
        for (const run_spec &r : select_shard(plan.runs, shard{k, 4})) {
            kinds.insert(r.kind);
        }
        CHECK(kinds.size() == 4);
    }
    // No stopping rule, or budget_sensitivity off: no sensitivity runs (they would repeat the
    // main runs, or train a budget too large to train in full).
    study_settings no_stop = s;
    no_stop.greedy_stop = greedy_stopping{50, 0};
    CHECK(make_plan(no_stop).count(run_kind::sensitivity) == 0);
    study_settings off = s;
    off.budget_sensitivity = false;
    CHECK(make_plan(off).count(run_kind::sensitivity) == 0);
    CHECK(make_plan(off).count(run_kind::robustness) == 36);
}

TEST_CASE("runs: parse_shard", "[study]") {
    CHECK(parse_shard("1/1")->whole());
    CHECK(parse_shard("2/3")->index == 2);
    CHECK(parse_shard("2/3")->count == 3);
    CHECK_FALSE(parse_shard("0/3"));
    CHECK_FALSE(parse_shard("4/3"));
    CHECK_FALSE(parse_shard("1/0"));
    CHECK_FALSE(parse_shard("3"));
    CHECK_FALSE(parse_shard("a/b"));
    CHECK_FALSE(parse_shard("-1/2"));
}

TEST_CASE("runs: A* on the study maps equals the BFS distance", "[study]") {
    const auto maps = load_study_maps(paper_study());
    REQUIRE(maps.size() == 3);
    const std::int32_t expected[] = {18, 28, 38};
    for (std::size_t m = 0; m < maps.size(); ++m) {
        const astar_result a = run_astar(maps[m], 1);
        CHECK(a.found);
        CHECK(static_cast<std::int32_t>(a.steps) == maps[m].optimal_steps());
        CHECK(maps[m].optimal_steps() == expected[m]);
        CHECK(a.path.front() == maps[m].start);
        CHECK(a.path.back() == maps[m].goal);
        // 15-25 % walls.
        const double walls =
            static_cast<double>(maps[m].cells.size() - maps[m].cells.passable_count());
        CHECK(walls / static_cast<double>(maps[m].cells.size()) >= 0.15);
        CHECK(walls / static_cast<double>(maps[m].cells.size()) <= 0.25);
    }
}

TEST_CASE("report JSON: invalid UTF-8 in a study's text becomes U+FFFD, never invalid JSON",
          "[study]") {
    // Regression (#13, item 9): a non-UTF-8 study name produced invalid JSON in manifest.json.
    pathfinder::study::study_settings s;
    s.name = "a\xff"
             "b";
    const std::string json = pathfinder::study::settings_json(s).dump(
        -1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    CHECK(json.find("\"name\":\"a\xef\xbf\xbd"
                    "b\"") != std::string::npos);
}
