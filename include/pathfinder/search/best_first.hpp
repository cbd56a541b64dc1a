// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_SEARCH_BEST_FIRST_HPP
#define PATHFINDER_SEARCH_BEST_FIRST_HPP

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "options.hpp"
#include "result.hpp"

namespace pathfinder::detail {

/// Per-cell search state, 16 bytes in two arrays: a 4-byte stamp and this 12-byte record. The
/// cost so far is kept exactly, as `orth + diag * sqrt(2)` with integer parts (the sums of the
/// costs of the orthogonal and of the diagonal steps), so equal costs compare equal whatever the
/// order of the additions: ties on f are real ties, broken towards the larger g as intended, and
/// results do not depend on rounding. The stamp says which search last touched the cell
/// (2 * id) and whether it is closed (2 * id + 1), so a new search needs no clearing: it bumps
/// the id and every stale cell reads as untouched. Stamps live apart because most neighbour
/// visits read only them (a closed or already better node), and a dense stamp array keeps those
/// reads in the first-level cache.
struct search_node {
    std::uint32_t orth;
    std::uint32_t diag;
    cell_id parent;
};
/// Bytes of search state a map cell costs: the node record and its stamp.
inline constexpr std::size_t search_state_bytes_per_cell =
    sizeof(search_node) + sizeof(std::uint32_t);
static_assert(search_state_bytes_per_cell == 16, "search state must stay at 16 bytes a cell");

/// The value of an exact cost `orth + diag * sqrt(2)`: one rounding, so equal parts give equal
/// doubles.
[[nodiscard]] PATHFINDER_HOT_INLINE double exact_cost(double orth, double diag) noexcept {
    return orth + sqrt2 * diag;
}

/// The bit pattern of `value`, from which the queue keys are built: for a non-negative double it
/// orders like the value.
[[nodiscard]] PATHFINDER_HOT_INLINE std::uint64_t double_bits(double value) noexcept {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}
/// The bit pattern of `value` rounded to a float (the tie-breaking part of a key).
[[nodiscard]] PATHFINDER_HOT_INLINE std::uint32_t float_bits(double value) noexcept {
    const auto rounded = static_cast<float>(value);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &rounded, sizeof bits);
    return bits;
}

/// Open-list entry: one 128-bit key, compared as two unsigned integers. `hi` holds the bits of
/// f (a non-negative double, whose bit pattern orders like its value); `lo` holds, from the top,
/// the inverted bits of g as a float (so a larger g sorts first among equal f: deeper nodes
/// first, fewer expansions on plateaus), then y and x (16 bits each, since max_grid_side is
/// 2^16). The order is total, so the heap's result never depends on insertion order, and an
/// integer compare is cheaper than a floating-point one. The node array holds the exact g; the
/// float here only breaks ties. Searches whose costs are integers compute f and g in integers
/// but build the same key, so a search resumed under other options still compares its old
/// entries correctly, and results never depend on which loop ran.
struct open_entry {
    std::uint64_t lo;
    std::uint64_t hi;

    /// The key of a node with estimate `f` and cost so far `g` at (x, y).
    [[nodiscard]] static PATHFINDER_HOT_INLINE open_entry make(double f, double g, std::int32_t x,
                                                               std::int32_t y) noexcept {
        const std::uint64_t lo = (static_cast<std::uint64_t>(~float_bits(g)) << 32) |
                                 (static_cast<std::uint64_t>(static_cast<std::uint16_t>(y)) << 16) |
                                 static_cast<std::uint16_t>(x);
        return open_entry{lo, double_bits(f)};
    }
    /// Column of the node.
    [[nodiscard]] std::int32_t x() const noexcept {
        return static_cast<std::int32_t>(lo & 0xFFFFu);
    }
    /// Row of the node.
    [[nodiscard]] std::int32_t y() const noexcept {
        return static_cast<std::int32_t>((lo >> 16) & 0xFFFFu);
    }
};
static_assert(sizeof(open_entry) == 16, "open list entries must stay at 16 bytes");

