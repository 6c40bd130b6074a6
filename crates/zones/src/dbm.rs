//! One convex zone: a difference bound matrix in canonical form.

use std::cell::RefCell;
use std::fmt;

use crate::bound::{
    Bound, INFINITY, LE_ZERO, LT_ZERO, add_raw, admits_scaled, negate_raw, raw_constant,
    sum_is_negative,
};
use crate::print::ZoneDisplay;

/// One constraint `x_left - x_right ≺ c`. Clock 0 is the reference clock, constantly 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Constraint {
    /// The clock on the positive side.
    pub left: usize,
    /// The clock on the negative side.
    pub right: usize,
    /// The bound `≺ c`.
    pub bound: Bound,
}

impl Constraint {
    /// `x_left - x_right ≺ c`.
    pub fn new(left: usize, right: usize, bound: Bound) -> Constraint {
        Constraint { left, right, bound }
    }

    /// `x_clock ≺ c`.
    pub fn upper(clock: usize, bound: Bound) -> Constraint {
        Constraint::new(clock, 0, bound)
    }

    /// `x_clock ≻ c`, that is `0 - x_clock ≺ -c`; `bound` gives the constant `c` and the
    /// strictness (`Bound::lt(2)` means `x > 2`, `Bound::le(2)` means `x ≥ 2`).
    ///
    /// # Panics
    /// When `bound` is infinite.
    pub fn lower(clock: usize, bound: Bound) -> Constraint {
        let constant = bound.constant().expect("a lower bound needs a finite constant");
        Constraint::new(0, clock, Bound::new(-constant, bound.strictness()))
    }

    /// The complement `x_right - x_left ≺' -c`.
    ///
    /// # Panics
    /// When the bound is infinite (its complement is empty).
    pub fn negated(self) -> Constraint {
        Constraint::new(self.right, self.left, self.bound.negated())
    }
}

/// How two zones compare as sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Relation {
    /// The same set.
    Equal,
    /// The left one is strictly included in the right one.
    Subset,
    /// The left one strictly includes the right one.
    Superset,
    /// Neither includes the other.
    Different,
}

/// A zone over `dim - 1` clocks `x_1 .. x_{dim-1}` and the reference clock `x_0 = 0`, every clock
/// non-negative.
///
/// Entry `(i, j)` bounds `x_i - x_j`. **Invariant:** the matrix is either canonical (every entry
/// is the tightest bound implied by the others, the diagonal is `≤ 0`, row 0 is at most `≤ 0`)
/// or the single empty matrix of its dimension, whose entries are all `< 0`. So the derived
/// `Eq` and `Hash` are set equality and a hash of the set.
#[derive(PartialEq, Eq, Hash)]
pub struct Dbm {
    dim: usize,
    bounds: Box<[i32]>,
}

thread_local! {
    /// The matrices of dropped DBMs, for the next clones of the same size. A solver clones and
    /// drops millions of DBMs, and taking a matrix from here costs less than the allocator does
    /// (1.6 to 5.2 % of the instructions of the solver's benchmark games, docs/performance.md).
    static SPARE_MATRICES: RefCell<Vec<Box<[i32]>>> = const { RefCell::new(Vec::new()) };
}

/// How many spare matrices a thread keeps at most.
const SPARE_LIMIT: usize = 1024;

impl Clone for Dbm {
    fn clone(&self) -> Dbm {
        let len = self.bounds.len();
        // The list is out of reach while the thread ends; the allocator serves then.
        let spare = SPARE_MATRICES
            .try_with(|spare| spare.try_borrow_mut().ok()?.pop_if(|matrix| matrix.len() == len))
            .ok()
            .flatten();
        let bounds = match spare {
            Some(mut matrix) => {
                matrix.copy_from_slice(&self.bounds);
                matrix
            }
            None => self.bounds.clone(),
        };
        Dbm { dim: self.dim, bounds }
    }
}

