// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_SEARCH_INCREMENTAL_HPP
#define PATHFINDER_SEARCH_INCREMENTAL_HPP

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "../config/config.hpp"
#include "../core/point.hpp"
#include "../grid/grid.hpp"
#include "astar.hpp"
#include "best_first.hpp"
#include "heuristics.hpp"
#include "options.hpp"
#include "result.hpp"

namespace pathfinder {

/// Settings of an incremental search (LPA*, D* Lite): the move model and heuristic of A*. The
/// heuristic must be consistent under the move model (every kind is, except manhattan under
/// 8-connectivity); there is no weight and no expansion limit.
struct incremental_options {
    move_model moves{};                                  ///< Connectivity and corner rule.
    heuristic_kind heuristic{heuristic_kind::automatic}; ///< Distance estimate.
};

/// Work counters of an incremental searcher since its last reset().
struct incremental_stats {
    std::uint64_t expanded{0};  ///< Vertices taken off the queue and made consistent.
    std::uint64_t generated{0}; ///< Vertices inserted into the queue or re-keyed there.
    std::uint64_t rekeyed{0};   ///< Queue entries re-keyed because the target moved (k_m).
    std::uint64_t replans{0};   ///< Calls of compute() that searched.
    std::uint64_t updates{0};   ///< Cells reported changed.
};

namespace detail {

/// Per-cell state of an incremental search: this 24-byte record, g and rhs as exact integer
/// parts (orth + diag sqrt(2), as A*'s search_node), the cell's position in the queue (0: not
/// queued) and the stamp of the search that last touched it (an older stamp reads as g = rhs =
/// infinity, not queued, so reset() is O(1)); and, in an array of its own, one byte naming the
/// neighbour its rhs rests on, along which the path is walked.
struct incremental_node {
    std::uint32_t g_orth;
    std::uint32_t g_diag;
    std::uint32_t rhs_orth;
    std::uint32_t rhs_diag;
    std::uint32_t heap_pos;
    std::uint32_t stamp;
};
static_assert(sizeof(incremental_node) == 24, "incremental state must stay at 24 bytes a cell");
/// Bytes of incremental search state a map cell costs: the record and its direction byte.
inline constexpr std::size_t incremental_bytes_per_cell = sizeof(incremental_node) + 1;

/// An exact cost orth + diag sqrt(2), or infinity (infinite_parts).
struct exact_parts {
    std::uint32_t orth;
    std::uint32_t diag;
};
/// The orth part of an infinite cost.
inline constexpr std::uint32_t infinite_part = 0xFFFFFFFFu;
/// Infinity as exact parts: its value (about 1.0e10) exceeds every finite cost, whose parts sum
/// to less than 2^32 (so its value is below 1.5 * 2^32): comparisons need no test for it.
inline constexpr exact_parts infinite_parts{infinite_part, infinite_part};

/// The value of `p` (of infinite_parts: a value above every finite cost).
[[nodiscard]] PATHFINDER_HOT_INLINE double value_of(exact_parts p) noexcept {
    return exact_cost(p.orth, p.diag);
}

/// A cell by id and position (both, so neither is recomputed from the other).
struct cell_ref {
    std::uint32_t id; ///< y * width + x.
    point p;          ///< (x, y).
};

/// The heuristic of an incremental search as exact parts: the linear kinds as A* computes them,
/// euclidean as one irrational part.
struct incremental_heuristic {
    linear_heuristic linear{1, -1, 1}; ///< Coefficients unless euclidean.
    bool euclidean{false};             ///< True for heuristics::euclidean.