/// True when `a` should leave the open list before `b` (smaller key first). Written without
/// branches: heap comparisons are unpredictable and a mispredicted branch costs more than the
/// compare.
[[nodiscard]] PATHFINDER_HOT_INLINE bool open_before(const open_entry &a,
                                                     const open_entry &b) noexcept {
#if defined(__SIZEOF_INT128__)
    __extension__ typedef unsigned __int128 u128; // __extension__: no -Wpedantic warning
    return ((static_cast<u128>(a.hi) << 64) | a.lo) < ((static_cast<u128>(b.hi) << 64) | b.lo);
#else
    return (a.hi < b.hi) | ((a.hi == b.hi) & (a.lo < b.lo));
#endif
}

/// A binary min-heap of open_entry, best entry at index 1 (index 0 unused, so a node's children
/// are 2i and 2i + 1). Each call of the search loop builds this small handle as a local
/// variable: the compiler then keeps the pointer and size in registers, where members of an
/// object reached through `this` would be reloaded after every store to the node arrays. The
/// storage vector stays with the search state, which keeps end() between calls. Pop uses
/// Floyd's method (walk the hole down to a leaf choosing the better child without branching,
/// then sift the last entry up), which needs about half the comparisons of the textbook
/// sift-down. The operation sequence is fixed, so the order of equal entries, and every
/// result, is deterministic.
class open_heap {
  public:
    /// A heap over `storage` (at least one element) holding entries 1 .. end - 1.
    open_heap(std::vector<open_entry> &storage, std::size_t end) noexcept
        : storage_{&storage}, data_{storage.data()}, end_{end}, capacity_{storage.size()} {}

    /// True when no entry is left.
    [[nodiscard]] PATHFINDER_HOT_INLINE bool empty() const noexcept { return end_ == 1; }
    /// The best entry. Precondition: not empty.
    [[nodiscard]] PATHFINDER_HOT_INLINE const open_entry &top() const noexcept { return data_[1]; }
    /// One past the last entry, to store between calls.
    [[nodiscard]] std::size_t end() const noexcept { return end_; }

    /// Adds `entry`, doubling the storage when it is full.
    PATHFINDER_HOT_INLINE void push(const open_entry &entry) {
        if (end_ >= capacity_) { // >=: a moved-from storage is empty
            data_ = grow(*storage_);
            capacity_ = storage_->size();
        }
        ++end_;
        sift_up(end_ - 1, entry);
    }

    /// Removes the best entry. Precondition: not empty.
    PATHFINDER_HOT_INLINE void pop() noexcept {
        const std::size_t last = --end_;
        if (last == 1) { return; }
        const open_entry moving = data_[last];
        open_entry *const data = data_;
        std::size_t hole = 1;
        std::size_t child = 2;
        while (child + 1 < last) { // valid indices 1 .. last - 1
            child += static_cast<std::size_t>(open_before(data[child + 1], data[child]));
            data[hole] = data[child];
            hole = child;
            child = 2 * hole;
        }
        if (child < last) {
            data[hole] = data[child];
            hole = child;
        }
        sift_up(hole, moving);
    }

    /// Pops the top and pushes `entry` in one pass (a sift-down from the root that stops where
    /// `entry` belongs, usually near the top since it is a fresh, good successor). Returns the old
    /// top. Precondition: not empty.
    [[nodiscard]] PATHFINDER_HOT_INLINE open_entry replace_top(const open_entry &entry) noexcept {
        open_entry *const data = data_;
        const open_entry old_top = data[1];
        const std::size_t end = end_;
        std::size_t hole = 1;
        for (std::size_t child = 2; child < end; child = 2 * hole) {
            child += static_cast<std::size_t>(child + 1 < end &&
                                              open_before(data[child + 1], data[child]));
            if (!open_before(data[child], entry)) { break; }
            data[hole] = data[child];
            hole = child;
        }
        data[hole] = entry;
        return old_top;
    }

  private:
    PATHFINDER_HOT_INLINE void sift_up(std::size_t hole, const open_entry &entry) noexcept {
        open_entry *const data = data_;
        while (hole > 1) {
            const std::size_t parent = hole / 2;
            if (!open_before(entry, data[parent])) { break; }
            data[hole] = data[parent];
            hole = parent;
        }
        data[hole] = entry;
    }

