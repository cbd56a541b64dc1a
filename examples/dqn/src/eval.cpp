// SPDX-License-Identifier: MIT
// pathfinder_dqn eval: a trained network (or the lookahead rule alone) on unseen maps against
// A*. The maps are checked against the training record: maps the weights were trained or
// validated on are refused unless asked for.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

#include "app.hpp"
#include "commands.hpp"

namespace pathfinder::dqn_app {

namespace {

struct eval_options {
    map_options maps;
    std::string weights{};
    std::size_t test_maps{50};
    std::size_t episodes{0}; // 0: 4 per map
    std::string csv{};
    std::string paths{};
    std::size_t path_count{10};
    bool json_out{false};
    double loop_penalty{0.0};
    bool loop_penalty_given{false};  // false: from the train.json next to the weights, else 0
    bool lookahead_only{false};      // the lookahead rule instead of a network
    bool window_given{false};        // --window (only with --lookahead-only)
    std::string train_record{};      // empty: the train.json next to --weights
    bool allow_training_maps{false}; // score maps the weights were trained or validated on
    // Which map flags were given (the others come from the training record).
    bool map_seed_given{false};
    bool size_given{false};
    bool density_given{false};
    bool max_steps_given{false};
    bool min_distance_given{false};
    cli::memory_budget budget{};
};

/// The training record of `o.weights`: --train-record, else the train.json beside the weights
/// (an empty optional when that does not exist). Exits 2 (usage_error) naming the file when it
/// is unreadable or malformed.
std::optional<pf::dqn_app::train_record> find_train_record(const eval_options &o,
                                                           std::string &path) {
    path = o.train_record.empty()
               ? (std::filesystem::path{o.weights}.parent_path() / "train.json").string()
               : o.train_record;
    std::error_code ec;
    if (o.train_record.empty() && !std::filesystem::is_regular_file(path, ec)) {
        return std::nullopt;
    }
    auto record = pf::dqn_app::read_train_record(path);
    if (!record) { throw usage_error{record.error().to_string()}; }
    return std::move(record).value();
}

/// Every map a training run trained or validated on (each stage's), rebuilt from its record
/// `r` (read from `file`) by the program's own map sets; costed against `budget` first.
std::vector<pf::grid> training_maps_of(const pf::dqn_app::train_maps_record &r,
                                       const std::string &file, const cli::memory_budget &budget) {
    train_options t;
    t.maps.size = r.size;
    t.maps.density = r.density;
    try {
        (void)parse_density(r.density);
    } catch (const usage_error &) {
        throw usage_error{pf::shown_file_name(file) + ": settings.density " +
                          pf::quote_token(cli::clip(r.density)) + " is not LO,HI"};
    }
    t.maps.map_seed = r.map_seed;
    t.maps.min_distance = std::max(1, r.min_distance);
    t.train_maps = r.train_maps;
    // A record of the earlier checkpoint selection may name a larger target-stage validation
    // set; map i of a set depends on its seed and i alone, so the larger count covers both
    // (and, for the earlier stages, more maps than they had: a refusal errs on the safe side).
    t.validation_maps = std::max(r.validation_maps, r.target_validation_maps);
    t.validation_episodes = 1;
    const double stages = r.curriculum ? 3.0 : 1.0;
    budget.check(
        fmt::format("the training maps of {} (to check the evaluation maps are unseen)",
                    pf::shown_file_name(file)),
        map_set_bytes(r.size, stages * static_cast<double>(r.train_maps + t.validation_maps)));
    std::vector<pf::grid> maps;
    for (auto &stage : make_stages(t, r.curriculum)) {
        for (auto &m : stage.train_maps) {
            maps.push_back(std::move(m));
        }
        for (auto &m : stage.validation_maps) {
            maps.push_back(std::move(m));
        }
    }
    return maps;
}

/// How many of `maps` equal a map of `training` (each evaluation map counted once).
std::size_t maps_also_in(const std::vector<pf::grid> &maps, const std::vector<pf::grid> &training) {
    std::size_t n = 0;
    for (const auto &m : maps) {
        n +=
            std::any_of(training.begin(), training.end(), [&](const pf::grid &t) { return t == m; })
                ? 1
                : 0;
    }
    return n;
}

/// Map seeds eval tries, in order, when --map-seed is not given: the first whose set shares no
/// map with the training run's is the default (1000, 2000, ...: the unseen sets of docs/dqn.md).
constexpr std::uint64_t default_eval_map_seeds[] = {1000, 2000, 3000, 4000, 5000, 6000, 7000, 8000};

/// The `count` worst episodes of `rows` (failures first, then the largest excess over A*; ties
/// in episode order), each replayed with `policy` and drawn as text, so a reader sees where the
/// agent went: render_ascii's map ('#' wall, 'S' start, 'G' goal, '.' a free cell) with 1-9 the
/// times the agent stood on a cell ('+' for more) and 'o' a cell of A*'s path the agent never
/// entered. The generated maps have unit costs, so a digit is always a count. `who` names the
/// policy in each episode's header ("DQN", or "lookahead" for --lookahead-only).
template<typename Policy>
std::string
worst_paths_text(const Policy &policy, const pf::observation_encoder &encoder,
                 const std::vector<pf::grid> &maps, const std::vector<pf::episode_task> &tasks,
                 const std::vector<eval_row> &rows, const pf::multi_map_config &env_config,
                 std::size_t count, const char *who) {
    auto badness = [&](std::size_t i) {
        if (!rows[i].success) { return std::numeric_limits<double>::infinity(); }
        return rows[i].optimal > 0 ? rows[i].excess() : 0.0;
    };
    std::vector<std::size_t> order(rows.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return badness(a) > badness(b); });
    order.resize(std::min(count, order.size()));
    pf::multi_map_environment env{maps, env_config};
    std::vector<float> observation(encoder.width());
    pf::search_options options;
    options.moves.connectivity = pf::connectivity::four;
    std::string text;
    for (const std::size_t i : order) {
        const pf::episode_task &task = tasks[i];
        const pf::grid &map = maps[task.map];
        pf::astar searcher{map, options};
        std::string drawing = pf::render_ascii(map, searcher.find_path(task.start, task.goal).path,
                                               task.start, task.goal);
        std::replace(drawing.begin(), drawing.end(), '*', 'o'); // cells entered are redrawn below
        // Visit counts by the drawing's own index (rows of width + 1 characters).
        const auto row = static_cast<std::size_t>(map.width()) + 1;
        auto at = [&](pf::point p) {
            return static_cast<std::size_t>(p.y) * row + static_cast<std::size_t>(p.x);
        };
        std::vector<std::uint32_t> stood(drawing.size(), 0);
        env.reset(task);
        ++stood[at(task.start)];
        std::uint32_t steps = 0;
        for (;;) {
            encoder.encode(env, observation.data());
            const pf::step_result r = env.step(policy.act(env, observation.data()));
            ++steps;
            ++stood[at(env.position())];
            if (r.done()) { break; }
        }
        if (steps != rows[i].steps) {
            throw std::logic_error{"a replayed greedy episode differs from its evaluation"};
        }
        for (std::size_t c = 0; c < drawing.size(); ++c) {
            if (stood[c] == 0 || drawing[c] == 'S' || drawing[c] == 'G') { continue; }
            drawing[c] = stood[c] > 9 ? '+' : static_cast<char>('0' + stood[c]);
        }
        text += fmt::format("episode {}: map {}, start ({}, {}), goal ({}, {}), A* {} steps, ", i,
                            task.map, task.start.x, task.start.y, task.goal.x, task.goal.y,
                            rows[i].optimal);
        text += rows[i].success
                    ? fmt::format("{} {} steps (excess {:.1f} %)\n", who, steps, 100.0 * badness(i))
                    : fmt::format("{} failed after {} steps\n", who, steps);
        text += drawing;
        text += '\n';
    }
    return text;
}

/// The maps and episodes an evaluation scores, and what it checked them against.
struct eval_set {
    std::vector<pf::grid> maps;
    std::vector<pf::episode_task> tasks;
    std::size_t training_maps{0}; ///< Maps of the training record in the set.
    bool checked{false};          ///< Checked against a training record.
    std::string record_file{};    ///< The record's file.
    bool penalty_from_record{false};
};

/// Scores `policy` (observations by `encoder`) on `set` and prints the summary (text unless
/// --json, then the JSON line); writes --csv and --paths.
template<typename Policy>
int score(const eval_options &o, const Policy &policy, const pf::observation_encoder &encoder,
          const eval_set &set, const char *who) {
    const auto start = steady::now();
    const auto rows = evaluate(policy, encoder, set.maps, set.tasks, o.maps.environment());
    const double ms = 1000.0 * seconds_since(start);
    const eval_summary s = summarise(rows, set.maps.size());
    if (!o.csv.empty()) { write_text(o.csv, rows_csv(rows)); }
    if (!o.paths.empty()) {
        write_text(o.paths, worst_paths_text(policy, encoder, set.maps, set.tasks, rows,
                                             o.maps.environment(), o.path_count, who));
    }
    if (!o.json_out) {
        const std::string record = pf::shown_file_name(set.record_file);
        const std::string checked =
            o.lookahead_only ? std::string{"no training"}
            : !set.checked   ? std::string{"not checked against training (--allow-training-maps)"}
            : set.training_maps == 0 ? "none of them a training or validation map of " + record
                                     : fmt::format("{} of them training or validation maps of "
                                                   "{} (--allow-training-maps)",
                                                   set.training_maps, record);
        fmt::print("{} maps {} ({}x{}, density {}, map seed {}; {}), episodes {}\n",
                   set.training_maps == 0 && set.checked ? "unseen" : "evaluation", set.maps.size(),
                   o.maps.size, o.maps.size, o.maps.density, o.maps.map_seed, checked, s.episodes);
        fmt::print("encoder             {}\n", encoder.tag());
        fmt::print("loop penalty        {}{}\n", o.loop_penalty,
                   set.penalty_from_record ? " (from train.json)" : "");
        fmt::print("A* success          {:.3f}\n", s.astar_success_rate);
        fmt::print("{:<20}{:.3f}  (95% CI {}: {})\n",
                   o.lookahead_only ? "lookahead success" : "DQN greedy success", s.success_rate,
                   ends_text(s.success_ci.low, s.success_ci.high), success_interval_method);
        if (s.successes == 0) {
            fmt::print("mean excess over A* n/a (no successful episode)\n");
        } else {
            fmt::print("mean excess over A* {:.2f} % ({:.2f} steps) on successful episodes\n",
                       100 * s.mean_excess, s.mean_excess_steps);
        }
        fmt::print("wall time           {:.1f} ms\n", ms);
    }
    json j = summary_json(s, ms);
    j["map_seed"] = o.maps.map_seed;
    j["maps_checked_against_training"] = set.checked;
    j["training_maps_in_set"] = set.training_maps;
    j["encoder"] = encoder.tag();
    fmt::print("{}\n", j.dump());
    return 0;
}

int run_eval(eval_options &o) {
    if (o.path_count < 1) { throw usage_error{"--path-count: must be at least 1"}; }
    if (o.lookahead_only == !o.weights.empty()) {
        throw usage_error{"eval: give exactly one of --weights FILE and --lookahead-only"};
    }
    if (o.window_given && !o.lookahead_only) {
        throw usage_error{"--window: only with --lookahead-only (a network's window is named in "
                          "its weights file)"};
    }
    check_loop_penalty(o.loop_penalty);
    // The training record: the loop penalty, the encoder and the maps the weights were trained
    // on.
    eval_set set;
    std::optional<pf::dqn_app::train_record> record;
    if (!o.lookahead_only) { record = find_train_record(o, set.record_file); }
    if (!o.loop_penalty_given && record && record->loop_penalty) {
        o.loop_penalty = *record->loop_penalty;
        set.penalty_from_record = true;
    }
    if (!o.loop_penalty_given && o.lookahead_only) {
        o.loop_penalty = recipe_loop_penalty; // the recipe's, as the networks it is set against
    }
    // The map settings default to the training's, so the unseen maps are drawn alike.
    if (record && record->maps) {
        const auto &r = *record->maps;
        if (!o.size_given) { o.maps.size = r.size; }
        if (!o.density_given) { o.maps.density = r.density; }
        if (!o.max_steps_given) { o.maps.max_steps = r.max_steps; }
        if (!o.min_distance_given && !o.size_given) { o.maps.min_distance = r.min_distance; }
    }
    std::unique_ptr<pf::q_network> network;
    if (o.lookahead_only) {
        if (o.maps.window < 3 || o.maps.window % 2 == 0 ||
            o.maps.window > pf::max_observation_window) {
            throw usage_error{"--lookahead-only: needs an odd --window in [3, 63], got " +
                              std::to_string(o.maps.window)};
        }
    } else {
        network = load_network(o.weights, o.budget);
        const pf::observation_encoder &encoder = network->encoder();
        if (record && record->encoder && *record->encoder != encoder.tag()) {
            throw usage_error{pf::shown_file_name(o.weights) + ": the weights are for encoder '" +
                              encoder.tag() + "' where their training record " +
                              pf::shown_file_name(set.record_file) + " names '" + *record->encoder +
                              "'"};
        }
        o.maps.window = encoder.window();
        o.maps.layout = encoder.layout();
    }
    if (!o.lookahead_only && !o.allow_training_maps && !(record && record->maps)) {
        throw usage_error{
            record ? pf::shown_file_name(set.record_file) +
                         ": the training record does not name its map sets (settings.size, "
                         "density, map_seed, train_maps, validation_maps, "
                         "target_validation_maps, min_distance, max_steps and curriculum), so "
                         "eval cannot check that its maps are unseen; pass "
                         "--allow-training-maps to evaluate without the check"
                   : "eval: no train.json next to " + pf::shown_file_name(o.weights) +
                         ", so eval cannot check that its maps are unseen; name the training "
                         "record with --train-record FILE, or pass --allow-training-maps to "
                         "evaluate without the check"};
    }
    o.maps.check();
    if (o.test_maps < 1) { throw usage_error{"--test-maps: must be at least 1"}; }
    const density_range d = parse_density(o.maps.density);
    const std::size_t episodes = o.episodes == 0 ? 4 * o.test_maps : o.episodes;
    o.budget.check(fmt::format("--test-maps {} of --size {}", o.test_maps, o.maps.size),
                   map_set_bytes(o.maps.size, static_cast<double>(o.test_maps)));
    o.budget.check(fmt::format("--episodes {}", episodes),
                   static_cast<double>(episodes) * episode_bytes);
    // Honest evaluation: the maps must not be maps the weights were trained or validated on.
    std::vector<pf::grid> training;
    if (record && record->maps) {
        training = training_maps_of(*record->maps, set.record_file, o.budget);
        set.checked = true;
    }
    if (o.map_seed_given) {
        set.maps = make_map_set(o.maps.size, d.lo, d.hi, o.test_maps, o.maps.map_seed);
    } else {
        for (const std::uint64_t seed : default_eval_map_seeds) {
            o.maps.map_seed = seed;
            set.maps = make_map_set(o.maps.size, d.lo, d.hi, o.test_maps, seed);
            if ((!set.checked || seed != record->maps->map_seed) &&
                maps_also_in(set.maps, training) == 0) {
                break;
            }
        }
    }
    set.training_maps = maps_also_in(set.maps, training);
    if (set.training_maps > 0 && !o.allow_training_maps) {
        throw usage_error{fmt::format(
            "eval: {} of the {} maps of --map-seed {} (--size {}, --density {}) are maps the "
            "weights were trained or validated on ({}: map seed {}{}); leave --map-seed out for "
            "an unseen set, or pass --allow-training-maps to score them anyway",
            set.training_maps, set.maps.size(), o.maps.map_seed, o.maps.size,
            cli::clip(o.maps.density, 20), pf::shown_file_name(set.record_file),
            record->maps->map_seed, record->maps->curriculum ? ", three curriculum stages" : "")};
    }
    set.tasks = pf::draw_tasks(set.maps, episodes, o.maps.min_distance,
                               pf::derive_seed(o.maps.map_seed, 0xE7A1));
    if (o.lookahead_only) {
        const pf::lookahead_rule rule{o.maps.window};
        const pf::lookahead_policy policy{rule, static_cast<float>(o.loop_penalty)};
        return score(o, policy,
                     pf::observation_encoder{pf::observation_layout::lookahead, o.maps.window}, set,
                     "lookahead");
    }
    const network_policy policy{*network, static_cast<float>(o.loop_penalty)};
    return score(o, policy, network->encoder(), set, "DQN");
}

} // namespace