impl Drop for Dbm {
    fn drop(&mut self) {
        let matrix = std::mem::take(&mut self.bounds);
        let _ = SPARE_MATRICES.try_with(|spare| {
            let Ok(mut spare) = spare.try_borrow_mut() else { return };
            // Matrices of another dimension would never be taken again.
            if spare.last().is_some_and(|last| last.len() != matrix.len()) {
                spare.clear();
            }
            if spare.len() < SPARE_LIMIT {
                spare.push(matrix);
            }
        });
    }
}

impl Dbm {
    /// Every valuation with non-negative clocks.
    ///
    /// # Panics
    /// When `dim == 0`: dimension 1 (no clock, only the reference) is the smallest.
    pub fn universe(dim: usize) -> Dbm {
        assert!(dim >= 1, "a DBM holds at least the reference clock");
        let mut bounds = vec![INFINITY; dim * dim].into_boxed_slice();
        for j in 0..dim {
            bounds[j] = LE_ZERO;
            bounds[j * dim + j] = LE_ZERO;
        }
        Dbm { dim, bounds }
    }

    /// The single valuation where every clock is 0.
    pub fn zero(dim: usize) -> Dbm {
        assert!(dim >= 1, "a DBM holds at least the reference clock");
        Dbm { dim, bounds: vec![LE_ZERO; dim * dim].into_boxed_slice() }
    }

    /// The empty zone.
    pub fn empty(dim: usize) -> Dbm {
        assert!(dim >= 1, "a DBM holds at least the reference clock");
        Dbm { dim, bounds: vec![LT_ZERO; dim * dim].into_boxed_slice() }
    }

    /// The conjunction of `constraints` (and `x_k ≥ 0`), closed to canonical form.
    ///
    /// # Panics
    /// When a constraint names a clock `≥ dim`.
    pub fn from_constraints(dim: usize, constraints: impl IntoIterator<Item = Constraint>) -> Dbm {
        let mut dbm = Dbm::universe(dim);
        for constraint in constraints {
            let Constraint { left, right, bound } = constraint;
            dbm.check_clock(left);
            dbm.check_clock(right);
            let index = left * dim + right;
            if left == right {
                if bound.raw() < LE_ZERO {
                    return Dbm::empty(dim);
                }
            } else if bound.raw() < dbm.bounds[index] {
                dbm.bounds[index] = bound.raw();
            }
        }
        dbm.close();
        dbm
    }

    /// The number of clocks plus one (the reference clock).
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Whether the zone holds no valuation.
    pub fn is_empty(&self) -> bool {
        self.bounds[0] != LE_ZERO
    }

    /// Whether the zone is the whole non-negative orthant.
    pub fn is_universe(&self) -> bool {
        !self.is_empty()
            && (1..self.dim).all(|i| self.bounds[i * self.dim] == INFINITY)
            && (1..self.dim).all(|j| self.bounds[j] == LE_ZERO)
            && (1..self.dim)
                .all(|i| (1..self.dim).all(|j| i == j || self.bounds[i * self.dim + j] == INFINITY))
    }

    /// Whether the zone is a single valuation.
    pub fn is_point(&self) -> bool {
        !self.is_empty()
            && (1..self.dim).all(|i| add_raw(self.bounds[i * self.dim], self.bounds[i]) == LE_ZERO)
    }

    /// Whether some clock has no upper bound, so that time can elapse forever from some point.
    pub fn is_unbounded(&self) -> bool {
        !self.is_empty() && (1..self.dim).any(|i| self.bounds[i * self.dim] == INFINITY)
    }

    /// The tightest bound on `x_i - x_j` (all `< 0` when the zone is empty).
    pub fn bound(&self, i: usize, j: usize) -> Bound {
        self.check_clock(i);
        self.check_clock(j);
        Bound::from_raw(self.bounds[i * self.dim + j])
    }

