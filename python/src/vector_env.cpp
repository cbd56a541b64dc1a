// SPDX-License-Identifier: MIT
// The vectorised environment: n multi-map environments (the DQN's) stepped in C++ into
// preallocated numpy buffers, with Gymnasium's reset/step signatures and same-step autoreset.
#include "common.hpp"

#include <cstring>
#include <string>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/rl/multi_map_environment.hpp"
#include "rl_common.hpp"

namespace pathfinder::python {
namespace {

/// n environments over one map set, their generators and the buffers step() writes.
class vector_env {
  public:
    vector_env(std::int64_t n, const std::vector<grid_ptr> &maps, multi_map_config config,
               std::uint64_t seed)
        : config_{config} {
        if (n < 1 || n > (1 << 20)) {
            value_error("VectorEnv: n must be 1..1048576, got " + std::to_string(n));
        }
        if (maps.empty()) { value_error("VectorEnv: the map set is empty"); }
        std::vector<grid> copies;
        bool usable = false;
        for (const grid_ptr &g : maps) {
            if (!g) { type_error("VectorEnv: maps must be Grid objects"); }
            copies.push_back(g->map);
            // reset() redraws until some map has two 4-connected passable cells.
            for (std::int32_t y = 0; y < g->map.height() && !usable; ++y) {
                for (std::int32_t x = 0; x < g->map.width() && !usable; ++x) {
                    usable = g->map.passable(x, y) &&
                             (g->map.passable(x + 1, y) || g->map.passable(x, y + 1));
                }
            }
        }
        if (!usable) {
            value_error("VectorEnv: no map of the set has two neighbouring passable cells");
        }
        maps_ = maps;
        const auto count = static_cast<std::size_t>(n);
        envs_.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
            envs_.emplace_back(copies, config_);
        }
        rngs_.resize(count);
        seed_all(seed);
        width_ = envs_.front().observation_width();
        const auto rows = static_cast<py::ssize_t>(count);
        const auto cols = static_cast<py::ssize_t>(width_);
        obs_ = py::array_t<float>({rows, cols});
        final_obs_ = py::array_t<float>({rows, cols});
        std::fill(final_obs_.mutable_data(), final_obs_.mutable_data() + rows * cols, 0.0f);
        reward_ = py::array_t<double>(rows);
        terminated_ = py::array_t<bool>(rows);
        truncated_ = py::array_t<bool>(rows);
        done_ = py::array_t<bool>(rows);
        success_ = py::array_t<bool>(rows);
        episode_return_ = py::array_t<double>(rows);
        episode_steps_ = py::array_t<std::int32_t>(rows);
        returns_.assign(count, 0.0);
        info_["final_observation"] = final_obs_;
        info_["_final_observation"] = done_;
        info_["success"] = success_;
        info_["episode_return"] = episode_return_;
        info_["episode_steps"] = episode_steps_;
        // The same objects every step (the arrays are reused), so one tuple serves every step.
        step_result_ = py::make_tuple(obs_, reward_, terminated_, truncated_, info_);
    }

    [[nodiscard]] std::size_t num_envs() const noexcept { return envs_.size(); }
    [[nodiscard]] std::size_t observation_width() const noexcept { return width_; }
    [[nodiscard]] const std::vector<grid_ptr> &maps() const noexcept { return maps_; }
    [[nodiscard]] const multi_map_config &config() const noexcept { return config_; }

    py::tuple reset(const std::optional<std::uint64_t> &seed, const py::object &options) {
        if (seed) { seed_all(*seed); }
        py::object tasks = py::none();
        if (!options.is_none()) {
            if (!py::isinstance<py::dict>(options)) {
                type_error("VectorEnv.reset: options must be a dict or None");
            }
            for (const auto &item : options.cast<py::dict>()) {
                const auto key = py::str(item.first).cast<std::string>();
                if (key != "tasks") {
                    value_error("VectorEnv.reset: unknown option " +
                                py::repr(item.first).cast<std::string>() + " (tasks)");
                }
            }
            if (options.cast<py::dict>().contains("tasks")) { tasks = options["tasks"]; }
        }
        if (tasks.is_none()) {
            for (std::size_t i = 0; i < envs_.size(); ++i) {
                envs_[i].reset(rngs_[i]);
            }
        } else {
            reset_to(tasks);
        }
        float *obs = obs_.mutable_data();
        for (std::size_t i = 0; i < envs_.size(); ++i) {
            envs_[i].observe(obs + i * width_);
            returns_[i] = 0.0;
        }
        started_ = true;
        return py::make_tuple(obs_, py::dict());
    }

