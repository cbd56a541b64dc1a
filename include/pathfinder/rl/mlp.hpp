// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_MLP_HPP
#define PATHFINDER_RL_MLP_HPP

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "../config/config.hpp"
#include "../core/atomic_file.hpp"
#include "../core/error.hpp"
#include "../core/number_text.hpp"
#include "../core/random.hpp"
#include "fwd.hpp"

namespace pathfinder {

/// What the network reader (basic_mlp::parse, basic_mlp::try_load) may allocate for what a
/// file declares: a `sizes` line that asks for more is refused before anything is allocated,
/// and the file's text is read under a byte budget derived from the declared sizes.
struct mlp_read_limits {
    /// Bytes the network (or the copies of it the caller will hold, see `copies`) may take:
    /// parameters and gradients, copies x parameters x 2 x sizeof(Scalar). Default 1 GiB.
    std::uint64_t max_bytes{std::uint64_t{1} << 30};
    /// Networks of the declared sizes, each with its gradients, the caller holds once the file
    /// is read (a DQN agent that acts with the weights holds the read network, its online and
    /// target networks and Adam's two moments: 4).
    std::uint32_t copies{1};
    /// Appended to the message of a network refused by the budget, e.g. " (raise it with
    /// --max-memory)".
    std::string raise_hint{};
};

namespace detail {

/// Splits text into lines of whitespace-separated words, counting lines (for error positions).
class mlp_lines {
  public:
    explicit mlp_lines(std::string_view text) : text_{text} {}
    /// Words of the next line (empty at the end of the text).
    std::vector<std::string> next() {
        std::vector<std::string> words;
        start_ = pos_;
        if (pos_ >= text_.size()) {
            ++line_;
            return words;
        }
        std::size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) { end = text_.size(); }
        ++line_;
        std::size_t i = pos_;
        while (i < end) {
            while (i < end && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\r')) {
                ++i;
            }
            const std::size_t start = i;
            while (i < end && text_[i] != ' ' && text_[i] != '\t' && text_[i] != '\r') {
                ++i;
            }
            if (i > start) { words.emplace_back(text_.substr(start, i - start)); }
        }
        pos_ = end + 1;
        return words;
    }
    /// 1-based number of the line last returned.
    [[nodiscard]] std::size_t number() const noexcept { return line_; }
    /// Offset of the first byte of the line last returned.
    [[nodiscard]] std::size_t line_start() const noexcept { return start_; }
    /// Bytes after the line last returned.
    [[nodiscard]] std::size_t remaining() const noexcept {
        return pos_ >= text_.size() ? 0 : text_.size() - pos_;
    }
    /// True when nothing but whitespace follows the line last returned; else `line` is the
    /// 1-based number of the first line holding something else.
    [[nodiscard]] bool only_whitespace_left(std::size_t &line) const noexcept {
        line = line_ + 1;
        for (std::size_t i = pos_; i < text_.size(); ++i) {
            const char c = text_[i];
            if (c == '\n') {
                ++line;
            } else if (c != ' ' && c != '\t' && c != '\r') {
                return false;
            }
        }
        return true;
    }

  private:
    std::string_view text_;
    std::size_t pos_{0};
    std::size_t start_{0};
    std::size_t line_{0};
};

/// FNV-1a, 64 bits, of `text` with its carriage returns left out (so a file whose line ends
/// were changed to CRLF keeps its checksum): the checksum of version 2 network files.
[[nodiscard]] inline std::uint64_t mlp_checksum(std::string_view text) noexcept {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const char c : text) {
        if (c == '\r') { continue; }
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001b3ull;
    }
    return hash;
}

/// `value` as 16 lowercase hex digits.
[[nodiscard]] inline std::string hex64(std::uint64_t value) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string text(16, '0');
    for (std::size_t i = 16; i-- > 0; value >>= 4) {
        text[i] = digits[value & 15u];
    }
    return text;
}

/// Parses a layer size: the whole token digits only, in [1, 2^20].
[[nodiscard]] inline bool parse_layer_size(const std::string &token, std::size_t &out) noexcept {
    std::uint64_t v = 0;
    const char *first = token.data(), *last = token.data() + token.size();
    const auto [end, ec] = std::from_chars(first, last, v);
    if (token.empty() || token[0] < '0' || token[0] > '9' || ec != std::errc{} || end != last ||
        v == 0 || v > (std::uint64_t{1} << 20)) {
        return false;
    }
    out = static_cast<std::size_t>(v);
    return true;
}

/// Parses a finite number from the whole token (digits, sign, point and exponent only: no
/// hex, no inf or nan, nothing after an embedded NUL).
template<typename Scalar>
[[nodiscard]] bool parse_weight(const std::string &token, Scalar &out) noexcept {
    if (token.empty()) { return false; }
    for (const char c : token) {
        if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E')) {
            return false;
        }
    }
    char *end = nullptr;
    const Scalar v = std::is_same_v<Scalar, float>
                         ? static_cast<Scalar>(std::strtof(token.c_str(), &end))
                         : static_cast<Scalar>(std::strtod(token.c_str(), &end));
    if (end != token.c_str() + token.size() || !std::isfinite(v)) { return false; }
    out = v;
    return true;
}

/// Most bytes the header (the first two lines) of a network file may take.
inline constexpr std::size_t mlp_header_bytes = std::size_t{1} << 16;

