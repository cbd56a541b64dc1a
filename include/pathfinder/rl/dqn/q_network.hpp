// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DQN_Q_NETWORK_HPP
#define PATHFINDER_RL_DQN_Q_NETWORK_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "../../config/config.hpp"
#include "../../core/atomic_file.hpp"
#include "../../core/error.hpp"
#include "../../core/random.hpp"
#include "../environment.hpp"
#include "../fwd.hpp"
#include "../mlp.hpp"
#include "conv_front.hpp"
#include "encoder.hpp"

namespace pathfinder {

/// Settings of a q_network.
struct q_network_config {
    std::vector<std::size_t> hidden{default_hidden_sizes}; ///< Hidden layer sizes (ReLU).
    adam_config optimiser{5e-4};                           ///< Adam; learning rate 5e-4.
    float huber_delta{1.0f};                               ///< Huber loss threshold.
    float max_gradient_norm{10.0f}; ///< Global gradient-norm clip; <= 0: off.
    std::uint64_t seed{0};          ///< The online network is initialised from this seed.
    /// Filters of a convolutional front (conv_front) between the observation and the MLP; 0:
    /// none, the MLP sees the observation. Its kernel is initialised from derive_seed(seed, 1).
    std::int32_t conv_filters{0};
    std::int32_t conv_kernel{3}; ///< The front's kernel side (odd), when conv_filters > 0.
};

/// What a Q-network's weights file names in its header: the observation encoder and, for a
/// network with a convolutional front, its kernel side and filters (`visits 9 conv 3 8`).
struct q_network_tag {
    observation_encoder encoder{}; ///< The observation encoder.
    std::int32_t conv_kernel{0};   ///< The front's kernel side; 0: no front.
    std::int32_t conv_filters{0};  ///< The front's filters; 0: no front.

    /// The tag: `NAME K`, followed by ` conv KERNEL FILTERS` for a front.
    [[nodiscard]] std::string text() const {
        std::string tag = encoder.tag();
        if (conv_filters > 0) {
            tag += " conv " + std::to_string(conv_kernel) + ' ' + std::to_string(conv_filters);
        }
        return tag;
    }

    /// The tag `text` names, or nothing when it names no valid encoder and front.
    [[nodiscard]] static std::optional<q_network_tag> parse(std::string_view text) {
        const std::size_t conv = text.find(" conv ");
        q_network_tag tag;
        const auto encoder = observation_encoder::from_tag(text.substr(0, conv));
        if (!encoder) { return std::nullopt; }
        tag.encoder = *encoder;
        if (conv == std::string_view::npos) { return tag; }
        // Two numbers of one to three digits, one space between them.
        const std::string_view rest = text.substr(conv + 6);
        const std::size_t space = rest.find(' ');
        if (space == std::string_view::npos) { return std::nullopt; }
        const auto number = [](std::string_view digits) -> std::int32_t {
            if (digits.empty() || digits.size() > 3) { return -1; }
            std::int32_t n = 0;
            for (const char c : digits) {
                if (c < '0' || c > '9') { return -1; }
                n = 10 * n + (c - '0');
            }
            return n;
        };
        const std::int32_t numbers[2] = {number(rest.substr(0, space)),
                                         number(rest.substr(space + 1))};
        if (!conv_front::valid(tag.encoder, numbers[0], numbers[1])) { return std::nullopt; }
        tag.conv_kernel = numbers[0];
        tag.conv_filters = numbers[1];
        return tag;
    }
};

/// A Q-network over the observations of one encoder, with 4 outputs (one per action): the
/// online basic_mlp, the target network it is copied to (sync_target), and Adam on the Huber
/// loss of the chosen actions' values (train). With config.conv_filters > 0 a convolutional
/// front (conv_front, with its own target copy and Adam moments) turns the observation's planes
/// into the MLP's inputs, and both are trained as one network (one gradient-norm clip over
/// both). Saved with its tag (q_network_tag: the encoder, and the front) in the weights file's
/// header, and loaded only by a reader that expects that encoder. Single-threaded and
/// deterministic.
class q_network {
  public:
    /// Number of actions (outputs).
    static constexpr std::uint32_t actions = action::count;