command add_eval_command(CLI::App &app) {
    auto o = std::make_shared<eval_options>();
    CLI::App *sub = app.add_subcommand("eval", "greedy evaluation on unseen maps against A*");
    o->maps.add(*sub);
    sub->get_option("--map-seed")
        ->description("seed of the evaluation maps (default: the first of 1000, 2000, ..., 8000 "
                      "whose set shares no map with the training record's; --size, --density, "
                      "--max-steps and --min-distance default to the training's)")
        ->default_str("");
    sub->add_option("--weights", o->weights, "weights file written by train (format 3)");
    cli::once(sub->add_flag(
        "--lookahead-only", o->lookahead_only,
        "instead of --weights: the lookahead rule alone (a breadth-first search over the "
        "--window view, no network), less --loop-penalty"));
    sub->add_option("--window", o->maps.window,
                    "with --lookahead-only: the view's side k (odd; a network's is named in its "
                    "weights file)")
        ->capture_default_str();
    sub->add_option("--test-maps", o->test_maps, "unseen maps to evaluate on")
        ->capture_default_str();
    sub->add_option("--episodes", o->episodes, "episodes (0: 4 per map)")->capture_default_str();
    sub->add_option("--csv", o->csv, "per-episode CSV file");
    sub->add_option("--paths", o->paths,
                    "text file drawing the worst episodes' paths (failures, then the largest "
                    "excess) next to A*'s");
    sub->add_option("--path-count", o->path_count, "episodes drawn by --paths")
        ->capture_default_str();
    cli::once(sub->add_flag("--json", o->json_out, "print only the JSON summary line"));
    sub->add_option("--train-record", o->train_record,
                    "the training run's train.json (default: the one next to --weights): its "
                    "map sets are the maps eval refuses to score");
    cli::once(sub->add_flag(
        "--allow-training-maps", o->allow_training_maps,
        "score maps the weights were trained or validated on, or weights without a training "
        "record (by default eval refuses them: exit 2)"));
    add_loop_penalty(*sub, o->loop_penalty,
                     "; default: settings.loop_penalty of the training record, 0 without one; "
                     "with --lookahead-only the recipe's 0.05");
    cli::add_memory_budget(*sub, o->budget);
    return {sub, [o, sub]() {
                o->loop_penalty_given = sub->get_option("--loop-penalty")->count() > 0;
                o->window_given = sub->get_option("--window")->count() > 0;
                o->map_seed_given = sub->get_option("--map-seed")->count() > 0;
                o->size_given = sub->get_option("--size")->count() > 0;
                o->density_given = sub->get_option("--density")->count() > 0;
                o->max_steps_given = sub->get_option("--max-steps")->count() > 0;
                o->min_distance_given = sub->get_option("--min-distance")->count() > 0;
                return run_eval(*o);
            }};
}

} // namespace pathfinder::dqn_app