/// Most bytes of text a value may take in a network file, separator included (the writer uses
/// at most 25, for a double).
inline constexpr std::size_t mlp_value_bytes = 48;

/// True when `tag` is words of printable ASCII separated by single spaces, 1 to 200 characters.
[[nodiscard]] inline bool valid_input_tag(std::string_view tag) noexcept {
    if (tag.empty() || tag.size() > 200 || tag.front() == ' ' || tag.back() == ' ') {
        return false;
    }
    for (std::size_t i = 0; i < tag.size(); ++i) {
        const char c = tag[i];
        if (c < ' ' || c > '~' || (c == ' ' && tag[i - 1] == ' ')) { return false; }
    }
    return true;
}

} // namespace detail

/// Default hidden layer sizes of the Q-network: two layers of 128 ReLU units.
inline const std::vector<std::size_t> default_hidden_sizes{128, 128};

/// A fully connected network: inputs -> hidden ReLU layers -> linear outputs, with minibatch
/// forward and backward passes as Eigen matrix products.
///
/// A batch is a matrix with one column per sample (inputs x B, column-major), so a sample's
/// features are contiguous. Layer l computes z_l = W_l a_l + b_l (W_l is out x in), a_{l+1} =
/// max(z_l, 0) for hidden layers, and the last z is the output. The buffers of the passes live
/// in the network and keep their size between calls, so repeated passes with the same batch
/// size allocate nothing. Initialisation is PyTorch's nn.Linear default: W and b uniform in
/// [-1/sqrt(in), 1/sqrt(in)], drawn from pathfinder::rng (same seed, same weights).
///
/// File format (text, `save`/`load`): line 1 `pathfinder-mlp 2 float` (or `double`); line 2
/// `sizes n0 n1 ... nL` (inputs, hidden sizes, outputs); then for each layer l = 1..L a line
/// `layer l`, out lines of W_l's rows (in values each) and one line of b_l (out values); last
/// the end marker `end fnv1a64 H`, H the 16 hex digits of the FNV-1a 64 hash of every byte
/// before that line (carriage returns left out, a leading UTF-8 byte-order mark too). Values
/// are written with max_digits10 significant digits, so a load gives back the same bits.
/// Version 3 adds a line 2 `inputs TAG...` (the sizes follow on line 3): what the inputs are,
/// e.g. `inputs lookahead 9` for a Q-network's observation encoder (rl/dqn/encoder.hpp); a
/// network with an input tag (input_tag()) is written as version 3, one without as version 2.
/// Version 1 files (version 2 without the end marker) still read. The reader parses whole
/// tokens, accepts a byte-order mark, refuses anything after the last line, and allocates
/// nothing a file declares before checking it against mlp_read_limits and against the bytes
/// the file holds.
template<typename Scalar>
class basic_mlp {
    static_assert(std::is_floating_point_v<Scalar>, "Scalar must be float or double");

  public:
    /// float or double.
    using scalar_type = Scalar;
    /// Column-major dynamic matrix of Scalar.
    using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    /// Column vector of Scalar.
    using vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

    /// An empty network (no layers).
    basic_mlp() = default;

    /// A network of layer sizes `sizes` = {inputs, hidden..., outputs} initialised from `seed`.
    /// Precondition: at least two sizes, all positive.
    basic_mlp(std::vector<std::size_t> sizes, std::uint64_t seed) : sizes_{std::move(sizes)} {
        PATHFINDER_ASSERT(sizes_.size() >= 2, "a network needs inputs and outputs");
        allocate();
        rng random{seed};
        for (std::size_t l = 0; l < layers(); ++l) {
            const double bound = 1.0 / std::sqrt(static_cast<double>(sizes_[l]));
            auto draw = [&] {
                return static_cast<Scalar>((2.0 * random.uniform01() - 1.0) * bound);
            };
            for (Eigen::Index r = 0; r < weights_[l].rows(); ++r) {
                for (Eigen::Index c = 0; c < weights_[l].cols(); ++c) {
                    weights_[l](r, c) = draw();
                }
            }
            for (Eigen::Index r = 0; r < biases_[l].size(); ++r) {
                biases_[l](r) = draw();
            }
        }
    }

    /// A network with `inputs` inputs, the given hidden sizes and `outputs` outputs.
    basic_mlp(std::size_t inputs, const std::vector<std::size_t> &hidden, std::size_t outputs,
              std::uint64_t seed)
        : basic_mlp{concat(inputs, hidden, outputs), seed} {}