    /// Doubles the storage; rare, so kept out of the loop (and static, so the handle's address
    /// never escapes and its fields can live in registers).
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((noinline))
#endif
    static open_entry *
    grow(std::vector<open_entry> &storage) {
        storage.resize(std::max<std::size_t>(16, 2 * storage.size()));
        return storage.data();
    }

    std::vector<open_entry> *storage_;
    open_entry *data_;
    std::size_t end_;
    std::size_t capacity_;
};

/// True for expansion policies whose steps are all orthogonal with integer costs
/// (`static constexpr bool orthogonal_steps = true;`): then g has no sqrt(2) part.
template<typename Policy, typename = void>
struct orthogonal_integer_steps : std::false_type {};
template<typename Policy>
struct orthogonal_integer_steps<Policy, std::void_t<decltype(Policy::orthogonal_steps)>>
    : std::bool_constant<Policy::orthogonal_steps> {};

/// True for heuristics with an integer `integral(dx, dy)` equal to their value.
template<typename Heuristic, typename = void>
struct integral_heuristic : std::false_type {};
template<typename Heuristic>
struct integral_heuristic<Heuristic,
                          std::void_t<decltype(std::declval<const Heuristic &>().integral(0, 0))>>
    : std::true_type {};

/// True for heuristics whose integer values depend on a run-time choice: they say so through
/// `bool integer_valued() const`.
template<typename Heuristic, typename = void>
struct run_time_integral : std::false_type {};
template<typename Heuristic>
struct run_time_integral<Heuristic,
                         std::void_t<decltype(std::declval<const Heuristic &>().integer_valued())>>
    : std::true_type {};

/// True when `heuristic` has integer values (then `integral` gives them).
template<typename Heuristic>
[[nodiscard]] constexpr bool integer_valued(const Heuristic &heuristic) noexcept {
    if constexpr (run_time_integral<Heuristic>::value) {
        return heuristic.integer_valued();
    } else {
        (void)heuristic;
        return integral_heuristic<Heuristic>::value;
    }
}

/// The one search loop of pathfinder: best-first search over a grid, generic over an expansion
/// policy (which successors a node has and what each step costs) and a heuristic. A*,
/// Dijkstra (zero heuristic), weighted A* and JPS are all this loop with different arguments.
///
/// Policy: `template<class Visit> void expand(std::int32_t x, std::int32_t y, cell_id parent,
/// Visit &&visit) const` calling `visit(nx, ny, orth, diag)` for each successor, the step cost
/// being `orth + diag * sqrt(2)` (std::uint32_t parts). Heuristic: `parts(dx, dy)` giving the
/// estimate as a pair (a, b) meaning a + b sqrt(2).
///
/// The best successor of an expansion skips the heap when it would be the next node popped
/// anyway (it comes strictly before the heap's top): on open ground, where f stays constant
/// along the way to the goal, most expansions then cost no heap operation at all. Otherwise it
/// takes the top's place in one sift-down (pop and push in one pass). The order of expansions
/// is the heap's order, so both change speed only.
class best_first_state {
  public:
    /// Sizes the state for a width x height map; O(1) when it already is.
    void resize(std::int32_t width, std::int32_t height) {
        const std::size_t cells =
            static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        if (width == width_ && height == height_ && nodes_.size() == cells) { return; }
        width_ = width;
        height_ = height;
        nodes_.assign(cells, search_node{0, 0, invalid_cell});
        stamps_.assign(cells, 0);
        search_id_ = 0;
    }

    /// Starts a new search from `start` to `goal`; O(1) amortised.
    void begin(point start, point goal) {
        if (search_id_ >= 0x7FFFFFFEu) { // stamps would wrap: clear once every 2^31 searches
            std::fill(stamps_.begin(), stamps_.end(), 0u);
            search_id_ = 0;
        }
        ++search_id_;
        open_end_ = 1;
        has_next_ = false;
        goal_ = goal;
        reset_result();
        done_ = false;
        nodes_[dense(start.x, start.y)] = search_node{0, 0, invalid_cell};
        stamps_[dense(start.x, start.y)] = open_stamp();
        next_ = open_entry::make(0.0, 0.0, start.x, start.y);
        has_next_ = true;
        result_.generated = 1;
        result_.status = search_status::limit_reached;
    }

