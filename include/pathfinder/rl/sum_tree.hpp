// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_SUM_TREE_HPP
#define PATHFINDER_RL_SUM_TREE_HPP

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "../config/config.hpp"
#include "../core/random.hpp"
#include "fwd.hpp"

namespace pathfinder {

/// A binary sum tree over `capacity` non-negative double priorities (its leaves), for
/// proportional prioritised replay (Schaul et al. 2016): set() and find() cost O(log capacity),
/// total() O(1). Leaf i covers the half-open range [c_i, c_i + p_i) of the prefix line, c_i the
/// sum of the leaves before it, so a prefix drawn uniformly from [0, total()) finds leaf i with
/// probability p_i / total(). The storage, a complete binary tree of 2 m doubles for m the
/// capacity rounded up to a power of two, is allocated once at construction; every leaf starts
/// at 0.
class sum_tree {
  public:
    /// Room for `capacity` priorities, all 0. Precondition: capacity >= 1.
    explicit sum_tree(std::size_t capacity) : capacity_{capacity} {
        PATHFINDER_ASSERT(capacity >= 1, "the sum tree needs room for one priority");
        while (leaves_ < capacity) {
            leaves_ *= 2;
        }
        nodes_.assign(2 * leaves_, 0.0);
    }

    /// Number of priorities.
    [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
    /// Bytes of the storage (allocated at construction).
    [[nodiscard]] std::size_t bytes() const noexcept { return nodes_.capacity() * sizeof(double); }
    /// Sum of all priorities (the root; summed pairwise up the tree, not left to right).
    [[nodiscard]] double total() const noexcept { return nodes_[1]; }
    /// Largest priority ever set since construction (0 before the first set), including ones
    /// since overwritten by smaller values: a running maximum, which costs nothing per set.
    [[nodiscard]] double max_priority() const noexcept { return max_priority_; }

    /// Priority of leaf `i`, i < capacity().
    [[nodiscard]] double get(std::size_t i) const noexcept {
        PATHFINDER_ASSERT(i < capacity_, "sum tree leaf out of range");
        return nodes_[leaves_ + i];
    }
    /// Sets leaf `i` (i < capacity()) to `priority` (finite, >= 0) and recomputes the sums above
    /// it. Allocates nothing.
    void set(std::size_t i, double priority) noexcept {
        PATHFINDER_ASSERT(i < capacity_, "sum tree leaf out of range");
        PATHFINDER_ASSERT(priority >= 0.0 && priority <= std::numeric_limits<double>::max(),
                          "a priority must be finite and non-negative");
        std::size_t node = leaves_ + i;
        nodes_[node] = priority;
        // Each sum is recomputed from its two children rather than shifted by the change, so
        // no rounding drift accumulates over many sets.
        while (node > 1) {
            node /= 2;
            nodes_[node] = nodes_[2 * node] + nodes_[2 * node + 1];
        }
        if (priority > max_priority_) { max_priority_ = priority; }
    }

    /// The leaf whose range [c_i, c_i + p_i) contains `prefix`; never a leaf of priority 0. A
    /// prefix below 0 finds the first non-zero leaf, one at or above total() (which rounding
    /// can give) the last non-zero leaf. Precondition: total() > 0.
    [[nodiscard]] std::size_t find(double prefix) const noexcept {
        PATHFINDER_ASSERT(total() > 0.0, "finding in a sum tree of total 0");
        // A negative prefix is treated as 0, which the walk below sends past empty subtrees.
        prefix = std::max(prefix, 0.0);
        std::size_t node = 1;
        while (node < leaves_) {
            const double left = nodes_[2 * node];
            const double right = nodes_[2 * node + 1];
            // Right when the prefix is past the left subtree and there is something there; so a
            // zero subtree is never entered (this node's sum is positive, hence one child is).
            if (right > 0.0 && !(prefix < left)) {
                prefix -= left;
                node = 2 * node + 1;
            } else {
                node = 2 * node;
            }
        }
        return node - leaves_;
    }

    /// Draws `count` leaves in proportion to their priorities into `leaves`, stratified:
    /// [0, total()) is cut into `count` equal segments and one prefix is drawn uniformly in
    /// each, prefix_j = (j + u_j) total() / count with u_j = generator.uniform01(), j in order.
    /// Allocates nothing. Precondition: total() > 0.
    void sample(std::size_t count, rng &generator, std::size_t *leaves) const noexcept {
        const double segment = total() / static_cast<double>(count);
        for (std::size_t j = 0; j < count; ++j) {
            leaves[j] = find((static_cast<double>(j) + generator.uniform01()) * segment);
        }
    }

  private:
    std::size_t capacity_{0};
    std::size_t leaves_{1};       ///< capacity_ rounded up to a power of two.
    std::vector<double> nodes_{}; ///< nodes_[1] the root, node k's children 2k and 2k + 1.
    double max_priority_{0.0};
};

} // namespace pathfinder

#endif