    /// Layer sizes {inputs, hidden..., outputs}.
    [[nodiscard]] const std::vector<std::size_t> &sizes() const noexcept { return sizes_; }
    /// Number of weight layers (sizes().size() - 1; 0 for an empty network).
    [[nodiscard]] std::size_t layers() const noexcept {
        return sizes_.empty() ? 0 : sizes_.size() - 1;
    }
    /// Input width.
    [[nodiscard]] std::size_t inputs() const noexcept {
        return sizes_.empty() ? 0 : sizes_.front();
    }
    /// Output width.
    [[nodiscard]] std::size_t outputs() const noexcept {
        return sizes_.empty() ? 0 : sizes_.back();
    }
    /// Number of trainable parameters.
    [[nodiscard]] std::size_t parameters() const noexcept {
        std::size_t n = 0;
        for (std::size_t l = 0; l < layers(); ++l) {
            n += sizes_[l + 1] * (sizes_[l] + 1);
        }
        return n;
    }
    /// Bytes of the parameters (the weights and biases alone).
    [[nodiscard]] std::size_t parameter_bytes() const noexcept {
        return parameters() * sizeof(Scalar);
    }
    /// Bytes of the gradients and the pass buffers at the current batch size.
    [[nodiscard]] std::size_t workspace_bytes() const noexcept {
        std::size_t n = parameters();
        for (const auto &m : z_) {
            n += static_cast<std::size_t>(m.size());
        }
        for (const auto &m : a_) {
            n += static_cast<std::size_t>(m.size());
        }
        for (const auto &m : delta_) {
            n += static_cast<std::size_t>(m.size());
        }
        n += static_cast<std::size_t>(input_grad_.size());
        return n * sizeof(Scalar);
    }

    /// W_l, out x in (0-based l).
    [[nodiscard]] matrix &weight(std::size_t l) noexcept { return weights_[l]; }
    /// W_l, out x in (0-based l).
    [[nodiscard]] const matrix &weight(std::size_t l) const noexcept { return weights_[l]; }
    /// b_l (0-based l).
    [[nodiscard]] vector &bias(std::size_t l) noexcept { return biases_[l]; }
    /// b_l (0-based l).
    [[nodiscard]] const vector &bias(std::size_t l) const noexcept { return biases_[l]; }
    /// dLoss/dW_l from the last backward pass.
    [[nodiscard]] matrix &weight_gradient(std::size_t l) noexcept { return weight_grads_[l]; }
    /// dLoss/dW_l from the last backward pass.
    [[nodiscard]] const matrix &weight_gradient(std::size_t l) const noexcept {
        return weight_grads_[l];
    }
    /// dLoss/db_l from the last backward pass.
    [[nodiscard]] vector &bias_gradient(std::size_t l) noexcept { return bias_grads_[l]; }
    /// dLoss/db_l from the last backward pass.
    [[nodiscard]] const vector &bias_gradient(std::size_t l) const noexcept {
        return bias_grads_[l];
    }

    /// Forward pass of a batch `x` (inputs x B); keeps what backward needs and returns the
    /// outputs (outputs x B), valid until the next pass.
    template<typename Derived>
    const matrix &forward(const Eigen::MatrixBase<Derived> &x) {
        PATHFINDER_ASSERT(static_cast<std::size_t>(x.rows()) == inputs(),
                          "batch has the wrong width");
        const Eigen::Index batch = x.cols();
        a_[0].resize(x.rows(), batch);
        a_[0] = x;
        for (std::size_t l = 0; l < layers(); ++l) {
            z_[l].resize(weights_[l].rows(), batch);
            z_[l].noalias() = weights_[l] * a_[l];
            z_[l].colwise() += biases_[l];
            if (l + 1 < layers()) {
                a_[l + 1].resize(z_[l].rows(), batch);
                a_[l + 1] = z_[l].cwiseMax(Scalar{0});
            }
        }
        return z_[layers() - 1];
    }

    /// Forward pass of one sample `x` (inputs values) into `out` (outputs values) without
    /// touching the batch buffers of forward/backward; `scratch` is resized as needed.
    void predict(const Scalar *x, Scalar *out, std::vector<vector> &scratch) const {
        scratch.resize(2);
        Eigen::Map<const vector> in{x, static_cast<Eigen::Index>(inputs())};
        const vector *current = nullptr;
        for (std::size_t l = 0; l < layers(); ++l) {
            vector &next = scratch[l % 2];
            next.resize(weights_[l].rows());
            if (l == 0) {
                next.noalias() = weights_[l] * in;
            } else {
                next.noalias() = weights_[l] * *current;
            }
            next += biases_[l];
            if (l + 1 < layers()) { next = next.cwiseMax(Scalar{0}); }
            current = &next;
        }
        Eigen::Map<vector>{out, static_cast<Eigen::Index>(outputs())} = *current;
    }

    /// Backward pass after `forward`: `grad_output` is dLoss/d(outputs) (outputs x B, same B);
    /// overwrites the parameter gradients, and with `input_gradient` also input_gradient() (for
    /// a layer in front of the network, such as a conv_front).
    template<typename Derived>
    void backward(const Eigen::MatrixBase<Derived> &grad_output, bool input_gradient = false) {
        const std::size_t last = layers() - 1;
        PATHFINDER_ASSERT(grad_output.rows() == z_[last].rows() &&
                              grad_output.cols() == z_[last].cols(),
                          "output gradient has the wrong shape");
        delta_[last].resize(grad_output.rows(), grad_output.cols());
        delta_[last] = grad_output;
        for (std::size_t l = last + 1; l-- > 0;) {
            weight_grads_[l].noalias() = delta_[l] * a_[l].transpose();
            bias_grads_[l].noalias() = delta_[l].rowwise().sum();
            if (l == 0) {
                if (input_gradient) { input_grad_.noalias() = weights_[0].transpose() * delta_[0]; }
                break;
            }
            delta_[l - 1].resize(weights_[l].cols(), delta_[l].cols());
            delta_[l - 1].noalias() = weights_[l].transpose() * delta_[l];
            delta_[l - 1].array() *= (z_[l - 1].array() > Scalar{0}).template cast<Scalar>();
        }
    }