    /// The heuristic of `kind` under `moves` (automatic resolved).
    [[nodiscard]] static constexpr incremental_heuristic of(heuristic_kind kind,
                                                            connectivity moves) noexcept {
        return resolve(kind, moves) == heuristic_kind::euclidean
                   ? incremental_heuristic{linear_heuristic{0, 0, 0}, true}
                   : incremental_heuristic{linear_heuristic::of(kind, moves), false};
    }
    /// The estimate between a and b as (a, b) meaning a + b sqrt(2).
    [[nodiscard]] std::pair<double, double> parts(point a, point b) const noexcept {
        const std::int32_t dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
        if (euclidean) { return heuristics::euclidean{}.parts(dx, dy); }
        return linear.parts(dx, dy);
    }
};

/// Queue entry of an incremental search: the 128-bit key of open_entry, with one bit more in
/// front of g. hi: the bits of k1 = min(g, rhs) + h + k_m. lo, from the top: 1 for an
/// overconsistent vertex (rhs < g), 0 for an underconsistent one, so that among equal k1 the
/// underconsistent ones come first; the inverted bits of min(g, rhs) as a float (31 bits: it is
/// never negative), so that among equal k1 the larger g comes first as in A*; then the cell id
/// (y * width + x, so the order of y, then x).
struct incremental_entry {
    std::uint64_t lo;
    std::uint64_t hi;

    /// The key of cell `id` with first key `k1` and `k2` = min(g, rhs).
    [[nodiscard]] static PATHFINDER_HOT_INLINE incremental_entry make(double k1, double k2,
                                                                      bool overconsistent,
                                                                      std::uint32_t id) noexcept {
        const std::uint64_t lo = (static_cast<std::uint64_t>(overconsistent) << 63) |
                                 (static_cast<std::uint64_t>(~float_bits(k2) & 0x7FFFFFFFu) << 32) |
                                 id;
        return incremental_entry{lo, double_bits(k1)};
    }
    /// The first key.
    [[nodiscard]] double k1() const noexcept {
        double v = 0;
        std::memcpy(&v, &hi, sizeof v);
        return v;
    }
    /// True for an overconsistent vertex.
    [[nodiscard]] bool overconsistent() const noexcept { return (lo >> 63) != 0; }
    /// The cell id.
    [[nodiscard]] std::uint32_t cell() const noexcept { return static_cast<std::uint32_t>(lo); }
    /// Lexicographic order on (hi, lo): the smaller key leaves the queue first.
    [[nodiscard]] friend PATHFINDER_HOT_INLINE bool operator<(const incremental_entry &a,
                                                              const incremental_entry &b) noexcept {
#if defined(__SIZEOF_INT128__)
        __extension__ typedef unsigned __int128 u128; // as open_before: one compare, no branch
        return ((static_cast<u128>(a.hi) << 64) | a.lo) < ((static_cast<u128>(b.hi) << 64) | b.lo);
#else
        return (a.hi < b.hi) | ((a.hi == b.hi) & (a.lo < b.lo));
#endif
    }
};

/// The shared core of LPA* and D* Lite (Koenig and Likhachev 2002, the optimised versions):
/// an incremental best-first search that keeps g (cost from the source) and rhs (its one-step
/// lookahead) for every cell it touched, and a queue of the locally inconsistent cells (g !=
/// rhs), with decrease-key and remove (an indexed binary heap whose positions live in the
/// cells' records). The search runs from the source towards the target: LPA* is it with source
/// = start and target = goal, D* Lite with source = goal and target = the agent, whose moves
/// are absorbed by the key modifier k_m instead of re-keying the queue.
///
/// Costs are A*'s: entering a cell costs its value, diagonals sqrt(2) times that, the corner
/// rule as configured; `Backward` says the search runs against the moves (D* Lite: g is the
/// cost from a cell to the source), so the entered cell of an edge is the one nearer the
/// source. Ties on k1 go to underconsistent vertices first (needed for correctness, see
/// compute()), then to the larger g, as A* breaks them.
template<typename Cell, bool Backward>
class incremental_core {
  public:
    /// A core over `map` (which must outlive it) with `options`.
    incremental_core(const basic_grid<Cell> &map, incremental_options options)
        : map_{&map}, options_{options}, heuristic_{incremental_heuristic::of(
                                             options.heuristic, options.moves.connectivity)} {
        PATHFINDER_ASSERT(admissible(options.heuristic, options.moves.connectivity),
                          "incremental search needs a consistent heuristic");
        resize();
    }

    /// The options.
    [[nodiscard]] const incremental_options &options() const noexcept { return options_; }

