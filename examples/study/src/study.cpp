// SPDX-License-Identifier: MIT
#include "study.hpp"

namespace pathfinder::experiment {

study_data prepare_study(const study_settings &settings, bool timing) {
    study_data d;
    d.settings = settings;
    d.timing = timing;
    d.maps = load_study_maps(settings);
    check_rewards(settings, d.maps); // exit 2 before any run when the rewards cannot be learned
    for (const auto &m : d.maps) { d.astar.push_back(run_astar(m, timing ? 200 : 1)); } // untimed: one search
    d.runs = enumerate_runs(settings);
    d.results.assign(d.runs.size(), run_result{});
    return d;
}

void write_partial_outputs(const std::filesystem::path &dir, const study_data &d, const run_info &info) {
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    write_file_atomically(dir / "study.toml", to_study_text(d.settings));
    write_file_atomically(dir / "manifest.json", manifest_json(d, info));
}

void write_study_outputs(const std::filesystem::path &dir, const study_data &d, const run_info &info) {
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    write_file_atomically(dir / "study.toml", to_study_text(d.settings));
    const study_summary sum = summarise_study(d);
    const study_findings &found = sum.findings;
    write_file_atomically(dir / "curves.csv", curves_csv(d, sum));
    write_file_atomically(dir / "sample_complexity.csv", sample_complexity_csv(d, found));
    write_file_atomically(dir / "coverage.csv", coverage_csv(d, found));
    write_file_atomically(dir / "table_coverage.tex", coverage_tex(d, found));
    write_file_atomically(dir / "convergence.csv", convergence_csv(d, found));
    write_file_atomically(dir / "table_sample_complexity.tex", sample_complexity_tex(d, found));
    write_file_atomically(dir / "sensitivity.csv", sensitivity_csv(d, sum.quality));
    write_file_atomically(dir / "table_sensitivity.tex", sensitivity_tex(d, sum.quality));
    const std::vector<robustness_row> robust = run_robustness(d);
    write_file_atomically(dir / "robustness.csv", robustness_csv(d, robust));
    write_file_atomically(dir / "table_robustness.tex", robustness_tex(robust));
    const std::vector<adaptation_row> adapted = run_adaptation(d);
    write_file_atomically(dir / "adaptation.csv", adaptation_csv(d, adapted));
    write_file_atomically(dir / "table_adaptation.tex", adaptation_tex(adapted));
    write_file_atomically(dir / "summary.csv", summary_csv(sum));
    write_file_atomically(dir / "success_by_config.csv", success_by_config_csv(d, sum));
    write_file_atomically(dir / "table_summary.tex", table_summary_tex(sum));
    write_file_atomically(dir / "stats.csv", stats_csv(d, sum));
    write_file_atomically(dir / "stats.md", stats_md(d, sum));
    std::vector<figure_file> figures = write_figures(dir, d, sum);
    for (auto &f : write_question_figures(dir, d, found, robust, adapted)) { figures.push_back(std::move(f)); }
    write_file_atomically(dir / "report.md", report_md(d, sum, figures, info,
                                                       findings_md(d, found) + quality_md(d, sum.quality) +
                                                           robustness_md(d, robust) + adaptation_md(d, adapted)));
    write_file_atomically(dir / "manifest.json", manifest_json(d, info));
}

} // namespace pathfinder::experiment