    /// dLoss/d(inputs) (inputs x B) from the last backward pass asked for it.
    [[nodiscard]] const matrix &input_gradient() const noexcept { return input_grad_; }

    /// Multiplies every parameter gradient by `scale` (a clip over several networks).
    void scale_gradients(Scalar scale) noexcept {
        for (std::size_t l = 0; l < layers(); ++l) {
            weight_grads_[l] *= scale;
            bias_grads_[l] *= scale;
        }
    }

    /// Euclidean norm of all parameter gradients together.
    [[nodiscard]] Scalar gradient_norm() const noexcept {
        Scalar sum{0};
        for (std::size_t l = 0; l < layers(); ++l) {
            sum += weight_grads_[l].squaredNorm() + bias_grads_[l].squaredNorm();
        }
        return std::sqrt(sum);
    }

    /// Gradient-norm clipping (as torch.nn.utils.clip_grad_norm_): when the global norm exceeds
    /// `max_norm`, every gradient is scaled by max_norm / (norm + 1e-6). Returns the norm before
    /// clipping. max_norm <= 0 switches clipping off.
    Scalar clip_gradients(Scalar max_norm) noexcept {
        const Scalar norm = gradient_norm();
        if (max_norm > Scalar{0} && norm > max_norm) {
            scale_gradients(max_norm / (norm + static_cast<Scalar>(1e-6)));
        }
        return norm;
    }

    /// Copies the parameters of `other` (same sizes) into this network.
    void copy_parameters(const basic_mlp &other) noexcept {
        PATHFINDER_ASSERT(other.sizes_ == sizes_, "networks of different shapes");
        for (std::size_t l = 0; l < layers(); ++l) {
            weights_[l] = other.weights_[l];
            biases_[l] = other.biases_[l];
        }
    }
    /// Polyak averaging: p = tau * other + (1 - tau) * p for every parameter.
    void blend_parameters(const basic_mlp &other, Scalar tau) noexcept {
        PATHFINDER_ASSERT(other.sizes_ == sizes_, "networks of different shapes");
        for (std::size_t l = 0; l < layers(); ++l) {
            weights_[l] = tau * other.weights_[l] + (Scalar{1} - tau) * weights_[l];
            biases_[l] = tau * other.biases_[l] + (Scalar{1} - tau) * biases_[l];
        }
    }

    /// True when both networks have the same sizes and bit-identical parameters.
    [[nodiscard]] bool same_parameters(const basic_mlp &other) const noexcept {
        if (other.sizes_ != sizes_) { return false; }
        for (std::size_t l = 0; l < layers(); ++l) {
            if (!(weights_[l].array() == other.weights_[l].array()).all() ||
                !(biases_[l].array() == other.biases_[l].array()).all()) {
                return false;
            }
        }
        return true;
    }

    /// What the inputs are (the `inputs` line of a version 3 file), empty when not said.
    [[nodiscard]] const std::string &input_tag() const noexcept { return input_tag_; }
    /// Sets input_tag(): words of printable ASCII separated by single spaces, at most 200
    /// characters (an empty tag writes version 2).
    void set_input_tag(std::string tag) {
        PATHFINDER_ASSERT(detail::valid_input_tag(tag), "an input tag is printable words");
        input_tag_ = std::move(tag);
    }

    /// The network in the text format described above.
    [[nodiscard]] std::string to_text() const {
        std::string text = std::string{"pathfinder-mlp "} + (input_tag_.empty() ? "2 " : "3 ") +
                           scalar_name() + "\n";
        if (!input_tag_.empty()) { text += "inputs " + input_tag_ + '\n'; }
        text += "sizes";
        for (std::size_t n : sizes_) {
            text += ' ' + std::to_string(n);
        }
        text += '\n';
        char buffer[64];
        auto put = [&](Scalar v, bool first) {
            if (!first) { text += ' '; }
            std::snprintf(buffer, sizeof buffer, "%.*g", std::numeric_limits<Scalar>::max_digits10,
                          static_cast<double>(v));
            text += buffer;
        };
        for (std::size_t l = 0; l < layers(); ++l) {
            text += "layer " + std::to_string(l + 1) + '\n';
            for (Eigen::Index r = 0; r < weights_[l].rows(); ++r) {
                for (Eigen::Index c = 0; c < weights_[l].cols(); ++c) {
                    put(weights_[l](r, c), c == 0);
                }
                text += '\n';
            }
            for (Eigen::Index r = 0; r < biases_[l].size(); ++r) {
                put(biases_[l](r), r == 0);
            }
            text += '\n';
        }
        text += "end fnv1a64 " + detail::hex64(detail::mlp_checksum(text)) + '\n';
        return text;
    }

    /// Writes the network to `path` atomically; throws std::runtime_error naming the file.
    void save(const std::filesystem::path &path) const { write_file_atomically(path, to_text()); }

