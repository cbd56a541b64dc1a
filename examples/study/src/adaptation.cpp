// SPDX-License-Identifier: MIT
#include "adaptation.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/core.h>

#include "cells.hpp"
#include "findings.hpp"
#include "pathfinder/grid/map_changes.hpp"
#include "pathfinder/rl/adaptation.hpp"
#include "pathfinder/rl/optimum.hpp"
#include "pathfinder/rl/q_learning.hpp"
#include "pathfinder/search/astar.hpp"
#include "pathfinder/stats/proportion.hpp"

namespace pathfinder::study {

adaptation_row run_adaptation_case(const study_settings &s, const run_spec &r,
                                   const study_map &map) {
    environment_config c;
    c.rewards = rewards_of(reward_preset::cost);
    c.max_steps = s.max_steps;
    const environment env{map.cells, map.start, map.goal, c};
    q_learning trained{env.states(), learner_params{r.alpha, r.gamma, 0.0}};
    train_config config;
    config.episodes = r.episodes;
    config.epsilon = epsilon_schedule(s.decay, r.epsilon0, r.episodes);
    config.seed = r.seed;
    config.greedy_stop = s.greedy_stop;
    const std::int32_t old_optimum =
        environment_optimum(map.cells, map.start, map.goal, c.rewards, r.gamma).steps;
    config.optimal_steps = old_optimum;
    config.record_episodes = false;
    const train_result first = train(trained, env, config);
    // The protocol's environment (the cost preset) and its reference: the changes are looked
    // for on the planning map (hazards blocked), where the optimum lies.
    const grid planned = planning_map(map.cells, map.start, map.goal, c.rewards);
    const std::size_t k = r.change;
    adaptation_row row;
    row.map = r.map;
    row.change = k;
    row.trained = first.episodes_trained;
    const map_change change = k == 0 ? find_blocking_cell(planned, map.start, map.goal)
                                     : find_shortcut_cell(planned, map.start, map.goal);
    row.found = change.found;
    row.old_optimum = old_optimum;
    if (!change.found) { return row; }
    row.cell = change.cell;
    grid changed = map.cells;
    changed.set_blocked(change.cell.x, change.cell.y, k == 0);
    // A shortcut through a hazard cell (blocked on the planning map) removes the hazard.
    if (k == 1 && changed.hazard(change.cell)) {
        changed.set_hazard(change.cell.x, change.cell.y, false);
    }
    const environment_optimum_result new_optimum =
        environment_optimum(changed, map.start, map.goal, c.rewards, r.gamma);
    row.new_optimum = new_optimum.steps;
    const grid changed_plan = planning_map(changed, map.start, map.goal, c.rewards);
    search_options options;
    options.moves.connectivity = connectivity::four;
    astar searcher{changed_plan, options};
    constexpr int repeats = 200;
    const auto t0 = std::chrono::steady_clock::now();
    search_result found;
    for (int i = 0; i < repeats; ++i) {
        found = searcher.find_path(map.start, map.goal);
    }
    row.astar_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
        repeats;
    row.astar_steps = found.path.empty() ? 0u : static_cast<std::uint32_t>(found.path.size() - 1);
    const environment changed_env{changed, map.start, map.goal, c};
    train_config tune = config;
    tune.epsilon = constant_schedule{0.1};
    tune.seed = derive_seed(r.seed, 10 + k);
    const adaptation_result a = adapt(trained, changed_env, tune, new_optimum.steps);
    row.before_success = a.before.success;
    row.before_steps = a.before.steps;
    row.to_success = a.fine_tune.to_success;
    row.to_optimal = a.fine_tune.to_optimal;
    row.fine_tuned = a.fine_tune.episodes_trained;
    return row;
}

std::string adaptation_csv(const study_data &d, const std::vector<adaptation_row> &rows) {
    std::string out =
        "map,family,size,change,found,cell_x,cell_y,old_optimum,new_optimum,astar_steps,astar_us,"
        "episodes_trained,before_success,before_steps,to_success,to_success_censored,to_optimal,"
        "to_optimal_censored,fine_tune_episodes\n";
    for (const adaptation_row &r : rows) {
        const study_map &m = d.maps[r.map];
        out += fmt::format("{},{},{}x{},{},{},{},{},{},{},{},{:.3f},{},{},{},{},{},{},{},{}\n",
                           m.name, map_family_of(m.name), m.cells.width(), m.cells.height(),
                           adaptation_changes[r.change], r.found ? 1 : 0, r.cell.x, r.cell.y,
                           r.old_optimum, r.new_optimum, r.astar_steps, r.astar_us, r.trained,
                           r.before_success ? 1 : 0, r.before_steps, r.to_success.episodes,
                           r.to_success.censored ? 1 : 0, r.to_optimal.episodes,
                           r.to_optimal.censored ? 1 : 0, r.fine_tuned);
    }
    return out;
}

std::string adaptation_md(const study_data & /*d*/, const std::vector<adaptation_row> &rows) {
    std::string o = "## 4. Adaptation to a changed map\n\n";
    o += "The paper claims learning adapts where planning does not. After training (Q-learning, "
         "`cost` preset, greedy "
         "early stopping) the map changes: a cell of the optimal corridor is blocked where a path "
         "remains, or "
         "separately the wall whose opening shortens the optimum most is opened. A* simply replans "
         "(its mean time per "
         "search below; 0 with --no-timing); the learned policy is evaluated as it is, then "
         "fine-tuned with epsilon "
         "0.1 until its greedy policy succeeds and is optimal on the new map (episodes at the "
         "greedy checks' "
         "resolution; censored runs counted). Per map in [adaptation.csv](adaptation.csv).\n\n";
    o += "| change | maps | A* optimal on the new map | A* time us (mean) | learned as is: success "
         "% [Wilson] | as is: "
         "optimal % | fine-tuning episodes to success, mean over maps | to optimal (censored) |\n"
         "|---|---:|---|---|---|---|---|---|\n";
    std::size_t all = 0, all_astar = 0, all_before_optimal = 0, all_censored = 0;
    for (std::size_t k = 0; k < std::size(adaptation_changes); ++k) {
        std::size_t n = 0, astar_ok = 0, before = 0, before_optimal = 0, censored = 0;
        std::vector<double> us, to_success, to_optimal;
        for (const adaptation_row &r : rows) {
            if (r.change != k || !r.found) { continue; }
            ++n;
            astar_ok += r.astar_steps == static_cast<std::uint32_t>(r.new_optimum) ? 1 : 0;
            before += r.before_success ? 1 : 0;
            before_optimal +=
                r.before_success && r.before_steps == static_cast<std::uint32_t>(r.new_optimum) ? 1
                                                                                                : 0;
            us.push_back(r.astar_us);
            to_success.push_back(static_cast<double>(r.to_success.episodes));
            to_optimal.push_back(static_cast<double>(r.to_optimal.episodes));
            censored += r.to_optimal.censored ? 1 : 0;
        }
        if (n == 0) { continue; }
        const auto w = stats::wilson_interval(before, n);
        const over_maps ts = mean_over_maps(to_success), to = mean_over_maps(to_optimal),
                        t = mean_over_maps(us);
        o += fmt::format("| {} | {} | {} of {} | {:.2f} | {:.1f} [{:.1f}, {:.1f}] | {:.1f} | "
                         "{:.0f} [{:.0f}, {:.0f}] | "
                         "{:.0f} [{:.0f}, {:.0f}] ({}) |\n",
                         adaptation_changes[k], n, astar_ok, n, t.value.mean, 100.0 * w.estimate,
                         100.0 * w.low, 100.0 * w.high,
                         100.0 * static_cast<double>(before_optimal) / static_cast<double>(n),
                         ts.value.mean, ts.value.low, ts.value.high, to.value.mean, to.value.low,
                         to.value.high, censored);
        all += n;
        all_astar += astar_ok;
        all_before_optimal += before_optimal;
        all_censored += censored;
    }
    if (all > 0) {
        o += fmt::format(
            "\n- A* replanning is optimal on {} of {} changed maps without any retraining; the "
            "learned policy "
            "as it is is optimal on {} of {}, and after fine-tuning it still is not optimal on {} "
            "of {} "
            "(censored: the greedy rule stopped it on a stable but longer path, or the budget ran "
            "out). {}\n\n",
            all_astar, all, all_before_optimal, all, all_censored, all,
            all_astar == all && all_before_optimal < all
                ? "Planning adapts at once and learning only with more training: the paper's claim "
                  "that "
                  "learning adapts where planning does not is not supported on these maps."
                : "The comparison does not contradict the paper's claim on these maps.");
    }
    return o;
}

std::string adaptation_tex(const std::vector<adaptation_row> &rows) {
    std::string o =
        "% Generated by pathfinder_study: adaptation to a changed map (per change, all maps).\n";
    o += "\\begin{tabular}{lrrrrr}\n\\hline\n";
    o += "Change & Maps & A* optimal & Learned as is optimal & Fine-tuning to optimal (mean) & "
         "Censored \\\\\n\\hline\n";
    for (std::size_t k = 0; k < std::size(adaptation_changes); ++k) {
        std::size_t n = 0, astar = 0, before = 0, censored = 0;
        double episodes = 0.0;
        for (const auto &r : rows) {
            if (r.change != k || !r.found) { continue; }
            ++n;
            astar += r.astar_steps == static_cast<std::uint32_t>(r.new_optimum) ? 1 : 0;
            before +=
                r.before_success && r.before_steps == static_cast<std::uint32_t>(r.new_optimum) ? 1
                                                                                                : 0;
            censored += r.to_optimal.censored ? 1 : 0;
            episodes += static_cast<double>(r.to_optimal.episodes);
        }
        if (n == 0) { continue; }
        o += fmt::format("{} & {} & {} & {} & {:.0f} & {} \\\\\n", tex_text(adaptation_changes[k]),
                         n, astar, before, episodes / static_cast<double>(n), censored);
    }
    o += "\\hline\n\\end{tabular}\n";
    return o;
}

} // namespace pathfinder::study