    /// Forgets every g and rhs (O(1): a new stamp) and starts a search from `source` towards
    /// `target`. Resizes the state if the map's size changed. Preconditions: both on the map.
    void reset(point source, point target) {
        PATHFINDER_ASSERT(map_->contains(source) && map_->contains(target),
                          "incremental search endpoints off the map");
        resize();
        if (stamp_ >= 0xFFFFFFFEu) {
            for (auto &n : nodes_) {
                n.stamp = 0;
            }
            stamp_ = 0;
        }
        ++stamp_;
        heap_.resize(1);
        source_ = source;
        source_id_ = id(source);
        target_ = target;
        anchor_ = target;
        km_orth_ = km_diag_ = 0.0;
        stats_ = incremental_stats{};
        set_rhs(touch(id(source)), exact_parts{0, 0});
        update_vertex(cell_ref{id(source), source});
        result_.status = search_status::no_path;
        result_.path.clear();
        result_.cost = 0.0;
        result_.expanded = result_.generated = 0;
    }

    /// The source (g = 0).
    [[nodiscard]] point source() const noexcept { return source_; }
    /// The target the next compute() searches for.
    [[nodiscard]] point target() const noexcept { return target_; }

    /// Moves the target to `p` (D* Lite: the agent moved): O(1), the queue keeps its keys and
    /// the next update adds h(old, new) to k_m. Precondition: on the map.
    void set_target(point p) noexcept {
        PATHFINDER_ASSERT(map_->contains(p), "incremental search target off the map");
        target_ = p;
    }

    /// Moves the source to `p` (a new goal for D* Lite, a new start for LPA*): the old source
    /// becomes an ordinary cell, `p` the new root. Precondition: on the map.
    void set_source(point p) {
        PATHFINDER_ASSERT(map_->contains(p), "incremental search source off the map");
        if (p == source_) { return; }
        sync_target();
        const cell_ref old{id(source_), source_};
        source_ = p;
        source_id_ = id(p);
        recompute_rhs(old);
        update_vertex(old);
        set_rhs(touch(source_id_), exact_parts{0, 0});
        update_vertex(cell_ref{source_id_, p});
    }

    /// Tells the search that cell `p` of the map changed (blocked, opened or a new cost): the
    /// rhs of the cell and of its neighbours are recomputed (entering costs and corner rules
    /// read the cell), and those that became inconsistent are queued. O(1). Call it after the
    /// change; several changes may be reported before the next compute().
    void cell_changed(point p) {
        PATHFINDER_ASSERT(map_->contains(p), "changed cell off the map");
        sync_target();
        ++stats_.updates;
        affected_.clear();
        add_neighbourhood(p);
        repair_affected();
    }

    /// cell_changed for each of `cells`, the cells near several of them repaired once. Does
    /// not allocate once its scratch list has reached 9 times the largest batch.
    void cells_changed(const std::vector<point> &cells) {
        sync_target();
        affected_.clear();
        for (const point p : cells) {
            PATHFINDER_ASSERT(map_->contains(p), "changed cell off the map");
            ++stats_.updates;
            add_neighbourhood(p);
        }
        std::sort(affected_.begin(), affected_.end(),
                  [](cell_ref a, cell_ref b) { return a.id < b.id; });
        affected_.erase(std::unique(affected_.begin(), affected_.end(),
                                    [](cell_ref a, cell_ref b) { return a.id == b.id; }),
                        affected_.end());
        repair_affected();
    }

