// SPDX-License-Identifier: MIT
// DQN throughput and memory, next to a PyTorch peer (benchmarks/rl/torch_peer.py) measured in
// the same run when python3 with torch is available:
//   - supervised updates/s: forward, Huber loss on the chosen action, backward, gradient-norm
//     clip, Adam step, on a fixed batch of 64, the default network 247-128-128-4;
//   - DQN updates/s: dqn_agent::learn (minibatch from the replay buffer, Double-DQN targets with
//     the target network, the supervised step, target update), batch 64;
//   - environment steps/s including the observation (9 x 9 window) on 20 x 20 maps with 15-25 %
//     walls, random actions, resets included; also with the planned layout (plan values);
//   - bytes of weights (online + target), Adam state and the replay buffer (50000 transitions).
// One thread (Eigen is not parallelised here; the peer calls torch.set_num_threads(1)).
// Usage: bench_dqn [--seconds S] [--no-peer]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "pathfinder/grid/generate.hpp"
#include "pathfinder/rl/dqn.hpp"

namespace {

using namespace pathfinder;
using steady = std::chrono::steady_clock;

/// CPU seconds of this process (on a shared machine the wall clock counts other processes' time).
double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Operations per second of `step`, run for `seconds` of wall time: per wall second and per
/// CPU second.
struct rate {
    double wall{0.0};
    double cpu{0.0};
};

template<typename Step>
rate per_second(Step &&step, double seconds) {
    for (int i = 0; i < 20; ++i) {
        step();
    }
    std::uint64_t count = 0;
    const auto start = steady::now();
    const double cpu_start = cpu_seconds();
    for (;;) {
        for (int i = 0; i < 50; ++i) {
            step();
        }
        count += 50;
        const double elapsed = std::chrono::duration<double>(steady::now() - start).count();
        if (elapsed >= seconds) {
            const auto n = static_cast<double>(count);
            return rate{n / elapsed, n / (cpu_seconds() - cpu_start)};
        }
    }
}

std::vector<grid> maps(std::size_t count) {
    std::vector<grid> set;
    for (std::size_t i = 0; i < count; ++i) {
        rng random{derive_seed(42, i)};
        set.push_back(random_obstacle_map(obstacle_map_spec{
            20, 20, 0.15 + 0.1 * random.uniform01(), {0, 0}, {19, 19}, derive_seed(43, i)}));
    }
    return set;
}

/// A number from a one-line JSON object: the value after "key":.
double json_number(const std::string &line, const std::string &key) {
    const auto at = line.find("\"" + key + "\":");
    if (at == std::string::npos) { return 0.0; }
    return std::strtod(line.c_str() + at + key.size() + 3, nullptr);
}

} // namespace

