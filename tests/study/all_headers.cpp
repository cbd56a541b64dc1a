// SPDX-License-Identifier: MIT
// Every experiment header compiles on its own and through the umbrella header.
#include "fwd.hpp"
#include "settings.hpp"
#include "study_file.hpp"
#include "runs.hpp"
#include "runner.hpp"
#include "results_file.hpp"
#include "aggregate.hpp"
#include "tables.hpp"
#include "report.hpp"
#include "figures.hpp"
#include "study.hpp"
#include "study.hpp"

#include "catch.hpp"

TEST_CASE("experiment headers: the defaults are the paper's study", "[study]") {
    const pathfinder::experiment::study_settings s;
    CHECK(s.alphas == std::vector<double>{0.05, 0.1});
    CHECK(s.gammas == std::vector<double>{0.9, 0.99});
    CHECK(s.epsilons == std::vector<double>{0.3, 0.2});
    CHECK(s.episodes == std::vector<std::uint64_t>{500, 1000, 2000, 5000});
    CHECK(s.seeds == 20);
    CHECK(s.root_seed == 42);
    CHECK(s.max_steps == 1000);
    CHECK(s.algorithms.size() == 1);
    CHECK(s.rewards.goal == 1.0);
    CHECK(s.rewards.step == 0.0);
    CHECK(s.q_init == 0.0);
    CHECK(s.early_stop.enabled());
}