    /// Starts and at once ends a search that has no path (blocked endpoint, other component).
    void begin_empty() {
        reset_result();
        done_ = true;
    }

    /// Expands at most `max_expansions` nodes. Returns the status: found, no_path, or
    /// limit_reached (call again to continue).
    template<typename Policy, typename Heuristic>
    search_status run(const Policy &policy, const Heuristic &heuristic, double weight,
                      std::uint64_t max_expansions) {
        // Orthogonal steps, an integer-valued heuristic and weight 1: g and f are integers, and a
        // loop compiled for that case computes them without floating point.
        if constexpr (orthogonal_integer_steps<Policy>::value &&
                      integral_heuristic<Heuristic>::value) {
            if (weight == 1.0 && integer_valued(heuristic)) {
                return run_loop<true>(policy, heuristic, weight, max_expansions);
            }
        }
        return run_loop<false>(policy, heuristic, weight, max_expansions);
    }

    /// The result so far (complete once run() returned found or no_path).
    [[nodiscard]] search_result &result() noexcept { return result_; }

  private:
    template<bool IntegralCosts, typename Policy, typename Heuristic>
    search_status run_loop(const Policy &policy, const Heuristic &heuristic, double weight,
                           std::uint64_t max_expansions) {
        if (done_) { return result_.status; }
        // While the loop runs the search reads as finished without a path: if an allocation
        // throws, the heap size and counters in locals are lost, and a resume() must not
        // continue from that state. The budget exit restores limit_reached.
        done_ = true;
        result_.status = search_status::no_path;
        const std::uint32_t open_mark = open_stamp();
        const std::uint32_t closed_mark = open_mark + 1;
        const std::int32_t gx = goal_.x, gy = goal_.y;
        std::uint64_t budget = max_expansions;
        // Counters and the bypass slot live in locals inside the loop (members would be
        // reloaded after every store to the node array) and are written back on every exit.
        std::uint64_t expanded = result_.expanded, generated = result_.generated;
        open_entry next_entry = next_;
        bool has_next = has_next_;
        open_heap open{open_storage_, open_end_};
        const auto save = [&] {
            open_end_ = open.end();
            result_.expanded = expanded;
            result_.generated = generated;
            next_ = next_entry;
            has_next_ = has_next;
        };
        const std::uint32_t goal_key =
            (static_cast<std::uint32_t>(static_cast<std::uint16_t>(gy)) << 16) |
            static_cast<std::uint16_t>(gx);
        search_node *const nodes = nodes_.data();
        std::uint32_t *const stamps = stamps_.data();
        const std::size_t width = static_cast<std::size_t>(width_);
        while (has_next || !open.empty()) {
            open_entry top;
            if (has_next) {
                top = next_entry;
                has_next = false;
            } else {
                top = open.top();
                open.pop();
            }
            const std::int32_t top_x = top.x(), top_y = top.y();
            const cell_id current = static_cast<cell_id>(static_cast<std::size_t>(top_y) * width +
                                                         static_cast<std::size_t>(top_x));
            search_node &node = nodes[current];
            // A node improved after it was pushed has an older entry with a larger f; the better
            // entry pops first and closes it, so closed entries are the only stale ones.
            if (stamps[current] == closed_mark) { continue; }
            if (static_cast<std::uint32_t>(top.lo) == goal_key) { // (y << 16 | x) == the goal's
                save();
                finish_found(exact_cost(node.orth, node.diag));
                return result_.status;
            }
            if (budget == 0) { // put it back: the next call resumes exactly here
                next_entry = top;
                has_next = true;
                save();
                done_ = false;
                result_.status = search_status::limit_reached;
                return result_.status;
            }
            --budget;
            stamps[current] = closed_mark;
            ++expanded;
            const std::uint32_t g_orth = node.orth, g_diag = node.diag;
            bool have_best = false;
            open_entry best{};
            // Keeps the best successor of this expansion aside; the others go to the heap.
            const auto offer = [&](const open_entry &entry) PATHFINDER_INLINE_LAMBDA {
                ++generated;
                if (!have_best) {
                    best = entry;
                    have_best = true;
                } else if (open_before(entry, best)) {
                    open.push(best);
                    best = entry;
                } else {
                    open.push(entry);
                }
            };
            policy.expand(
                top_x, top_y, node.parent,
                [&](std::int32_t nx, std::int32_t ny, std::uint32_t orth, std::uint32_t diag)
                    PATHFINDER_INLINE_LAMBDA {
                        const std::size_t next_id =
                            static_cast<std::size_t>(ny) * width + static_cast<std::size_t>(nx);
                        std::uint32_t &next_stamp = stamps[next_id];
                        // Closed first (the parent always is): consistent heuristics never
                        // improve a closed node, so nothing else needs reading.
                        if (next_stamp == closed_mark) { return; }
                        search_node &next = nodes[next_id];
                        if constexpr (IntegralCosts) {
                            // The same values the general path computes, in integers.
                            const std::uint32_t next_orth = g_orth + orth;
                            if (next_stamp == open_mark && next_orth >= next.orth) { return; }
                            next = search_node{next_orth, 0u, current};
                            next_stamp = open_mark;
                            const std::int64_t f =
                                std::int64_t{next_orth} +
                                heuristic.integral(std::abs(nx - gx), std::abs(ny - gy));
                            offer(open_entry::make(static_cast<double>(f),
                                                   static_cast<double>(next_orth), nx, ny));
                            return;
                        }
                        const std::uint32_t next_orth = g_orth + orth, next_diag = g_diag + diag;
                        const double next_g = exact_cost(next_orth, next_diag);
                        if (next_stamp == open_mark && next_g >= exact_cost(next.orth, next.diag)) {
                            return;
                        }
                        next = search_node{next_orth, next_diag, current};
                        next_stamp = open_mark;
                        const auto estimate = heuristic.parts(std::abs(nx - gx), std::abs(ny - gy));
                        const open_entry entry =
                            open_entry::make(exact_cost(next_orth + weight * estimate.first,
                                                        next_diag + weight * estimate.second),
                                             next_g, nx, ny);
                        offer(entry);
                    });
            if (have_best) {
                // The next node to expand is `best` if it beats the heap's top (then it skips the
                // heap), else the top, which `best` replaces in one sift-down instead of a push
                // and a pop.
                next_entry =
                    open.empty() || open_before(best, open.top()) ? best : open.replace_top(best);
                has_next = true;
            }
        }
        save();
        return result_.status; // no_path, set above
    }