    /// A network for observations of `encoder`, initialised from config.seed. Precondition:
    /// config.conv_filters is 0 or conv_front::valid(encoder, conv_kernel, conv_filters).
    explicit q_network(observation_encoder encoder, q_network_config config = {})
        : encoder_{encoder}, config_{std::move(config)}, front_{make_front(encoder_, config_)},
          front_target_{front_}, online_{front_ ? front_->outputs() : encoder.width(),
                                         config_.hidden, actions, config_.seed},
          target_{online_}, optimiser_{online_, config_.optimiser} {
        finish();
    }
    /// A network with the weights of `net` (online and target), for observations of `encoder`.
    /// Precondition: net has encoder.width() inputs and 4 outputs.
    q_network(observation_encoder encoder, const mlp &net, q_network_config config = {})
        : encoder_{encoder}, config_{std::move(config)}, online_{net}, target_{net},
          optimiser_{online_, config_.optimiser} {
        PATHFINDER_ASSERT(net.inputs() == encoder.width() && net.outputs() == actions,
                          "the network does not fit the encoder");
        config_.conv_filters = 0;
        finish();
    }
    /// A network with a convolutional front of `kernel`'s weights (side `kernel_size`) and the
    /// head `head`, for observations of `encoder`. Precondition: they fit (see
    /// q_network_mismatch).
    q_network(observation_encoder encoder, std::int32_t kernel_size, const mlp &kernel,
              const mlp &head, q_network_config config = {})
        : encoder_{encoder}, config_{std::move(config)}, front_{conv_front{encoder, kernel_size,
                                                                           kernel}},
          front_target_{front_}, online_{head}, target_{head}, optimiser_{online_,
                                                                          config_.optimiser} {
        PATHFINDER_ASSERT(head.inputs() == front_->outputs() && head.outputs() == actions,
                          "the head does not fit the front");
        config_.conv_kernel = kernel_size;
        config_.conv_filters = front_->filters();
        finish();
    }

    /// The encoder of the inputs.
    [[nodiscard]] const observation_encoder &encoder() const noexcept { return encoder_; }
    /// What the weights file's header names: the encoder and the front, if any.
    [[nodiscard]] q_network_tag tag() const noexcept {
        return front_ ? q_network_tag{encoder_, front_->kernel_size(), front_->filters()}
                      : q_network_tag{encoder_, 0, 0};
    }
    /// The settings.
    [[nodiscard]] const q_network_config &config() const noexcept { return config_; }
    /// The online network (the MLP head, after the front when there is one).
    [[nodiscard]] const mlp &online() const noexcept { return online_; }
    /// The target network (the head).
    [[nodiscard]] const mlp &target() const noexcept { return target_; }
    /// The online convolutional front, or null when there is none.
    [[nodiscard]] const conv_front *front() const noexcept { return front_ ? &*front_ : nullptr; }
    /// The optimiser (of the head).
    [[nodiscard]] const adam &optimiser() const noexcept { return optimiser_; }

    /// Q-values of one observation into `q` (4 floats), from the online network.
    void q_values(const float *observation, float *q) const {
        if (front_) {
            front_->predict(observation, features_.data());
            online_.predict(features_.data(), q, scratch_);
        } else {
            online_.predict(observation, q, scratch_);
        }
    }
    /// As a Q source of the policies (see greedy_q_policy): the environment is not read.
    template<typename Environment>
    void q_values(const Environment &, const float *observation, float *q) const {
        q_values(observation, q);
    }
    /// The online network's Q-values of a batch (one observation a column).
    const mlp::matrix &forward(const mlp::matrix &batch) {
        return front_ ? online_.forward(front_->forward(batch)) : online_.forward(batch);
    }
    /// The target network's Q-values of a batch.
    const mlp::matrix &forward_target(const mlp::matrix &batch) {
        return front_target_ ? target_.forward(front_target_->forward(batch))
                             : target_.forward(batch);
    }