    /// Bytes a network of layer sizes `sizes` holds for its parameters and their gradients
    /// (as a double, so no declared size can overflow it).
    [[nodiscard]] static double bytes_for(const std::vector<std::size_t> &sizes) noexcept {
        double n = 0;
        for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
            n += static_cast<double>(sizes[l + 1]) * (static_cast<double>(sizes[l]) + 1.0);
        }
        return 2.0 * n * static_cast<double>(sizeof(Scalar));
    }

    /// Parses the text format; `file` names the source in errors. When `expected_sizes` is not
    /// empty, a network of other sizes is refused ("network has sizes 4-8-2 where 4-16-2 were
    /// expected" on line 2). The declared sizes are checked against `limits` and against the
    /// bytes of `text` (every value takes at least two) before the network is allocated.
    [[nodiscard]] static parse_result<basic_mlp>
    parse(std::string_view text, const std::string &file,
          const std::vector<std::size_t> &expected_sizes = {}, const mlp_read_limits &limits = {}) {
        skip_bom(text);
        detail::mlp_lines lines{text};
        auto fail = [&](std::size_t line, std::string message) {
            return parse_result<basic_mlp>{parse_failure{file, line, 0, std::move(message)}};
        };
        header_info header;
        if (auto failure = read_header(lines, file, expected_sizes, limits, header)) {
            return parse_result<basic_mlp>{std::move(*failure)};
        }
        const std::vector<std::size_t> &sizes = header.sizes;
        const bool has_end_marker = header.version >= 2;
        std::vector<std::string> words;
        const double values = values_of(sizes);
        if (2.0 * values > static_cast<double>(lines.remaining()) + 1.0) {
            return fail(lines.number(),
                        "sizes " + shape_text(sizes) + " declare " +
                            std::to_string(static_cast<std::uint64_t>(values)) +
                            " values, more than the " + std::to_string(lines.remaining()) +
                            " bytes after this line can hold (the file is cut short?)");
        }
        basic_mlp net;
        net.sizes_ = sizes;
        net.input_tag_ = header.input_tag;
        net.allocate();
        auto read_row = [&](Scalar *out, std::size_t count) -> std::string {
            const std::vector<std::string> row_words = lines.next();
            if (row_words.size() != count) {
                return "expected " + std::to_string(count) + " values, got " +
                       std::to_string(row_words.size());
            }
            for (std::size_t i = 0; i < count; ++i) {
                if (!detail::parse_weight(row_words[i], out[i])) {
                    return quote_token(row_words[i]) + " is not a finite number";
                }
            }
            return {};
        };
        for (std::size_t l = 0; l < net.layers(); ++l) {
            words = lines.next();
            if (words.size() != 2 || words[0] != "layer" || words[1] != std::to_string(l + 1)) {
                return fail(lines.number(), "expected 'layer " + std::to_string(l + 1) + "'");
            }
            std::vector<Scalar> row(sizes[l]);
            for (std::size_t r = 0; r < sizes[l + 1]; ++r) {
                if (std::string why = read_row(row.data(), sizes[l]); !why.empty()) {
                    return fail(lines.number(), "layer " + std::to_string(l + 1) + " weight row " +
                                                    std::to_string(r + 1) + ": " + why);
                }
                for (std::size_t c = 0; c < sizes[l]; ++c) {
                    net.weights_[l](static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
                        row[c];
                }
            }
            if (std::string why = read_row(net.biases_[l].data(), sizes[l + 1]); !why.empty()) {
                return fail(lines.number(), "layer " + std::to_string(l + 1) + " biases: " + why);
            }
        }
        if (has_end_marker) {
            words = lines.next();
            const std::uint64_t hash = detail::mlp_checksum(text.substr(0, lines.line_start()));
            if (words.empty() && lines.remaining() == 0) {
                return fail(lines.number(), "the file ends before its end marker 'end fnv1a64 "
                                            "HASH' (cut short?)");
            }
            if (words.size() != 3 || words[0] != "end" || words[1] != "fnv1a64") {
                return fail(lines.number(), "expected the end marker 'end fnv1a64 HASH' after the "
                                            "last layer");
            }
            if (words[2] != detail::hex64(hash)) {
                return fail(lines.number(), "checksum mismatch: the end marker says " +
                                                quote_token(words[2]) + ", the contents hash to " +
                                                detail::hex64(hash) +
                                                " (the file was changed or damaged)");
            }
        }
        std::size_t line = 0;
        if (!lines.only_whitespace_left(line)) {
            return fail(line, has_end_marker ? "unexpected text after the end marker"
                                             : "unexpected text after the last layer");
        }
        return parse_result<basic_mlp>{std::move(net)};
    }

    /// Reads a network file without throwing (see parse): the header first (at most 64 KiB),
    /// whose sizes are checked against `limits` before the rest is read under a byte budget of
    /// what those sizes may take as text, so a huge file or `/dev/zero` is refused early.
    [[nodiscard]] static parse_result<basic_mlp>
    try_load(const std::filesystem::path &path, const std::vector<std::size_t> &expected_sizes = {},
             const mlp_read_limits &limits = {}) {
        auto in = pathfinder::open_input(path);
        if (!in) { return parse_result<basic_mlp>{in.error()}; }
        const std::string file = path.string();
        std::string text(detail::mlp_header_bytes, '\0');
        in.value().read(text.data(), static_cast<std::streamsize>(text.size()));
        text.resize(static_cast<std::size_t>(in.value().gcount()));
        if (in.value().bad()) { return parse_failure{file, 0, 0, "read error"}; }
        if (text.size() == detail::mlp_header_bytes) {
            // More may follow: check the header's sizes, then read the rest under their budget.
            std::string_view head{text};
            skip_bom(head);
            // The header: two lines (version 1 and 2), three with version 3's `inputs` line.
            std::size_t second = head.find('\n');
            const bool one_line = second != std::string_view::npos;
            const bool version3 =
                one_line && head.substr(0, second).find(" 3 ") != std::string_view::npos;
            if (one_line) { second = head.find('\n', second + 1); }
            if (version3 && second != std::string_view::npos) {
                second = head.find('\n', second + 1);
            }
            detail::mlp_lines lines{
                head.substr(0, second == std::string_view::npos ? head.size() : second + 1)};
            header_info header;
            if (auto failure = read_header(lines, file, expected_sizes, limits, header)) {
                if (second != std::string_view::npos || failure->line == 1) {
                    return std::move(*failure);
                }
            }
            if (second == std::string_view::npos) {
                return parse_failure{file, one_line ? 2u : 1u, 0,
                                     "the header is longer than " +
                                         std::to_string(detail::mlp_header_bytes) +
                                         " bytes (not a network file?)"};
            }
            // The text counts against the budget too: what the network leaves of it.
            const double left = std::max(0.0, static_cast<double>(limits.max_bytes) -
                                                  network_cost(header.sizes, limits));
            const double cap = std::min(left, static_cast<double>(detail::mlp_header_bytes) +
                                                  values_of(header.sizes) *
                                                      static_cast<double>(detail::mlp_value_bytes) +
                                                  64.0 * static_cast<double>(header.sizes.size()));
            const auto total = static_cast<std::uint64_t>(cap);
            const auto rest = pathfinder::read_capped(
                in.value(), file, total > text.size() ? total - text.size() : 0, "weights file");
            if (!rest) {
                if (in.value().bad()) { return rest.error(); }
                return parse_failure{file, 0, 0,
                                     "is larger than the " + std::to_string(total) +
                                         " bytes a weights file of sizes " +
                                         shape_text(header.sizes) +
                                         " may hold (refused before reading on)"};
            }
            text += rest.value();
        }
        return parse(text, file, expected_sizes, limits);
    }

    /// Reads a network file; throws parse_error naming the file, the line and the reason.
    [[nodiscard]] static basic_mlp load(const std::filesystem::path &path,
                                        const std::vector<std::size_t> &expected_sizes = {},
                                        const mlp_read_limits &limits = {}) {
        auto result = try_load(path, expected_sizes, limits);
        if (!result) { throw parse_error{result.error()}; }
        return std::move(result).value();
    }

    /// "n0-n1-...-nL", a run of three or more equal sizes written once with its count
    /// ("31-4096x64-4"), so a message stays short; beyond 60 characters the middle is left out
    /// ("4-4-7-...-4-7 (90 sizes)": found by the weights fuzzer, a 300-byte message).
    [[nodiscard]] static std::string shape_text(const std::vector<std::size_t> &sizes) {
        std::string text = full_shape_text(sizes);
        if (text.size() <= 60) { return text; }
        const auto head = text.rfind('-', 30);
        const auto tail = text.find('-', text.size() - 20);
        return text.substr(0, head == std::string::npos ? 30 : head) + "-...-" +
               text.substr(tail == std::string::npos ? text.size() - 20 : tail + 1) + " (" +
               std::to_string(sizes.size()) + " sizes)";
    }

  private:
    [[nodiscard]] static std::string full_shape_text(const std::vector<std::size_t> &sizes) {
        std::string text;
        for (std::size_t i = 0; i < sizes.size();) {
            std::size_t run = 1;
            while (i + run < sizes.size() && sizes[i + run] == sizes[i]) {
                ++run;
            }
            const std::size_t shown = run >= 3 ? 1 : run;
            for (std::size_t k = 0; k < shown; ++k) {
                if (!text.empty()) { text += '-'; }
                text += std::to_string(sizes[i]);
            }
            if (run >= 3) { text += 'x' + std::to_string(run); }
            i += run;
        }
        return text;
    }

    /// The first two lines of a network file.
    struct header_info {
        unsigned version{0};              ///< 1, 2 (with the end marker) or 3 (and an input tag).
        std::string input_tag{};          ///< Version 3: the `inputs` line's words.
        std::vector<std::size_t> sizes{}; ///< Layer sizes.
    };

    /// What the copies of a network of sizes `sizes` the caller will hold cost (the budget's unit).
    [[nodiscard]] static double network_cost(const std::vector<std::size_t> &sizes,
                                             const mlp_read_limits &limits) noexcept {
        return bytes_for(sizes) * static_cast<double>(std::max<std::uint32_t>(1, limits.copies));
    }

    /// Parameters of a network of layer sizes `sizes`.
    [[nodiscard]] static double values_of(const std::vector<std::size_t> &sizes) noexcept {
        return bytes_for(sizes) / (2.0 * static_cast<double>(sizeof(Scalar)));
    }

    /// Reads the header line and the sizes line into `out`, checking the sizes against
    /// `expected_sizes` (when not empty) and the cost of the network against `limits`.
    [[nodiscard]] static std::optional<parse_failure>
    read_header(detail::mlp_lines &lines, const std::string &file,
                const std::vector<std::size_t> &expected_sizes, const mlp_read_limits &limits,
                header_info &out) {
        auto fail = [&](std::string message) {
            return parse_failure{file, lines.number(), 0, std::move(message)};
        };
        std::vector<std::string> words = lines.next();
        if (words.empty() || words[0] != "pathfinder-mlp") {
            return fail(std::string{"not a pathfinder network file (expected 'pathfinder-mlp 3 "} +
                        scalar_name() + "')");
        }
        if (words.size() != 3 || (words[1] != "1" && words[1] != "2" && words[1] != "3") ||
            (words[2] != "float" && words[2] != "double")) {
            return fail(
                "unsupported header (expected 'pathfinder-mlp 3 float' or 'pathfinder-mlp 3 "
                "double'; versions 1 and 2 still read)");
        }
        out.version = static_cast<unsigned>(words[1][0] - '0');
        if (words[2] != scalar_name()) {
            return fail("the file holds " + words[2] + " weights where " + scalar_name() +
                        " were expected");
        }
        words = lines.next();
        out.input_tag.clear();
        if (out.version == 3) {
            if (words.size() < 2 || words[0] != "inputs") {
                return fail("expected 'inputs TAG' (what the inputs are) in a version 3 file");
            }
            for (std::size_t i = 1; i < words.size(); ++i) {
                out.input_tag += (i > 1 ? " " : "") + words[i];
            }
            if (!detail::valid_input_tag(out.input_tag)) {
                return fail("the input tag " + quote_token(out.input_tag.substr(0, 60)) +
                            " is not printable words of at most 200 characters");
            }
            words = lines.next();
        }
        if (words.empty() || words[0] != "sizes" || words.size() < 3) {
            return fail("expected 'sizes INPUTS [HIDDEN...] OUTPUTS'");
        }
        out.sizes.clear();
        for (std::size_t i = 1; i < words.size(); ++i) {
            std::size_t v = 0;
            if (!detail::parse_layer_size(words[i], v)) {
                return fail("layer size " + quote_token(words[i]) +
                            " is not an integer in [1, 1048576]");
            }
            out.sizes.push_back(v);
        }
        if (!expected_sizes.empty() && out.sizes != expected_sizes) {
            return fail("network has sizes " + shape_text(out.sizes) + " where " +
                        shape_text(expected_sizes) + " were expected");
        }
        // What the declared sizes cost, before anything is allocated for them.
        const double cost = network_cost(out.sizes, limits);
        if (cost > static_cast<double>(limits.max_bytes)) {
            return fail("a network of sizes " + shape_text(out.sizes) + " needs " +
                        pathfinder::bytes_text(cost) + ", above the memory budget of " +
                        pathfinder::bytes_text(static_cast<double>(limits.max_bytes)) +
                        limits.raise_hint);
        }
        return std::nullopt;
    }

    [[nodiscard]] static const char *scalar_name() noexcept {
        return std::is_same_v<Scalar, float> ? "float" : "double";
    }
    [[nodiscard]] static std::vector<std::size_t>
    concat(std::size_t inputs, const std::vector<std::size_t> &hidden, std::size_t outputs) {
        std::vector<std::size_t> sizes{inputs};
        sizes.insert(sizes.end(), hidden.begin(), hidden.end());
        sizes.push_back(outputs);
        return sizes;
    }
    void allocate() {
        const std::size_t n = layers();
        weights_.resize(n);
        biases_.resize(n);
        weight_grads_.resize(n);
        bias_grads_.resize(n);
        z_.resize(n);
        a_.resize(n);
        delta_.resize(n);
        for (std::size_t l = 0; l < n; ++l) {
            PATHFINDER_ASSERT(sizes_[l] > 0 && sizes_[l + 1] > 0, "layer sizes must be positive");
            const auto out = static_cast<Eigen::Index>(sizes_[l + 1]);
            const auto in = static_cast<Eigen::Index>(sizes_[l]);
            weights_[l] = matrix::Zero(out, in);
            biases_[l] = vector::Zero(out);
            weight_grads_[l] = matrix::Zero(out, in);
            bias_grads_[l] = vector::Zero(out);
        }
    }

    std::vector<std::size_t> sizes_{};
    std::string input_tag_{}; ///< What the inputs are (version 3's `inputs` line), or empty.
    std::vector<matrix> weights_{};
    std::vector<vector> biases_{};
    std::vector<matrix> weight_grads_{};
    std::vector<vector> bias_grads_{};
    std::vector<matrix> z_{};     // pre-activations per layer
    std::vector<matrix> a_{};     // inputs of each layer (a_[0] = x)
    std::vector<matrix> delta_{}; // dLoss/dz per layer
    matrix input_grad_{};         // dLoss/d(inputs), when backward was asked for it
};