    /// Whether the valuation `values[k - 1] / scale` for clock `k` lies in the zone.
    ///
    /// # Panics
    /// When `values` does not hold exactly `dim - 1` values or `scale <= 0`.
    pub fn contains_scaled(&self, values: &[i64], scale: i64) -> bool {
        assert_eq!(values.len() + 1, self.dim, "one value per clock");
        assert!(scale > 0, "the scale must be positive");
        if self.is_empty() {
            return false;
        }
        let value = |k: usize| if k == 0 { 0 } else { values[k - 1] };
        (0..self.dim).all(|i| {
            (0..self.dim).all(|j| {
                i == j || admits_scaled(self.bounds[i * self.dim + j], value(i) - value(j), scale)
            })
        })
    }

    /// Whether the integer valuation `values[k - 1]` for clock `k` lies in the zone.
    pub fn contains(&self, values: &[i64]) -> bool {
        self.contains_scaled(values, 1)
    }

    /// Intersects with `x_i - x_j ≺ c`, keeping canonical form in O(dim²).
    /// Returns whether the zone is still non-empty.
    pub fn constrain(&mut self, constraint: Constraint) -> bool {
        let Constraint { left: i, right: j, bound } = constraint;
        self.check_clock(i);
        self.check_clock(j);
        if self.is_empty() {
            return false;
        }
        let raw = bound.raw();
        if i == j {
            if raw < LE_ZERO {
                self.make_empty();
                return false;
            }
            return true;
        }
        self.constrain_raw(i, j, raw)
    }

    /// Intersects with every constraint in turn. Returns whether the zone is still non-empty.
    pub fn constrain_all(&mut self, constraints: impl IntoIterator<Item = Constraint>) -> bool {
        for constraint in constraints {
            if !self.constrain(constraint) {
                return false;
            }
        }
        !self.is_empty()
    }

    /// Delay (future): `{ v + d | v ∈ Z, d ≥ 0 }`.
    pub fn up(&mut self) {
        if self.is_empty() {
            return;
        }
        // Removing the upper bounds of a canonical DBM leaves it canonical.
        for i in 1..self.dim {
            self.bounds[i * self.dim] = INFINITY;
        }
    }

    /// Past: `{ v - d | v ∈ Z, d ≥ 0, v - d ≥ 0 }`.
    pub fn down(&mut self) {
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        // Going back, x_j can shrink until the first clock x_i hits 0, so the new lower bound of
        // x_j is the tightest x_i - x_j ≤ ... over all i (x_i ≥ 0); the result stays canonical.
        for j in 1..n {
            let mut lowest = LE_ZERO;
            for i in 1..n {
                lowest = lowest.min(self.bounds[i * n + j]);
            }
            self.bounds[j] = lowest;
        }
    }

    /// Removes every constraint on `clock` except `clock ≥ 0`.
    ///
    /// # Panics
    /// When `clock` is 0 or `≥ dim`.
    pub fn free(&mut self, clock: usize) {
        self.check_real_clock(clock);
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        for j in 0..n {
            if j != clock {
                self.bounds[clock * n + j] = INFINITY;
                self.bounds[j * n + clock] = self.bounds[j * n];
            }
        }
    }

    /// Assigns `clock := value`.
    ///
    /// # Panics
    /// When `clock` is 0 or `≥ dim`, or `value` is negative or above `Bound::MAX_CONSTANT`.
    pub fn reset(&mut self, clock: usize, value: i32) {
        self.check_real_clock(clock);
        assert!(value >= 0, "clocks are non-negative");
        let at_most = Bound::le(value).raw();
        let at_least = Bound::le(-value).raw();
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        for j in 0..n {
            if j != clock {
                self.bounds[clock * n + j] = add_raw(at_most, self.bounds[j]);
                self.bounds[j * n + clock] = add_raw(self.bounds[j * n], at_least);
            }
        }
    }

