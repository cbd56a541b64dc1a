// SPDX-License-Identifier: MIT
#include "runner.hpp"

#include <stdexcept>

#include "adaptation.hpp"
#include "robustness.hpp"

#include "pathfinder/rl/double_q_learning.hpp"
#include "pathfinder/rl/expected_sarsa.hpp"
#include "pathfinder/rl/q_learning.hpp"
#include "pathfinder/rl/sarsa.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "pathfinder/rl/value_iteration.hpp"
#include "pathfinder/search/astar.hpp"

#include <fmt/core.h>

namespace pathfinder::study {

namespace detail {

template<typename Learner>
run_result train_and_evaluate(const study_settings &s, const run_spec &r, const environment &env,
                              std::int32_t optimal) {
    epsilon_greedy behaviour;
    Learner learner =
        make_learner<Learner>(env.states(), learner_params{r.alpha, r.gamma, r.q_init}, behaviour,
                              derive_seed(r.seed, 2));
    train_config config;
    config.episodes = r.episodes;
    config.epsilon = epsilon_schedule(s.decay, r.epsilon0, r.episodes);
    config.seed = r.seed;
    const bool main = r.kind == run_kind::main;
    // A sensitivity run trains to its budget: no plateau rule, greedy checks without a stop.
    config.early_stop = main ? s.early_stop : early_stopping{0, s.early_stop.tolerance, 0};
    config.greedy_stop = main ? s.greedy_stop : greedy_stopping{s.greedy_stop.every, 0};
    config.optimal_steps = optimal;
    const bool snapshot = captures_snapshot(s, r);
    config.count_visits = snapshot;
    // The learning curve is summed into its blocks as the episodes run, so a run keeps at most
    // curve_points blocks however many episodes it trains (no record per episode).
    run_result out;
    const std::uint64_t block = curve_block_size(r.episodes, s.curve_points);
    std::uint64_t episode = 0;
    config.record_episodes = false;
    if (main) {
        config.on_episode = [&out, &episode, block](const episode_record &rec) {
            const auto b = static_cast<std::size_t>(episode++ / block);
            if (b >= out.curve.size()) { out.curve.resize(b + 1); }
            curve_block &c = out.curve[b];
            ++c.episodes;
            c.successes += rec.success ? 1 : 0;
            c.steps += rec.steps;
            c.returns += rec.episode_return;
        };
    }
    const auto t0 = std::chrono::steady_clock::now();
    const train_result trained = train(learner, env, config, behaviour);
    out.train_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const greedy_result greedy = evaluate_greedy(learner, env, r.seed);
    out.done = true;
    out.success = greedy.success;
    out.steps = greedy.steps;
    out.optimal_steps = optimal;
    out.episodes_trained = trained.episodes_trained;
    out.stopped_early = trained.stopped_early;
    out.reason = trained.reason;
    out.to_success = trained.to_success;
    out.to_optimal = trained.to_optimal;
    if (main) { out.checks = trained.checks; }
    const coverage_result covered = greedy_coverage(learner, env, r.seed);
    out.coverage = covered.fraction;
    out.coverage_excess = covered.mean_excess;
    out.training_steps = trained.training_steps;
    out.greedy_return = greedy.episode_return;
    if (snapshot) {
        const auto table = learner.table();
        policy_snapshot &snap = out.snapshot;
        snap.max_q.assign(env.states(), std::numeric_limits<double>::quiet_NaN());
        snap.arrows.assign(env.states(), -1);
        for (std::uint32_t st = 0; st < env.states(); ++st) {
            if (!env.passable(st)) { continue; }
            snap.max_q[st] = static_cast<double>(table.max(st));
            if (env.terminal(st)) { continue; }
            rng ties{derive_seed(
                r.seed, 3)}; // a greedy rollout's generator, fresh from each cell (greedy_coverage)
            snap.arrows[st] = static_cast<int>(learner.greedy(st, ties));
        }
        snap.path = greedy.path;
        snap.visits = trained.visits;
    }
    return out;
}

} // namespace detail

environment_config study_environment(const study_settings &s, std::size_t rewards) noexcept {
    environment_config c;
    c.rewards = s.reward_models[rewards].rewards;
    c.slip = s.slip;
    c.max_steps = s.max_steps;
    return c;
}

bool captures_snapshot(const study_settings &s, const run_spec &r) noexcept {
    return r.kind == run_kind::main && !s.algorithms.empty() && r.learner == s.algorithms.front();
}

run_result execute_protocol_run(const study_settings &s, const run_spec &r, const study_map &map) {
    run_result out;
    out.done = true;
    if (r.kind == run_kind::robustness) {
        out.robustness = run_robustness_case(s, r, map);
    } else {
        out.adaptation = run_adaptation_case(s, r, map);
    }
    return out;
}

run_result execute_run(const study_settings &s, const run_spec &r, const environment &env,
                       std::int32_t optimal) {
    switch (r.learner) {
    case algorithm::sarsa:
        return detail::train_and_evaluate<sarsa>(s, r, env, optimal);
    case algorithm::expected_sarsa:
        return detail::train_and_evaluate<expected_sarsa>(s, r, env, optimal);
    case algorithm::double_q:
        return detail::train_and_evaluate<double_q_learning>(s, r, env, optimal);
    default:
        return detail::train_and_evaluate<q_learning>(s, r, env, optimal);
    }
}

void check_rewards(const study_settings &s, const std::vector<study_map> &maps) {
    for (const study_map &m : maps) {
        for (std::size_t k = 0; k < s.reward_models.size(); ++k) {
            const environment env{m.cells, m.start, m.goal, study_environment(s, k)};
            for (const double gamma : s.gammas) {
                const reward_check check = check_goal_reachable(env, gamma);
                if (check.ok) { continue; }
                const reward_config &r = s.reward_models[k].rewards;
                const char *hazards = !m.optimum.hazard_free && m.has_hazards()
                                          ? " (no hazard-free path joins the start and the goal)"
                                          : "";
                throw parse_error{parse_failure{
                    m.path, 0, 0,
                    fmt::format("rewards {} (goal {}, step {}, bump {}) with gamma {}: the optimal "
                                "policy never reaches "
                                "the goal: {}{}; not training toward an unreachable goal",
                                s.reward_models[k].name, detail::shortest(r.goal),
                                detail::shortest(r.step), detail::shortest(r.bump()),
                                detail::shortest(gamma), check.message, hazards)}};
            }
        }
    }
}

astar_result run_astar(const study_map &m, int repeats) {
    search_options options;
    options.moves.connectivity = connectivity::four;
    astar searcher{m.planning, options};
    astar_result out;
    const auto t0 = std::chrono::steady_clock::now();
    search_result found;
    for (int i = 0; i < std::max(repeats, 1); ++i) {
        found = searcher.find_path(m.start, m.goal);
    }
    out.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
        static_cast<double>(std::max(repeats, 1));
    out.found = found.found();
    out.steps = found.path.empty() ? 0u : static_cast<std::uint32_t>(found.path.size() - 1);
    out.expansions = found.expanded;
    out.path = std::move(found.path);
    return out;
}

std::size_t run_runs(const study_settings &s, const std::vector<study_map> &maps,
                     const std::vector<run_spec> &runs, const std::vector<std::size_t> &todo,
                     std::vector<run_result> &results, const run_options &options) {
    std::vector<environment> envs; // map-major: envs[map * models + rewards]
    const std::size_t models = s.reward_models.size();
    envs.reserve(maps.size() * models);
    for (const auto &m : maps) {
        for (std::size_t k = 0; k < models; ++k) {
            envs.emplace_back(m.cells, m.start, m.goal, study_environment(s, k));
        }
    }
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    std::atomic<bool> failed{false};
    const std::size_t limit =
        static_cast<std::size_t>(std::min<std::uint64_t>(todo.size(), options.max_runs));
    const auto worker = [&]() {
        for (;;) {
            if (options.stop != nullptr && options.stop->load()) { return; }
            const std::size_t i = next.fetch_add(1);
            if (i >= limit) { return; }
            const run_spec &r = runs[todo[i]];
            try {
                const bool trained = r.kind == run_kind::main || r.kind == run_kind::sensitivity;
                results[r.index] = trained ? execute_run(s, r, envs[r.map * models + r.rewards],
                                                         maps[r.map].optimal_steps())
                                           : execute_protocol_run(s, r, maps[r.map]);
                if (options.on_finished) {
                    const std::string error = options.on_finished(r);
                    if (!error.empty()) { throw std::runtime_error{error}; }
                }
            } catch (...) {
                const std::lock_guard<std::mutex> lock{failure_mutex};
                if (!failure) { failure = std::current_exception(); }
                failed.store(true);
                next.store(limit);
                return;
            }
            finished.fetch_add(1);
        }
    };
    const unsigned count =
        std::max(1u, std::min<unsigned>(options.threads,
                                        static_cast<unsigned>(std::max<std::size_t>(limit, 1))));
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < count; ++t) {
        pool.emplace_back(worker);
    }
    if (options.progress) {
        auto last = std::chrono::steady_clock::now() - options.progress_interval;
        while (finished.load() < limit && !(options.stop != nullptr && options.stop->load()) &&
               !failed.load()) {
            if (std::chrono::steady_clock::now() - last >= options.progress_interval) {
                last = std::chrono::steady_clock::now();
                options.progress(finished.load());
            }
            std::this_thread::sleep_for(std::chrono::milliseconds{10});
        }
    }
    for (auto &t : pool) {
        t.join();
    }
    if (options.progress) { options.progress(finished.load()); }
    if (failure) { std::rethrow_exception(failure); }
    return finished.load();
}

} // namespace pathfinder::study
