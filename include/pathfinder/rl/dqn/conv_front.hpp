// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_DQN_CONV_FRONT_HPP
#define PATHFINDER_RL_DQN_CONV_FRONT_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "../../config/config.hpp"
#include "../fwd.hpp"
#include "../mlp.hpp"
#include "encoder.hpp"

namespace pathfinder {

/// Largest kernel side a conv_front accepts.
inline constexpr std::int32_t max_conv_kernel = 9;
/// Most filters a conv_front accepts.
inline constexpr std::int32_t max_conv_filters = 256;

/// The start of each k x k plane in an observation of `encoder`, in channel order: wall, hazard
/// and goal at 0, k^2 and 2 k^2, then (visits, lookahead) the visit plane after the four goal
/// floats, at 3 k^2 + 4. The other floats (goal offset and direction, lookahead values) are not
/// planes.
[[nodiscard]] inline std::vector<std::size_t> plane_offsets(const observation_encoder &encoder) {
    const auto plane =
        static_cast<std::size_t>(encoder.window()) * static_cast<std::size_t>(encoder.window());
    std::vector<std::size_t> offsets{0, plane, 2 * plane};
    if (has_visit_plane(encoder.layout())) { offsets.push_back(3 * plane + 4); }
    return offsets;
}

/// A convolutional front end for a Q-network: one K x K convolution with F filters and ReLU
/// over the C planes of an encoder's observation (stride 1, zero padding, so each filter gives a
/// k x k map), its F k^2 outputs followed by the observation's other floats unchanged, as the
/// input of the MLP head. Computed as im2col and one matrix product: the patches of a batch are
/// gathered into a (C K^2) x (k^2 B) matrix, and the kernel, an F x (C K^2) weight matrix with F
/// biases, multiplies it. The kernel is held as a one-layer basic_mlp of sizes {C K^2, F}, so
/// it is saved, loaded, copied, blended and stepped by Adam as any network.
///
/// Features of sample b: the value of filter f at window position p = (y, x) at index p F + f,
/// then the non-plane floats in their order. The front computes no gradient for its inputs (it
/// is the first layer). Buffers keep their size between passes of one batch size.
template<typename Scalar>
class basic_conv_front {
  public:
    /// The kernel's network type.
    using network_type = basic_mlp<Scalar>;
    /// Column-major dynamic matrix of Scalar.
    using matrix = typename network_type::matrix;

    /// An empty front (no kernel).
    basic_conv_front() = default;

    /// A front over observations of `encoder` with a `kernel` x `kernel` convolution of
    /// `filters` filters, initialised as nn.Linear over a patch from `seed`. Precondition:
    /// valid(encoder, kernel, filters).
    basic_conv_front(const observation_encoder &encoder, std::int32_t kernel, std::int32_t filters,
                     std::uint64_t seed)
        : basic_conv_front{
              encoder, kernel,
              network_type{{patch_size(encoder, kernel), static_cast<std::size_t>(filters)},
                           seed}} {}

    /// A front whose kernel is `weights` (sizes {C K^2, F}). Precondition: fits(encoder, kernel,
    /// weights.sizes()).
    basic_conv_front(const observation_encoder &encoder, std::int32_t kernel, network_type weights)
        : encoder_{encoder}, kernel_size_{kernel}, kernel_{std::move(weights)} {
        PATHFINDER_ASSERT(fits(encoder, kernel, kernel_.sizes()),
                          "the kernel does not fit the encoder");
        build_tables();
    }

    /// True when a front of `kernel` and `filters` suits `encoder`: the kernel odd, in [1,
    /// max_conv_kernel] and no wider than the window, filters in [1, max_conv_filters].
    [[nodiscard]] static constexpr bool valid(const observation_encoder &encoder,
                                              std::int32_t kernel, std::int32_t filters) noexcept {
        return kernel >= 1 && kernel % 2 == 1 && kernel <= max_conv_kernel &&
               kernel <= encoder.window() && filters >= 1 && filters <= max_conv_filters;
    }
    /// True when a kernel network of `sizes` is one of a valid front over `encoder`.
    [[nodiscard]] static bool fits(const observation_encoder &encoder, std::int32_t kernel,
                                   const std::vector<std::size_t> &sizes) {
        return sizes.size() == 2 && sizes[1] <= static_cast<std::size_t>(max_conv_filters) &&
               valid(encoder, kernel, static_cast<std::int32_t>(sizes[1])) &&
               sizes[0] == patch_size(encoder, kernel);
    }
    /// Floats in one patch: C K^2.
    [[nodiscard]] static std::size_t patch_size(const observation_encoder &encoder,
                                                std::int32_t kernel) {
        return plane_offsets(encoder).size() * static_cast<std::size_t>(kernel) *
               static_cast<std::size_t>(kernel);
    }
    /// Features a front of `filters` gives over `encoder`: F k^2 plus the non-plane floats.
    [[nodiscard]] static std::size_t outputs_for(const observation_encoder &encoder,
                                                 std::int32_t filters) {
        const auto plane =
            static_cast<std::size_t>(encoder.window()) * static_cast<std::size_t>(encoder.window());
        return static_cast<std::size_t>(filters) * plane + encoder.width() -
               plane_offsets(encoder).size() * plane;
    }

