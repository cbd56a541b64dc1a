// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DQN_DOUBLE_DQN_HPP
#define PATHFINDER_RL_DQN_DOUBLE_DQN_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "../../config/config.hpp"
#include "../../core/random.hpp"
#include "../fwd.hpp"
#include "q_network.hpp"
#include "replay_buffer.hpp"

namespace pathfinder {

/// Settings of a double_dqn learner.
struct double_dqn_config {
    double gamma{0.95};                  ///< Discount.
    std::size_t batch_size{64};          ///< Minibatch size.
    std::size_t replay_capacity{200000}; ///< Replay buffer capacity (transitions).
    std::uint64_t learning_starts{1000}; ///< Transitions stored before the first update.
    std::uint32_t train_period{1};       ///< Transitions per gradient update.
    /// Hard target update: the target network copies the online one every `target_period`
    /// updates (when tau is 0).
    std::uint32_t target_period{1000};
    double tau{0.0};       ///< Polyak rate: when > 0, target = tau online + (1 - tau) target.
    bool double_q{true};   ///< Double-DQN targets; false: the target network's own max.
    std::uint64_t seed{0}; ///< Minibatches are drawn from rng(seed).
};

/// The Double-DQN learner (van Hasselt et al. 2016) of a q_network: a uniform replay_buffer of
/// one-step transitions, and every train_period stored transitions after learning_starts one
/// update on a minibatch drawn uniformly with replacement, towards
///
///     y = r + gamma Q_target(o', argmax_a Q_online(o', a))
///
/// (plain DQN: max_a Q_target(o', a)), y = r for a transition that terminated (truncated ones
/// bootstrap). The target network is synchronised every target_period updates. The learner
/// holds the network by reference (it must outlive the learner) and the replay buffer, which is
/// allocated once at its full capacity, so storing and learning allocate nothing after the
/// first update.
class double_dqn {
  public:
    /// A learner of `network` (which must outlive it).
    double_dqn(q_network &network, double_dqn_config config = {})
        : network_{&network}, config_{config},
          replay_{config.replay_capacity, network.encoder().width()}, sampler_{config.seed} {
        PATHFINDER_ASSERT(config_.batch_size >= 1, "the batch size must be at least 1");
        PATHFINDER_ASSERT(config_.train_period >= 1, "train_period must be at least 1");
        PATHFINDER_ASSERT(config_.target_period >= 1, "target_period must be at least 1");
        const auto b = static_cast<Eigen::Index>(config_.batch_size);
        const auto w = static_cast<Eigen::Index>(replay_.width());
        batch_.resize(w, b);
        next_batch_.resize(w, b);
        slots_.resize(config_.batch_size);
        actions_.resize(config_.batch_size);
        next_actions_.resize(config_.batch_size);
        targets_.resize(1, b);
        discount_ = static_cast<float>(config_.gamma);
    }

    /// The settings.
    [[nodiscard]] const double_dqn_config &config() const noexcept { return config_; }
    /// The network it trains.
    [[nodiscard]] const q_network &network() const noexcept { return *network_; }
    /// The replay buffer.
    [[nodiscard]] const replay_buffer &replay() const noexcept { return replay_; }
    /// Transitions stored.
    [[nodiscard]] std::uint64_t transitions() const noexcept { return stored_; }
    /// Gradient updates made.
    [[nodiscard]] std::uint64_t updates() const noexcept { return updates_; }
    /// Bytes of the minibatch buffers.
    [[nodiscard]] std::size_t workspace_bytes() const noexcept {
        return static_cast<std::size_t>(batch_.size() + next_batch_.size() + targets_.size()) *
                   sizeof(float) +
               (slots_.capacity() + actions_.capacity()) * sizeof(std::size_t) +
               next_actions_.capacity() * sizeof(Eigen::Index);
    }

    /// Stores one transition and, when due, makes one update; returns its loss, or -1 when none
    /// was made. `terminated`: the step entered a terminal state (no bootstrap). Allocates
    /// nothing after the first update.
    float observe(const float *observation, std::uint32_t action, float reward,
                  const float *next_observation, bool terminated) {
        replay_.push(observation, action, reward, next_observation, terminated);
        ++stored_;
        if (stored_ >= config_.learning_starts && stored_ % config_.train_period == 0) {
            return learn();
        }
        return -1.0f;
    }