    /// Intersects with `other`. Returns whether the result is non-empty.
    ///
    /// # Panics
    /// When the dimensions differ (so for every binary operation below).
    pub fn intersect(&mut self, other: &Dbm) -> bool {
        self.check_same_dim(other);
        if self.is_empty() {
            return false;
        }
        if other.is_empty() {
            self.make_empty();
            return false;
        }
        let n = self.dim;
        let tightened = self
            .bounds
            .iter()
            .zip(other.bounds.iter())
            .filter(|(mine, theirs)| theirs < mine)
            .count();
        if tightened == 0 {
            return true;
        }
        // A few constraints: incremental closure, O(dim²) each; many: one Floyd-Warshall.
        if 2 * tightened <= n {
            for i in 0..n {
                for j in 0..n {
                    let theirs = other.bounds[i * n + j];
                    if theirs < self.bounds[i * n + j] && !self.constrain_raw(i, j, theirs) {
                        return false;
                    }
                }
            }
            true
        } else {
            for (mine, theirs) in self.bounds.iter_mut().zip(other.bounds.iter()) {
                *mine = (*mine).min(*theirs);
            }
            self.close()
        }
    }

    /// Whether the two zones share a valuation.
    pub fn intersects(&self, other: &Dbm) -> bool {
        self.may_intersect(other) && self.clone().intersect(other)
    }

    /// False when the two zones share no valuation; true when they may. A negative 2-cycle
    /// through both canonical matrices proves them disjoint, but a negative cycle through both
    /// can be longer: `x1 >= 6 && x2 <= x3` and `x3 <= 3 && x1 <= x2` are disjoint with no
    /// negative 2-cycle. So this is a filter, for callers whose result stays exact either way.
    pub(crate) fn may_intersect(&self, other: &Dbm) -> bool {
        self.check_same_dim(other);
        if self.is_empty() || other.is_empty() {
            return false;
        }
        let n = self.dim;
        let (mine, theirs) = (&self.bounds[..n * n], &other.bounds[..n * n]);
        for i in 0..n {
            for j in (i + 1)..n {
                if sum_is_negative(mine[i * n + j], theirs[j * n + i])
                    || sum_is_negative(theirs[i * n + j], mine[j * n + i])
                {
                    return false;
                }
            }
        }
        true
    }

    /// Whether the closures of the two zones meet (they intersect or are adjacent): the
    /// 2-cycle test of [`Dbm::may_intersect`] with every bound made non-strict.
    pub(crate) fn touches(&self, other: &Dbm) -> bool {
        let n = self.dim;
        // Setting the last bit makes a bound non-strict, and leaves infinity as it is.
        let (mine, theirs) = (&self.bounds[..n * n], &other.bounds[..n * n]);
        (0..n).all(|i| {
            ((i + 1)..n).all(|j| {
                !sum_is_negative(mine[i * n + j] | 1, theirs[j * n + i] | 1)
                    && !sum_is_negative(theirs[i * n + j] | 1, mine[j * n + i] | 1)
            })
        })
    }

    /// Compares the two zones as sets in one pass over the matrices.
    pub fn relation(&self, other: &Dbm) -> Relation {
        self.check_same_dim(other);
        match (self.is_empty(), other.is_empty()) {
            (true, true) => return Relation::Equal,
            (true, false) => return Relation::Subset,
            (false, true) => return Relation::Superset,
            (false, false) => {}
        }
        // Without early exits the comparisons vectorise, which is faster at these sizes.
        let pairs = self.bounds.iter().zip(other.bounds.iter());
        let (subset, superset) =
            pairs.fold((true, true), |(sub, sup), (a, b)| (sub & (a <= b), sup & (a >= b)));
        match (subset, superset) {
            (true, true) => Relation::Equal,
            (true, false) => Relation::Subset,
            (false, true) => Relation::Superset,
            (false, false) => Relation::Different,
        }
    }

    /// Whether `self ⊆ other`.
    pub fn is_subset_of(&self, other: &Dbm) -> bool {
        self.check_same_dim(other);
        if self.is_empty() {
            return true;
        }
        if other.is_empty() {
            return false;
        }
        let pairs = self.bounds.iter().zip(other.bounds.iter());
        pairs.fold(true, |subset, (mine, theirs)| subset & (mine <= theirs))
    }

