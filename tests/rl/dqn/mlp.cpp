// SPDX-License-Identifier: MIT
// The MLP: backward pass against finite differences, Adam against hand arithmetic, a
// regression fit, and the weight file (round trip, wrong shape refused).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "pathfinder/core/random.hpp"
#include "pathfinder/rl/mlp.hpp"

#include "random_batch.hpp"

namespace {

using dmlp = pathfinder::basic_mlp<double>;

double loss_of(dmlp &net, const dmlp::matrix &x, const dmlp::matrix &target, double delta) {
    dmlp::matrix grad;
    return pathfinder::huber_loss(net.forward(x), target, delta, grad);
}

/// max over entries of |analytic - numeric| / max(|analytic|, |numeric|, 1e-6).
template<typename Param, typename Grad>
double worst_relative_error(dmlp &net, Param &param, const Grad &analytic, const dmlp::matrix &x,
                            const dmlp::matrix &target, double delta) {
    const double h = 1e-6;
    double worst = 0.0;
    for (Eigen::Index i = 0; i < param.size(); ++i) {
        const double saved = param.data()[i];
        param.data()[i] = saved + h;
        const double up = loss_of(net, x, target, delta);
        param.data()[i] = saved - h;
        const double down = loss_of(net, x, target, delta);
        param.data()[i] = saved;
        const double numeric = (up - down) / (2.0 * h);
        const double a = analytic.data()[i];
        worst = std::max(worst,
                         std::abs(a - numeric) / std::max({std::abs(a), std::abs(numeric), 1e-6}));
    }
    return worst;
}

} // namespace

TEST_CASE("mlp: backward pass matches central finite differences for every layer") {
    // Fixed seeds 11, 12, 13. Three weight layers (two ReLU hidden layers, a linear output);
    // targets spread so that some errors fall on each side of the Huber threshold.
    dmlp net{{5, 7, 6, 3}, 11};
    const dmlp::matrix x = pathfinder::test::random_batch(5, 4, 12);
    const dmlp::matrix target = 3.0 * pathfinder::test::random_batch(3, 4, 13);
    const double delta = 1.0;
    dmlp::matrix grad_out;
    const dmlp::matrix out = net.forward(x);
    (void)pathfinder::huber_loss(out, target, delta, grad_out);
    const double above = ((out - target).array().abs() > delta).cast<double>().sum();
    REQUIRE(above > 0);
    REQUIRE(above < 12);
    net.backward(grad_out);
    // Copies: the finite-difference passes overwrite nothing but the forward buffers.
    for (std::size_t l = 0; l < net.layers(); ++l) {
        const dmlp::matrix gw = net.weight_gradient(l);
        const dmlp::vector gb = net.bias_gradient(l);
        INFO("layer " << l + 1);
        CHECK(worst_relative_error(net, net.weight(l), gw, x, target, delta) < 1e-5);
        CHECK(worst_relative_error(net, net.bias(l), gb, x, target, delta) < 1e-5);
    }
}

TEST_CASE("mlp: Huber loss value and gradient against its definition and finite differences") {
    dmlp::matrix p(1, 4), t(1, 4), g;
    p << 0.5, -2.0, 3.0, 0.1;
    t << 0.0, 0.0, 0.5, 0.1;
    // Errors 0.5, -2, 2.5, 0 with delta 1: 0.125, 1.5, 2.0, 0 -> mean 3.625 / 4.
    CHECK(pathfinder::huber_loss(p, t, 1.0, g) == Approx(3.625 / 4.0).epsilon(1e-14));
    CHECK(g(0, 0) == Approx(0.5 / 4.0));
    CHECK(g(0, 1) == Approx(-1.0 / 4.0));
    CHECK(g(0, 2) == Approx(1.0 / 4.0));
    CHECK(g(0, 3) == 0.0);
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < 4; ++i) {
        dmlp::matrix up = p, down = p, unused;
        up(0, i) += h;
        down(0, i) -= h;
        const double numeric = (pathfinder::huber_loss(up, t, 1.0, unused) -
                                pathfinder::huber_loss(down, t, 1.0, unused)) /
                               (2 * h);
        CHECK(g(0, i) == Approx(numeric).epsilon(1e-6).margin(1e-9));
    }
}

