// SPDX-License-Identifier: MIT
#include "robustness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "cells.hpp"
#include "findings.hpp"
#include "pathfinder/rl/optimum.hpp"
#include "pathfinder/rl/planner_policies.hpp"
#include "pathfinder/rl/policy.hpp"
#include "pathfinder/rl/q_learning.hpp"
#include "pathfinder/rl/robustness.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "pathfinder/rl/value_iteration.hpp"
#include "pathfinder/stats/proportion.hpp"

namespace pathfinder::study {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

robustness_row row_of(std::size_t map, double slip, std::size_t policy, const execution_stats &e,
                      std::uint64_t trained, std::int32_t optimal) {
    robustness_row r;
    r.optimal_steps = optimal;
    r.map = map;
    r.slip = slip;
    r.policy = policy;
    r.runs = e.runs;
    r.successes = e.successes;
    r.mean_steps = e.successes > 0 ? e.mean_steps_success : nan;
    r.mean_discounted = e.mean_discounted;
    r.trained = trained;
    return r;
}

} // namespace

robustness_row run_robustness_case(const study_settings &s, const run_spec &r,
                                   const study_map &map) {
    const double gamma = r.gamma;
    // The reference of the robustness environment (the cost preset: terrain off, hazards
    // terminate).
    const environment_optimum_result optimum =
        environment_optimum(map.cells, map.start, map.goal, rewards_of(reward_preset::cost), gamma);
    environment_config c;
    c.rewards = rewards_of(reward_preset::cost);
    c.slip = robustness_slips[r.slip];
    c.max_steps = s.max_steps;
    const environment env{map.cells, map.start, map.goal, c};
    execution_config run;
    run.runs = robustness_executions;
    run.seed = derive_seed(r.seed, 7);
    run.gamma = gamma;
    switch (r.policy) {
    case 0: {
        q_learning learner{env.states(), learner_params{r.alpha, gamma, 0.0}};
        train_config config;
        config.episodes = r.episodes;
        config.epsilon = epsilon_schedule(s.decay, r.epsilon0, r.episodes);
        config.seed = r.seed;
        config.greedy_stop = s.greedy_stop;
        config.optimal_steps = optimum.steps;
        config.record_episodes = false;
        const train_result trained = train(learner, env, config);
        const table_policy<double> learned{learner.table()};
        return row_of(r.map, c.slip, 0, execute_policy(learned, env, run), trained.episodes_trained,
                      optimum.steps);
    }
    case 1:
        return row_of(
            r.map, c.slip, 1,
            execute_policy(open_loop_policy{map.cells, map.start, map.goal, c.rewards}, env, run),
            0, optimum.steps);
    case 2:
        return row_of(r.map, c.slip, 2,
                      execute_policy(replanning_policy<>{map.cells, map.start, map.goal, c.rewards},
                                     env, run),
                      0, optimum.steps);
    default: {
        const value_iteration_result vi =
            value_iteration(env, value_iteration_config{gamma, 1e-10, 100000});
        return row_of(r.map, c.slip, 3, execute_policy(table_policy<double>{vi.q}, env, run), 0,
                      optimum.steps);
    }
    }
}

robustness_pool pool_robustness(const study_data & /*d*/, const std::vector<robustness_row> &rows,
                                double slip, std::size_t policy) {
    robustness_pool pool;
    for (const robustness_row &r : rows) {
        if (r.slip != slip || r.policy != policy) { continue; }
        pool.runs += r.runs;
        pool.successes += r.successes;
        pool.success_per_map.push_back(static_cast<double>(r.successes) /
                                       static_cast<double>(r.runs));
        pool.steps_ratio_per_map.push_back(
            std::isnan(r.mean_steps) ? nan : r.mean_steps / r.optimal_steps);
    }
    return pool;
}

std::string robustness_csv(const study_data &d, const std::vector<robustness_row> &rows) {
    std::string out = "map,family,size,slip,policy,runs,successes,success_rate,wilson_low,wilson_"
                      "high,mean_steps_success,"
                      "optimal_steps,mean_discounted_return,episodes_trained\n";
    for (const robustness_row &r : rows) {
        const study_map &m = d.maps[r.map];
        const auto w = stats::wilson_interval(r.successes, r.runs);
        out += fmt::format("{},{},{}x{},{},{},{},{},{},{},{},{},{},{},{}\n", m.name,
                           map_family_of(m.name), m.cells.width(), m.cells.height(),
                           detail::shortest(r.slip), robustness_policies[r.policy], r.runs,
                           r.successes, detail::cell(w.estimate), detail::cell(w.low),
                           detail::cell(w.high), detail::cell(r.mean_steps), r.optimal_steps,
                           detail::cell(r.mean_discounted), r.trained);
    }
    return out;
}