int main(int argc, char **argv) {
    double seconds = 3.0;
    bool peer = true;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
            seconds = std::strtod(argv[++i], nullptr);
        } else if (std::strcmp(argv[i], "--no-peer") == 0) {
            peer = false;
        } else {
            std::fprintf(
                stderr,
                "bench_dqn: unknown argument '%s' (usage: bench_dqn [--seconds S] [--no-peer])\n",
                argv[i]);
            return 2;
        }
    }
    if (!(seconds > 0.0)) {
        std::fprintf(stderr, "bench_dqn: --seconds must be positive\n");
        return 2;
    }
    const std::size_t width = observation_size(default_observation_window);

    // Supervised step on a fixed batch.
    mlp net{width, default_hidden_sizes, 4, 1};
    adam opt{net, adam_config{5e-4}};
    mlp::matrix x(static_cast<Eigen::Index>(width), 64), y(1, 64), chosen(1, 64), grad(4, 64),
        chosen_grad;
    rng random{3};
    std::vector<Eigen::Index> actions(64);
    for (Eigen::Index c = 0; c < 64; ++c) {
        for (Eigen::Index r = 0; r < x.rows(); ++r) {
            x(r, c) = static_cast<float>(random.uniform01());
        }
        y(0, c) = static_cast<float>(random.uniform01());
        actions[static_cast<std::size_t>(c)] = random.uniform_below(4);
    }
    const rate supervised = per_second(
        [&] {
            const mlp::matrix &q = net.forward(x);
            for (Eigen::Index c = 0; c < 64; ++c) {
                chosen(0, c) = q(actions[static_cast<std::size_t>(c)], c);
            }
            (void)huber_loss(chosen, y, 1.0f, chosen_grad);
            grad.setZero();
            for (Eigen::Index c = 0; c < 64; ++c) {
                grad(actions[static_cast<std::size_t>(c)], c) = chosen_grad(0, c);
            }
            net.backward(grad);
            (void)net.clip_gradients(10.0f);
            opt.step(net);
        },
        seconds);

    // Environment steps with observations, and a replay buffer filled by them.
    multi_map_environment env{maps(50)};
    dqn_config config;
    config.learning_starts = ~std::uint64_t{0}; // updates only by learn() below
    dqn_agent agent{width, config};
    std::vector<float> obs(width), next(width);
    rng world{5}, policy{6};
    env.reset(world);
    env.observe(obs.data());
    const rate env_steps = per_second(
        [&] {
            const std::uint32_t a = policy.uniform_below(4);
            const step_result r = env.step(a);
            env.observe(next.data());
            if (r.done()) {
                env.reset(world);
                env.observe(obs.data());
            } else {
                obs.swap(next);
            }
        },
        seconds);
    // The planned layout (visit plane and value iteration over the view), random actions too.
    multi_map_config planned;
    planned.layout = observation_layout::planned;
    multi_map_environment planned_env{maps(50), planned};
    std::vector<float> planned_obs(planned_env.observation_width());
    planned_env.reset(world);
    const rate planned_steps = per_second(
        [&] {
            const step_result r = planned_env.step(policy.uniform_below(4));
            if (r.done()) { planned_env.reset(world); }
            planned_env.observe(planned_obs.data());
        },
        seconds);
    // Same loop again, now also storing each transition (what training does besides updates).
    const rate env_steps_stored = per_second(
        [&] {
            const std::uint32_t a = policy.uniform_below(4);
            const step_result r = env.step(a);
            env.observe(next.data());
            (void)agent.observe(obs.data(), a, static_cast<float>(r.reward), next.data(),
                                r.terminated);
            if (r.done()) {
                env.reset(world);
                env.observe(obs.data());
            } else {
                obs.swap(next);
            }
        },
        seconds);
    const rate dqn_updates = per_second([&] { (void)agent.learn(); }, seconds);
    const dqn_memory memory = agent.memory();

    std::printf("bench_dqn: network %s, batch 64, one thread\n",
                mlp::shape_text(agent.network().sizes()).c_str());
    std::printf("%-62s %12s %12s\n", "figure", "per wall s", "per CPU s");
    auto row = [](const char *name, rate r) {
        std::printf("%-62s %12.0f %12.0f\n", name, r.wall, r.cpu);
    };
    row("supervised updates/s (forward, Huber, backward, clip, Adam)", supervised);
    row("DQN updates/s (replay sample, Double-DQN targets, update)", dqn_updates);
    row("environment steps/s incl. 9x9 observation", env_steps);
    row("environment steps/s incl. observation and replay push", env_steps_stored);
    row("environment steps/s incl. planned 9x9 observation", planned_steps);
    std::printf("memory bytes: weights (online + target) %zu, Adam %zu, replay (%zu transitions) "
                "%zu, workspace %zu\n",
                memory.weights, memory.optimiser, agent.replay().capacity(), memory.replay,
                memory.workspace);
    if (!peer) { return 0; }
    const std::string script = std::string{PATHFINDER_SOURCE_DIR} + "/benchmarks/rl/torch_peer.py";
    // Debian's python3-torch belongs to the system interpreter: prefer /usr/bin/python3, which a
    // pyenv or virtualenv python3 earlier on PATH would otherwise shadow. $PYTHON overrides both.
    std::string python = "python3";
    if (const char *chosen = std::getenv("PYTHON"); chosen != nullptr && *chosen != '\0') {
        python = chosen;
    } else if (std::FILE *system_python = std::fopen("/usr/bin/python3", "rb")) {
        std::fclose(system_python);
        python = "/usr/bin/python3";
    }
    const std::string command =
        python + " '" + script + "' --seconds " + std::to_string(seconds) + " 2>&1";
    std::FILE *pipe = popen(command.c_str(), "r");
    std::string output;
    if (pipe != nullptr) {
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
            output += buffer;
        }
        const int status = pclose(pipe);
        if (status != 0) {
            std::printf("PyTorch peer: not run (%s)\n",
                        output.empty() ? "python3 failed"
                                       : output.substr(0, output.find('\n')).c_str());
            return 0;
        }
    }
    const double torch_supervised = json_number(output, "supervised_updates_per_second");
    const double torch_dqn = json_number(output, "dqn_updates_per_second");
    const double torch_supervised_cpu = json_number(output, "supervised_updates_per_cpu_second");
    const double torch_dqn_cpu = json_number(output, "dqn_updates_per_cpu_second");
    if (torch_supervised <= 0.0 || torch_dqn <= 0.0 || torch_supervised_cpu <= 0.0 ||
        torch_dqn_cpu <= 0.0) {
        std::printf("PyTorch peer: unexpected output: %s\n", output.c_str());
        return 0;
    }
    std::printf("PyTorch peer: %s", output.c_str());
    std::printf("supervised updates/s: pathfinder %.0f, PyTorch %.0f, ratio %.2fx (per CPU s: %.0f "
                "vs %.0f, %.2fx)\n",
                supervised.wall, torch_supervised, supervised.wall / torch_supervised,
                supervised.cpu, torch_supervised_cpu, supervised.cpu / torch_supervised_cpu);
    std::printf("DQN updates/s:        pathfinder %.0f, PyTorch %.0f, ratio %.2fx (per CPU s: %.0f "
                "vs %.0f, %.2fx)\n",
                dqn_updates.wall, torch_dqn, dqn_updates.wall / torch_dqn, dqn_updates.cpu,
                torch_dqn_cpu, dqn_updates.cpu / torch_dqn_cpu);
    return 0;
}