/// The Huber function h(e) = e^2 / 2 for |e| <= delta, delta (|e| - delta / 2) otherwise.
template<typename Scalar>
[[nodiscard]] Scalar huber(Scalar error, Scalar delta) noexcept {
    const Scalar a = std::abs(error);
    return a <= delta ? Scalar{0.5} * error * error : delta * (a - Scalar{0.5} * delta);
}

/// Huber loss (torch.nn.SmoothL1Loss with beta = delta, times delta; i.e. HuberLoss) averaged
/// over all entries: L = mean(h(p - t)) with h(e) = e^2 / 2 for |e| <= delta and
/// delta (|e| - delta / 2) otherwise. Writes dL/dp into `gradient` (resized to p's shape) and
/// returns L. Precondition: prediction and target have the same shape.
template<typename DerivedP, typename DerivedT, typename Matrix>
typename DerivedP::Scalar huber_loss(const Eigen::MatrixBase<DerivedP> &prediction,
                                     const Eigen::MatrixBase<DerivedT> &target,
                                     typename DerivedP::Scalar delta, Matrix &gradient) {
    using Scalar = typename DerivedP::Scalar;
    PATHFINDER_ASSERT(prediction.rows() == target.rows() && prediction.cols() == target.cols(),
                      "prediction and target differ in shape");
    gradient.resize(prediction.rows(), prediction.cols());
    const auto n = static_cast<Scalar>(prediction.size());
    Scalar loss{0};
    for (Eigen::Index c = 0; c < prediction.cols(); ++c) {
        for (Eigen::Index r = 0; r < prediction.rows(); ++r) {
            const Scalar e = prediction(r, c) - target(r, c);
            loss += huber(e, delta);
            gradient(r, c) = (std::abs(e) <= delta ? e : (e > 0 ? delta : -delta)) / n;
        }
    }
    return loss / n;
}