    /// The smallest zone holding both (entrywise loosest bounds, which stays canonical).
    pub fn convex_hull(&self, other: &Dbm) -> Dbm {
        self.check_same_dim(other);
        if self.is_empty() {
            return other.clone();
        }
        if other.is_empty() {
            return self.clone();
        }
        let mut hull = self.clone();
        for (mine, theirs) in hull.bounds.iter_mut().zip(&other.bounds) {
            *mine = (*mine).max(*theirs);
        }
        hull
    }

    /// The zone with clock `i` renamed `image[i]`: entry `(i, j)` moves to `(image[i], image[j])`.
    /// A renaming keeps the matrix canonical.
    ///
    /// # Panics
    /// When `image` is not a permutation of `0..dim` that fixes the reference clock 0.
    pub fn renamed(&self, image: &[usize]) -> Dbm {
        let n = self.dim;
        assert!(image.len() == n && image.first() == Some(&0), "a renaming of every clock");
        let mut bounds = vec![LT_ZERO; n * n].into_boxed_slice();
        let mut seen = vec![false; n];
        for (i, &to) in image.iter().enumerate() {
            assert!(to < n && !std::mem::replace(&mut seen[to], true), "a permutation");
            for (j, &to_column) in image.iter().enumerate() {
                bounds[to * n + to_column] = self.bounds[i * n + j];
            }
        }
        Dbm { dim: n, bounds }
    }

    /// `self \ other` as disjoint DBMs, split along the minimal constraints of `other`.
    pub fn subtract(&self, other: &Dbm) -> Vec<Dbm> {
        let mut pieces = Vec::new();
        self.subtract_into(other, &other.minimal_constraints(), &mut pieces);
        pieces
    }

    /// Whether `self \ other ⊆ within`, stopping at the first piece that is not;
    /// `other_constraints` are `other`'s minimal ones.
    pub(crate) fn difference_is_within(
        &self,
        other: &Dbm,
        other_constraints: &[Constraint],
        within: &Dbm,
    ) -> bool {
        self.each_piece_of_difference(other, other_constraints, |piece| piece.is_subset_of(within))
    }

    /// Whether `other` may add a convex part to `self`: a necessary condition for `self ∪ other`
    /// to equal their hull, in O(dim²) and without building the hull. The hull is canonical;
    /// where `other` is looser than `self` on some `x_i - x_j`, the part of the hull beyond
    /// `self`'s bound lies outside `self`, so it must lie in `other`. Its bounds follow from one
    /// new edge `x_j - x_i ≺ ¬c`: the shortest path `k -> j -> i -> l`, or the hull's own bound.
    pub(crate) fn may_extend_convexly(&self, other: &Dbm) -> bool {
        let n = self.dim;
        let Some(index) = (0..n * n).find(|&index| other.bounds[index] > self.bounds[index]) else {
            return true;
        };
        let (i, j) = (index / n, index % n);
        let hull = |k: usize, l: usize| self.bounds[k * n + l].max(other.bounds[k * n + l]);
        let negated = negate_raw(self.bounds[index]);
        (0..n).all(|k| {
            let to_j = hull(k, j);
            let to_i = if to_j == INFINITY { INFINITY } else { add_raw(to_j, negated) };
            (0..n).all(|l| {
                let theirs = other.bounds[k * n + l];
                let bound = hull(k, l);
                theirs >= bound || add_raw(to_i, hull(i, l)).min(bound) <= theirs
            })
        })
    }

    /// Appends the pieces of `self \ other` to `out`; `other_constraints` are the minimal
    /// constraints of `other`, computed once by the caller when it subtracts `other` often.
    pub(crate) fn subtract_into(
        &self,
        other: &Dbm,
        other_constraints: &[Constraint],
        out: &mut Vec<Dbm>,
    ) {
        self.each_piece_of_difference(other, other_constraints, |piece| {
            out.push(piece);
            true
        });
    }

