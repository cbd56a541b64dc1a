// SPDX-License-Identifier: MIT
// Every study-application header together and through study.hpp, and the study's defaults
// (each header alone: tests/self_contained and scripts/check_headers.sh).
#include "aggregate.hpp"
#include "figures.hpp"
#include "fwd.hpp"
#include "report.hpp"
#include "results_file.hpp"
#include "run_kinds.hpp"
#include "runner.hpp"
#include "runs.hpp"
#include "settings.hpp"
#include "study.hpp"
#include "study_data.hpp"
#include "study_file.hpp"
#include "tables.hpp"

#include "catch.hpp"

TEST_CASE("experiment headers: the defaults are the study of issue #10", "[study]") {
    using namespace pathfinder;
    const study::study_settings s;
    CHECK(s.alphas == std::vector<double>{0.1});
    CHECK(s.gammas == std::vector<double>{0.99});
    CHECK(s.epsilons == std::vector<double>{0.3});
    CHECK(s.episodes == std::vector<std::uint64_t>{500, 1000, 2000, 5000});
    CHECK(s.seeds == 5);
    CHECK(s.root_seed == 42);
    CHECK(s.max_steps == 1000);
    CHECK(s.algorithms.size() == 1);
    REQUIRE(s.reward_models.size() == 2);
    CHECK(s.reward_models[0].name == "success");
    CHECK(s.reward_models[0].rewards.goal == 1.0);
    CHECK(s.reward_models[0].rewards.step == 0.0);
    CHECK(s.reward_models[1].name == "cost");
    CHECK(s.reward_models[1].rewards.step == -1.0);
    CHECK(s.reward_models[1].rewards.bump() == -1.0);
    CHECK(s.reward_models[1].rewards.goal == 0.0);
    CHECK(s.q_inits == std::vector<double>{0.0});
    CHECK_FALSE(s.early_stop.enabled());
    CHECK(s.early_stop.tolerance > 0.0);
    CHECK(s.greedy_stop.every == 50);
    CHECK(s.greedy_stop.patience == 5);
}
