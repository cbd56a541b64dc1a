// SPDX-License-Identifier: MIT
// The convolutional front of a Q-network (rl/dqn/conv_front.hpp): its forward pass against a
// convolution written out, its backward pass (through an MLP head) against finite differences,
// Adam by hand on its kernel (biases included), training, and its tag in the weights file
// (round trip, refusals with file, line and reason).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/ascii_map.hpp"
#include "pathfinder/rl.hpp"
#include "pathfinder/rl/dqn.hpp"

#include "random_batch.hpp"

namespace {

namespace pf = pathfinder;
using conv_dfront = pf::basic_conv_front<double>;
using conv_dmlp = pf::basic_mlp<double>;

/// The front's features of sample `b` of `x` by the definition of a zero-padded convolution,
/// one multiply-add at a time: for filter f at window cell (y, x), relu(b_f + sum over planes
/// c and offsets (dy, dx) of W_f[c, dy, dx] x[plane_c + (y + dy) k + (x + dx)]), then the
/// floats that are no plane's.
std::vector<double> convolution_by_definition(const conv_dfront &front, const conv_dmlp::matrix &x,
                                              Eigen::Index b) {
    const pf::observation_encoder &encoder = front.encoder();
    const std::int32_t k = encoder.window(), kernel = front.kernel_size(), r = kernel / 2;
    const std::vector<std::size_t> planes = pf::plane_offsets(encoder);
    std::vector<double> out;
    for (std::int32_t y = 0; y < k; ++y) {
        for (std::int32_t xx = 0; xx < k; ++xx) {
            for (std::int32_t f = 0; f < front.filters(); ++f) {
                double sum = front.kernel().bias(0)(f);
                for (std::size_t c = 0; c < planes.size(); ++c) {
                    for (std::int32_t dy = -r; dy <= r; ++dy) {
                        for (std::int32_t dx = -r; dx <= r; ++dx) {
                            if (y + dy < 0 || y + dy >= k || xx + dx < 0 || xx + dx >= k) {
                                continue;
                            }
                            const auto column =
                                static_cast<Eigen::Index>((c * static_cast<std::size_t>(kernel) +
                                                           static_cast<std::size_t>(dy + r)) *
                                                              static_cast<std::size_t>(kernel) +
                                                          static_cast<std::size_t>(dx + r));
                            const auto input = static_cast<Eigen::Index>(
                                planes[c] + static_cast<std::size_t>((y + dy) * k + xx + dx));
                            sum += front.kernel().weight(0)(f, column) * x(input, b);
                        }
                    }
                }
                out.push_back(std::max(sum, 0.0));
            }
        }
    }
    for (std::size_t i = 0; i < encoder.width(); ++i) {
        const bool in_plane = std::any_of(planes.begin(), planes.end(), [&](std::size_t p) {
            return i >= p && i < p + static_cast<std::size_t>(k * k);
        });
        if (!in_plane) { out.push_back(x(static_cast<Eigen::Index>(i), b)); }
    }
    return out;
}

} // namespace

TEST_CASE("conv front: the forward pass is the zero-padded convolution written out") {
    // Fixed seeds 3 and 4; each encoder, kernels 1, 3 and 5 (5 reaches past the 5 x 5 window's
    // edge from every cell).
    for (const auto layout : {pf::observation_layout::standard, pf::observation_layout::visits,
                              pf::observation_layout::lookahead}) {
        for (const std::int32_t kernel : {1, 3, 5}) {
            const pf::observation_encoder encoder{layout, 5};
            conv_dfront front{encoder, kernel, 3, 3};
            const conv_dmlp::matrix x =
                pathfinder::test::random_batch(static_cast<Eigen::Index>(encoder.width()), 4, 4);
            const conv_dmlp::matrix features = front.forward(x);
            REQUIRE(static_cast<std::size_t>(features.rows()) == front.outputs());
            REQUIRE(front.outputs() ==
                    3 * 25 + encoder.width() - pf::plane_offsets(encoder).size() * 25);
            INFO(encoder.tag() << ", kernel " << kernel);
            for (Eigen::Index b = 0; b < x.cols(); ++b) {
                const std::vector<double> expected = convolution_by_definition(front, x, b);
                std::vector<double> one(front.outputs());
                front.predict(x.col(b).data(), one.data());
                double worst = 0.0, worst_one = 0.0;
                for (std::size_t i = 0; i < expected.size(); ++i) {
                    worst = std::max(
                        worst, std::abs(features(static_cast<Eigen::Index>(i), b) - expected[i]));
                    worst_one = std::max(worst_one, std::abs(one[i] - expected[i]));
                }
                CHECK(worst < 1e-12);
                CHECK(worst_one < 1e-12);
            }
        }
    }
}