    /// Brings g up to date for the target and returns the path from the target's side to the
    /// source's (the caller orients it), its cost and this call's expansions. No path (the
    /// target unreachable, or source or target blocked) gives no_path.
    const search_result &compute() {
        result_.path.clear();
        result_.cost = 0.0;
        result_.expanded = result_.generated = 0;
        result_.status = search_status::no_path;
        if (!map_->passable(source_) || !map_->passable(target_)) { return result_; }
        sync_target();
        ++stats_.replans;
        const std::uint64_t expanded_before = stats_.expanded, generated_before = stats_.generated;
        const std::uint32_t target_id = id(target_);
        // The loop ends when the target is consistent and no queued vertex comes before it:
        // none has a smaller k1, and none with the same k1 is underconsistent. A vertex left
        // with k1 equal to the target's is then overconsistent, and cannot lower the target's
        // cost or lie on a shorter path (the usual proof that g(target) is exact goes through
        // unchanged: a vertex that could has k1 below the target's, or equal and is
        // underconsistent). The paper breaks ties towards the smaller g, which expands every
        // vertex of the target's k1 first; this order stops as soon as it may.
        while (heap_.size() > 1) {
            const incremental_node &tn = node(target_id);
            const incremental_entry top = heap_[1];
            if (tn.g_orth == tn.rhs_orth && tn.g_diag == tn.rhs_diag &&
                tn.g_orth != infinite_part) {
                const double target_k1 = exact_cost(tn.g_orth + km_orth_, tn.g_diag + km_diag_);
                const double top_k1 = top.k1();
                if (top_k1 > target_k1 || (top_k1 == target_k1 && top.overconsistent())) { break; }
            }
            const std::uint32_t uid = top.cell();
            const cell_ref u{uid, position(uid)};
            incremental_node &un = nodes_[uid];
            const incremental_entry fresh = key(u, un);
            if (top < fresh) { // stale k1 (the target moved since it was queued): re-key
                heap_[1] = fresh;
                sift_down(1);
                ++stats_.generated;
                ++stats_.rekeyed;
                continue;
            }
            ++stats_.expanded;
            const exact_parts g_old = g_of(un);
            const exact_parts rhs = rhs_of(un);
            if (value_of(rhs) < value_of(g_old)) { // overconsistent: g becomes final
                un.g_orth = rhs.orth;
                un.g_diag = rhs.diag;
                remove(uid);
                for_each_dependent(u, [&](cell_ref s, exact_parts link) {
                    if (s.id == source_id_) { return; }
                    incremental_node &sn = touch(s.id);
                    const exact_parts through{rhs.orth + link.orth, rhs.diag + link.diag};
                    if (value_of(through) < value_of(rhs_of(sn))) {
                        set_rhs(sn, through);
                        next_[s.id] = direction(s.p, u.p);
                        update_vertex(s);
                    }
                });
            } else { // underconsistent: g to infinity, then repair what rested on it
                un.g_orth = un.g_diag = infinite_part;
                for_each_dependent(u, [&](cell_ref s, exact_parts link) {
                    if (s.id == source_id_) { return; }
                    incremental_node &sn = touch(s.id);
                    // Equal exact parts, equal costs (sqrt(2) is irrational): rhs rested on u.
                    if (sn.rhs_orth == g_old.orth + link.orth &&
                        sn.rhs_diag == g_old.diag + link.diag) {
                        recompute_rhs(s);
                        update_vertex(s);
                    }
                });
                update_vertex(u);
            }
        }
        result_.expanded = stats_.expanded - expanded_before;
        result_.generated = stats_.generated - generated_before;
        const incremental_node &tn = node(target_id);
        if (tn.g_orth == infinite_part) { return result_; }
        // Walk from the target to the source, each step to the neighbour minimising
        // g + link: g falls strictly on the way, so the walk ends at the source.
        cell_ref at{target_id, target_};
        result_.path.push_back(target_);
        const std::size_t most = map_->size();
        const auto w = static_cast<std::int32_t>(width_);
        while (at.id != source_id_ && result_.path.size() <= most) {
            const std::int32_t d = next_[at.id], dx = d % 3 - 1, dy = d / 3 - 1;
            at =
                cell_ref{static_cast<std::uint32_t>(static_cast<std::int32_t>(at.id) + dy * w + dx),
                         point{at.p.x + dx, at.p.y + dy}};
            result_.path.push_back(at.p);
        }
        PATHFINDER_ASSERT(at.id == source_id_, "incremental search path walk did not end");
        result_.cost = value_of(g_of(tn));
        result_.status = search_status::found;
        return result_;
    }

    /// The latest result.
    [[nodiscard]] const search_result &result() const noexcept { return result_; }
    /// The latest result, for the wrappers to orient its path.
    [[nodiscard]] search_result &result() noexcept { return result_; }

    /// Counters since the last reset().
    [[nodiscard]] const incremental_stats &stats() const noexcept { return stats_; }

    /// g of `p`: its cost to (D* Lite) or from (LPA*) the source as last computed, +infinity
    /// when not known. Exact for the cells of the latest path.
    [[nodiscard]] double g(point p) const noexcept {
        if (!map_->contains(p)) { return std::numeric_limits<double>::infinity(); }
        const incremental_node &n = node(id(p));
        return n.g_orth == infinite_part ? std::numeric_limits<double>::infinity()
                                         : value_of(g_of(n));
    }