/// Hyperparameters of Adam (Kingma and Ba 2015), PyTorch's defaults.
struct adam_config {
    double learning_rate{1e-3}; ///< Step size alpha.
    double beta1{0.9};          ///< Decay of the first-moment estimate.
    double beta2{0.999};        ///< Decay of the second-moment estimate.
    double epsilon{1e-8};       ///< Added to sqrt(v-hat) in the denominator.
};

/// Adam over the parameters of a basic_mlp, in PyTorch's arithmetic: with t the step count,
/// m = b1 m + (1 - b1) g, v = b2 v + (1 - b2) g^2, and
/// p -= (lr / (1 - b1^t)) * m / (sqrt(v) / sqrt(1 - b2^t) + eps).
template<typename Scalar>
class basic_adam {
  public:
    /// The network type it optimises.
    using network_type = basic_mlp<Scalar>;

    /// An optimiser without state.
    basic_adam() = default;
    /// Zero moments shaped like `net`'s parameters.
    explicit basic_adam(const network_type &net, adam_config config = {}) : config_{config} {
        for (std::size_t l = 0; l < net.layers(); ++l) {
            m_w_.push_back(network_type::matrix::Zero(net.weight(l).rows(), net.weight(l).cols()));
            v_w_.push_back(m_w_.back());
            m_b_.push_back(network_type::vector::Zero(net.bias(l).size()));
            v_b_.push_back(m_b_.back());
        }
    }