TEST_CASE("conv front: the backward pass through a head matches central finite differences") {
    // Fixed seeds 21-24. The visits encoder over a 5 x 5 window, a 3 x 3 kernel of 3 filters,
    // a head of one ReLU layer; targets spread across the Huber threshold.
    const pf::observation_encoder encoder{pf::observation_layout::visits, 5};
    conv_dfront front{encoder, 3, 3, 21};
    conv_dmlp head{{front.outputs(), 6, 3}, 22};
    const conv_dmlp::matrix x =
        pathfinder::test::random_batch(static_cast<Eigen::Index>(encoder.width()), 4, 23);
    const conv_dmlp::matrix target = 3.0 * pathfinder::test::random_batch(3, 4, 24);
    const double delta = 1.0;
    auto loss = [&] {
        conv_dmlp::matrix grad;
        return pf::huber_loss(head.forward(front.forward(x)), target, delta, grad);
    };
    conv_dmlp::matrix grad_out;
    (void)pf::huber_loss(head.forward(front.forward(x)), target, delta, grad_out);
    head.backward(grad_out, true);
    front.backward(head.input_gradient());
    const conv_dmlp::matrix gw = front.kernel().weight_gradient(0);
    const conv_dmlp::vector gb = front.kernel().bias_gradient(0);
    REQUIRE(gb.cwiseAbs().maxCoeff() > 1e-3); // the biases' gradient is not trivially zero
    auto worst = [&](auto &param, const auto &analytic) {
        const double h = 1e-6;
        double w = 0.0;
        for (Eigen::Index i = 0; i < param.size(); ++i) {
            const double saved = param.data()[i];
            param.data()[i] = saved + h;
            const double up = loss();
            param.data()[i] = saved - h;
            const double down = loss();
            param.data()[i] = saved;
            const double numeric = (up - down) / (2.0 * h);
            const double a = analytic.data()[i];
            w = std::max(w,
                         std::abs(a - numeric) / std::max({std::abs(a), std::abs(numeric), 1e-6}));
        }
        return w;
    };
    CHECK(worst(front.kernel().weight(0), gw) < 1e-5);
    CHECK(worst(front.kernel().bias(0), gb) < 1e-5);
    // The head's input gradient, itself checked against finite differences of its inputs.
    const conv_dmlp::matrix features = front.forward(x);
    (void)pf::huber_loss(head.forward(features), target, delta, grad_out);
    head.backward(grad_out, true);
    const conv_dmlp::matrix gx = head.input_gradient();
    conv_dmlp::matrix probe = features;
    double w = 0.0;
    for (Eigen::Index i = 0; i < probe.size(); ++i) {
        const double saved = probe.data()[i], h = 1e-6;
        conv_dmlp::matrix g;
        probe.data()[i] = saved + h;
        const double up = pf::huber_loss(head.forward(probe), target, delta, g);
        probe.data()[i] = saved - h;
        const double down = pf::huber_loss(head.forward(probe), target, delta, g);
        probe.data()[i] = saved;
        const double numeric = (up - down) / (2.0 * h);
        w = std::max(w, std::abs(gx.data()[i] - numeric) /
                            std::max({std::abs(gx.data()[i]), std::abs(numeric), 1e-4}));
    }
    CHECK(w < 1e-5);
}