    /// Vertices queued now.
    [[nodiscard]] std::size_t queued() const noexcept { return heap_.size() - 1; }

  private:
    [[nodiscard]] std::uint32_t id(point p) const noexcept {
        return static_cast<std::uint32_t>(p.y) * static_cast<std::uint32_t>(width_) +
               static_cast<std::uint32_t>(p.x);
    }
    [[nodiscard]] point position(std::uint32_t i) const noexcept {
        const auto w = static_cast<std::uint32_t>(width_);
        return point{static_cast<std::int32_t>(i % w), static_cast<std::int32_t>(i / w)};
    }

    void resize() {
        if (width_ == map_->width() && height_ == map_->height()) { return; }
        width_ = map_->width();
        height_ = map_->height();
        nodes_.assign(map_->size(), untouched_);
        next_.assign(map_->size(), std::uint8_t{4});
        stamp_ = 0;
        heap_.assign(1, incremental_entry{0, 0});
        heap_.reserve(std::min<std::size_t>(map_->size() + 1, 1u << 12));
    }

    /// The record of cell `i`, read-only: a stale one reads as untouched.
    [[nodiscard]] PATHFINDER_HOT_INLINE const incremental_node &
    node(std::uint32_t i) const noexcept {
        return nodes_[i].stamp == stamp_ ? nodes_[i] : untouched_;
    }
    /// The record of cell `i`, initialised for this search when stale.
    PATHFINDER_HOT_INLINE incremental_node &touch(std::uint32_t i) noexcept {
        incremental_node &n = nodes_[i];
        if (n.stamp != stamp_) {
            n = untouched_;
            n.stamp = stamp_;
        }
        return n;
    }
    [[nodiscard]] static exact_parts g_of(const incremental_node &n) noexcept {
        return exact_parts{n.g_orth, n.g_diag};
    }
    [[nodiscard]] static exact_parts rhs_of(const incremental_node &n) noexcept {
        return exact_parts{n.rhs_orth, n.rhs_diag};
    }
    static void set_rhs(incremental_node &n, exact_parts p) noexcept {
        n.rhs_orth = p.orth;
        n.rhs_diag = p.diag;
    }

    /// Adds h(anchor, target) to k_m when the target moved since the queue's keys were made.
    void sync_target() noexcept {
        if (anchor_ == target_) { return; }
        const auto [a, b] = heuristic_.parts(anchor_, target_);
        km_orth_ += a;
        km_diag_ += b;
        anchor_ = target_;
    }

    /// The cost of a move entering a cell of value `c`, as exact parts.
    [[nodiscard]] static PATHFINDER_HOT_INLINE exact_parts step(std::uint32_t c,
                                                                bool diagonal) noexcept {
        return diagonal ? exact_parts{0, c} : exact_parts{c, 0};
    }

    /// Calls `visit(s, own, other, diagonal)` for each neighbour s of cell `u` joined to it by
    /// a legal move: `own` is u's value, `other` s's, `diagonal` whether the move is one. A
    /// blocked cell has none.
    template<typename Visit>
    PATHFINDER_HOT_INLINE void for_each_neighbour(cell_ref u, Visit &&visit) const {
        const std::int32_t stride = map_->padded_width();
        const auto w = static_cast<std::uint32_t>(width_);
        const Cell *here = map_->padded_data() + map_->padded_index(u.p.x, u.p.y);
        const auto own = static_cast<std::uint32_t>(*here);
        if (own == 0) { return; }
        const Cell up = here[-stride], right = here[1], down = here[stride], left = here[-1];
        const auto value = [](Cell c) { return static_cast<std::uint32_t>(c); };
        const std::uint32_t i = u.id;
        const std::int32_t x = u.p.x, y = u.p.y;
        if (up != 0) { visit(cell_ref{i - w, {x, y - 1}}, own, value(up), false); }
        if (right != 0) { visit(cell_ref{i + 1, {x + 1, y}}, own, value(right), false); }
        if (down != 0) { visit(cell_ref{i + w, {x, y + 1}}, own, value(down), false); }
        if (left != 0) { visit(cell_ref{i - 1, {x - 1, y}}, own, value(left), false); }
        if (options_.moves.connectivity == connectivity::eight) {
            const std::uint32_t need = options_.moves.corners == corner_rule::no_cutting ? 2u : 1u;
            const auto diagonal = [&](Cell side_a, Cell side_b, Cell target, cell_ref s) {
                if (target == 0) { return; }
                const std::uint32_t sides = static_cast<std::uint32_t>(side_a != 0) +
                                            static_cast<std::uint32_t>(side_b != 0);
                if (sides >= need) { visit(s, own, value(target), true); }
            };
            diagonal(up, right, here[1 - stride], cell_ref{i - w + 1, {x + 1, y - 1}});
            diagonal(down, right, here[1 + stride], cell_ref{i + w + 1, {x + 1, y + 1}});
            diagonal(down, left, here[stride - 1], cell_ref{i + w - 1, {x - 1, y + 1}});
            diagonal(up, left, here[-1 - stride], cell_ref{i - w - 1, {x - 1, y - 1}});
        }
    }