    /// The encoder of the inputs.
    [[nodiscard]] const observation_encoder &encoder() const noexcept { return encoder_; }
    /// The kernel side K.
    [[nodiscard]] std::int32_t kernel_size() const noexcept { return kernel_size_; }
    /// The filter count F.
    [[nodiscard]] std::int32_t filters() const noexcept {
        return static_cast<std::int32_t>(kernel_.outputs());
    }
    /// Input width (the encoder's).
    [[nodiscard]] std::size_t inputs() const noexcept { return encoder_.width(); }
    /// Output width: F k^2 plus the non-plane floats.
    [[nodiscard]] std::size_t outputs() const { return outputs_for(encoder_, filters()); }
    /// The kernel: weights F x (C K^2), one bias a filter, with their gradients.
    [[nodiscard]] network_type &kernel() noexcept { return kernel_; }
    /// The kernel.
    [[nodiscard]] const network_type &kernel() const noexcept { return kernel_; }
    /// Bytes of the pass buffers at the current batch size.
    [[nodiscard]] std::size_t workspace_bytes() const noexcept {
        return static_cast<std::size_t>(columns_.size() + pre_activation_.size() +
                                        features_.size() + delta_.size()) *
               sizeof(Scalar);
    }
    /// Bytes of the pass buffers for a batch of `batch` samples (an upper bound of
    /// workspace_bytes, before the front is built).
    [[nodiscard]] static double workspace_bytes_for(const observation_encoder &encoder,
                                                    std::int32_t kernel, std::int32_t filters,
                                                    double batch) {
        const double positions = static_cast<double>(encoder.window()) * encoder.window();
        const double patch = static_cast<double>(patch_size(encoder, kernel));
        return (patch * positions + 2.0 * filters * positions +
                static_cast<double>(outputs_for(encoder, filters))) *
               batch * sizeof(Scalar);
    }

    /// Forward pass of a batch `x` (inputs x B): keeps what backward needs and returns the
    /// features (outputs x B), valid until the next pass.
    const matrix &forward(const matrix &x) {
        PATHFINDER_ASSERT(static_cast<std::size_t>(x.rows()) == inputs(),
                          "batch has the wrong width");
        const Eigen::Index batch = x.cols();
        const auto positions = static_cast<Eigen::Index>(positions_);
        const auto patch = static_cast<Eigen::Index>(kernel_.inputs());
        columns_.resize(patch, positions * batch);
        padded_.resize(static_cast<Eigen::Index>(inputs()) + 1);
        padded_(padded_.size() - 1) = Scalar{0};
        for (Eigen::Index b = 0; b < batch; ++b) {
            padded_.head(x.rows()) = x.col(b);
            gather(padded_.data(), columns_.data() + b * positions * patch);
        }
        pre_activation_.noalias() = kernel_.weight(0) * columns_;
        pre_activation_.colwise() += kernel_.bias(0);
        features_.resize(static_cast<Eigen::Index>(outputs()), batch);
        const Eigen::Index mapped = pre_activation_.rows() * positions;
        for (Eigen::Index b = 0; b < batch; ++b) {
            // Sample b's positions are contiguous columns, so its F k^2 values are too.
            features_.col(b).head(mapped) =
                Eigen::Map<const typename network_type::vector>{pre_activation_.data() + b * mapped,
                                                                mapped}
                    .cwiseMax(Scalar{0});
            for (std::size_t e = 0; e < passthrough_.size(); ++e) {
                features_(mapped + static_cast<Eigen::Index>(e), b) =
                    x(static_cast<Eigen::Index>(passthrough_[e]), b);
            }
        }
        return features_;
    }

