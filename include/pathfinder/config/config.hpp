// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_CONFIG_CONFIG_HPP
#define PATHFINDER_CONFIG_CONFIG_HPP

#include "version.hpp"

/// Precondition check. Define PATHFINDER_ASSERT before including pathfinder to route failed
/// preconditions into an engine's own assert; by default it is the standard `assert`, so it is
/// compiled out under NDEBUG. Preconditions are programming errors: bad input files are reported
/// through exceptions or error values instead, never through this macro.
#ifndef PATHFINDER_ASSERT
#include <cassert>
#define PATHFINDER_ASSERT(condition, message) assert((condition) && (message))
#endif

/// Defined when exceptions are available; with -fno-exceptions only the non-throwing overloads
/// of the readers are usable.
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
#define PATHFINDER_HAS_EXCEPTIONS 1
#else
#define PATHFINDER_HAS_EXCEPTIONS 0
#endif

/// Forces a lambda to be inlined where it is called (placed after the parameter list): the
/// search loops hand their hot inner step to an expansion policy as a lambda, and an outlined
/// call there costs more than the step itself.
#if defined(__GNUC__) || defined(__clang__)
#define PATHFINDER_INLINE_LAMBDA __attribute__((always_inline))
#else
#define PATHFINDER_INLINE_LAMBDA
#endif

/// Forces inlining of the few small functions on a search's hot path (heap operations, the
/// neighbour expansion). Compilers stop inlining once a translation unit has grown large, as
/// an engine's or a benchmark's does, and the search then runs markedly slower; this keeps its
/// speed independent of what else the unit contains. Forced inlining roughly doubles the time
/// to compile a search instantiation: define PATHFINDER_NO_HOT_INLINE (before including
/// pathfinder, or with -DPATHFINDER_NO_HOT_INLINE) to make it plain `inline` where compile time
/// matters more than speed, as in test builds. Results are the same either way.
#if defined(PATHFINDER_NO_HOT_INLINE)
#define PATHFINDER_HOT_INLINE inline
#elif defined(__GNUC__) || defined(__clang__)
#define PATHFINDER_HOT_INLINE __attribute__((always_inline)) inline
#elif defined(_MSC_VER)
#define PATHFINDER_HOT_INLINE __forceinline
#else
#define PATHFINDER_HOT_INLINE inline
#endif

#endif