    /// The hyperparameters.
    [[nodiscard]] const adam_config &config() const noexcept { return config_; }
    /// Changes the learning rate (e.g. from a schedule).
    void set_learning_rate(double lr) noexcept { config_.learning_rate = lr; }
    /// Steps taken.
    [[nodiscard]] std::uint64_t steps() const noexcept { return t_; }
    /// Bytes of the moment estimates.
    [[nodiscard]] std::size_t bytes() const noexcept {
        std::size_t n = 0;
        for (std::size_t l = 0; l < m_w_.size(); ++l) {
            n += static_cast<std::size_t>(m_w_[l].size() + m_b_[l].size()) * 2;
        }
        return n * sizeof(Scalar);
    }

    /// One update of `net`'s parameters from its current gradients. Allocates nothing.
    void step(network_type &net) noexcept {
        ++t_;
        const double bias1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
        const double bias2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
        const auto step_size = static_cast<Scalar>(config_.learning_rate / bias1);
        const auto inv_sqrt_bias2 = static_cast<Scalar>(1.0 / std::sqrt(bias2));
        const auto b1 = static_cast<Scalar>(config_.beta1), b2 = static_cast<Scalar>(config_.beta2);
        const auto eps = static_cast<Scalar>(config_.epsilon);
        for (std::size_t l = 0; l < net.layers(); ++l) {
            update(net.weight(l).array(), net.weight_gradient(l).array(), m_w_[l].array(),
                   v_w_[l].array(), b1, b2, step_size, inv_sqrt_bias2, eps);
            update(net.bias(l).array(), net.bias_gradient(l).array(), m_b_[l].array(),
                   v_b_[l].array(), b1, b2, step_size, inv_sqrt_bias2, eps);
        }
    }

  private:
    template<typename P, typename G, typename M, typename V>
    static void update(P &&p, const G &g, M &&m, V &&v, Scalar b1, Scalar b2, Scalar step_size,
                       Scalar inv_sqrt_bias2, Scalar eps) noexcept {
        m = b1 * m + (Scalar{1} - b1) * g;
        v = b2 * v + (Scalar{1} - b2) * g.square();
        p -= step_size * m / (v.sqrt() * inv_sqrt_bias2 + eps);
    }

    adam_config config_{};
    std::vector<typename network_type::matrix> m_w_{}, v_w_{};
    std::vector<typename network_type::vector> m_b_{}, v_b_{};
    std::uint64_t t_{0};
};

/// The float network the DQN uses.
using mlp = basic_mlp<float>;
/// Adam for the float network.
using adam = basic_adam<float>;

} // namespace pathfinder

#endif