    [[nodiscard]] std::size_t dense(std::int32_t x, std::int32_t y) const noexcept {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(x);
    }
    [[nodiscard]] std::uint32_t open_stamp() const noexcept { return 2 * search_id_; }

    /// Clears the result but keeps the path's capacity, so repeated queries do not allocate.
    void reset_result() noexcept {
        result_.status = search_status::no_path;
        result_.path.clear();
        result_.cost = 0.0;
        result_.expanded = 0;
        result_.generated = 0;
    }

    /// Builds the path back from the goal; the status says found only once it is complete.
    void finish_found(double cost) {
        done_ = true;
        auto &path = result_.path;
        path.clear();
        // Cell ids fit cell_id: maps hold at most max_grid_cells cells.
        for (auto at = static_cast<cell_id>(dense(goal_.x, goal_.y)); at != invalid_cell;
             at = nodes_[at].parent) {
            path.push_back(point{static_cast<std::int32_t>(at % static_cast<cell_id>(width_)),
                                 static_cast<std::int32_t>(at / static_cast<cell_id>(width_))});
        }
        std::reverse(path.begin(), path.end());
        result_.cost = cost;
        result_.status = search_status::found;
    }

    std::int32_t width_{-1};
    std::int32_t height_{-1};
    std::vector<search_node> nodes_{};
    std::vector<std::uint32_t> stamps_{};
    std::vector<open_entry> open_storage_ =
        std::vector<open_entry>(16); // the heap's entries; [0] unused
    std::size_t open_end_{1};        // one past the heap's last entry
    std::uint32_t search_id_{0};
    point goal_{};
    search_result result_{};
    bool done_{true};
    open_entry next_{}; // the node to expand next when it bypassed the heap
    bool has_next_{false};
};

} // namespace pathfinder::detail

#endif