TEST_CASE("conv front: two Adam steps of a Q-network move the kernel and its biases as by hand") {
    // A Q-network with a 3 x 3, 4-filter front over the visits encoder (seed 5), trained twice
    // on one fixed batch (seed 6). Adam by hand from the gradients the steps used (after the
    // joint clip): step 1 moves each parameter by -lr g / (|g| + eps); step 2 by
    // -(lr / (1 - b1^2)) m / (sqrt(v) / sqrt(1 - b2^2) + eps).
    const pf::observation_encoder encoder{pf::observation_layout::visits, 5};
    pf::q_network_config config;
    config.hidden = {16};
    config.seed = 5;
    config.conv_filters = 4;
    config.conv_kernel = 3;
    pf::q_network network{encoder, config};
    REQUIRE(network.front() != nullptr);
    const pf::mlp::matrix batch =
        pathfinder::test::random_batch(static_cast<Eigen::Index>(encoder.width()), 8, 6)
            .cast<float>();
    const std::size_t actions[8] = {0, 1, 2, 3, 3, 2, 1, 0};
    pf::mlp::matrix targets(1, 8);
    targets << 2.0f, -1.0f, 0.5f, 3.0f, -2.0f, 1.0f, 0.0f, 4.0f;
    const double lr = config.optimiser.learning_rate, b1 = 0.9, b2 = 0.999, eps = 1e-8;
    std::vector<double> m, v;
    for (int step = 1; step <= 2; ++step) {
        const pf::mlp before = network.front()->kernel();
        (void)network.train(batch, actions, targets);
        const pf::mlp &after = network.front()->kernel();
        std::vector<double> g, p0, p1;
        for (Eigen::Index i = 0; i < before.weight(0).size(); ++i) {
            g.push_back(after.weight_gradient(0).data()[i]);
            p0.push_back(before.weight(0).data()[i]);
            p1.push_back(after.weight(0).data()[i]);
        }
        const std::size_t first_bias = g.size();
        for (Eigen::Index i = 0; i < before.bias(0).size(); ++i) {
            g.push_back(after.bias_gradient(0)(i));
            p0.push_back(before.bias(0)(i));
            p1.push_back(after.bias(0)(i));
        }
        m.resize(g.size(), 0.0);
        v.resize(g.size(), 0.0);
        double bias_gradient = 0.0, worst = 0.0;
        for (std::size_t i = 0; i < g.size(); ++i) {
            m[i] = b1 * m[i] + (1 - b1) * g[i];
            v[i] = b2 * v[i] + (1 - b2) * g[i] * g[i];
            const double expected =
                p0[i] - (lr / (1 - std::pow(b1, step))) * m[i] /
                            (std::sqrt(v[i]) / std::sqrt(1 - std::pow(b2, step)) + eps);
            worst = std::max(worst, std::abs(p1[i] - expected));
            if (i >= first_bias) { bias_gradient = std::max(bias_gradient, std::abs(g[i])); }
        }
        INFO("step " << step);
        REQUIRE(bias_gradient > 1e-4); // the biases have a gradient to follow
        CHECK(worst < 1e-3 * lr);      // float arithmetic, steps of about lr
        // The biases moved (a mutant that never steps them fails here).
        CHECK(!(after.bias(0).array() == before.bias(0).array()).all());
    }
}

TEST_CASE("conv front: a Q-network with a front learns the tiny map set, the same seed the same "
          "weights (fixed seeds 1 and 2)") {
    const std::vector<pf::grid> maps{
        pf::parse_ascii_map(".....\n.#.#.\n.....\n.#.#.\n.....\n").map,
        pf::parse_ascii_map("..#..\n..#..\n.....\n.##..\n.....\n").map,
        pf::parse_ascii_map(".....\n.###.\n...#.\n.#...\n.....\n").map};
    pf::multi_map_config env_config;
    env_config.window = 5;
    env_config.max_steps = 40;
    env_config.min_distance = 2;
    const pf::observation_encoder encoder{pf::observation_layout::visits, 5};
    struct run {
        double success;
        pf::mlp kernel, head;
    };
    auto train = [&](std::uint64_t seed, std::uint64_t steps) {
        pf::q_network_config config;
        config.hidden = {32, 32};
        config.optimiser.learning_rate = 1e-3;
        config.seed = pf::derive_seed(seed, 0);
        config.conv_filters = 4;
        pf::q_network network{encoder, config};
        pf::double_dqn_config learner_config;
        learner_config.batch_size = 32;
        learner_config.replay_capacity = 5000;
        learner_config.learning_starts = 200;
        learner_config.target_period = 200;
        learner_config.seed = pf::derive_seed(seed, 2);
        pf::double_dqn learner{network, learner_config};
        const pf::loop_breaking_q_policy<pf::q_network> greedy{network, 0.1f};
        pf::epsilon_greedy_q_policy<pf::loop_breaking_q_policy<pf::q_network>> behaviour{
            greedy, pf::linear_schedule{1.0, 0.05, 4000}, pf::derive_seed(seed, 1)};
        pf::multi_map_environment env{maps, env_config};
        pf::dqn_training_loop<decltype(behaviour), pf::double_dqn> loop{behaviour, learner, encoder,
                                                                        env, seed};
        loop.run(steps);
        const auto rollouts =
            pf::evaluate_policy(greedy, encoder, env, pf::draw_tasks(maps, 60, 2, 99));
        return run{pf::success_rate(rollouts), network.front()->kernel(), network.online()};
    };
    const run a = train(1, 12000), b = train(1, 12000), c = train(2, 1500);
    CHECK(a.kernel.same_parameters(b.kernel));
    CHECK(a.head.same_parameters(b.head));
    CHECK(!a.kernel.same_parameters(c.kernel));
    // An untrained or broken front does not reach this on the 60 fixed tasks (seed 99).
    CHECK(a.success >= 0.95);
}