    /// One Adam step on the Huber loss between the online Q-values of the batch's chosen
    /// actions, Q(o_b, actions[b]), and `targets` (1 x B): forward, loss, backward, global norm
    /// clip, step. Returns the loss before the step. Allocates nothing after the first call with
    /// a batch of this size.
    float train(const mlp::matrix &batch, const std::size_t *actions_taken,
                const mlp::matrix &targets) {
        const auto n = batch.cols();
        const mlp::matrix &q = forward(batch);
        chosen_.resize(1, n);
        for (Eigen::Index b = 0; b < n; ++b) {
            chosen_(0, b) = q(static_cast<Eigen::Index>(actions_taken[b]), b);
        }
        const float loss = huber_loss(chosen_, targets, config_.huber_delta, chosen_grad_);
        grad_.setZero(actions, n);
        for (Eigen::Index b = 0; b < n; ++b) {
            grad_(static_cast<Eigen::Index>(actions_taken[b]), b) = chosen_grad_(0, b);
        }
        online_.backward(grad_, front_.has_value());
        if (!front_) {
            online_.clip_gradients(config_.max_gradient_norm);
            optimiser_.step(online_);
            return loss;
        }
        front_->backward(online_.input_gradient());
        // One clip over the head and the front, as clip_grad_norm_ over all parameters.
        mlp &kernel = front_->kernel();
        const float head_norm = online_.gradient_norm(), kernel_norm = kernel.gradient_norm();
        const float norm = std::sqrt(head_norm * head_norm + kernel_norm * kernel_norm);
        if (config_.max_gradient_norm > 0.0f && norm > config_.max_gradient_norm) {
            const float scale = config_.max_gradient_norm / (norm + 1e-6f);
            online_.scale_gradients(scale);
            kernel.scale_gradients(scale);
        }
        optimiser_.step(online_);
        front_optimiser_.step(kernel);
        return loss;
    }

    /// Copies the online weights into the target network (a hard update).
    void sync_target() noexcept {
        target_.copy_parameters(online_);
        if (front_) { front_target_->kernel().copy_parameters(front_->kernel()); }
    }
    /// Polyak update: target = tau online + (1 - tau) target.
    void blend_target(float tau) noexcept {
        target_.blend_parameters(online_, tau);
        if (front_) { front_target_->kernel().blend_parameters(front_->kernel(), tau); }
    }
    /// Replaces the online and target weights by `net`'s. Precondition: the same sizes, and no
    /// front.
    void set_weights(const mlp &net) {
        PATHFINDER_ASSERT(net.sizes() == online_.sizes() && !front_, "network of the wrong shape");
        online_.copy_parameters(net);
        target_.copy_parameters(net);
    }

    /// Bytes of the parameters of the online and target networks (and their gradients).
    [[nodiscard]] std::size_t parameter_bytes() const noexcept {
        return online_.parameter_bytes() + target_.parameter_bytes() +
               (front_ ? 2 * front_->kernel().parameter_bytes() : 0);
    }
    /// Bytes of the pass buffers.
    [[nodiscard]] std::size_t workspace_bytes() const noexcept {
        return online_.workspace_bytes() + target_.workspace_bytes() +
               (front_ ? front_->workspace_bytes() + front_target_->workspace_bytes() +
                             front_->kernel().workspace_bytes()
                       : 0);
    }
    /// Bytes of Adam's moments (head and front).
    [[nodiscard]] std::size_t optimiser_bytes() const noexcept {
        return optimiser_.bytes() + front_optimiser_.bytes();
    }

    /// The weights file's text: the online network with the tag in its header (format version
    /// 3); with a front, the front's kernel first, then the head, each a network text of its
    /// own with the same tag (see try_load_q_network).
    [[nodiscard]] std::string to_text() const {
        return front_ ? front_->kernel().to_text() + online_.to_text() : online_.to_text();
    }
    /// Saves to_text() atomically; throws std::runtime_error naming the file.
    void save(const std::filesystem::path &path) const { write_file_atomically(path, to_text()); }