TEST_CASE("mlp: gradient-norm clipping scales to the bound") {
    dmlp net{{1, 2}, 3};
    net.weight_gradient(0) << 3.0, 0.0;
    net.bias_gradient(0) << 0.0, 4.0;
    CHECK(net.gradient_norm() == Approx(5.0));
    CHECK(net.clip_gradients(10.0) == Approx(5.0)); // below the bound: unchanged
    CHECK(net.weight_gradient(0)(0, 0) == 3.0);
    CHECK(net.clip_gradients(1.0) == Approx(5.0));
    CHECK(net.weight_gradient(0)(0, 0) == Approx(3.0 / (5.0 + 1e-6)));
    CHECK(net.gradient_norm() == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("mlp: two Adam steps against hand arithmetic") {
    dmlp net{{1, 1}, 0};
    net.weight(0)(0, 0) = 0.5;
    pathfinder::basic_adam<double> opt{net, pathfinder::adam_config{0.1, 0.9, 0.999, 1e-8}};
    // Step 1, g = 0.2: m = 0.1 * 0.2 = 0.02, v = 0.001 * 0.04 = 4e-5; m-hat = 0.2, v-hat = 0.04;
    // w = 0.5 - 0.1 * 0.2 / (0.2 + 1e-8) = 0.400000005 (to 9 digits).
    net.weight_gradient(0)(0, 0) = 0.2;
    net.bias_gradient(0)(0) = 0.0;
    opt.step(net);
    CHECK(net.weight(0)(0, 0) == Approx(0.40000000499999977).epsilon(1e-13));
    // Step 2, g = 0.4: m = 0.9 * 0.02 + 0.1 * 0.4 = 0.058, v = 0.999 * 4e-5 + 0.001 * 0.16 =
    // 1.9996e-4; step size 0.1 / (1 - 0.81) = 0.526316; denominator sqrt(1.9996e-4) /
    // sqrt(1 - 0.998001) + 1e-8 = 0.316275; w = 0.400000005 - 0.526316 * 0.058 / 0.316275 =
    // 0.303481805.
    net.weight_gradient(0)(0, 0) = 0.4;
    opt.step(net);
    CHECK(net.weight(0)(0, 0) == Approx(0.3034818054695385).epsilon(1e-12));
    // A zero gradient leaves the bias where it was at step 1 (m = v = 0).
    CHECK(opt.steps() == 2);
}

TEST_CASE("mlp: Adam updates the biases too, against hand arithmetic (non-zero bias gradient)") {
    // A mutant that never steps the biases passed every other network test (#24). One output,
    // one input; the weight's gradient is 0 throughout, the bias's -0.3 then 0.1.
    dmlp net{{1, 1}, 0};
    net.weight(0)(0, 0) = 0.5;
    net.bias(0)(0) = -0.25;
    pathfinder::basic_adam<double> opt{net, pathfinder::adam_config{0.1, 0.9, 0.999, 1e-8}};
    // Step 1, g = -0.3: m = -0.03, v = 0.001 * 0.09 = 9e-5; step size 0.1 / (1 - 0.9) = 1,
    // denominator sqrt(9e-5) / sqrt(0.001) + 1e-8 = 0.3 + 1e-8; b = -0.25 + 0.03 / 0.30000001 =
    // -0.150000003333.
    net.weight_gradient(0)(0, 0) = 0.0;
    net.bias_gradient(0)(0) = -0.3;
    opt.step(net);
    CHECK(net.bias(0)(0) == Approx(-0.15000000333333322).epsilon(1e-12));
    CHECK(net.weight(0)(0, 0) == 0.5); // a zero gradient leaves the weight (m = v = 0)
    // Step 2, g = 0.1: m = 0.9 * -0.03 + 0.1 * 0.1 = -0.017, v = 0.999 * 9e-5 + 0.001 * 0.01 =
    // 9.991e-5; step size 0.1 / (1 - 0.81) = 0.526316; denominator sqrt(9.991e-5) /
    // sqrt(1 - 0.998001) + 1e-8 = 0.223562; b = -0.150000003 + 0.526316 * 0.017 / 0.223562 =
    // -0.109978148.
    net.bias_gradient(0)(0) = 0.1;
    opt.step(net);
    CHECK(net.bias(0)(0) == Approx(-0.1099781479280808).epsilon(1e-11));
    CHECK(net.weight(0)(0, 0) == 0.5);
}

TEST_CASE("mlp: fits a small fixed regression target") {
    // 64 fixed points (seed 5) of f(x, y) = sin(2x) + y^2 / 2 on [-1, 1]^2; float network
    // 2-32-32-1, full-batch Adam (lr 1e-2), 1500 steps, Huber with a large delta (= MSE / 2).
    using fmlp = pathfinder::mlp;
    pathfinder::rng random{5};
    fmlp::matrix x(2, 64), y(1, 64), grad;
    for (Eigen::Index c = 0; c < 64; ++c) {
        x(0, c) = static_cast<float>(2.0 * random.uniform01() - 1.0);
        x(1, c) = static_cast<float>(2.0 * random.uniform01() - 1.0);
        y(0, c) = std::sin(2.0f * x(0, c)) + 0.5f * x(1, c) * x(1, c);
    }
    const float variance = (y.array() - y.mean()).square().mean();
    fmlp net{2, {32, 32}, 1, 6};
    pathfinder::adam opt{net, pathfinder::adam_config{1e-2}};
    float loss = 0;
    for (int step = 0; step < 1500; ++step) {
        loss = pathfinder::huber_loss(net.forward(x), y, 100.0f, grad);
        net.backward(grad);
        opt.step(net);
    }
    const float mse = 2.0f * loss;
    INFO("variance " << variance << ", mse " << mse);
    CHECK(mse < 0.01f * variance);
}

TEST_CASE("mlp: a saved network loads back identical") {
    const auto path = std::filesystem::temp_directory_path() / "pathfinder_test_mlp_roundtrip.txt";
    const pathfinder::mlp net{7, {9, 5}, 4, 21};
    net.save(path);
    const pathfinder::mlp back = pathfinder::mlp::load(path, {7, 9, 5, 4});
    CHECK(back.same_parameters(net));
    CHECK(back.to_text() == net.to_text());
    const pathfinder::basic_mlp<double> wide{{3, 4, 2}, 22};
    const auto round = pathfinder::basic_mlp<double>::parse(wide.to_text(), "<string>");
    REQUIRE(round);
    CHECK(round.value().same_parameters(wide));
    std::filesystem::remove(path);
}

TEST_CASE("mlp: a wrong-shape or malformed file is refused with file, line and reason") {
    const auto path = std::filesystem::temp_directory_path() / "pathfinder_test_mlp_shape.txt";
    const pathfinder::mlp net{5, {8}, 4, 1};
    net.save(path);
    try {
        (void)pathfinder::mlp::load(path, {5, 16, 4});
        FAIL("a wrong shape was accepted");
    } catch (const pathfinder::parse_error &e) {
        CHECK(e.file() == path.string());
        CHECK(e.line() == 2);
        CHECK(e.message() == "network has sizes 5-8-4 where 5-16-4 were expected");
        CHECK(std::string{e.what()} ==
              path.string() + ":2: network has sizes 5-8-4 where 5-16-4 were expected");
    }
    std::string text = net.to_text();
    auto parse = [](const std::string &t) { return pathfinder::mlp::parse(t, "w.txt"); };
    CHECK(parse("hello\n").error().to_string() ==
          "w.txt:1: not a pathfinder network file (expected 'pathfinder-mlp 3 float')");
    CHECK(pathfinder::basic_mlp<double>::parse(text, "w.txt").error().to_string() ==
          "w.txt:1: the file holds float weights where double were expected");
    // Drop the last value of the first weight row (line 4).
    std::string cut = text;
    const std::size_t line4 = cut.find('\n', cut.find("layer 1")) + 1;
    const std::size_t end4 = cut.find('\n', line4);
    cut.erase(cut.rfind(' ', end4), end4 - cut.rfind(' ', end4));
    CHECK(parse(cut).error().to_string() ==
          "w.txt:4: layer 1 weight row 1: expected 5 values, got 4");
    std::string bad = text;
    bad.replace(line4, bad.find(' ', line4) - line4, "nan");
    CHECK(parse(bad).error().to_string() ==
          "w.txt:4: layer 1 weight row 1: 'nan' is not a finite number");
    // Without the last two lines (layer 2's biases and the end marker).
    std::string short_text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
    short_text = short_text.substr(0, short_text.rfind('\n', short_text.size() - 2) + 1);
    const auto lines =
        static_cast<std::size_t>(std::count(short_text.begin(), short_text.end(), '\n'));
    CHECK(parse(short_text).error().to_string() ==
          "w.txt:" + std::to_string(lines + 1) + ": layer 2 biases: expected 4 values, got 0");
    CHECK(parse(text + "extra\n").error().message == "unexpected text after the end marker");
    const auto missing = pathfinder::mlp::try_load(path.string() + ".missing");
    CHECK(missing.error().message == "no such file");
    std::filesystem::remove(path);
}

namespace {

/// `text` written to a file of the temporary directory; returns its path.
std::filesystem::path weights_file(const std::string &name, const std::string &text) {
    const auto path = std::filesystem::temp_directory_path() / ("pathfinder_test_mlp_" + name);
    std::ofstream{path, std::ios::binary} << text;
    return path;
}

} // namespace

TEST_CASE("mlp: a file's declared sizes are checked against the budget before allocation (#21)") {
    // The reproducers: tiny files declaring huge networks.
    const auto tiny =
        weights_file("tiny.txt", "pathfinder-mlp 1 float\nsizes 20000 20000 4\nlayer 1\n0\n");
    const pathfinder::mlp_read_limits agent{std::uint64_t{1} << 30, 4,
                                            " (raise it with --max-memory)"};
    auto r = pathfinder::mlp::try_load(tiny, {}, agent);
    REQUIRE_FALSE(r);
    CHECK(r.error().line == 2);
    CHECK(r.error().message ==
          "a network of sizes 20000-20000-4 needs 12.8 GB, above the memory budget of "
          "1.1 GB (raise it with --max-memory)");
    // With a budget large enough, the bytes in the file are what refuse it, still before
    // allocating.
    r = pathfinder::mlp::try_load(tiny, {}, pathfinder::mlp_read_limits{std::uint64_t{1} << 50});
    REQUIRE_FALSE(r);
    CHECK(r.error().message ==
          "sizes 20000-20000-4 declare 400100004 values, more than the 10 bytes after "
          "this line can hold (the file is cut short?)");
    std::string deep = "pathfinder-mlp 1 float\nsizes 31";
    for (int i = 0; i < 64; ++i) {
        deep += " 4096";
    }
    deep += " 4\nlayer 1\n0\n";
    r = pathfinder::mlp::try_load(weights_file("deep.txt", deep), {}, agent);
    REQUIRE_FALSE(r);
    CHECK(r.error().message.rfind("a network of sizes 31-4096x64-4 needs 33.8 GB", 0) == 0);
    CHECK(r.error().to_string().size() < 200);
    // /dev/zero is refused after its first 64 KiB, as not a network file.
    if (std::filesystem::exists("/dev/zero")) {
        r = pathfinder::mlp::try_load("/dev/zero", {}, agent);
        REQUIRE_FALSE(r);
        CHECK(r.error().to_string() ==
              "/dev/zero:1: not a pathfinder network file (expected 'pathfinder-mlp 3 float')");
    }
    // A file far longer than its sizes can need is refused while it is read.
    const pathfinder::mlp small{2, {}, 1, 3};
    const auto padded = weights_file("padded.txt", small.to_text() + std::string(200000, ' '));
    r = pathfinder::mlp::try_load(padded, {}, agent);
    REQUIRE_FALSE(r);
    CHECK(r.error().message.find("bytes a weights file of sizes 2-1 may hold") !=
          std::string::npos);
    for (const auto &path : {tiny, padded}) {
        std::filesystem::remove(path);
    }
}

TEST_CASE("mlp: version 2 files end in a checksum; whole tokens, a BOM, and version 1 still reads "
          "(#21)") {
    const pathfinder::mlp net{3, {2}, 4, 5};
    const std::string text = net.to_text();
    REQUIRE(text.rfind("pathfinder-mlp 2 float\n", 0) == 0);
    const std::size_t end_line = text.rfind("end fnv1a64 ");
    REQUIRE(end_line != std::string::npos);
    CHECK(text.size() - end_line == std::string{"end fnv1a64 "}.size() + 16 + 1);
    auto parse = [](const std::string &t) { return pathfinder::mlp::parse(t, "w.txt"); };
    REQUIRE(parse(text));
    CHECK(parse(text).value().same_parameters(net));
    // A byte-order mark, CRLF line ends: the same network.
    CHECK(parse("\xEF\xBB\xBF" + text).value().same_parameters(net));
    std::string crlf;
    for (const char c : text) {
        crlf += c == '\n' ? std::string{"\r\n"} : std::string(1, c);
    }
    CHECK(parse(crlf).value().same_parameters(net));
    // Cut inside the last number of the checksum, or anywhere before the end marker.
    for (std::size_t cut : {text.size() - 2, end_line - 3, end_line}) {
        INFO("cut at " << cut);
        CHECK_FALSE(parse(text.substr(0, cut)));
    }
    CHECK(parse(text.substr(0, end_line)).error().message ==
          "the file ends before its end marker 'end fnv1a64 HASH' (cut short?)");
    // A changed value: the checksum says so.
    std::string changed = text;
    const std::size_t value = changed.find('\n', changed.find("layer 1")) + 1;
    changed[value] = changed[value] == '1' ? '2' : '1';
    const auto mismatch = parse(changed);
    REQUIRE_FALSE(mismatch);
    CHECK(mismatch.error().message.rfind("checksum mismatch: the end marker says '", 0) == 0);
    // Garbage after a blank line, after the marker.
    CHECK(parse(text + "\ngarbage\n").error().message == "unexpected text after the end marker");
    // Whole tokens: text after a NUL inside a token is not ignored.
    const std::string nul{"pathfinder-mlp 1 float\nsizes 31\0junk 8 4\n", 40};
    CHECK(parse(nul).error().to_string() ==
          "w.txt:2: layer size '31\\x00junk' is not an integer in [1, 1048576]");
    std::string hex = "pathfinder-mlp 1 float\nsizes 2 1\nlayer 1\n0.5 0.25\n0x1p3\n";
    CHECK(parse(hex).error().to_string() ==
          "w.txt:5: layer 1 biases: '0x1p3' is not a finite number");
    std::string value_nul = "pathfinder-mlp 1 float\nsizes 2 1\nlayer 1\n0.5 0.25";
    value_nul += std::string{"\0"
                             "7",
                             2} +
                 "\n0\n";
    CHECK(parse(value_nul).error().to_string() ==
          "w.txt:4: layer 1 weight row 1: '0.25\\x007' is not a finite number");
    // Version 1 (no end marker), as the programs wrote it before: still read, garbage after a
    // blank line refused.
    const std::string old = "pathfinder-mlp 1 float\nsizes 2 1\nlayer 1\n0.5 0.25\n-1\n";
    const auto read_old = parse(old);
    REQUIRE(read_old);
    CHECK(read_old.value().weight(0)(0, 1) == 0.25f);
    CHECK(read_old.value().bias(0)(0) == -1.0f);
    CHECK(parse(old + "\nlayer 2\n").error().to_string() ==
          "w.txt:7: unexpected text after the last layer");
    const auto saved = weights_file("old.txt", old);
    CHECK(pathfinder::mlp::load(saved).same_parameters(read_old.value()));
    std::filesystem::remove(saved);
}
