// SPDX-License-Identifier: MIT
#include "catch.hpp"

#include <array>
#include <cmath>

#include "pathfinder/core/random.hpp"

TEST_CASE("xoshiro256** matches its reference output", "[random]") {
    // Reference: xoshiro256** seeded through SplitMix64 from 0 (Vigna's reference C code: the
    // first SplitMix64 outputs from seed 0 are e220a8397b1dcdaf, 6e789e6aa1b965f4, ...).
    pathfinder::splitmix64 mix{0};
    CHECK(mix() == 0xe220a8397b1dcdafull);
    CHECK(mix() == 0x6e789e6aa1b965f4ull);
    CHECK(mix() == 0x06c45d188009454full);
    CHECK(mix() == 0xf88bb8a8724c81ecull);
    // xoshiro256**'s first output is rotl(s1 * 5, 7) * 9 of the seeded state.
    const std::uint64_t s1 = 0x6e789e6aa1b965f4ull;
    const std::uint64_t product = s1 * 5;
    const std::uint64_t expected = ((product << 7) | (product >> 57)) * 9;
    pathfinder::rng random{0};
    CHECK(random() == expected);
}

TEST_CASE("same seed, same stream; different seeds differ", "[random]") {
    pathfinder::rng a{42}, b{42}, c{43};
    bool differs = false;
    for (int i = 0; i < 1000; ++i) {
        const auto x = a();
        CHECK(x == b());
        differs = differs || x != c();
    }
    CHECK(differs);
}

TEST_CASE("uniform_below is uniform (chi-square at a fixed seed)", "[random]") {
    pathfinder::rng random{7}; // fixed seed
    constexpr std::uint32_t bins = 10;
    constexpr int draws = 100000;
    std::array<int, bins> counts{};
    for (int i = 0; i < draws; ++i) {
        const auto v = random.uniform_below(bins);
        REQUIRE(v < bins);
        ++counts[v];
    }
    double chi2 = 0;
    for (const int c : counts) {
        const double e = draws / double{bins};
        chi2 += (c - e) * (c - e) / e;
    }
    CHECK(chi2 < 27.88); // chi-square 9 dof, 0.999 quantile
    double sum = 0;
    for (int i = 0; i < draws; ++i) {
        const double u = random.uniform01();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        sum += u;
    }
    CHECK(std::abs(sum / draws - 0.5) < 4 * std::sqrt(1.0 / 12 / draws));
}

TEST_CASE("derive_seed depends on root and stream only", "[random]") {
    CHECK(pathfinder::derive_seed(42, 3) == pathfinder::derive_seed(42, 3));
    CHECK(pathfinder::derive_seed(42, 3) != pathfinder::derive_seed(42, 4));
    CHECK(pathfinder::derive_seed(42, 3) != pathfinder::derive_seed(43, 3));
    static_assert(pathfinder::derive_seed(1, 2) == pathfinder::derive_seed(1, 2), "constexpr");
}