    /// [`Dbm::subtract_into`] for zones known to intersect (the caller has tested it).
    pub(crate) fn subtract_meeting_into(
        &self,
        other: &Dbm,
        other_constraints: &[Constraint],
        out: &mut Vec<Dbm>,
    ) {
        debug_assert!(self.may_intersect(other));
        self.each_piece_of_meeting_difference(other, other_constraints, |piece| {
            out.push(piece);
            true
        });
    }

    /// Hands the disjoint pieces of `self \ other` to `visit`, one per minimal constraint of
    /// `other` that cuts, until `visit` returns false; returns whether it never did.
    fn each_piece_of_difference(
        &self,
        other: &Dbm,
        other_constraints: &[Constraint],
        mut visit: impl FnMut(Dbm) -> bool,
    ) -> bool {
        if self.is_empty() {
            return true;
        }
        if !self.may_intersect(other) {
            return visit(self.clone());
        }
        self.each_piece_of_meeting_difference(other, other_constraints, visit)
    }

    /// [`Dbm::each_piece_of_difference`] for non-empty zones that intersect. Cutting a zone
    /// that `other` misses would split it for nothing.
    pub(crate) fn each_piece_of_meeting_difference(
        &self,
        other: &Dbm,
        other_constraints: &[Constraint],
        mut visit: impl FnMut(Dbm) -> bool,
    ) -> bool {
        if self.is_subset_of(other) {
            return true;
        }
        let n = self.dim;
        let mut rest = self.clone();
        for constraint in other_constraints {
            let raw = constraint.bound.raw();
            if rest.bounds[constraint.left * n + constraint.right] <= raw {
                continue;
            }
            // rest ∩ ¬c, then rest := rest ∩ c: the pieces are disjoint.
            let mut piece = rest.clone();
            if piece.constrain_raw(constraint.right, constraint.left, negate_raw(raw))
                && !visit(piece)
            {
                return false;
            }
            if !rest.constrain_raw(constraint.left, constraint.right, raw) {
                break;
            }
        }
        true
    }

    /// Max-bounds extrapolation `Extra_M` (k-normalisation), with `max[k]` the largest constant
    /// clock `k` is compared with (`max[0]` is ignored).
    ///
    /// On the canonical form: a bound on `x_i - x_j` above `max[i]` is dropped, and a bound below
    /// `-max[j]` is relaxed to `< -max[j]`; then the matrix is closed again. Diagonal entries
    /// `x_i - x_j` (i, j ≥ 1) are treated like the others, which is sound (region-preserving) only
    /// when the automaton's guards and invariants are diagonal-free.
    ///
    /// # Panics
    /// When `max` does not hold `dim` values, or one is negative.
    pub fn extrapolate_max_bounds(&mut self, max: &[i32]) {
        assert_eq!(max.len(), self.dim, "one maximal constant per clock, reference included");
        assert!(
            max.iter().all(|m| (0..=Bound::MAX_CONSTANT).contains(m)),
            "maximal constants are non-negative"
        );
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        let max_of = |k: usize| if k == 0 { 0 } else { max[k] };
        let mut changed = false;
        for i in 0..n {
            for j in 0..n {
                let raw = self.bounds[i * n + j];
                if i == j || raw == INFINITY {
                    continue;
                }
                let constant = raw_constant(raw);
                if constant > max_of(i) {
                    self.bounds[i * n + j] = INFINITY;
                    changed = true;
                } else if constant < -max_of(j) {
                    self.bounds[i * n + j] = Bound::lt(-max_of(j)).raw();
                    changed = true;
                }
            }
        }
        if changed {
            let non_empty = self.close();
            debug_assert!(non_empty, "extrapolation only enlarges a zone");
        }
    }