    /// Calls `visit(s, link)` for each neighbour s whose rhs may rest on g(u), `link` being the
    /// cost of the move between them: its entered cell is the one nearer the source when the
    /// search runs backward (u), the other one when forward.
    template<typename Visit>
    PATHFINDER_HOT_INLINE void for_each_dependent(cell_ref u, Visit &&visit) const {
        for_each_neighbour(
            u, [&](cell_ref s, std::uint32_t own, std::uint32_t other, bool diagonal)
                   PATHFINDER_INLINE_LAMBDA { visit(s, step(Backward ? own : other, diagonal)); });
    }

    /// The neighbour of cell `s` minimising g + link, and that sum (infinite_parts when no
    /// neighbour has a g). The first in the neighbour order wins a tie.
    [[nodiscard]] std::pair<cell_ref, exact_parts> best_neighbour(cell_ref s) const {
        cell_ref best_cell = s;
        exact_parts best = infinite_parts;
        double best_value = value_of(infinite_parts);
        for_each_neighbour(s, [&](cell_ref u, std::uint32_t own, std::uint32_t other,
                                  bool diagonal) PATHFINDER_INLINE_LAMBDA {
            const incremental_node &un = node(u.id);
            if (un.g_orth == infinite_part) { return; }
            const exact_parts link = step(Backward ? other : own, diagonal);
            const exact_parts sum{un.g_orth + link.orth, un.g_diag + link.diag};
            const double v = value_of(sum);
            if (v < best_value) {
                best_value = v;
                best = sum;
                best_cell = u;
            }
        });
        return {best_cell, best};
    }

    /// Adds `p` and its neighbours on the map to affected_.
    void add_neighbourhood(point p) {
        for (std::int32_t dy = -1; dy <= 1; ++dy) {
            for (std::int32_t dx = -1; dx <= 1; ++dx) {
                const point q{p.x + dx, p.y + dy};
                if (map_->contains(q)) { affected_.push_back(cell_ref{id(q), q}); }
            }
        }
    }

    /// Recomputes the rhs of each affected cell (but the source's) and queues what became
    /// inconsistent.
    void repair_affected() {
        for (const cell_ref c : affected_) {
            if (c.id != source_id_) { recompute_rhs(c); }
            update_vertex(c);
        }
    }

    /// The direction from `from` to its neighbour `to`: (dx + 1) + 3 (dy + 1).
    [[nodiscard]] static std::uint8_t direction(point from, point to) noexcept {
        return static_cast<std::uint8_t>((to.x - from.x + 1) + 3 * (to.y - from.y + 1));
    }

    /// Sets rhs of cell `s` from its neighbours' g, and the neighbour it rests on.
    /// Precondition: not the source.
    void recompute_rhs(cell_ref s) {
        const auto [best_cell, best] = best_neighbour(s);
        set_rhs(touch(s.id), best);
        next_[s.id] = direction(s.p, best_cell.p);
    }

