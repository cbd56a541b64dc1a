// SPDX-License-Identifier: MIT
// The sum tree of prioritised replay against brute-force sums and scans, and its draws'
// frequencies.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pathfinder/rl/sum_tree.hpp"

namespace {

/// The leaf whose range [c_i, c_i + p_i) holds `prefix`, by a left-to-right scan of the running
/// sums c_i; below 0 the first non-zero leaf, at or past the total the last non-zero leaf.
std::size_t scan_for_prefix(const std::vector<double> &priorities, double prefix) {
    double before = 0.0;
    std::size_t last_nonzero = priorities.size();
    for (std::size_t i = 0; i < priorities.size(); ++i) {
        if (priorities[i] == 0.0) { continue; }
        if (prefix < before + priorities[i]) { return i; }
        before += priorities[i];
        last_nonzero = i;
    }
    return last_nonzero;
}

} // namespace

TEST_CASE("sum tree: total and find agree with a brute-force sum and scan (fixed seed 21)") {
    pathfinder::rng draw{21};
    for (const std::size_t capacity :
         {std::size_t{1}, std::size_t{5}, std::size_t{64}, std::size_t{100}}) {
        for (const bool dyadic : {true, false}) {
            // Dyadic priorities (k / 8, k < 16) sum exactly in any order, so even the range
            // boundaries must agree; general ones only up to rounding, so their prefixes are drawn
            // (none lands within rounding of a boundary for this seed).
            INFO("capacity " << capacity << ", dyadic " << dyadic);
            pathfinder::sum_tree tree{capacity};
            CHECK(tree.capacity() == capacity);
            CHECK(tree.bytes() >= 2 * capacity * sizeof(double));
            std::vector<double> priorities(capacity, 0.0);
            double largest = 0.0;
            for (int set = 0; set < 400; ++set) {
                const std::size_t i = draw.uniform_below(static_cast<std::uint32_t>(capacity));
                double p = dyadic ? draw.uniform_below(16) / 8.0 : draw.uniform01() * 10.0;
                if (draw.bernoulli(0.3)) { p = 0.0; } // many zero leaves
                tree.set(i, p);
                priorities[i] = p;
                largest = std::max(largest, p);
            }
            if (std::all_of(priorities.begin(), priorities.end(),
                            [](double p) { return p == 0.0; })) {
                tree.set(0, 1.0);
                priorities[0] = 1.0;
                largest = std::max(largest, 1.0);
            }
            double sum = 0.0;
            for (std::size_t i = 0; i < capacity; ++i) {
                CHECK(tree.get(i) == priorities[i]);
                sum += priorities[i];
            }
            CHECK(tree.max_priority() == largest);
            if (dyadic) {
                CHECK(tree.total() == sum);
            } else {
                CHECK(tree.total() == Approx(sum).epsilon(1e-12));
            }
            std::vector<double> prefixes = {-1.0, 0.0, tree.total(), tree.total() * (1 + 1e-12),
                                            tree.total() + 1.0};
            for (int k = 0; k < 2000; ++k) {
                prefixes.push_back(draw.uniform01() * tree.total());
            }
            if (dyadic) { // every boundary and the middle of every range
                double before = 0.0;
                for (const double p : priorities) {
                    prefixes.push_back(before);
                    prefixes.push_back(before + p / 2);
                    before += p;
                }
            }
            for (const double prefix : prefixes) {
                INFO("prefix " << prefix);
                const std::size_t found = tree.find(prefix);
                REQUIRE(found < capacity);
                CHECK(priorities[found] > 0.0); // a zero leaf is never found
                CHECK(found == scan_for_prefix(priorities, prefix));
            }
        }
    }
}

TEST_CASE(
    "sum tree: leading and trailing zero leaves are skipped at both ends of the prefix line") {
    // Leaves {0, 0, 1, 0, 2, 0} (a total of 3): the scan's answers, worked out by hand.
    pathfinder::sum_tree tree{6};
    tree.set(2, 1.0);
    tree.set(4, 2.0);
    CHECK(tree.total() == 3.0);
    CHECK(tree.find(-1.0) == 2); // below the line: the first non-zero leaf
    CHECK(tree.find(0.0) == 2);
    CHECK(tree.find(0.999) == 2);
    CHECK(tree.find(1.0) == 4);
    CHECK(tree.find(2.999) == 4);
    CHECK(tree.find(3.0) == 4); // at or past the total: the last non-zero leaf
    CHECK(tree.find(10.0) == 4);
}

TEST_CASE("sum tree: stratified draws follow priority / total, one per segment (fixed seed 8)") {
    // 25 000 draws of 8: each frequency within 0.005 of p / total (a binomial standard deviation
    // is at most 0.0012 here, and stratification only lowers it); zero leaves never drawn; the
    // j-th draw comes from the j-th segment, so a batch's leaves never decrease.
    const std::vector<double> pattern = {0.0, 1.0, 2.0, 3.0, 0.0, 4.0, 0.5, 0.0, 8.0, 1.5};
    pathfinder::sum_tree tree{pattern.size()};
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        tree.set(i, pattern[i]);
    }
    REQUIRE(tree.total() == 20.0);
    pathfinder::rng generator{8};
    constexpr std::size_t batch = 8, batches = 25000;
    std::vector<std::size_t> counts(pattern.size(), 0), leaves(batch);
    bool ordered = true;
    for (std::size_t k = 0; k < batches; ++k) {
        tree.sample(batch, generator, leaves.data());
        ordered = ordered && std::is_sorted(leaves.begin(), leaves.end());
        for (const std::size_t leaf : leaves) {
            ++counts[leaf];
        }
    }
    CHECK(ordered);
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        INFO("leaf " << i);
        const double frequency = static_cast<double>(counts[i]) / (batch * batches);
        CHECK(std::abs(frequency - pattern[i] / 20.0) < 0.005);
        if (pattern[i] == 0.0) { CHECK(counts[i] == 0); }
    }
}