    py::tuple step(const py::handle &actions_obj) {
        if (!started_) {
            throw std::runtime_error("VectorEnv.step: call reset() before the first step");
        }
        using int64_array = py::array_t<std::int64_t, py::array::c_style>;
        py::array a; // int64 and contiguous: the common case (numpy's default integers), no copy
        if (py::isinstance<int64_array>(actions_obj)) {
            a = py::reinterpret_borrow<py::array>(actions_obj);
        } else {
            py::array actions =
                py::isinstance<py::array>(actions_obj)
                    ? py::reinterpret_borrow<py::array>(actions_obj)
                    : py::array(py::module_::import("numpy").attr("asarray")(actions_obj));
            const char kind = actions.dtype().kind();
            if (kind != 'i' && kind != 'u') {
                type_error("VectorEnv.step: actions must be integers 0..3, got dtype " +
                           dtype_name(actions));
            }
            a = py::array_t<std::int64_t, py::array::forcecast | py::array::c_style>::ensure(
                actions);
        }
        if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != envs_.size()) {
            value_error("VectorEnv.step: actions must have shape (" + std::to_string(envs_.size()) +
                        ",), one per environment");
        }
        const auto *act = static_cast<const std::int64_t *>(a.data());
        for (std::size_t i = 0; i < envs_.size(); ++i) {
            if (act[i] < 0 || act[i] > 3) {
                value_error("VectorEnv.step: actions[" + std::to_string(i) + "] is " +
                            std::to_string(act[i]) + "; actions are 0 up, 1 right, 2 down, 3 left");
            }
        }
        float *obs = obs_.mutable_data();
        float *final_obs = final_obs_.mutable_data();
        double *reward = reward_.mutable_data();
        bool *terminated = terminated_.mutable_data();
        bool *truncated = truncated_.mutable_data();
        bool *done = done_.mutable_data();
        bool *success = success_.mutable_data();
        double *episode_return = episode_return_.mutable_data();
        std::int32_t *episode_steps = episode_steps_.mutable_data();
        for (std::size_t i = 0; i < envs_.size(); ++i) {
            multi_map_environment &env = envs_[i];
            const step_result r = env.step(static_cast<std::uint32_t>(act[i]));
            reward[i] = r.reward;
            terminated[i] = r.terminated;
            truncated[i] = r.truncated;
            done[i] = r.done();
            success[i] = r.outcome == step_outcome::goal;
            returns_[i] += r.reward;
            float *row = obs + i * width_;
            if (r.done()) {
                episode_return[i] = returns_[i];
                episode_steps[i] = static_cast<std::int32_t>(env.steps());
                returns_[i] = 0.0;
                env.observe(final_obs + i * width_);
                env.reset(rngs_[i]);
            } else {
                episode_return[i] = 0.0;
                episode_steps[i] = 0;
            }
            env.observe(row);
        }
        return step_result_;
    }

    /// The current tasks: (n, 6) int32 rows of map, start x, y, goal x, y, optimal steps.
    [[nodiscard]] py::array_t<std::int32_t> tasks() const {
        py::array_t<std::int32_t> out({static_cast<py::ssize_t>(envs_.size()), py::ssize_t{6}});
        auto v = out.mutable_unchecked<2>();
        for (std::size_t i = 0; i < envs_.size(); ++i) {
            const episode_task &t = envs_[i].task();
            const auto k = static_cast<py::ssize_t>(i);
            v(k, 0) = static_cast<std::int32_t>(t.map);
            v(k, 1) = t.start.x;
            v(k, 2) = t.start.y;
            v(k, 3) = t.goal.x;
            v(k, 4) = t.goal.y;
            v(k, 5) = t.optimal_steps;
        }
        return out;
    }

    /// The agents' cells: (n, 2) int32.
    [[nodiscard]] py::array_t<std::int32_t> positions() const {
        std::vector<point> p;
        for (const auto &env : envs_) {
            p.push_back(env.position());
        }
        return points_array(p);
    }

  private:
    void seed_all(std::uint64_t seed) {
        for (std::size_t i = 0; i < rngs_.size(); ++i) {
            rngs_[i].reseed(derive_seed(seed, i));
        }
    }

    void reset_to(const py::object &tasks_obj) {
        const auto tasks = py::array_t<std::int64_t, py::array::c_style>::ensure(tasks_obj);
        if (!tasks || tasks.ndim() != 2 || tasks.shape(1) < 5 ||
            static_cast<std::size_t>(tasks.shape(0)) != envs_.size()) {
            value_error("VectorEnv.reset: options[\"tasks\"] must be an integer array of shape (" +
                        std::to_string(envs_.size()) +
                        ", 5 or 6): map, start x, start y, goal x, goal y[, optimal steps]");
        }
        const auto v = tasks.unchecked<2>();
        for (std::size_t i = 0; i < envs_.size(); ++i) {
            const auto k = static_cast<py::ssize_t>(i);
            if (v(k, 0) < 0 || static_cast<std::size_t>(v(k, 0)) >= maps_.size()) {
                value_error("VectorEnv.reset: task " + std::to_string(i) + " names map " +
                            std::to_string(v(k, 0)) + " of a set of " +
                            std::to_string(maps_.size()));
            }
            episode_task t;
            t.map = static_cast<std::size_t>(v(k, 0));
            const grid &map = maps_[t.map]->map;
            const std::string which = "task " + std::to_string(i) + " ";
            t.start = cell_on(map, {v(k, 1), v(k, 2)}, (which + "start").c_str());
            t.goal = cell_on(map, {v(k, 3), v(k, 4)}, (which + "goal").c_str());
            if (!map.passable(t.start) || !map.passable(t.goal)) {
                value_error("VectorEnv.reset: " + which + "has a blocked start or goal");
            }
            t.optimal_steps =
                tasks.shape(1) > 5
                    ? static_cast<std::int32_t>(v(k, 5))
                    : bfs_distances(map, t.start)[static_cast<std::size_t>(map.id(t.goal))];
            envs_[i].reset(t);
        }
    }