TEST_CASE("conv front: its tag round-trips through the weights file; a wrong front, encoder or "
          "file is refused with file, line and reason") {
    const auto path = std::filesystem::temp_directory_path() / "pathfinder_test_conv_front.txt";
    const std::string name = pf::shown_file_name(path.string());
    const pf::observation_encoder visits{pf::observation_layout::visits, 5};
    pf::q_network_config config;
    config.hidden = {8};
    config.seed = 3;
    config.conv_filters = 4;
    const pf::q_network network{visits, config};
    network.save(path);
    {
        std::ifstream in{path};
        std::string first, second;
        std::getline(in, first);
        std::getline(in, second);
        CHECK(first == "pathfinder-mlp 3 float");
        CHECK(second == "inputs visits 5 conv 3 4");
    }
    const auto loaded = pf::try_load_q_network(path, visits);
    REQUIRE(loaded.has_value());
    CHECK(loaded.value().tag.encoder == visits);
    CHECK(loaded.value().tag.conv_kernel == 3);
    CHECK(loaded.value().tag.conv_filters == 4);
    CHECK(loaded.value().kernel.same_parameters(network.front()->kernel()));
    CHECK(loaded.value().head.same_parameters(network.online()));
    // The loaded network gives the same Q-values bit for bit.
    const auto copy = loaded.value().make();
    const pf::mlp::matrix x =
        pathfinder::test::random_batch(static_cast<Eigen::Index>(visits.width()), 3, 9)
            .cast<float>();
    for (Eigen::Index b = 0; b < x.cols(); ++b) {
        float q1[4], q2[4];
        network.q_values(x.col(b).data(), q1);
        copy->q_values(x.col(b).data(), q2);
        CHECK(std::equal(q1, q1 + 4, q2));
    }

    auto refusal = [&](const std::optional<pf::observation_encoder> &expected = std::nullopt) {
        const auto result = pf::try_load_q_network(path, expected);
        REQUIRE(!result.has_value());
        return result.error().to_string();
    };
    CHECK(refusal(pf::observation_encoder{pf::observation_layout::visits, 7}) ==
          name + ":2: the weights are for encoder 'visits 5' where 'visits 7' was expected");
    // The kernel is 10 lines (header 3, layer line, 4 rows, biases, end marker): the head's
    // header is on line 12, so a damaged head is reported at its line in the file.
    const std::string kernel_text = network.front()->kernel().to_text();
    const std::string head_text = network.online().to_text();
    REQUIRE(std::count(kernel_text.begin(), kernel_text.end(), '\n') == 10);
    {
        std::string damaged = kernel_text + head_text;
        damaged.replace(damaged.find("layer 1", kernel_text.size()), 7, "layer 2");
        std::ofstream{path, std::ios::binary} << damaged;
    }
    CHECK(refusal() == name + ":14: expected 'layer 1'");
    // A head alone that names a front; a kernel that is not the front's; a front wider than
    // the window; a head that does not fit the front.
    pf::mlp lone{{pf::conv_front::outputs_for(visits, 4), 8, 4}, 1};
    lone.set_input_tag("visits 5 conv 3 4");
    lone.save(path);
    CHECK(refusal() == name + ":2: the header names a convolutional front ('visits 5 conv 3 4') "
                              "but the file holds one network, not the front's kernel and the "
                              "head");
    pf::mlp small_kernel{{27, 4}, 1};
    small_kernel.set_input_tag("visits 5 conv 3 4");
    std::ofstream{path, std::ios::binary} << small_kernel.to_text() + lone.to_text();
    CHECK(refusal() == name + ":2: a kernel of sizes 27-4 is not the front 'visits 5 conv 3 4' "
                              "(36 inputs, 4 filters)");
    lone.set_input_tag("visits 5 conv 7 4");
    pf::mlp wide_kernel{{4 * 49, 4}, 1};
    wide_kernel.set_input_tag("visits 5 conv 7 4");
    std::ofstream{path, std::ios::binary} << wide_kernel.to_text() + lone.to_text();
    CHECK(refusal().rfind(name + ":2: the weights' encoder 'visits 5 conv 7 4' is not one of", 0) ==
          0);
    pf::mlp narrow_head{{50, 8, 4}, 1};
    narrow_head.set_input_tag("visits 5 conv 3 4");
    std::ofstream{path, std::ios::binary}
        << network.front()->kernel().to_text() + narrow_head.to_text();
    CHECK(refusal() == name + ":2: a network of sizes 50-8-4 does not fit front 'visits 5 conv "
                              "3 4' (104 inputs, 4 outputs)");
    // The tags: encoder and front, nothing else.
    CHECK(pf::q_network_tag::parse("visits 9 conv 3 16").has_value());
    for (const char *bad : {"visits 9 conv", "visits 9 conv 3", "visits 9 conv 4 8",
                            "visits 9 conv 3 0", "visits 9 conv 3 257", "visits 9 conv 3 8 1",
                            "visits 9 conv x 8", "visits 9 pool 3 8", "visits 3 conv 5 8"}) {
        INFO(bad);
        CHECK(!pf::q_network_tag::parse(bad));
    }
    std::filesystem::remove(path);
}