    /// A minimal set of constraints whose conjunction (with `x_k ≥ 0`) is this zone. The trivial
    /// `x_k ≥ 0` are left out, so the universe gives no constraint. An empty zone gives `0 < 0`.
    ///
    /// Clocks whose differences are fixed (zero cycles) form classes: each class keeps one cycle
    /// of equalities, and only edges between class representatives are tested for redundancy.
    pub fn minimal_constraints(&self) -> Vec<Constraint> {
        if self.is_empty() {
            return vec![Constraint::new(0, 0, Bound::LT_ZERO)];
        }
        // The same constraints as `MinimalGraph`, without building it: this runs in every
        // subtraction.
        let n = self.dim;
        let mut representative = vec![usize::MAX; n];
        for i in 0..n {
            if representative[i] != usize::MAX {
                continue;
            }
            representative[i] = i;
            for (j, slot) in representative.iter_mut().enumerate().skip(i + 1) {
                if *slot == usize::MAX && add_raw(self.raw_at(i, j), self.raw_at(j, i)) == LE_ZERO {
                    *slot = i;
                }
            }
        }
        // Seldom more than two per clock; growing from empty took several reallocations.
        let mut constraints = Vec::with_capacity(2 * n);
        let mut push = |i: usize, j: usize| {
            let raw = self.raw_at(i, j);
            if !(i == 0 && raw == LE_ZERO) {
                constraints.push(self.constraint_at(i, j));
            }
        };
        for i in (0..n).filter(|&i| representative[i] == i) {
            let mut previous = i;
            for j in (i + 1..n).filter(|&j| representative[j] == i) {
                push(previous, j);
                previous = j;
            }
            if previous != i {
                push(previous, i);
            }
        }
        let bounds = &self.bounds;
        for i in (0..n).filter(|&i| representative[i] == i) {
            let row_i = &bounds[i * n..(i + 1) * n];
            for j in (0..n).filter(|&j| representative[j] == j && j != i) {
                let direct = row_i[j];
                if direct == INFINITY {
                    continue;
                }
                let implied_through_another_class = (0..n).any(|k| {
                    let via = row_i[k];
                    via != INFINITY
                        && k != i
                        && k != j
                        && representative[k] == k
                        && add_raw(via, bounds[k * n + j]) <= direct
                });
                // A lower bound of a class follows from `x_k ≥ 0`, which goes without saying,
                // for a clock `k` of the class whose lower bound is 0: `x_k - x_j` is fixed.
                let implied_by_non_negativity = || {
                    i == 0
                        && (0..n).any(|k| k != j && representative[k] == j && row_i[k] == LE_ZERO)
                };
                if !implied_through_another_class && !implied_by_non_negativity() {
                    push(i, j);
                }
            }
        }
        constraints
    }

    /// Prints the zone in UPPAAL-TIGA's syntax, such as `1<x && x<=3 && y-x<2`;
    /// `clock_names[k - 1]` names clock `k` (a missing name prints as `x<k>`).
    pub fn display<'a, S: AsRef<str>>(&'a self, clock_names: &'a [S]) -> impl fmt::Display + 'a {
        ZoneDisplay { dbm: self, names: clock_names }
    }

    pub(crate) fn graph(&self) -> MinimalGraph {
        MinimalGraph::new(self)
    }

    pub(crate) fn raw_at(&self, i: usize, j: usize) -> i32 {
        self.bounds[i * self.dim + j]
    }

    fn constraint_at(&self, i: usize, j: usize) -> Constraint {
        Constraint::new(i, j, Bound::from_raw(self.raw_at(i, j)))
    }

    fn make_empty(&mut self) {
        self.bounds.fill(LT_ZERO);
    }

