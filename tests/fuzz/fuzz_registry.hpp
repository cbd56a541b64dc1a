// SPDX-License-Identifier: MIT
// The fuzz targets of the corpus-replay program, by name: each target registers itself
// (PATHFINDER_FUZZ_TARGET in fuzz_support.hpp), so one program replays every corpus.
#ifndef PATHFINDER_TESTS_FUZZ_REGISTRY_HPP
#define PATHFINDER_TESTS_FUZZ_REGISTRY_HPP

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace pathfinder::fuzz {

/// A fuzz target's body: LLVMFuzzerTestOneInput's signature.
using target_function = int (*)(const std::uint8_t *data, std::size_t size);

/// The registered targets, by name (one table for the whole program).
[[nodiscard]] inline std::map<std::string, target_function> &targets() {
    static std::map<std::string, target_function> table;
    return table;
}

/// Registers `function` under `name`; returns true so it can initialise a static.
inline bool register_target(const char *name, target_function function) {
    targets().emplace(name, function);
    return true;
}

} // namespace pathfinder::fuzz

#endif