    /// Backward pass after `forward`: `grad_features` is dLoss/d(features) (outputs x B, the
    /// same B); overwrites the kernel's gradients.
    template<typename Derived>
    void backward(const Eigen::MatrixBase<Derived> &grad_features) {
        PATHFINDER_ASSERT(grad_features.rows() == features_.rows() &&
                              grad_features.cols() == features_.cols(),
                          "feature gradient has the wrong shape");
        const Eigen::Index mapped = pre_activation_.rows() * static_cast<Eigen::Index>(positions_);
        delta_.resize(pre_activation_.rows(), pre_activation_.cols());
        for (Eigen::Index b = 0; b < grad_features.cols(); ++b) {
            Eigen::Map<typename network_type::vector>{delta_.data() + b * mapped, mapped} =
                grad_features.col(b).head(mapped);
        }
        delta_.array() *= (pre_activation_.array() > Scalar{0}).template cast<Scalar>();
        kernel_.weight_gradient(0).noalias() = delta_ * columns_.transpose();
        kernel_.bias_gradient(0).noalias() = delta_.rowwise().sum();
    }

    /// The features of one sample `x` (inputs() values) into `out` (outputs() values), without
    /// touching the batch buffers of forward and backward.
    void predict(const Scalar *x, Scalar *out) const {
        const auto positions = static_cast<Eigen::Index>(positions_);
        one_padded_.resize(static_cast<Eigen::Index>(inputs()) + 1);
        one_padded_.head(one_padded_.size() - 1) =
            Eigen::Map<const typename network_type::vector>{x, one_padded_.size() - 1};
        one_padded_(one_padded_.size() - 1) = Scalar{0};
        one_columns_.resize(static_cast<Eigen::Index>(kernel_.inputs()), positions);
        gather(one_padded_.data(), one_columns_.data());
        one_pre_activation_.noalias() = kernel_.weight(0) * one_columns_;
        one_pre_activation_.colwise() += kernel_.bias(0);
        const Eigen::Index mapped = one_pre_activation_.size();
        Eigen::Map<typename network_type::vector>{out, mapped} =
            Eigen::Map<const typename network_type::vector>{one_pre_activation_.data(), mapped}
                .cwiseMax(Scalar{0});
        for (std::size_t e = 0; e < passthrough_.size(); ++e) {
            out[static_cast<std::size_t>(mapped) + e] = x[passthrough_[e]];
        }
    }

  private:
    /// The patches of one sample (`padded`: its inputs and a trailing 0) into `out`, one
    /// column of C K^2 values a window position.
    void gather(const Scalar *padded, Scalar *out) const noexcept {
        for (std::size_t i = 0; i < source_.size(); ++i) {
            out[i] = padded[source_[i]];
        }
    }

    /// source_[p C K^2 + q]: the input index that patch row q of position p reads, or inputs()
    /// (the trailing 0) where the kernel reaches beyond the window; passthrough_: the
    /// non-plane inputs.
    void build_tables() {
        const std::int32_t k = encoder_.window();
        const std::int32_t r = kernel_size_ / 2;
        const std::vector<std::size_t> planes = plane_offsets(encoder_);
        positions_ = static_cast<std::size_t>(k) * static_cast<std::size_t>(k);
        source_.clear();
        for (std::int32_t y = 0; y < k; ++y) {
            for (std::int32_t x = 0; x < k; ++x) {
                for (const std::size_t plane : planes) {
                    for (std::int32_t dy = -r; dy <= r; ++dy) {
                        for (std::int32_t dx = -r; dx <= r; ++dx) {
                            const bool inside =
                                y + dy >= 0 && y + dy < k && x + dx >= 0 && x + dx < k;
                            source_.push_back(
                                inside ? plane + static_cast<std::size_t>((y + dy) * k + (x + dx))
                                       : inputs());
                        }
                    }
                }
            }
        }
        std::vector<bool> in_plane(inputs(), false);
        for (const std::size_t plane : planes) {
            for (std::size_t c = 0; c < positions_; ++c) {
                in_plane[plane + c] = true;
            }
        }
        passthrough_.clear();
        for (std::size_t i = 0; i < inputs(); ++i) {
            if (!in_plane[i]) { passthrough_.push_back(i); }
        }
    }

    observation_encoder encoder_{};
    std::int32_t kernel_size_{1};
    network_type kernel_{};
    std::size_t positions_{0};
    std::vector<std::size_t> source_{};
    std::vector<std::size_t> passthrough_{};
    matrix columns_{}, pre_activation_{}, features_{}, delta_{};
    typename network_type::vector padded_{};
    mutable typename network_type::vector one_padded_{};
    mutable matrix one_columns_{}, one_pre_activation_{};
};

/// The float front the DQN uses.
using conv_front = basic_conv_front<float>;

} // namespace pathfinder

#endif