    /// Tightens entry `(i, j)`, `i != j`, to `raw` and closes incrementally.
    fn constrain_raw(&mut self, i: usize, j: usize, raw: i32) -> bool {
        let n = self.dim;
        if raw >= self.bounds[i * n + j] {
            return true;
        }
        if add_raw(raw, self.bounds[j * n + i]) < LE_ZERO {
            self.make_empty();
            return false;
        }
        self.bounds[i * n + j] = raw;
        // Shortest paths through the new edge use it at most once: a -> i -> j -> b. Neither
        // column i nor row j can improve (that would need a negative cycle), so one pass suffices.
        for a in 0..n {
            let to_i = self.bounds[a * n + i];
            if to_i == INFINITY {
                continue;
            }
            let to_j = add_raw(to_i, raw);
            for b in 0..n {
                let from_j = self.bounds[j * n + b];
                if from_j == INFINITY {
                    continue;
                }
                let through = add_raw(to_j, from_j);
                if through < self.bounds[a * n + b] {
                    self.bounds[a * n + b] = through;
                }
            }
        }
        true
    }

    /// Floyd-Warshall closure. Returns whether the zone is non-empty (and empties it if not).
    fn close(&mut self) -> bool {
        let n = self.dim;
        for k in 0..n {
            for i in 0..n {
                let to_k = self.bounds[i * n + k];
                if i == k || to_k == INFINITY {
                    continue;
                }
                for j in 0..n {
                    let from_k = self.bounds[k * n + j];
                    if from_k == INFINITY {
                        continue;
                    }
                    let through = add_raw(to_k, from_k);
                    if through < self.bounds[i * n + j] {
                        self.bounds[i * n + j] = through;
                    }
                }
                // Stopping at the first negative cycle also keeps the constants small.
                if self.bounds[i * n + i] < LE_ZERO {
                    self.make_empty();
                    return false;
                }
            }
        }
        if self.bounds[0] < LE_ZERO {
            self.make_empty();
            return false;
        }
        true
    }

    fn check_clock(&self, clock: usize) {
        assert!(clock < self.dim, "clock {clock} out of range for dimension {}", self.dim);
    }

    fn check_real_clock(&self, clock: usize) {
        assert!(
            clock >= 1 && clock < self.dim,
            "clock {clock} is not a real clock of dimension {}",
            self.dim
        );
    }

    pub(crate) fn check_same_dim(&self, other: &Dbm) {
        assert_eq!(self.dim, other.dim, "zones of different dimensions");
    }
}

impl fmt::Debug for Dbm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: [&str; 0] = [];
        write!(f, "Dbm[{}]({})", self.dim, self.display(&names))
    }
}

/// The zero-cycle classes of a canonical DBM and its non-redundant edges between classes.
pub(crate) struct MinimalGraph {
    /// Each class in increasing clock order; its first clock is the representative.
    pub(crate) classes: Vec<Vec<usize>>,
    /// Non-redundant finite edges between representatives.
    pub(crate) edges: Vec<(usize, usize)>,
}

impl MinimalGraph {
    fn new(dbm: &Dbm) -> MinimalGraph {
        let n = dbm.dim;
        let mut classified = vec![false; n];
        let mut classes: Vec<Vec<usize>> = Vec::new();
        for i in 0..n {
            if classified[i] {
                continue;
            }
            let class: Vec<usize> = (i..n)
                .filter(|&j| {
                    !classified[j] && add_raw(dbm.raw_at(i, j), dbm.raw_at(j, i)) == LE_ZERO
                })
                .collect();
            for &member in &class {
                classified[member] = true;
            }
            classes.push(class);
        }
        let representatives: Vec<usize> = classes.iter().map(|class| class[0]).collect();
        let mut edges = Vec::new();
        for &i in &representatives {
            for &j in &representatives {
                let direct = dbm.raw_at(i, j);
                if i == j || direct == INFINITY {
                    continue;
                }
                let redundant = representatives.iter().any(|&k| {
                    k != i && k != j && add_raw(dbm.raw_at(i, k), dbm.raw_at(k, j)) <= direct
                });
                if !redundant {
                    edges.push((i, j));
                }
            }
        }
        MinimalGraph { classes, edges }
    }
}
