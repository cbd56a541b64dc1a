// SPDX-License-Identifier: MIT
#include "schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <system_error>

#include <toml++/toml.h>

#include "pathfinder/core/error.hpp"
#include "study_file.hpp"

namespace pathfinder::study {

namespace {

/// At most 60 characters of a value shown unquoted (numbers, lists), then an ellipsis, so a huge
/// one never floods stderr; quoted tokens go through quote_token (core/error.hpp).
std::string clip_token(std::string_view text) {
    return text.size() <= 60 ? std::string{text} : std::string{text.substr(0, 60)} + "...";
}

/// An interval of allowed numbers, for checking and for the key table.
struct bounds {
    double low;
    bool low_open;
    double high;
    bool high_open;

    [[nodiscard]] bool contains(double v) const noexcept {
        return !((low_open ? v <= low : v < low) || (high_open ? v >= high : v > high));
    }
    [[nodiscard]] std::string text() const {
        std::ostringstream out;
        out << (low_open ? '(' : '[') << low << ", " << high << (high_open ? ')' : ']');
        return out.str();
    }
};

constexpr bounds unit_open_low{0.0, true, 1.0, false}; // (0, 1]
constexpr bounds unit{0.0, false, 1.0, false};         // [0, 1]
constexpr bounds any_reward{-max_reward_magnitude, false, max_reward_magnitude, false};

/// A TOML string literal of `text`: JSON's escapes are TOML's, invalid UTF-8 becomes U+FFFD, and
/// DEL, which JSON leaves as it is but TOML refuses unescaped, is written \u007f (found by the
/// study-file fuzz target).
std::string toml_string(const std::string &text) {
    const std::string json =
        nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::string out;
    out.reserve(json.size());
    for (const char c : json) {
        if (c == '\x7f') {
            out += "\\u007f";
        } else {
            out += c;
        }
    }
    return out;
}

template<typename T, typename Show>
std::string toml_list(const std::vector<T> &items, Show show) {
    return "[" + detail::join(items, show) + "]";
}

std::string number_text(double v) { return detail::shortest(v); }
std::string count_text(std::uint64_t v) { return std::to_string(v); }

/// The reward model that the custom reward keys describe, or nothing under presets.
bool custom_rewards(const study_settings &s) {
    return s.reward_models.size() == 1 && s.reward_models[0].name == "custom";
}

} // namespace

/// The value readers of the study-file keys: each failure is a parse_error naming the file, the
/// value's line and the key.
class key_reader {
  public:
    key_reader(std::string file, std::filesystem::path base)
        : file_{std::move(file)}, base_{std::move(base)} {}

    /// Starts reading key `key` at `line`.
    void begin(std::string key, std::size_t line) {
        key_ = std::move(key);
        line_ = line;
    }
    [[nodiscard]] const std::string &key() const noexcept { return key_; }
    [[nodiscard]] const std::filesystem::path &base() const noexcept { return base_; }

    [[noreturn]] void fail(const std::string &message, std::size_t line = 0) const {
        throw parse_error{parse_failure{file_, line == 0 ? line_ : line, 0, message}};
    }
    [[noreturn]] void fail_at(const toml::node &node, const std::string &message) const {
        fail(message, node.source().begin.line);
    }
    static std::string shown(const toml::node &node) {
        std::ostringstream out;
        if (node.is_floating_point()) {
            return clip_token(detail::shortest(node.value<double>().value_or(0.0)));
        }
        // operator<< is defined on the concrete node types.
        node.visit([&out](const auto &n) { out << n; });
        return clip_token(out.str());
    }