std::string robustness_md(const study_data &d, const std::vector<robustness_row> &rows) {
    std::string o = "## 3. Robustness under slip\n\n";
    o += fmt::format(
        "The paper claims the learned policy copes with a stochastic world where a fixed plan does "
        "not. On every map, "
        "for slip p in {{0, 0.1, 0.2}} (a move goes to a perpendicular direction with probability "
        "p), each policy is "
        "executed R = {} times from the start with the same slip draws: the learned policy "
        "(Q-learning, `cost` preset, "
        "trained under that slip for at most {} episodes with greedy early stopping), A* open loop "
        "(its plan replayed), "
        "A* replanning after every deviation, and value iteration's optimum of the slippery MDP. "
        "Success: pooled rate "
        "with its Wilson interval, and the mean over maps of the per-map rates with a 95 % t "
        "interval; steps: mean over "
        "maps of the per-map mean steps of successful executions, relative to the A* optimum "
        "([robustness.csv](robustness.csv)).\n\n",
        robustness_executions, d.largest_budget);
    o += "| slip | policy | maps | success % (Wilson) | success % over maps | steps / optimum over "
         "maps |\n"
         "|---:|---|---:|---|---|---|\n";
    std::vector<std::vector<double>> rate(std::size(robustness_slips) *
                                          std::size(robustness_policies));
    for (std::size_t k = 0; k < std::size(robustness_slips); ++k) {
        for (std::size_t p = 0; p < std::size(robustness_policies); ++p) {
            const robustness_pool pool = pool_robustness(d, rows, robustness_slips[k], p);
            if (pool.runs == 0) { continue; }
            const std::vector<double> &per_map = pool.success_per_map;
            rate[k * std::size(robustness_policies) + p] = per_map;
            const auto w = stats::wilson_interval(pool.successes, pool.runs);
            over_maps success = mean_over_maps(per_map);
            success.value.low = std::max(0.0, success.value.low);
            success.value.high = std::min(1.0, success.value.high);
            const over_maps steps = mean_over_maps(pool.steps_ratio_per_map);
            o += fmt::format(
                "| {} | {} | {} | {:.1f} [{:.1f}, {:.1f}] | {:.1f} [{:.1f}, {:.1f}] | {} |\n",
                detail::shortest(robustness_slips[k]), robustness_policies[p], per_map.size(),
                100.0 * w.estimate, 100.0 * w.low, 100.0 * w.high, 100.0 * success.value.mean,
                100.0 * success.value.low, 100.0 * success.value.high,
                steps.maps == 0 ? std::string{"-"}
                                : fmt::format("{:.3f} [{:.3f}, {:.3f}]", steps.value.mean,
                                              steps.value.low, steps.value.high));
        }
    }
    o += "\n";
    // Verdicts at the largest slip, from the per-map rates.
    const std::size_t last = std::size(robustness_slips) - 1;
    const auto mean_of = [](const std::vector<double> &v) {
        double t = 0.0;
        for (const double x : v) {
            t += x;
        }
        return v.empty() ? nan : t / static_cast<double>(v.size());
    };
    const double learned = mean_of(rate[last * 4 + 0]), open = mean_of(rate[last * 4 + 1]),
                 replan = mean_of(rate[last * 4 + 2]), vi = mean_of(rate[last * 4 + 3]);
    if (!std::isnan(learned)) {
        o += fmt::format(
            "- At slip {}: the learned policy succeeds in {:.1f} % of executions on average over "
            "maps, A* open "
            "loop in {:.1f} %, A* replanning in {:.1f} %, the VI optimum in {:.1f} %. {} {}\n\n",
            detail::shortest(robustness_slips[last]), 100.0 * learned, 100.0 * open, 100.0 * replan,
            100.0 * vi,
            learned > open
                ? "The learned policy beats the fixed plan, as the paper says;"
                : "The learned policy does not beat the fixed plan, unlike the paper's claim;",
            replan >= learned
                ? "but a planner that replans does at least as well, which the paper does not "
                  "consider."
                : "and it also beats A* with replanning.");
    }
    return o;
}

std::string robustness_tex(const std::vector<robustness_row> &rows) {
    std::string o =
        "% Generated by pathfinder_study: success under slip per policy, all maps, Wilson 95 %.\n";
    o += "\\begin{tabular}{rlrl}\n\\hline\nSlip & Policy & Executions & Success (\\%) "
         "\\\\\n\\hline\n";
    for (const double slip : robustness_slips) {
        for (std::size_t p = 0; p < std::size(robustness_policies); ++p) {
            std::size_t n = 0, good = 0;
            for (const auto &r : rows) {
                if (r.slip == slip && r.policy == p) {
                    n += r.runs;
                    good += r.successes;
                }
            }
            if (n == 0) { continue; }
            const auto w = stats::wilson_interval(good, n);
            o += fmt::format("{} & {} & {} & {:.1f} [{:.1f}, {:.1f}] \\\\\n",
                             detail::shortest(slip), tex_text(robustness_policies[p]), n,
                             100.0 * w.estimate, 100.0 * w.low, 100.0 * w.high);
        }
    }
    o += "\\hline\n\\end{tabular}\n";
    return o;
}

} // namespace pathfinder::study