  private:
    [[nodiscard]] static std::optional<conv_front> make_front(const observation_encoder &encoder,
                                                              const q_network_config &config) {
        if (config.conv_filters <= 0) { return std::nullopt; }
        PATHFINDER_ASSERT(conv_front::valid(encoder, config.conv_kernel, config.conv_filters),
                          "not a valid convolutional front for the encoder");
        return conv_front{encoder, config.conv_kernel, config.conv_filters,
                          derive_seed(config.seed, 1)};
    }
    void finish() {
        const std::string tag_text = tag().text();
        online_.set_input_tag(tag_text);
        if (front_) {
            front_->kernel().set_input_tag(tag_text);
            front_target_ = front_;
            front_optimiser_ = adam{front_->kernel(), config_.optimiser};
            features_.resize(front_->outputs());
        }
    }

    observation_encoder encoder_;
    q_network_config config_;
    std::optional<conv_front> front_{};
    std::optional<conv_front> front_target_{};
    mlp online_;
    mlp target_;
    adam optimiser_;
    adam front_optimiser_{};
    mlp::matrix grad_{}, chosen_{}, chosen_grad_{};
    mutable std::vector<mlp::vector> scratch_{};
    mutable std::vector<float> features_{};
};

namespace detail {

/// True when the file at `path` begins as a weights file whose header names a convolutional
/// front (`inputs NAME K conv ...` on line 2): then it holds two network texts. Reads at most
/// the first 64 KiB; an unreadable file is false (the mlp reader reports it).
[[nodiscard]] inline bool names_conv_front(const std::filesystem::path &path) {
    auto in = open_input(path);
    if (!in) { return false; }
    std::string head(mlp_header_bytes, '\0');
    in.value().read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.value().gcount()));
    const std::size_t first = head.find('\n');
    if (first == std::string::npos) { return false; }
    const std::size_t second = head.find('\n', first + 1);
    const std::string_view line = std::string_view{head}.substr(
        first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
    return line.substr(0, 7) == "inputs " && line.find(" conv ") != std::string_view::npos;
}

} // namespace detail

/// The networks of a Q-network's weights file: what its header names, the front's kernel (an
/// empty network when there is no front) and the MLP head.
struct q_network_weights {
    q_network_tag tag{}; ///< The encoder and the front.
    mlp kernel{};        ///< The convolutional front's kernel, or an empty network.
    mlp head{};          ///< The MLP (the whole network when there is no front).

    /// A q_network with these weights (online and target).
    [[nodiscard]] std::unique_ptr<q_network> make(q_network_config config = {}) const {
        if (tag.conv_filters > 0) {
            return std::make_unique<q_network>(tag.encoder, tag.conv_kernel, kernel, head,
                                               std::move(config));
        }
        return std::make_unique<q_network>(tag.encoder, head, std::move(config));
    }
};

/// Why networks read from a weights file cannot be a Q-network, or nothing when they can: a
/// file of format 1 or 2 (no encoder named), an unknown encoder or front in the tag, another
/// encoder than `expected` (when given), a front named but not held (or held but not named), or
/// a kernel or head that does not fit the tag (`kernel` null: the file held one network).
[[nodiscard]] inline std::optional<std::string>
q_network_mismatch(const mlp *kernel, const mlp &head,
                   const std::optional<observation_encoder> &expected = {}) {
    if (head.input_tag().empty()) {
        return std::string{"the weights name no observation encoder (format 1 or 2); retrain "
                           "with pathfinder_dqn train (format 3)"};
    }
    const auto tag = q_network_tag::parse(head.input_tag());
    if (!tag) {
        return "the weights' encoder " + quote_token(head.input_tag().substr(0, 60)) +
               " is not one of standard, visits or lookahead with an odd window in [1, 63] (at "
               "least 3 for lookahead), optionally followed by 'conv K F' (an odd kernel K in [1, "
               "9] no wider than the window, F filters in [1, 256])";
    }
    const observation_encoder &encoder = tag->encoder;
    if (expected && encoder != *expected) {
        return "the weights are for encoder '" + encoder.tag() + "' where '" + expected->tag() +
               "' was expected";
    }
    const bool has_front = tag->conv_filters > 0;
    if (has_front && !kernel) {
        return "the header names a convolutional front ('" + tag->text() +
               "') but the file holds one network, not the front's kernel and the head";
    }
    if (has_front && kernel->input_tag() != head.input_tag()) {
        return "the front's kernel is tagged " + quote_token(kernel->input_tag().substr(0, 60)) +
               " and the head " + quote_token(head.input_tag().substr(0, 60)) +
               " (they must name the same encoder and front)";
    }
    if (has_front && !conv_front::fits(encoder, tag->conv_kernel, kernel->sizes())) {
        return "a kernel of sizes " + mlp::shape_text(kernel->sizes()) + " is not the front '" +
               tag->text() + "' (" +
               std::to_string(conv_front::patch_size(encoder, tag->conv_kernel)) + " inputs, " +
               std::to_string(tag->conv_filters) + " filters)";
    }
    const std::size_t inputs =
        has_front ? conv_front::outputs_for(encoder, tag->conv_filters) : encoder.width();
    if (head.inputs() != inputs || head.outputs() != q_network::actions) {
        return "a network of sizes " + mlp::shape_text(head.sizes()) + " does not fit " +
               (has_front ? "front '" : "encoder '") + tag->text() + "' (" +
               std::to_string(inputs) + " inputs, " + std::to_string(q_network::actions) +
               " outputs)";
    }
    return std::nullopt;
}