    [[nodiscard]] double number(const toml::node &node) const {
        if (!node.is_number()) { fail_at(node, key_ + ": " + shown(node) + " is not a number"); }
        const double v = node.value<double>().value_or(std::numeric_limits<double>::quiet_NaN());
        if (!std::isfinite(v)) {
            fail_at(node, key_ + ": " + shown(node) + " is not a finite number");
        }
        return v;
    }
    [[nodiscard]] double in(const toml::node &node, const bounds &range) const {
        const double v = number(node);
        if (!range.contains(v)) {
            fail_at(node, key_ + ": " + shown(node) + " is outside " + range.text());
        }
        return v;
    }
    [[nodiscard]] std::uint64_t count(const toml::node &node, std::uint64_t low,
                                      std::uint64_t high = UINT64_MAX) const {
        const auto v = node.value<std::int64_t>();
        if (!node.is_integer() || !v || *v < 0) {
            fail_at(node, key_ + ": " + shown(node) + " is not a non-negative integer");
        }
        const auto u = static_cast<std::uint64_t>(*v);
        if (u < low || u > high) {
            fail_at(node, key_ + ": " + shown(node) + " must be in [" + std::to_string(low) + ", " +
                              std::to_string(high) + "]");
        }
        return u;
    }
    [[nodiscard]] std::string text(const toml::node &node) const {
        if (!node.is_string()) {
            fail_at(node, key_ + ": expected a string in quotes, got " + shown(node));
        }
        return std::string{*node.value<std::string_view>()};
    }
    /// The items of a list (a single value counts as a list of one), none repeated.
    template<typename Reader>
    [[nodiscard]] auto list_of(const toml::node &node, Reader read) const {
        std::vector<decltype(read(node))> out;
        const auto add = [&](const toml::node &item) {
            auto v = read(item);
            if (std::find(out.begin(), out.end(), v) != out.end()) {
                fail_at(item, key_ + ": " + shown(item) + " is listed twice");
            }
            out.push_back(std::move(v));
        };
        if (const auto *array = node.as_array()) {
            if (array->empty()) { fail_at(node, key_ + ": the list is empty"); }
            for (const auto &item : *array) {
                add(item);
            }
        } else {
            add(node);
        }
        return out;
    }
    [[nodiscard]] point position(const toml::node &node) const {
        const auto *array = node.as_array();
        if (array == nullptr || array->size() != 2) {
            fail_at(node, key_ + ": expected [X, Y], got " + shown(node));
        }
        const auto x = count(*array->get(0), 0, 0x7FFFFFFF);
        const auto y = count(*array->get(1), 0, 0x7FFFFFFF);
        return point{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
    }
    [[nodiscard]] std::string choice(const toml::node &node,
                                     std::initializer_list<std::string_view> choices) const {
        const std::string value = text(node);
        std::string names;
        for (const auto c : choices) {
            if (c == value) { return value; }
            names += (names.empty() ? "" : ", ") + std::string{c};
        }
        fail_at(node, key_ + ": unknown value " + quote_token(value) + " (expected one of " +
                          names + ")");
    }
    /// Reads an inline table `{ a = ..., b = ... }` or the string "off" (then calls `off`); each
    /// inner key goes to `inner`, which returns false for a key it does not know.
    template<typename Off, typename Inner>
    void table_or_off(const toml::node &node, std::string_view shape, std::string_view known,
                      Off off, Inner inner) {
        if (node.is_string()) {
            (void)choice(node, {"off"});
            off();
            return;
        }
        const auto *table = node.as_table();
        if (table == nullptr) {
            fail_at(node,
                    key_ + ": expected \"off\" or " + std::string{shape} + ", got " + shown(node));
        }
        const std::string outer = key_;
        for (auto &&[name, value] : *table) {
            key_ = outer + "." + std::string{name.str()};
            if (!inner(name.str(), value)) {
                fail_at(value,
                        "unknown key " + quote_token(key_) + " (" + std::string{known} + ")");
            }
        }
        key_ = outer;
    }

    /// A reward key was given: the rewards axis becomes one model "custom" (finish).
    void custom_reward() noexcept { custom_ = true; }
    /// The preset list was given.
    void presets() noexcept { presets_ = true; }
    /// Resolves the reward keys once the whole table is read.
    void finish(study_settings &s) const {
        if (presets_ && custom_) {
            fail("rewards: give either the preset list or the reward keys (goal_reward, "
                 "step_reward, bump_extra, ...), not both",
                 1);
        }
        if (custom_) { s.reward_models = {reward_model{"custom", s.rewards}}; }
    }

  private:
    std::string file_;
    std::filesystem::path base_;
    std::size_t line_{0};
    std::string key_;
    bool presets_{false};
    bool custom_{false};
};

namespace {

using member_list = std::vector<double> study_settings::*;

/// A list-of-numbers axis (alpha, gamma, epsilon0, q_init).
study_key number_list(std::string_view name, member_list member, bounds range, std::string_view doc,
                      std::string_view example) {
    return study_key{
        name,
        "number or list of numbers",
        "each in " + range.text(),
        doc,
        example,
        {},
        [member, range](key_reader &r, const toml::node &v, study_settings &s) {
            s.*member = r.list_of(v, [&](const toml::node &item) { return r.in(item, range); });
        },
        [member](const study_settings &s) { return toml_list(s.*member, number_text); },
        [member](const study_settings &s) { return nlohmann::ordered_json(s.*member); }};
}

/// One count (seeds, max_steps, curve_points) in [low, high].
template<typename T>
study_key count_key(std::string_view name, T study_settings::*member, std::uint64_t low,
                    std::uint64_t high, std::string_view doc, std::string_view example) {
    return study_key{
        name,
        "integer",
        std::to_string(low) + " .. " + std::to_string(high),
        doc,
        example,
        {},
        [member, low, high](key_reader &r, const toml::node &v, study_settings &s) {
            s.*member = static_cast<T>(r.count(v, low, high));
        },
        [member](const study_settings &s) { return count_text(s.*member); },
        [member](const study_settings &s) { return nlohmann::ordered_json(s.*member); }};
}

/// One number (slip, stats_alpha) in `range`.
study_key number_key(std::string_view name, double study_settings::*member, bounds range,
                     std::string_view doc, std::string_view example) {
    return study_key{
        name,
        "number",
        range.text(),
        doc,
        example,
        {},
        [member, range](key_reader &r, const toml::node &v, study_settings &s) {
            s.*member = r.in(v, range);
        },
        [member](const study_settings &s) { return number_text(s.*member); },
        [member](const study_settings &s) { return nlohmann::ordered_json(s.*member); }};
}

/// One number of the custom reward model: giving it makes the rewards axis that one model.
study_key reward_key(std::string_view name, double reward_config::*member, bounds range,
                     std::string_view doc, std::string_view example) {
    return study_key{name,
                     "number",
                     range.text(),
                     doc,
                     example,
                     "- (the preset models)",
                     [member, range](key_reader &r, const toml::node &v, study_settings &s) {
                         r.custom_reward();
                         s.rewards.*member = r.in(v, range);
                     },
                     [member](const study_settings &s) -> std::optional<std::string> {
                         if (!custom_rewards(s)) { return std::nullopt; }
                         return number_text(s.reward_models[0].rewards.*member);
                     },
                     [member](const study_settings &s) -> nlohmann::ordered_json {
                         if (!custom_rewards(s)) { return nullptr; }
                         return s.reward_models[0].rewards.*member;
                     }};
}

/// A point key (start, goal): `[X, Y]`, or left out.
study_key point_key(std::string_view name, std::optional<point> study_settings::*member,
                    std::string_view doc, std::string_view example, std::string_view shown) {
    return study_key{name,
                     "[X, Y]",
                     "",
                     doc,
                     example,
                     shown,
                     [member](key_reader &r, const toml::node &v, study_settings &s) {
                         s.*member = r.position(v);
                     },
                     [member](const study_settings &s) -> std::optional<std::string> {
                         if (!(s.*member)) { return std::nullopt; }
                         return "[" + std::to_string((s.*member)->x) + ", " +
                                std::to_string((s.*member)->y) + "]";
                     },
                     [member](const study_settings &s) -> nlohmann::ordered_json {
                         if (!(s.*member)) { return nullptr; }
                         return nlohmann::ordered_json::array({(s.*member)->x, (s.*member)->y});
                     }};
}

/// The rows, in the order the writer writes them.
std::vector<study_key> make_schema() {
    std::vector<study_key> keys;
    keys.push_back(
        study_key{"name",
                  "string",
                  "",
                  "a title for the reports",
                  "\"another title\"",
                  {},
                  [](key_reader &r, const toml::node &v, study_settings &s) { s.name = r.text(v); },
                  [](const study_settings &s) { return toml_string(s.name); },
                  [](const study_settings &s) { return nlohmann::ordered_json(s.name); }});
    keys.push_back(study_key{
        "maps", "list of strings", "",
        "map files (ASCII or MovingAI), relative to the study file; a map's name in the outputs "
        "is its file name without the extension (names must differ)",
        "[\"tiny.txt\"]", "the 33 shipped maps",
        [](key_reader &r, const toml::node &v, study_settings &s) {
            s.maps = r.list_of(v, [&](const toml::node &item) {
                std::filesystem::path p{r.text(item)};
                if (p.is_relative()) { p = r.base() / p; }
                return p.lexically_normal().generic_string();
            });
        },
        [](const study_settings &s) -> std::optional<std::string> {
            if (s.maps.empty()) { return std::nullopt; }
            return toml_list(s.maps, toml_string);
        },
        [](const study_settings &s) { return nlohmann::ordered_json(s.maps); }});
    keys.push_back(point_key("start", &study_settings::start,
                             "overrides every map's S (MovingAI maps have none)", "[0, 0]",
                             "the map's S"));
    keys.push_back(point_key("goal", &study_settings::goal, "overrides every map's G", "[5, 3]",
                             "the map's G"));
    keys.push_back(
        study_key{"algorithms",
                  "string or list of strings",
                  "q-learning, sarsa, expected-sarsa, double-q",
                  "the tabular learners, in the order runs are enumerated",
                  "[\"sarsa\", \"q-learning\"]",
                  {},
                  [](key_reader &r, const toml::node &v, study_settings &s) {
                      s.algorithms = r.list_of(v, [&](const toml::node &item) {
                          const std::string name = r.text(item);
                          const auto a = algorithm_from_string(name);
                          if (!a) {
                              r.fail_at(item, r.key() + ": unknown algorithm " + quote_token(name) +
                                                  " (expected q-learning, sarsa, expected-sarsa or "
                                                  "double-q)");
                          }
                          return *a;
                      });
                  },
                  [](const study_settings &s) {
                      return toml_list(s.algorithms, [](algorithm a) {
                          return toml_string(std::string{to_string(a)});
                      });
                  },
                  [](const study_settings &s) {
                      auto names = nlohmann::ordered_json::array();
                      for (const algorithm a : s.algorithms) {
                          names.push_back(to_string(a));
                      }
                      return names;
                  }});
    keys.push_back(number_list("alpha", &study_settings::alphas, unit_open_low,
                               "step sizes (an axis)", "[0.05, 0.1]"));
    keys.push_back(
        number_list("gamma", &study_settings::gammas, unit, "discounts (an axis)", "[0.9, 0.99]"));
    keys.push_back(number_list("epsilon0", &study_settings::epsilons, unit,
                               "initial exploration rates (an axis)", "[0.3, 0.2]"));
    keys.push_back(study_key{
        "episodes",
        "integer or list of integers",
        "each >= 1",
        "training budgets in episodes (an axis; kept sorted, smallest first)",
        "[7, 1]",
        {},
        [](key_reader &r, const toml::node &v, study_settings &s) {
            s.episodes = r.list_of(v, [&](const toml::node &item) { return r.count(item, 1); });
            std::sort(s.episodes.begin(), s.episodes.end());
        },
        [](const study_settings &s) { return toml_list(s.episodes, count_text); },
        [](const study_settings &s) { return nlohmann::ordered_json(s.episodes); }});
    keys.push_back(count_key("seeds", &study_settings::seeds, 1, 1000000,
                             "independent seeds per configuration", "3"));
    keys.push_back(study_key{
        "root_seed",
        "integer (a string of digits above 2^63 - 1)",
        "0 .. 2^64 - 1",
        "seed index i runs with derive_seed(root_seed, i)",
        "\"18446744073709551615\"",
        {},
        [](key_reader &r, const toml::node &v, study_settings &s) {
            // TOML integers stop at 2^63 - 1; larger seeds are written as a string of digits.
            if (!v.is_string()) {
                s.root_seed = r.count(v, 0);
                return;
            }
            const std::string digits = r.text(v);
            const auto seed = pathfinder::parse_count(digits);
            if (!seed) {
                r.fail_at(v,
                          "root_seed: " + quote_token(digits) + " is not a non-negative integer");
            }
            s.root_seed = *seed;
        },
        [](const study_settings &s) {
            return s.root_seed > 0x7FFFFFFFFFFFFFFFull ? "\"" + std::to_string(s.root_seed) + "\""
                                                       : std::to_string(s.root_seed);
        },
        [](const study_settings &s) { return nlohmann::ordered_json(s.root_seed); }});
    keys.push_back(count_key("max_steps", &study_settings::max_steps, 1, 0xFFFFFFFFu,
                             "step cap of every episode (training and greedy evaluation)", "50"));
    keys.push_back(study_key{
        "rewards",
        "string or list of strings",
        "success, cost, cost_goal100",
        "the reward presets (an axis): success (goal +1, step 0), cost (every move -1, goal 0), "
        "cost_goal100 (every move -1, goal +100)",
        "[\"cost\"]",
        {},
        [](key_reader &r, const toml::node &v, study_settings &s) {
            r.presets();
            s.reward_models = r.list_of(v, [&](const toml::node &item) {
                const std::string name = r.text(item);
                reward_preset preset{};
                if (!parse_reward_preset(name, preset)) {
                    r.fail_at(item, r.key() + ": unknown reward preset " + quote_token(name) +
                                        " (expected success, cost or cost_goal100)");
                }
                return model_of(preset);
            });
        },
        [](const study_settings &s) -> std::optional<std::string> {
            if (custom_rewards(s)) { return std::nullopt; }
            return toml_list(s.reward_models,
                             [](const reward_model &m) { return toml_string(m.name); });
        },
        [](const study_settings &s) {
            auto models = nlohmann::ordered_json::array();
            for (const reward_model &m : s.reward_models) {
                const reward_config &r = m.rewards;
                models.push_back(
                    {{"name", m.name},
                     {"goal", r.goal},
                     {"step", r.step},
                     {"bump_extra", r.bump_extra},
                     {"bump", r.bump()},
                     {"hazard", r.hazard},
                     {"on_hazard", r.on_hazard == hazard_mode::terminate ? "terminate" : "restart"},
                     {"terrain_weight", r.terrain_weight}});
            }
            return models;
        }});
    keys.push_back(reward_key("goal_reward", &reward_config::goal, any_reward,
                              "the custom model's reward for reaching the goal; any reward key "
                              "replaces the rewards axis by one model named custom (keys left "
                              "out: goal 0, step -1, bump_extra 0, hazard -100); giving both is "
                              "refused",
                              "2"));
    keys.push_back(reward_key("step_reward", &reward_config::step, any_reward,
                              "the custom model's reward of every other move", "-0.5"));
    keys.push_back(reward_key("bump_extra", &reward_config::bump_extra, any_reward,
                              "added to step_reward when a move bumps into a wall or the edge "
                              "(the agent stays)",
                              "-0.25"));
    keys.push_back(reward_key("hazard_reward", &reward_config::hazard, any_reward,
                              "the custom model's reward for entering a hazard X", "-3"));
    keys.push_back(study_key{
        "hazard", "string", "terminate, restart", "what follows entering a hazard X", "\"restart\"",
        "terminate",
        [](key_reader &r, const toml::node &v, study_settings &s) {
            r.custom_reward();
            s.rewards.on_hazard = r.choice(v, {"terminate", "restart"}) == "terminate"
                                      ? hazard_mode::terminate
                                      : hazard_mode::restart;
        },
        [](const study_settings &s) -> std::optional<std::string> {
            if (!custom_rewards(s)) { return std::nullopt; }
            return s.reward_models[0].rewards.on_hazard == hazard_mode::terminate ? "\"terminate\""
                                                                                  : "\"restart\"";
        },
        [](const study_settings &s) -> nlohmann::ordered_json {
            if (!custom_rewards(s)) { return nullptr; }
            return s.reward_models[0].rewards.on_hazard == hazard_mode::terminate ? "terminate"
                                                                                  : "restart";
        }});
    keys.push_back(reward_key("terrain_weight", &reward_config::terrain_weight,
                              bounds{0.0, false, max_reward_magnitude, false},
                              "terrain cost as a negative reward, per unit of cost above 1",
                              "1.5"));
    keys.push_back(number_list("q_init", &study_settings::q_inits, any_reward,
                               "initial value of every Q entry (an axis)", "0.75"));
    keys.push_back(number_key("slip", &study_settings::slip, bounds{0.0, false, 1.0, true},
                              "probability that a move goes to one of the two perpendicular "
                              "directions instead (half each)",
                              "0.2"));
    keys.push_back(study_key{
        "schedule",
        "string",
        "exponential, linear, constant",
        "epsilon decay: exponential halves at mid-training, linear reaches 0 at the end",
        "\"linear\"",
        {},
        [](key_reader &r, const toml::node &v, study_settings &s) {
            const std::string c = r.choice(v, {"exponential", "linear", "constant"});
            s.decay = c == "linear"     ? epsilon_decay::linear
                      : c == "constant" ? epsilon_decay::constant
                                        : epsilon_decay::exponential;
        },
        [](const study_settings &s) { return "\"" + std::string{to_string(s.decay)} + "\""; },
        [](const study_settings &s) { return nlohmann::ordered_json(to_string(s.decay)); }});
    keys.push_back(study_key{
        "early_stop",
        "{ window = W, tolerance = T, min_episodes = M } or \"off\"",
        "W >= 1, T >= 0, M >= 0",
        "stop on a reward plateau: the mean return of the last W episodes within T of the W "
        "before them, never before episode M (T 0.01, M 0 when left out)",
        "{ window = 10, tolerance = 0.5, min_episodes = 30 }",
        {},
        [](key_reader &r, const toml::node &v, study_settings &s) {
            r.table_or_off(
                v, "{ window = N, tolerance = T }", "window, tolerance, min_episodes",
                [&] { s.early_stop.window = 0; },
                [&](std::string_view inner, const toml::node &node) {
                    if (inner == "window") {
                        s.early_stop.window =
                            static_cast<std::uint32_t>(r.count(node, 1, 0xFFFFFFFFu));
                    } else if (inner == "tolerance") {
                        s.early_stop.tolerance = r.in(node, bounds{0.0, false, 1e300, false});
                    } else if (inner == "min_episodes") {
                        s.early_stop.min_episodes = r.count(node, 0);
                    } else {
                        return false;
                    }
                    return true;
                });
        },
        [](const study_settings &s) {
            return s.early_stop.enabled()
                       ? "{ window = " + std::to_string(s.early_stop.window) +
                             ", tolerance = " + number_text(s.early_stop.tolerance) +
                             ", min_episodes = " + std::to_string(s.early_stop.min_episodes) + " }"
                       : std::string{"\"off\""};
        },
        [](const study_settings &s) -> nlohmann::ordered_json {
            if (!s.early_stop.enabled()) { return nullptr; }
            return {{"window", s.early_stop.window},
                    {"tolerance", s.early_stop.tolerance},
                    {"min_episodes", s.early_stop.min_episodes}};
        }});
    keys.push_back(study_key{
        "greedy_stop",
        "{ every = K, patience = P } or \"off\"",
        "K >= 0, P >= 0",
        "a greedy check every K episodes; stop after P consecutive equal successful checks (P 0: "
        "checks without stopping)",
        "{ every = 20, patience = 3 }",
        {},
        [](key_reader &r, const toml::node &v, study_settings &s) {
            r.table_or_off(
                v, "{ every = K, patience = P }", "every, patience",
                [&] {
                    s.greedy_stop = greedy_stopping{0, 0};
                },
                [&](std::string_view inner, const toml::node &node) {
                    if (inner == "every") {
                        s.greedy_stop.every =
                            static_cast<std::uint32_t>(r.count(node, 0, 0xFFFFFFFFu));
                    } else if (inner == "patience") {
                        s.greedy_stop.patience =
                            static_cast<std::uint32_t>(r.count(node, 0, 0xFFFFFFFFu));
                    } else {
                        return false;
                    }
                    return true;
                });
        },
        [](const study_settings &s) {
            return s.greedy_stop.checks()
                       ? "{ every = " + std::to_string(s.greedy_stop.every) +
                             ", patience = " + std::to_string(s.greedy_stop.patience) + " }"
                       : std::string{"\"off\""};
        },
        [](const study_settings &s) -> nlohmann::ordered_json {
            if (!s.greedy_stop.checks()) { return nullptr; }
            return {{"every", s.greedy_stop.every}, {"patience", s.greedy_stop.patience}};
        }});
    keys.push_back(count_key("curve_points", &study_settings::curve_points, 1, 100000,
                             "learning-curve points per run (episodes grouped into this many "
                             "blocks)",
                             "5"));
    keys.push_back(number_key("stats_alpha", &study_settings::stats_alpha,
                              bounds{0.0, true, 1.0, true},
                              "level at which Shapiro-Wilk rejects normality", "0.01"));
    keys.push_back(study_key{
        "budget_sensitivity",
        "boolean",
        {},
        "train every run of the largest budget once more to its end without early stopping, to "
        "measure the stop rule's false stops (early_stopping.csv); false for a budget too large "
        "to train in full",
        "false",
        "`true`",
        [](key_reader &r, const toml::node &v, study_settings &s) {
            if (!v.is_boolean()) {
                r.fail_at(v, r.key() + ": " + key_reader::shown(v) + " is not true or false");
            }
            s.budget_sensitivity = v.value<bool>().value_or(true);
        },
        // Written only when off, so a default study's study.toml stays as it was.
        [](const study_settings &s) -> std::optional<std::string> {
            if (s.budget_sensitivity) { return std::nullopt; }
            return std::string{"false"};
        },
        [](const study_settings &s) { return nlohmann::ordered_json(s.budget_sensitivity); }});
    return keys;
}

/// Keys that study files once had, with what to write instead.
constexpr std::pair<std::string_view, std::string_view> removed_keys[] = {
    {"bump_reward", "give bump_extra instead (a bump earns step_reward + bump_extra)"},
    {"early_stop_min_episodes", "give early_stop = { ..., min_episodes = M } instead"},
};

} // namespace

const std::vector<study_key> &study_schema() {
    static const std::vector<study_key> keys = make_schema();
    return keys;
}

void read_study_table(const toml::table &table, const std::string &file,
                      const std::filesystem::path &base, study_settings &settings) {
    key_reader reader{file, base};
    const auto &schema = study_schema();
    for (auto &&[name, node] : table) {
        // A named copy: C++17 lambdas cannot capture a structured binding.
        const std::string key{name.str()};
        reader.begin(key, node.source().begin.line);
        const auto row = std::find_if(schema.begin(), schema.end(),
                                      [&key](const study_key &k) { return k.name == key; });
        if (row != schema.end()) {
            row->read(reader, node, settings);
            continue;
        }
        for (const auto &[old, instead] : removed_keys) {
            if (old == key) {
                reader.fail("the key " + quote_token(old) +
                            " was removed: " + std::string{instead});
            }
        }
        reader.fail("unknown key " + quote_token(key) + " (see docs/study.md for the keys)");
    }
    reader.finish(settings);
    if (const auto *maps = table.get("maps")) {
        check_maps(settings, file, maps->source().begin.line);
    }
}

std::string write_study_table(const study_settings &settings) {
    std::string text;
    for (const study_key &key : study_schema()) {
        if (const auto value = key.write(settings)) {
            text += std::string{key.name} + " = " + *value + "\n";
        }
    }
    return text;
}

nlohmann::ordered_json settings_json(const study_settings &settings) {
    nlohmann::ordered_json json = nlohmann::ordered_json::object();
    for (const study_key &key : study_schema()) {
        nlohmann::ordered_json value = key.json(settings);
        if (!value.is_null() || key.write(settings)) { json[std::string{key.name}] = value; }
    }
    return json;
}

std::string study_keys_markdown() {
    const study_settings defaults;
    std::string table = "| key | value | default | meaning |\n|---|---|---|---|\n";
    for (const study_key &key : study_schema()) {
        std::string value{key.type};
        if (!key.range.empty()) { value += ": " + key.range; }
        const auto written = key.write(defaults);
        const std::string shown = written ? "`" + *written + "`" : std::string{key.default_shown};
        table += "| `" + std::string{key.name} + "` | " + value + " | " + shown + " | " +
                 std::string{key.doc} + " |\n";
    }
    return table;
}

} // namespace pathfinder::study