    /// The key of cell `u` (record `n`) now.
    [[nodiscard]] PATHFINDER_HOT_INLINE incremental_entry
    key(cell_ref u, const incremental_node &n) const noexcept {
        const exact_parts g = g_of(n), rhs = rhs_of(n);
        const bool over = value_of(rhs) < value_of(g);
        const exact_parts m = over ? rhs : g;
        const auto [ha, hb] = heuristic_.parts(target_, u.p);
        const double k1 = exact_cost(m.orth + ha + km_orth_, m.diag + hb + km_diag_);
        return incremental_entry::make(k1, exact_cost(m.orth, m.diag), over, u.id);
    }

    /// Queues cell `u`, re-keys it, or takes it off the queue, as its consistency says.
    void update_vertex(cell_ref u) {
        incremental_node &n = touch(u.id);
        const bool consistent = n.g_orth == n.rhs_orth && n.g_diag == n.rhs_diag;
        if (consistent) {
            if (n.heap_pos != 0) { remove(u.id); }
            return;
        }
        const incremental_entry k = key(u, n);
        ++stats_.generated;
        if (n.heap_pos == 0) {
            heap_.push_back(k);
            sift_up(heap_.size() - 1);
        } else {
            const std::size_t pos = n.heap_pos;
            const bool earlier = k < heap_[pos];
            heap_[pos] = k;
            if (earlier) {
                sift_up(pos);
            } else {
                sift_down(pos);
            }
        }
    }

    /// Takes cell `i` off the queue. Precondition: queued.
    void remove(std::uint32_t i) noexcept {
        const std::size_t pos = nodes_[i].heap_pos;
        nodes_[i].heap_pos = 0;
        const std::size_t last = heap_.size() - 1;
        const incremental_entry moved = heap_[last];
        heap_.pop_back();
        if (pos == last) { return; }
        const bool earlier = moved < heap_[pos];
        heap_[pos] = moved;
        if (earlier) {
            sift_up(pos);
        } else {
            sift_down(pos);
        }
    }

    PATHFINDER_HOT_INLINE void sift_up(std::size_t pos) noexcept {
        incremental_entry *const heap = heap_.data();
        const incremental_entry moving = heap[pos];
        while (pos > 1 && moving < heap[pos / 2]) {
            heap[pos] = heap[pos / 2];
            nodes_[heap[pos].cell()].heap_pos = static_cast<std::uint32_t>(pos);
            pos /= 2;
        }
        heap[pos] = moving;
        nodes_[moving.cell()].heap_pos = static_cast<std::uint32_t>(pos);
    }

    PATHFINDER_HOT_INLINE void sift_down(std::size_t pos) noexcept {
        incremental_entry *const heap = heap_.data();
        const incremental_entry moving = heap[pos];
        const std::size_t end = heap_.size();
        for (std::size_t child = 2 * pos; child < end; child = 2 * pos) {
            child += static_cast<std::size_t>(child + 1 < end && heap[child + 1] < heap[child]);
            if (!(heap[child] < moving)) { break; }
            heap[pos] = heap[child];
            nodes_[heap[pos].cell()].heap_pos = static_cast<std::uint32_t>(pos);
            pos = child;
        }
        heap[pos] = moving;
        nodes_[moving.cell()].heap_pos = static_cast<std::uint32_t>(pos);
    }

    const basic_grid<Cell> *map_;
    incremental_options options_;
    incremental_heuristic heuristic_;
    std::int32_t width_{-1};
    std::int32_t height_{-1};
    std::vector<incremental_node> nodes_{};
    // Per cell, the direction ((dx + 1) + 3 (dy + 1)) of the neighbour its rhs rests on (read
    // only where rhs is finite): the path is walked along it without scanning neighbours.
    std::vector<std::uint8_t> next_{};
    std::vector<cell_ref> affected_{};      // scratch of cell_changed: the cells to repair
    std::vector<incremental_entry> heap_{}; // [0] unused
    std::uint32_t stamp_{0};
    point source_{};
    std::uint32_t source_id_{0};
    point target_{};
    point anchor_{}; // the target when k_m was last brought up to date
    double km_orth_{0.0};
    double km_diag_{0.0};
    incremental_stats stats_{};
    search_result result_{};
    incremental_node untouched_{infinite_part, infinite_part, infinite_part, infinite_part, 0, 0};
};

} // namespace detail

} // namespace pathfinder

#endif