namespace detail {

/// `weights` checked with q_network_mismatch, their tag filled in; a mismatch is reported at
/// the header's `inputs` line (line 2), which names what the file does not hold.
[[nodiscard]] inline parse_result<q_network_weights>
checked_q_network_weights(const std::string &file, q_network_weights weights,
                          const std::optional<observation_encoder> &expected) {
    const bool two = weights.kernel.layers() > 0;
    if (auto why = q_network_mismatch(two ? &weights.kernel : nullptr, weights.head, expected)) {
        return parse_failure{file, weights.head.input_tag().empty() ? 1u : 2u, 0, std::move(*why)};
    }
    weights.tag = *q_network_tag::parse(weights.head.input_tag());
    return weights;
}

} // namespace detail

/// Reads a Q-network's weights from `path` without throwing, and checks them with
/// q_network_mismatch against `expected`. A file is one network text (the mlp reader, format 3,
/// checked against `limits`) or, for a network with a convolutional front, two: the front's
/// kernel, then the head, each with its own end marker and the same tag. A failure names the
/// file, the line and the reason (`w.txt:2: the weights are for encoder 'visits 9' where
/// 'lookahead 9' was expected`).
[[nodiscard]] inline parse_result<q_network_weights>
try_load_q_network(const std::filesystem::path &path,
                   const std::optional<observation_encoder> &expected = {},
                   const mlp_read_limits &limits = {}) {
    const std::string file = path.string();
    q_network_weights weights;
    if (!detail::names_conv_front(path)) {
        auto loaded = mlp::try_load(path, {}, limits);
        if (!loaded) { return loaded.error(); }
        weights.head = std::move(loaded).value();
    } else {
        // The kernel's text ends with its end marker's line, where the head's begins.
        auto text = read_file_capped(path, limits.max_bytes, "weights file");
        if (!text) { return text.error(); }
        const std::string_view all{text.value()};
        const std::size_t marker = all.find("\nend fnv1a64 ");
        const std::size_t end =
            marker == std::string_view::npos ? marker : all.find('\n', marker + 1);
        const std::size_t split = end == std::string_view::npos ? all.size() : end + 1;
        const std::size_t head_line =
            1 + static_cast<std::size_t>(std::count(
                    all.begin(), all.begin() + static_cast<std::ptrdiff_t>(split), '\n'));
        auto kernel = mlp::parse(all.substr(0, split), file, {}, limits);
        if (!kernel) { return kernel.error(); }
        if (all.find_first_not_of(" \t\r\n", split) == std::string_view::npos) {
            // One network that names a front: q_network_mismatch says so.
            weights.head = std::move(kernel).value();
            return detail::checked_q_network_weights(file, std::move(weights), expected);
        }
        auto head = mlp::parse(all.substr(split), file, {}, limits);
        if (!head) {
            parse_failure failure = head.error();
            if (failure.line > 0) { failure.line += head_line - 1; }
            return failure;
        }
        weights.kernel = std::move(kernel).value();
        weights.head = std::move(head).value();
    }
    return detail::checked_q_network_weights(file, std::move(weights), expected);
}

} // namespace pathfinder

#endif
