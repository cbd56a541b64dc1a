// SPDX-License-Identifier: MIT
#include "aggregate.hpp"

#include <fmt/core.h>

namespace pathfinder::study {

mean_interval bootstrap95(const std::vector<double> &values) {
    mean_interval m;
    m.n = values.size();
    m.mean = group_summary::mean_of(values);
    m.low = m.high = m.mean;
    if (values.size() < 2) { return m; }
    std::vector<std::vector<double>> units;
    units.reserve(values.size());
    for (const double v : values) {
        units.push_back({v});
    }
    stats::cluster_bootstrap_options options;
    options.replicates = bootstrap_replicates;
    options.seed = bootstrap_seed;
    if (const auto boot = stats::try_cluster_bootstrap_mean(units, options)) {
        m.low = boot.value().low;
        m.high = boot.value().high;
    }
    return m;
}

comparison compare(std::string scope, std::string map, std::string learner, std::size_t runs,
                   const std::vector<double> &astar, const std::vector<double> &learned,
                   double alpha) {
    comparison c;
    c.scope = std::move(scope);
    c.map = std::move(map);
    c.learner = std::move(learner);
    c.runs = runs;
    c.n = astar.size();
    c.mean_astar = group_summary::mean_of(astar);
    c.mean_learned = group_summary::mean_of(learned);
    c.mean_excess = std::numeric_limits<double>::quiet_NaN();
    if (c.n > 0) {
        double sum = 0.0;
        for (std::size_t i = 0; i < c.n; ++i) {
            sum += learned[i] / astar[i] - 1.0;
        }
        c.mean_excess = sum / static_cast<double>(c.n);
    }
    if (c.n < 3) {
        c.note = "fewer than 3 successful pairs";
        return c;
    }
    if (c.n > stats::shapiro_wilk_max_n) {
        c.note = "more than 5000 pairs (Shapiro-Wilk's limit)";
        return c;
    }
    bool constant = true;
    for (std::size_t i = 1; i < c.n; ++i) {
        constant = constant && astar[i] - learned[i] == astar[0] - learned[0];
    }
    if (constant) {
        c.note = fmt::format("every difference is {}: no test is defined", astar[0] - learned[0]);
        return c;
    }
    try {
        c.test = stats::compare_paired(astar, learned, alpha);
    } catch (const stats::stats_error &error) { c.note = error.what(); }
    return c;
}

} // namespace pathfinder::study
