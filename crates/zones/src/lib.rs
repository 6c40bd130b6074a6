//! Difference bound matrices (DBMs) and federations (finite unions of DBMs), the symbolic
//! representation of clock valuations a zone-based timed-game solver works on.
//!
//! This crate knows nothing of PuRSUE or of automata: it speaks of clocks, bounds and zones only.
//! The timed-game solver (`pursue-solver`) builds symbolic states and winning sets from it; nothing
//! in the workspace sits below it.
//!
//! # Bounds
//!
//! A [`Bound`] is `< c` or `≤ c`, packed in one `i32` as UDBM does: `raw = 2c | 1` for `≤ c`,
//! `raw = 2c` for `< c`, and `i32::MAX` for "no bound". Raw order is tightness order, so the
//! tighter of two bounds is the `min` of their raw values. Sums are `a + b - ((a | b) & 1)`
//! unless one side is infinite. Constants are limited to `±Bound::MAX_CONSTANT` (2²⁰) so that
//! closure cannot overflow.
//!
//! # Zones
//!
//! A [`Dbm`] of dimension `dim` describes `dim - 1` clocks `x_1 .. x_{dim-1}` and the reference
//! clock `x_0 = 0`. Entry `(i, j)` bounds `x_i - x_j`. All clocks are non-negative. A `Dbm` is
//! **always canonical** (shortest-path closed) **or the one empty DBM of its dimension** (every
//! entry `< 0`). Every operation keeps that form, so the derived `Eq` and `Hash` are set equality
//! and a hash of the set, as a Passed table needs. Storage is one `Box<[i32]>` of `dim²` entries.
//!
//! Operations: [`Dbm::universe`], [`Dbm::zero`], [`Dbm::empty`], [`Dbm::from_constraints`]
//! (Floyd-Warshall), [`Dbm::constrain`] (O(dim²) incremental closure), [`Dbm::up`],
//! [`Dbm::down`], [`Dbm::free`], [`Dbm::reset`], [`Dbm::intersect`], [`Dbm::intersects`],
//! [`Dbm::relation`] (one pass: equal, subset, superset, different), [`Dbm::subtract`],
//! [`Dbm::minimal_constraints`], [`Dbm::extrapolate_max_bounds`], [`Dbm::convex_hull`],
//! [`Dbm::contains_scaled`], [`Dbm::is_point`], [`Dbm::display`].
//!
//! # Extrapolation
//!
//! [`Dbm::extrapolate_max_bounds`] is the classical `Extra_M` (k-normalisation) with one maximal
//! constant per clock: on the canonical form, a bound on `x_i - x_j` above `M(x_i)` is dropped and
//! a bound below `-M(x_j)` becomes `< -M(x_j)`; then the matrix is closed again. Diagonal entries
//! of the zone are abstracted by the same rule as the others. That is exact (every added
//! valuation is region-equivalent to one in the zone) only when the model's guards, invariants
//! and query are **diagonal-free**; with diagonal constraints `Extra_M` is unsound (Bouyer), and
//! a caller must split zones along the diagonals first or reject such models. The result is a
//! function of the set, so extrapolated zones can be compared with `==`.
//!
//! # Federations
//!
//! A [`Federation`] is a union of non-empty canonical DBMs in which no DBM includes another.
//! It offers union (with inclusion pruning), intersection, subtraction (each DBM the subtrahend
//! meets is split along the subtrahend's minimal constraints into disjoint pieces, and only the
//! pieces are tested for inclusion: the DBMs it misses stay as they are), complement, `up`,
//! `down`, `free`, `reset`, `constrain`, exact inclusion and equality as sets, and
//! [`Federation::reduce`], which merges pairs of DBMs whose union is convex. Most pairs that
//! touch do not merge; `reduce` first tests, for each side, the piece of the hull beyond one
//! bound of the other side, whose bounds follow from the hull's without building it, and builds
//! the hull only for the pairs that pass. A [`Subtrahend`] keeps the minimal constraints of a
//! federation subtracted from several others, and [`Federation::zone_minus`] subtracts one from a
//! single zone without inclusion tests, since its pieces stay pairwise disjoint.
//!
//! # The safe timed predecessor
//!
//! [`Federation::predt`] is the closed `Pred_t` UPPAAL-TIGA uses, where ties go to the
//! environment: `Pred_t(G, B) = { v | ∃δ ≥ 0. v + δ ∈ G ∧ ∀δ' ∈ [0, δ]. v + δ' ∉ B }`. Both the
//! start and the arrival point must avoid `B`, so `Pred_t(G, G) = ∅`. For convex `G` and `B`,
//! `Pred_t(G, B) = (G↓ \ B↓) ∪ ((G ∩ B↓) \ B)↓`; it distributes over the DBMs of `G`, and for one
//! convex `G` it is the intersection over the DBMs of `B`. [`Federation::predt_restricted`] also
//! intersects with a zone early, which keeps the intermediate federations small.
//!
//! # Size of results compared with UDBM
//!
//! Over the shared test vectors (`tests/vectors.rs` prints these totals), our results hold at
//! most as many DBMs as UDBM 2.0.14's: up 668 vs 729, down 670 vs 760, reset 524 vs 600, free
//! 503 vs 553, intersect 772 vs 787, union 1180 vs 1237, subtract 868 vs 908, predt 1503 vs 1517
//! (1384 after [`Federation::reduce`]), canon and extrapolate equal (428, 651).
//!
//! # Printing
//!
//! [`Dbm::display`] and [`Federation::display`] print UPPAAL-TIGA's syntax with caller-supplied
//! clock names: `1<x && x<=3 && y-x<2`, `x==1`, `(x<1) || (1<=x && x<2)`; the universe prints
//! as `true` and an empty set as `false`.

mod bound;
mod dbm;
mod federation;
mod print;

pub use bound::{Bound, Strictness};
pub use dbm::{Constraint, Dbm, Relation};
pub use federation::{Federation, Subtrahend};

#[cfg(test)]
mod tests {
    /// Zones travel between solver threads.
    #[test]
    fn values_are_send_and_sync() {
        fn assert_send_sync<T: Send + Sync + Clone>() {}
        assert_send_sync::<super::Dbm>();
        assert_send_sync::<super::Federation>();
    }
}
