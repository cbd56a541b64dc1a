// SPDX-License-Identifier: MIT
#include "runs.hpp"

#include <algorithm>

namespace pathfinder::study {

study_plan make_plan(const study_settings &s) {
    study_plan plan;
    plan.budgets = s.episodes;
    std::sort(plan.budgets.begin(), plan.budgets.end());
    plan.budgets.erase(std::unique(plan.budgets.begin(), plan.budgets.end()), plan.budgets.end());
    plan.largest_budget = plan.budgets.empty() ? 0 : plan.budgets.back();
    std::vector<run_spec> &runs = plan.runs;
    runs.reserve(s.maps.size() * s.algorithms.size() * s.reward_models.size() * s.q_inits.size() *
                 s.alphas.size() * s.gammas.size() * s.epsilons.size() * s.episodes.size() *
                 s.seeds);
    // The main runs in the settings' order of every axis (the budgets too: runs.csv keeps the
    // order a study file gives).
    for (std::size_t m = 0; m < s.maps.size(); ++m) {
        for (const algorithm a : s.algorithms) {
            for (std::size_t rw = 0; rw < s.reward_models.size(); ++rw) {
                for (const double q_init : s.q_inits) {
                    for (const double alpha : s.alphas) {
                        for (const double gamma : s.gammas) {
                            for (const double epsilon0 : s.epsilons) {
                                for (const std::uint64_t episodes : s.episodes) {
                                    for (std::uint64_t i = 0; i < s.seeds; ++i) {
                                        run_spec r{runs.size(), run_kind::main,
                                                   m,           a,
                                                   rw,          q_init,
                                                   alpha,       gamma,
                                                   epsilon0,    episodes,
                                                   i,           run_seed(s.root_seed, i)};
                                        runs.push_back(r);
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    const std::size_t main_runs = runs.size();
    if (s.budget_sensitivity && stops_early(s)) {
        for (std::size_t i = 0; i < main_runs; ++i) {
            if (runs[i].episodes != plan.largest_budget) { continue; }
            run_spec x = runs[i]; // a copy: push_back may move the runs
            x.index = runs.size();
            x.kind = run_kind::sensitivity;
            runs.push_back(x);
        }
    }
    if (s.alphas.empty() || s.gammas.empty() || s.epsilons.empty() || plan.budgets.empty()) {
        return plan;
    }
    // The protocol runs: Q-learning, the first configuration, the largest budget.
    run_spec protocol;
    protocol.kind = run_kind::robustness;
    protocol.learner = algorithm::q_learning;
    protocol.alpha = s.alphas.front();
    protocol.gamma = s.gammas.front();
    protocol.epsilon0 = s.epsilons.front();
    protocol.episodes = plan.largest_budget;
    for (std::size_t m = 0; m < s.maps.size(); ++m) {
        for (std::size_t k = 0; k < std::size(robustness_slips); ++k) {
            for (std::size_t p = 0; p < std::size(robustness_policies); ++p) {
                run_spec r = protocol;
                r.index = runs.size();
                r.map = m;
                r.slip = k;
                r.policy = p;
                r.seed = derive_seed(derive_seed(derive_seed(s.root_seed, 0x51197u), m), k);
                runs.push_back(r);
            }
        }
    }
    protocol.kind = run_kind::adaptation;
    for (std::size_t m = 0; m < s.maps.size(); ++m) {
        for (std::size_t k = 0; k < std::size(adaptation_changes); ++k) {
            run_spec r = protocol;
            r.index = runs.size();
            r.map = m;
            r.change = k;
            r.seed = derive_seed(derive_seed(s.root_seed, 0xada7u), m);
            runs.push_back(r);
        }
    }
    return plan;
}

std::vector<run_spec> enumerate_runs(const study_settings &s) {
    std::vector<run_spec> runs = make_plan(s).runs;
    runs.erase(std::remove_if(runs.begin(), runs.end(),
                              [](const run_spec &r) { return r.kind != run_kind::main; }),
               runs.end());
    return runs;
}

std::optional<shard> parse_shard(std::string_view text) {
    const auto slash = text.find('/');
    if (slash == std::string_view::npos) { return std::nullopt; }
    const auto k = pathfinder::parse_count(text.substr(0, slash));
    const auto n = pathfinder::parse_count(text.substr(slash + 1));
    if (!k || !n || *n == 0 || *k == 0 || *k > *n) { return std::nullopt; }
    return shard{*k, *n};
}

std::vector<run_spec> select_shard(const std::vector<run_spec> &runs, shard part) {
    std::vector<run_spec> out;
    for (const auto &r : runs) {
        if (part.contains(r.index)) { out.push_back(r); }
    }
    return out;
}

std::vector<study_map> load_study_maps(const study_settings &s) {
    std::vector<study_map> maps;
    for (const auto &path : s.maps) {
        loaded_map m = load_map(path);
        const std::string problem = endpoint_problem(m, s);
        if (!problem.empty()) { throw parse_error{parse_failure{path, 0, 0, problem}}; }
        study_map out;
        out.name = std::filesystem::path{path}.stem().string();
        out.path = path;
        out.start = s.start ? *s.start : *m.start;
        out.goal = s.goal ? *s.goal : *m.goal;
        out.cells = std::move(m.map);
        const reward_config rewards =
            s.reward_models.empty() ? reward_config{} : s.reward_models.front().rewards;
        out.planning = planning_map(out.cells, out.start, out.goal, rewards);
        out.optimum = environment_optimum(out.cells, out.start, out.goal, rewards,
                                          s.gammas.empty() ? 0.99 : s.gammas.front());
        maps.push_back(std::move(out));
    }
    return maps;
}

std::string main_key(const study_settings &s, const run_spec &r) {
    return std::filesystem::path{s.maps[r.map]}.stem().string() + ',' +
           std::string{to_string(r.learner)} + ',' + s.reward_models[r.rewards].name + ',' +
           detail::shortest(r.q_init) + ',' + detail::shortest(r.alpha) + ',' +
           detail::shortest(r.gamma) + ',' + detail::shortest(r.epsilon0) + ',' +
           std::to_string(r.episodes) + ',' + std::to_string(r.seed);
}

std::string run_key(const study_settings &s, const run_spec &r) {
    const std::string map = std::filesystem::path{s.maps[r.map]}.stem().string();
    switch (r.kind) {
    case run_kind::sensitivity:
        return "sensitivity:" + main_key(s, r);
    case run_kind::robustness:
        return "robustness:" + map + ',' + detail::shortest(robustness_slips[r.slip]) + ',' +
               robustness_policies[r.policy];
    case run_kind::adaptation:
        return "adaptation:" + map + ',' + adaptation_changes[r.change];
    default:
        return main_key(s, r);
    }
}

} // namespace pathfinder::study