    multi_map_config config_;
    std::vector<grid_ptr> maps_;
    std::vector<multi_map_environment> envs_;
    std::vector<rng> rngs_;
    std::vector<double> returns_;
    std::size_t width_{0};
    bool started_{false};
    py::array_t<float> obs_, final_obs_;
    py::array_t<double> reward_, episode_return_;
    py::array_t<bool> terminated_, truncated_, done_, success_;
    py::array_t<std::int32_t> episode_steps_;
    py::dict info_;
    py::tuple step_result_;
};

} // namespace

void bind_vector_env(py::module_ &m) {
    py::class_<vector_env>(m, "_VectorEnv", "The C++ side of pathfinder.VectorEnv.")
        .def(py::init([](std::int64_t n, const std::vector<grid_ptr> &maps, std::int64_t window,
                         const std::string &layout, std::int64_t max_steps,
                         std::int64_t min_distance, const py::object &rewards, double shaping,
                         double shaping_gamma, std::uint64_t seed) {
                 multi_map_config config;
                 config.layout = layout_of(layout);
                 check_window(window, config.layout);
                 config.window = static_cast<std::int32_t>(window);
                 config.max_steps = max_steps_of(max_steps);
                 if (min_distance < 1 || min_distance > (1 << 30)) {
                     value_error("min_distance must be at least 1, got " +
                                 std::to_string(min_distance));
                 }
                 config.min_distance = static_cast<std::int32_t>(min_distance);
                 config.rewards = rewards_from(rewards, config.rewards);
                 config.rewards.on_hazard = hazard_mode::terminate; // hazards end episodes here
                 if (!std::isfinite(shaping) || !(shaping_gamma >= 0.0 && shaping_gamma <= 1.0)) {
                     value_error("shaping must be finite and shaping_gamma in [0, 1]");
                 }
                 config.shaping = shaping;
                 config.shaping_gamma = shaping_gamma;
                 return std::make_unique<vector_env>(n, maps, config, seed);
             }),
             py::arg("n"), py::arg("maps"), py::kw_only(), py::arg("window"), py::arg("layout"),
             py::arg("max_steps"), py::arg("min_distance"), py::arg("rewards"), py::arg("shaping"),
             py::arg("shaping_gamma"), py::arg("seed"))
        .def_property_readonly("num_envs", &vector_env::num_envs)
        .def_property_readonly("observation_width", &vector_env::observation_width)
        .def_property_readonly("maps", &vector_env::maps)
        .def_property_readonly("max_steps",
                               [](const vector_env &v) { return v.config().max_steps; })
        .def_property_readonly("tasks", &vector_env::tasks)
        .def_property_readonly("positions", &vector_env::positions)
        .def("reset", &vector_env::reset, py::kw_only(), py::arg("seed") = py::none(),
             py::arg("options") = py::none())
        .def("step", &vector_env::step, py::arg("actions"))
        .def(
            "draw_tasks",
            [](const vector_env &v, std::int64_t count, std::uint64_t seed) {
                if (count < 1 || count > (1 << 24)) { value_error("count must be 1..2^24"); }
                std::vector<grid> copies;
                for (const grid_ptr &g : v.maps()) {
                    copies.push_back(g->map);
                }
                const std::vector<episode_task> tasks = draw_tasks(
                    copies, static_cast<std::size_t>(count), v.config().min_distance, seed);
                py::array_t<std::int32_t> out(
                    {static_cast<py::ssize_t>(tasks.size()), py::ssize_t{6}});
                auto w = out.mutable_unchecked<2>();
                for (std::size_t i = 0; i < tasks.size(); ++i) {
                    const auto k = static_cast<py::ssize_t>(i);
                    w(k, 0) = static_cast<std::int32_t>(tasks[i].map);
                    w(k, 1) = tasks[i].start.x;
                    w(k, 2) = tasks[i].start.y;
                    w(k, 3) = tasks[i].goal.x;
                    w(k, 4) = tasks[i].goal.y;
                    w(k, 5) = tasks[i].optimal_steps;
                }
                return out;
            },
            py::arg("count"), py::arg("seed") = 0);
}

} // namespace pathfinder::python