    /// One update on a minibatch of batch_size uniform draws (sampler rng::uniform_below) from
    /// the replay buffer; returns the Huber loss before it. Precondition: the buffer is not
    /// empty.
    float learn() {
        const std::size_t n = config_.batch_size;
        replay_.sample(n, sampler_, slots_.data());
        const auto w = static_cast<Eigen::Index>(replay_.width());
        for (std::size_t b = 0; b < n; ++b) {
            const auto col = static_cast<Eigen::Index>(b);
            batch_.col(col) = Eigen::Map<const Eigen::VectorXf>{replay_.observation(slots_[b]), w};
            next_batch_.col(col) =
                Eigen::Map<const Eigen::VectorXf>{replay_.next_observation(slots_[b]), w};
            actions_[b] = replay_.action(slots_[b]);
        }
        if (config_.double_q) {
            const mlp::matrix &q_next_online = network_->forward(next_batch_);
            for (std::size_t b = 0; b < n; ++b) {
                Eigen::Index best = 0;
                q_next_online.col(static_cast<Eigen::Index>(b)).maxCoeff(&best);
                next_actions_[b] = best;
            }
        }
        const mlp::matrix &q_next = network_->forward_target(next_batch_);
        for (std::size_t b = 0; b < n; ++b) {
            const auto col = static_cast<Eigen::Index>(b);
            float bootstrap = 0.0f;
            if (!replay_.terminated(slots_[b])) {
                bootstrap =
                    config_.double_q ? q_next(next_actions_[b], col) : q_next.col(col).maxCoeff();
            }
            targets_(0, col) = replay_.reward(slots_[b]) + discount_ * bootstrap;
        }
        const float loss = network_->train(batch_, actions_.data(), targets_);
        ++updates_;
        if (config_.tau > 0.0) {
            network_->blend_target(static_cast<float>(config_.tau));
        } else if (updates_ % config_.target_period == 0) {
            network_->sync_target();
        }
        return loss;
    }

  private:
    q_network *network_;
    double_dqn_config config_;
    replay_buffer replay_;
    rng sampler_;
    std::uint64_t stored_{0};
    std::uint64_t updates_{0};
    float discount_{0.0f};
    mlp::matrix batch_{}, next_batch_{}, targets_{};
    std::vector<std::size_t> slots_{};
    std::vector<std::size_t> actions_{};
    std::vector<Eigen::Index> next_actions_{};
};

/// What a q_network with its double_dqn learner will hold, by part, computed before they are
/// built (in doubles, so no setting overflows it): the online and target networks with their
/// gradients, Adam's two moments, the replay buffer at full capacity, and the pass and
/// minibatch buffers. An upper bound, to check a memory budget against before allocating.
struct dqn_cost {
    double networks{0.0};  ///< Parameters and gradients of the online and target networks.
    double optimiser{0.0}; ///< Adam's moments.
    double replay{0.0};    ///< Replay storage.
    double workspace{0.0}; ///< Minibatch and pass buffers.

    /// All parts together.
    [[nodiscard]] constexpr double total() const noexcept {
        return networks + optimiser + replay + workspace;
    }
};

/// The cost of a q_network of `hidden` sizes over `encoder` with a double_dqn of `config`; with
/// conv_filters > 0, of one with a convolutional front of that many filters of side
/// conv_kernel (q_network_config::conv_filters).
[[nodiscard]] inline dqn_cost estimate_dqn_cost(const observation_encoder &encoder,
                                                const std::vector<std::size_t> &hidden,
                                                const double_dqn_config &config,
                                                std::int32_t conv_kernel = 0,
                                                std::int32_t conv_filters = 0) {
    const bool front = conv_filters > 0;
    std::vector<std::size_t> sizes{front ? conv_front::outputs_for(encoder, conv_filters)
                                         : encoder.width()};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(q_network::actions);
    const double f = sizeof(float);
    const double kernel = front ? mlp::bytes_for({conv_front::patch_size(encoder, conv_kernel),
                                                  static_cast<std::size_t>(conv_filters)})
                                : 0.0;
    const double net = mlp::bytes_for(sizes) + kernel; // parameters and gradients
    const double width = static_cast<double>(encoder.width());
    dqn_cost cost;
    cost.networks = 2.0 * net;
    cost.optimiser = net;
    cost.replay = replay_buffer::bytes_for(static_cast<double>(config.replay_capacity), width);
    // The passes keep z, a and delta of every layer for a batch, in the online and the target
    // network, plus the minibatch's observations, targets and indices; a front adds its
    // buffers in both networks and the head's input gradient.
    double units = 0.0;
    for (const std::size_t n : sizes) {
        units += static_cast<double>(n);
    }
    const double batch = static_cast<double>(config.batch_size);
    cost.workspace = (2.0 * 3.0 * units + 2.0 * width + 4.0 * q_network::actions) * batch * f +
                     batch * 3.0 * sizeof(std::size_t);
    if (front) {
        cost.workspace +=
            2.0 * conv_front::workspace_bytes_for(encoder, conv_kernel, conv_filters, batch) +
            static_cast<double>(sizes[0]) * batch * f;
    }
    return cost;
}

} // namespace pathfinder

#endif
