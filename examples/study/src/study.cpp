// SPDX-License-Identifier: MIT
#include "study.hpp"
#include "report_tex.hpp"

#include <system_error>

#include <nlohmann/json.hpp>

namespace pathfinder::study {

study_data prepare_study(const study_settings &settings, bool timing,
                         const std::function<void(const std::vector<study_map> &)> &before_runs) {
    study_data d;
    d.settings = settings;
    d.timing = timing;
    d.maps = load_study_maps(settings);
    check_rewards(settings, d.maps); // exit 2 before any run when the rewards cannot be learned
    if (before_runs) { before_runs(d.maps); } // the memory budget, before the runs are enumerated
    for (const auto &m : d.maps) {
        d.astar.push_back(run_astar(m, timing ? 200 : 1));
    }                                      // untimed: one search
    study_plan plan = make_plan(settings); // the one plan: budgets and every run of every kind
    d.budgets = std::move(plan.budgets);
    d.largest_budget = plan.largest_budget;
    d.runs = std::move(plan.runs);
    d.results.assign(d.runs.size(), run_result{});
    return d;
}

namespace {

/// The output files a study writes itself, before the figures.
constexpr const char *run_files[] = {
    "curves_by_run.csv",      "checks_by_run.csv",     "snapshots_by_run.csv",  "runs.csv",
    "sensitivity_by_run.csv", "robustness_by_run.csv", "adaptation_by_run.csv", "study.toml"};

/// The "files" of the manifest.json in `dir` (empty when there is none, or it lists none).
std::vector<std::string> listed_files(const std::filesystem::path &dir) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(dir / "manifest.json", ec)) { return {}; }
    auto text =
        pathfinder::read_file_capped(dir / "manifest.json", std::uint64_t{64} << 20, "manifest");
    if (!text) { return {}; }
    const nlohmann::json manifest = nlohmann::json::parse(text.value(), nullptr, false);
    std::vector<std::string> files;
    if (!manifest.is_object() || !manifest.contains("files") || !manifest["files"].is_array()) {
        return files;
    }
    for (const auto &f : manifest["files"]) {
        if (f.is_string()) { files.push_back(f.get<std::string>()); }
    }
    return files;
}

/// Writes manifest.json last, after removing the files the previous manifest in `dir` lists
/// and this output does not write (another study's figures), so an output directory never holds
/// two studies' files. Only plain relative paths inside `dir` are removed.
void write_manifest(const std::filesystem::path &dir, const study_data &d, run_info info) {
    info.files.push_back("manifest.json");
    for (const std::string &old : listed_files(dir)) {
        const std::filesystem::path p{old};
        bool inside = !old.empty() && p.is_relative() && !p.has_root_name();
        for (const auto &part : p) {
            inside = inside && part != ".." && part != ".";
        }
        if (!inside || std::find(info.files.begin(), info.files.end(), old) != info.files.end()) {
            continue;
        }
        std::error_code ec;
        if (std::filesystem::is_regular_file(dir / p, ec)) { std::filesystem::remove(dir / p, ec); }
    }
    write_file_atomically(dir / "manifest.json", manifest_json(d, info));
}

} // namespace

void write_partial_outputs(const std::filesystem::path &dir, const study_data &d,
                           const run_info &info) {
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    write_file_atomically(dir / "study.toml", to_study_text(d.settings));
    run_info written = info;
    written.files.assign(std::begin(run_files), std::end(run_files));
    write_manifest(dir, d, written);
}

void write_study_outputs(const std::filesystem::path &dir, const study_data &d,
                         const run_info &info) {
    std::filesystem::create_directories(dir);
    run_info written = info;
    written.files.assign(std::begin(run_files), std::end(run_files));
    const auto put = [&](const char *name, const std::string &text) {
        write_file_atomically(dir / name, text);
        written.files.emplace_back(name);
    };
    write_run_files(dir, d);
    write_file_atomically(dir / "study.toml", to_study_text(d.settings));
    const study_summary sum = summarise_study(d);
    const study_findings &found = sum.findings;
    put("curves.csv", curves_csv(d, sum));
    put("sample_complexity.csv", sample_complexity_csv(d, found));
    put("coverage.csv", coverage_csv(d, found));
    put("table_coverage.tex", coverage_tex(d, found));
    put("convergence.csv", convergence_csv(d, found));
    put("table_sample_complexity.tex", sample_complexity_tex(d, found));
    put("sensitivity.csv", sensitivity_csv(d, sum.quality));
    put("table_sensitivity.tex", sensitivity_tex(d, sum.quality));
    if (!found.stop_rule.empty()) { put("early_stopping.csv", early_stopping_csv(d, found)); }
    const std::vector<robustness_row> &robust = sum.robustness;
    put("robustness.csv", robustness_csv(d, robust));
    put("table_robustness.tex", robustness_tex(robust));
    const std::vector<adaptation_row> &adapted = sum.adaptation;
    put("adaptation.csv", adaptation_csv(d, adapted));
    put("table_adaptation.tex", adaptation_tex(adapted));
    put("summary.csv", summary_csv(sum));
    put("success_by_config.csv", success_by_config_csv(d, sum));
    put("table_summary.tex", table_summary_tex(sum));
    put("stats.csv", stats_csv(d, sum));
    put("stats.md", stats_md(d, sum));
    std::vector<figure_file> figures = write_figures(dir, d, sum);
    for (auto &f : write_question_figures(dir, d, found, robust, adapted)) {
        figures.push_back(std::move(f));
    }
    for (const figure_file &f : figures) { // each figure is an .svg and its .dat
        written.files.push_back(f.file);
        written.files.push_back(f.file.substr(0, f.file.size() - 4) + ".dat");
    }
    const std::string report = report_md(d, sum, figures, info,
                                         findings_md(d, found) + quality_md(d, sum.quality) +
                                             robustness_md(d, robust) + adaptation_md(d, adapted));
    put("report.md", report);
    // The paper-style PDF's source typesets report.md itself, so it states no verdict of its own.
    put("report.tex", report_tex(report));
    write_manifest(dir, d, written);
}

} // namespace pathfinder::study
