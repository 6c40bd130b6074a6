//! Federations: finite unions of zones, and the safe timed predecessor.

use std::cell::OnceCell;
use std::fmt;

use rustc_hash::FxHashSet;

use crate::dbm::{Constraint, Dbm, Relation};
use crate::print::FederationDisplay;

/// A union of zones of one dimension.
///
/// **Invariant:** every DBM is non-empty and canonical, and no DBM is included in another one
/// (adding a DBM drops the DBMs it includes, and is skipped when one includes it). The list is
/// not unique for a set: compare federations with [`Federation::set_eq`] or
/// [`Federation::relation`], never by their DBM lists.
#[derive(Clone)]
pub struct Federation {
    dim: usize,
    dbms: Vec<Dbm>,
}

impl Federation {
    /// The empty set.
    pub fn empty(dim: usize) -> Federation {
        assert!(dim >= 1, "a DBM holds at least the reference clock");
        Federation { dim, dbms: Vec::new() }
    }

    /// Every valuation with non-negative clocks.
    pub fn universe(dim: usize) -> Federation {
        Federation::from(Dbm::universe(dim))
    }

    /// The union of `dbms`, pruned.
    ///
    /// # Panics
    /// When a DBM's dimension is not `dim` (so for every binary operation below).
    pub fn from_dbms(dim: usize, dbms: impl IntoIterator<Item = Dbm>) -> Federation {
        let mut federation = Federation::empty(dim);
        for dbm in dbms {
            federation.add(dbm);
        }
        federation
    }

    /// The number of clocks plus one.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The DBMs of the union (non-empty, canonical, none included in another).
    pub fn dbms(&self) -> &[Dbm] {
        &self.dbms
    }

    /// Takes the DBMs out.
    pub fn into_dbms(self) -> Vec<Dbm> {
        self.dbms
    }

    /// The number of DBMs.
    pub fn len(&self) -> usize {
        self.dbms.len()
    }

    /// Whether the set is empty (the invariant makes this a length test).
    pub fn is_empty(&self) -> bool {
        self.dbms.is_empty()
    }

    /// Iterates over the DBMs.
    pub fn iter(&self) -> std::slice::Iter<'_, Dbm> {
        self.dbms.iter()
    }

    /// Whether the valuation `values[k - 1] / scale` of clock `k` lies in the set.
    pub fn contains_scaled(&self, values: &[i64], scale: i64) -> bool {
        self.dbms.iter().any(|dbm| dbm.contains_scaled(values, scale))
    }

    /// Adds one zone: skipped when a DBM already includes it; drops the DBMs it includes.
    pub fn add(&mut self, dbm: Dbm) {
        assert_eq!(dbm.dim(), self.dim, "zones of different dimensions");
        if !dbm.is_empty() {
            add_pruned(&mut self.dbms, dbm);
        }
    }

    /// `self ∪ other` for an `other` that shares no valuation with `self`: no DBM of one can
    /// include a DBM of the other, so none is tested.
    pub fn union_disjoint(&mut self, other: Federation) {
        self.check_same_dim(&other);
        debug_assert!(!self.intersects(&other), "the federations meet");
        self.dbms.extend(other.dbms);
    }

    /// Adds one zone without the inclusion tests of [`Federation::add`]: the set is the same,
    /// but one DBM may lie in another.
    pub fn add_unpruned(&mut self, dbm: Dbm) {
        if !dbm.is_empty() {
            self.dbms.push(dbm);
        }
    }

    /// `self ∪ other`, with inclusion pruning.
    pub fn union(&mut self, other: &Federation) {
        self.check_same_dim(other);
        for dbm in &other.dbms {
            add_pruned(&mut self.dbms, dbm.clone());
        }
    }

    /// `self ∩ zone`.
    pub fn intersect_dbm(&mut self, zone: &Dbm) {
        assert_eq!(zone.dim(), self.dim, "zones of different dimensions");
        let old = std::mem::take(&mut self.dbms);
        for mut dbm in old {
            if dbm.intersect(zone) {
                add_pruned(&mut self.dbms, dbm);
            }
        }
    }

    /// `self ∩ other`, DBM by DBM, then merged with [`Federation::reduce`] when it holds several
    /// DBMs (that costs tens of µs on a dozen DBMs; [`Federation::intersect_dbm`] does not merge).
    pub fn intersect(&mut self, other: &Federation) {
        self.check_same_dim(other);
        // A DBM included in a DBM of the other side is a piece of the result as it is, and
        // every pairwise intersection it takes part in lies within it.
        let old = std::mem::take(&mut self.dbms);
        let mine_inside: Vec<bool> = old
            .iter()
            .map(|mine| other.dbms.iter().any(|theirs| mine.is_subset_of(theirs)))
            .collect();
        let theirs_inside: Vec<bool> = other
            .dbms
            .iter()
            .map(|theirs| old.iter().any(|mine| theirs.is_subset_of(mine)))
            .collect();
        for (dbm, _) in old.iter().zip(&mine_inside).filter(|(_, inside)| **inside) {
            add_pruned(&mut self.dbms, dbm.clone());
        }
        for (dbm, _) in other.dbms.iter().zip(&theirs_inside).filter(|(_, inside)| **inside) {
            add_pruned(&mut self.dbms, dbm.clone());
        }
        let other_rest: Vec<&Dbm> = other
            .dbms
            .iter()
            .zip(&theirs_inside)
            .filter(|(_, inside)| !**inside)
            .map(|(dbm, _)| dbm)
            .collect();
        for (dbm, _) in old.iter().zip(&mine_inside).filter(|(_, inside)| !**inside) {
            for &theirs in &other_rest {
                if dbm.may_intersect(theirs) {
                    let mut piece = dbm.clone();
                    if piece.intersect(theirs) {
                        add_pruned(&mut self.dbms, piece);
                    }
                }
            }
        }
        // Pairwise intersections often cut one zone along the other side's seams: merge them back.
        if self.dbms.len() > 1 {
            self.reduce();
        }
    }

    /// `self ∩ other` DBM by DBM, with inclusion pruning but without [`Federation::intersect`]'s
    /// merging, for callers that merge later.
    pub fn intersection_unmerged(&self, other: &Federation) -> Federation {
        self.check_same_dim(other);
        let mut out = Federation::empty(self.dim);
        for theirs in &other.dbms {
            for mine in &self.dbms {
                if mine.may_intersect(theirs) {
                    let mut piece = mine.clone();
                    if piece.intersect(theirs) {
                        add_pruned(&mut out.dbms, piece);
                    }
                }
            }
        }
        out
    }

    /// Whether the two sets share a valuation.
    pub fn intersects(&self, other: &Federation) -> bool {
        self.check_same_dim(other);
        self.dbms.iter().any(|mine| other.dbms.iter().any(|theirs| mine.intersects(theirs)))
    }

    /// Whether the set shares a valuation with `zone`.
    pub fn intersects_dbm(&self, zone: &Dbm) -> bool {
        self.dbms.iter().any(|mine| mine.intersects(zone))
    }

    /// `self \ zone`.
    pub fn subtract_dbm(&mut self, zone: &Dbm) {
        assert_eq!(zone.dim(), self.dim, "zones of different dimensions");
        self.subtract_dbm_with(zone, &OnceCell::new(), add_pruned);
    }

    /// `self \ zone`, with `zone`'s minimal constraints computed into `constraints` if needed,
    /// and each piece added with `add`.
    fn subtract_dbm_with(
        &mut self,
        zone: &Dbm,
        constraints: &OnceCell<Vec<Constraint>>,
        add: fn(&mut Vec<Dbm>, Dbm),
    ) {
        // The DBMs `zone` misses stay as they are, and need no pruning against each other: they
        // were pruned before. Only the pieces of the others are tested.
        let cut: Vec<Dbm> = self.dbms.extract_if(.., |dbm| dbm.may_intersect(zone)).collect();
        if cut.is_empty() {
            return;
        }
        let constraints = constraints.get_or_init(|| zone.minimal_constraints());
        for dbm in cut {
            dbm.each_piece_of_meeting_difference(zone, constraints, |piece| {
                add(&mut self.dbms, piece);
                true
            });
        }
    }

    /// `self \ other`.
    pub fn subtract(&mut self, other: &Federation) {
        self.subtract_prepared(&Subtrahend::new(other));
    }

    /// `self \ other` for a federation subtracted from several others.
    pub fn subtract_prepared(&mut self, other: &Subtrahend<'_>) {
        self.subtract_each(other, add_pruned);
    }

    /// `zone \ other`. It needs no inclusion tests: the pieces of one DBM are disjoint and lie
    /// in it, so DBMs that start disjoint (one zone) stay so, and none can include another.
    pub fn zone_minus(zone: &Dbm, other: &Subtrahend<'_>) -> Federation {
        let mut difference = Federation::from(zone.clone());
        difference.subtract_each(other, Vec::push);
        difference
    }

    /// `self \ other` without inclusion tests among the pieces, for a federation whose DBMs
    /// are pairwise disjoint, as [`Federation::zone_minus`] gives them (the pieces of one DBM are
    /// disjoint and lie in it, so they stay so), or one that is [reduced](Federation::reduce)
    /// later (which merges a DBM into one that includes it): as with
    /// [`Federation::add_unpruned`], the set is the same, but one DBM may lie in another.
    pub fn subtract_unpruned(&mut self, other: &Subtrahend<'_>) {
        self.subtract_each(other, Vec::push);
    }

    /// `self \ other` for a federation that holds many DBMs of `other` as they are, such as a
    /// set computed again from `other` and more: those are left out whole (found by comparing,
    /// or by hashing when `other` is larger) instead of being cut to nothing, and only the
    /// others are cut. The result has the DBMs [`Federation::subtract_unpruned`] gives, in the
    /// same order.
    pub fn difference_unpruned(&self, other: &Subtrahend<'_>) -> Federation {
        // Below this, comparing with each costs less than hashing.
        const HASHED_FROM: usize = 8;
        let dbms = if other.federation.len() < HASHED_FROM {
            let shared = &other.federation.dbms;
            self.dbms.iter().filter(|dbm| !shared.contains(dbm)).cloned().collect()
        } else {
            let shared: FxHashSet<&Dbm> = other.federation.dbms.iter().collect();
            self.dbms.iter().filter(|dbm| !shared.contains(dbm)).cloned().collect()
        };
        let mut difference = Federation { dim: self.dim, dbms };
        difference.subtract_unpruned(other);
        difference
    }

    fn subtract_each(&mut self, other: &Subtrahend<'_>, add: fn(&mut Vec<Dbm>, Dbm)) {
        self.check_same_dim(other.federation);
        for (zone, constraints) in other.federation.dbms.iter().zip(&other.constraints) {
            if self.dbms.is_empty() {
                return;
            }
            self.subtract_dbm_with(zone, constraints, add);
        }
    }

    /// The complement within the non-negative orthant.
    pub fn complement(&self) -> Federation {
        Federation::zone_minus(&Dbm::universe(self.dim), &Subtrahend::new(self))
    }

    /// Whether `self ⊆ other` as sets (exact, even when a DBM is covered only by several).
    pub fn is_subset_of(&self, other: &Federation) -> bool {
        self.check_same_dim(other);
        self.dbms.iter().all(|dbm| is_covered(dbm, &other.dbms))
    }

    /// Whether `zone ⊆ self`.
    pub fn includes_dbm(&self, zone: &Dbm) -> bool {
        assert_eq!(zone.dim(), self.dim, "zones of different dimensions");
        is_covered(zone, &self.dbms)
    }

    /// Whether the two federations hold the same valuations.
    pub fn set_eq(&self, other: &Federation) -> bool {
        self.is_subset_of(other) && other.is_subset_of(self)
    }

    /// Compares the two federations as sets.
    pub fn relation(&self, other: &Federation) -> Relation {
        match (self.is_subset_of(other), other.is_subset_of(self)) {
            (true, true) => Relation::Equal,
            (true, false) => Relation::Subset,
            (false, true) => Relation::Superset,
            (false, false) => Relation::Different,
        }
    }

    /// Delay (future) of every DBM.
    pub fn up(&mut self) {
        self.map_each(Dbm::up);
    }

    /// Past of every DBM (clocks stay non-negative).
    pub fn down(&mut self) {
        self.map_each(Dbm::down);
    }

    /// Frees `clock` in every DBM.
    pub fn free(&mut self, clock: usize) {
        self.map_each(|dbm| dbm.free(clock));
    }

    /// Assigns `clock := value` in every DBM.
    pub fn reset(&mut self, clock: usize, value: i32) {
        self.map_each(|dbm| dbm.reset(clock, value));
    }

    /// Intersects with `x_i - x_j ≺ c`.
    pub fn constrain(&mut self, constraint: Constraint) {
        self.map_each(|dbm| {
            dbm.constrain(constraint);
        });
    }

    /// `Extra_M` on every DBM; see [`Dbm::extrapolate_max_bounds`].
    pub fn extrapolate_max_bounds(&mut self, max: &[i32]) {
        self.map_each(|dbm| dbm.extrapolate_max_bounds(max));
    }

    /// Every DBM with its clocks renamed; see [`Dbm::renamed`].
    pub fn renamed(&self, image: &[usize]) -> Federation {
        Federation { dim: self.dim, dbms: self.dbms.iter().map(|dbm| dbm.renamed(image)).collect() }
    }

    /// The smallest zone including the whole set.
    pub fn convex_hull(&self) -> Dbm {
        self.dbms.iter().fold(Dbm::empty(self.dim), |hull, dbm| hull.convex_hull(dbm))
    }

    /// Drops every DBM that the union of the others covers; the set does not change. Unions
    /// of overlapping pieces, such as a timed predecessor's, hold many of them. Which DBMs go
    /// depends on their order: each is tested against those that remain.
    pub fn drop_covered(&mut self) {
        let mut constraints: Vec<OnceCell<Vec<Constraint>>> = vec![OnceCell::new(); self.len()];
        let mut i = 0;
        while i < self.dbms.len() {
            let dbm = &self.dbms[i];
            let cover: Vec<usize> = (0..self.dbms.len())
                .filter(|&j| j != i && self.dbms[j].may_intersect(dbm))
                .collect();
            // One DBM alone would include it, which the invariant excludes; and the union of
            // the cover lies in the cover's hull.
            let hull =
                || cover.iter().fold(Dbm::empty(self.dim), |h, &j| h.convex_hull(&self.dbms[j]));
            let covered = cover.len() >= 2
                && dbm.is_subset_of(&hull())
                && is_covered_by(dbm, cover.iter().map(|&j| (&self.dbms[j], &constraints[j])));
            if covered {
                self.dbms.remove(i);
                constraints.remove(i);
            } else {
                i += 1;
            }
        }
    }

    /// Merges pairs of DBMs whose union is convex (the union equals their hull), until no pair
    /// merges. The set does not change; the number of DBMs never grows.
    ///
    /// One pass suffices: each DBM is tried against every other after its last change, and a
    /// merge is symmetric, so every pair has been tried in its current form at the end. A DBM
    /// that has not changed is tried only against the DBMs after it (those before it tried it
    /// when their turn came), so removals keep the order.
    pub fn reduce(&mut self) {
        if self.dbms.len() < 2 {
            return;
        }
        // Minimal constraints of each DBM, computed when first needed and kept in step with
        // `self.dbms`.
        let mut constraints: Vec<Option<Vec<Constraint>>> = vec![None; self.dbms.len()];
        let mut i = 0;
        while i < self.dbms.len() {
            let mut j = i + 1;
            while j < self.dbms.len() {
                let (a, b) = (&self.dbms[i], &self.dbms[j]);
                // Most pairs that touch do not merge, and most of those fail the cheap test.
                if j == i || !a.touches(b) || !a.may_extend_convexly(b) || !b.may_extend_convexly(a)
                {
                    j += 1;
                    continue;
                }
                let a_constraints = constraints[i].get_or_insert_with(|| a.minimal_constraints());
                let Some(hull) = convex_union(a, a_constraints, b) else {
                    j += 1;
                    continue;
                };
                constraints[i] = None;
                self.dbms[i] = hull;
                // The hull replaces both and may include other DBMs: drop them all.
                let mut k = 0;
                while k < self.dbms.len() {
                    if k != i && self.dbms[k].is_subset_of(&self.dbms[i]) {
                        self.dbms.remove(k);
                        constraints.remove(k);
                        if k < i {
                            i -= 1;
                        }
                    } else {
                        k += 1;
                    }
                }
                // The hull is new: it is tried against every other DBM.
                j = 0;
            }
            i += 1;
        }
    }

    /// The safe timed predecessor with ties to the environment (the closed version UPPAAL-TIGA
    /// uses): the valuations that can delay into `self` (the good set `G`) while the whole closed
    /// delay interval, start and arrival included, avoids `bad`:
    /// `{ v | ∃δ ≥ 0. v + δ ∈ G ∧ ∀δ' ∈ [0, δ]. v + δ' ∉ bad }`.
    pub fn predt(&self, bad: &Federation) -> Federation {
        self.predt_inner(bad, None)
    }

    /// [`Federation::predt`] intersected with `restrict`; intersecting early keeps the
    /// intermediate federations small (pass the symbolic state's zone).
    pub fn predt_restricted(&self, bad: &Federation, restrict: &Dbm) -> Federation {
        assert_eq!(restrict.dim(), self.dim, "zones of different dimensions");
        self.predt_inner(bad, Some(restrict))
    }

    /// Prints in UPPAAL-TIGA's syntax, such as `(x<1) || (1<=x && x<2)`; see [`Dbm::display`].
    pub fn display<'a, S: AsRef<str>>(&'a self, clock_names: &'a [S]) -> impl fmt::Display + 'a {
        FederationDisplay { federation: self, names: clock_names }
    }

    fn predt_inner(&self, bad: &Federation, restrict: Option<&Dbm>) -> Federation {
        self.check_same_dim(bad);
        let bad_zones: Vec<BadZone> = bad.dbms.iter().map(BadZone::new).collect();
        let mut result = Federation::empty(self.dim);
        let mut pieces = Vec::new();
        for good in &self.dbms {
            let mut good_past = good.clone();
            good_past.down();
            if let Some(zone) = restrict
                && !good_past.intersect(zone)
            {
                continue;
            }
            // Pred_t distributes over the DBMs of G, and for one convex G it is the intersection
            // over the DBMs of B (the safe delays for each B_j form nested prefixes of one
            // interval of delays). acc holds Pred_t(G, B_1 ∪ .. ∪ B_j) ∩ restrict.
            let mut acc = vec![good_past.clone()];
            for bad_zone in &bad_zones {
                // A run from G↓ to G stays in G↓, so a B_j that misses G↓ changes nothing.
                if !good_past.may_intersect(bad_zone.zone) {
                    continue;
                }
                // Pred_t(G, B) = (G↓ \ B↓) ∪ ((G ∩ B↓) \ B)↓, and acc ⊆ G↓, so
                // acc ∩ Pred_t(G, B) = ⋃_a (a \ B↓) ∪ (a ∩ ((G ∩ B↓) \ B)↓).
                let late_escapes = late_escapes(good, bad_zone, &mut pieces);
                let old = std::mem::take(&mut acc);
                for a in old {
                    if !a.may_intersect(bad_zone.past()) {
                        add_pruned(&mut acc, a);
                        continue;
                    }
                    pieces.clear();
                    a.subtract_meeting_into(
                        bad_zone.past(),
                        bad_zone.past_constraints(),
                        &mut pieces,
                    );
                    for piece in pieces.drain(..) {
                        add_pruned(&mut acc, piece);
                    }
                    for escape in &late_escapes {
                        if a.may_intersect(escape) {
                            let mut piece = a.clone();
                            if piece.intersect(escape) {
                                add_pruned(&mut acc, piece);
                            }
                        }
                    }
                }
                if acc.is_empty() {
                    break;
                }
            }
            for dbm in acc {
                add_pruned(&mut result.dbms, dbm);
            }
        }
        result
    }

    fn map_each(&mut self, mut operation: impl FnMut(&mut Dbm)) {
        let old = std::mem::take(&mut self.dbms);
        for mut dbm in old {
            operation(&mut dbm);
            if !dbm.is_empty() {
                add_pruned(&mut self.dbms, dbm);
            }
        }
    }

    fn check_same_dim(&self, other: &Federation) {
        assert_eq!(self.dim, other.dim, "federations of different dimensions");
    }
}

impl From<Dbm> for Federation {
    fn from(dbm: Dbm) -> Federation {
        let dim = dbm.dim();
        let dbms = if dbm.is_empty() { Vec::new() } else { vec![dbm] };
        Federation { dim, dbms }
    }
}

impl fmt::Debug for Federation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: [&str; 0] = [];
        write!(f, "Federation[{}]({})", self.dim, self.display(&names))
    }
}

/// A federation to subtract from several others ([`Federation::subtract_prepared`]): each
/// subtraction splits along the minimal constraints of the DBMs it cuts with, which are computed
/// once, when first needed.
pub struct Subtrahend<'a> {
    federation: &'a Federation,
    constraints: Vec<OnceCell<Vec<Constraint>>>,
}

impl<'a> Subtrahend<'a> {
    /// Prepares `federation` for subtraction.
    pub fn new(federation: &'a Federation) -> Subtrahend<'a> {
        Subtrahend { federation, constraints: vec![OnceCell::new(); federation.len()] }
    }
}

/// A DBM of the bad set, with what `Pred_t` needs of it, computed when first needed: most bad
/// DBMs miss most good ones.
struct BadZone<'a> {
    zone: &'a Dbm,
    constraints: OnceCell<Vec<Constraint>>,
    past: OnceCell<Dbm>,
    past_constraints: OnceCell<Vec<Constraint>>,
}

impl<'a> BadZone<'a> {
    fn new(zone: &'a Dbm) -> BadZone<'a> {
        BadZone {
            zone,
            constraints: OnceCell::new(),
            past: OnceCell::new(),
            past_constraints: OnceCell::new(),
        }
    }

    fn constraints(&self) -> &[Constraint] {
        self.constraints.get_or_init(|| self.zone.minimal_constraints())
    }

    fn past(&self) -> &Dbm {
        self.past.get_or_init(|| {
            let mut past = self.zone.clone();
            past.down();
            past
        })
    }

    fn past_constraints(&self) -> &[Constraint] {
        self.past_constraints.get_or_init(|| self.past().minimal_constraints())
    }
}

/// `((G ∩ B↓) \ B)↓`: the points that reach G after B's delay window has passed, or reach a part
/// of G that lies before B.
fn late_escapes(good: &Dbm, bad: &BadZone<'_>, scratch: &mut Vec<Dbm>) -> Vec<Dbm> {
    let mut escapes = Vec::new();
    let mut meeting = good.clone();
    if !meeting.intersect(bad.past()) {
        return escapes;
    }
    scratch.clear();
    meeting.subtract_into(bad.zone, bad.constraints(), scratch);
    for mut piece in scratch.drain(..) {
        piece.down();
        add_pruned(&mut escapes, piece);
    }
    escapes
}

/// Adds `dbm` to a pruned list of DBMs, keeping it pruned.
fn add_pruned(dbms: &mut Vec<Dbm>, dbm: Dbm) {
    let mut i = 0;
    while i < dbms.len() {
        match dbms[i].relation(&dbm) {
            Relation::Equal | Relation::Superset => return,
            Relation::Subset => {
                dbms.swap_remove(i);
            }
            Relation::Different => i += 1,
        }
    }
    dbms.push(dbm);
}

/// Whether `zone` is covered by the union of `cover`.
fn is_covered(zone: &Dbm, cover: &[Dbm]) -> bool {
    if zone.is_empty() || cover.iter().any(|dbm| zone.is_subset_of(dbm)) {
        return true;
    }
    let constraints = vec![OnceCell::new(); cover.len()];
    is_covered_by(zone, cover.iter().zip(&constraints))
}

/// Whether `zone` is covered by the union of `cover`, whose DBMs come with a place for their
/// minimal constraints, computed when first needed.
fn is_covered_by<'a>(
    zone: &Dbm,
    cover: impl Iterator<Item = (&'a Dbm, &'a OnceCell<Vec<Constraint>>)>,
) -> bool {
    let mut rest = vec![zone.clone()];
    let mut pieces = Vec::new();
    for (dbm, constraints) in cover {
        if !rest.iter().any(|piece| piece.may_intersect(dbm)) {
            continue;
        }
        let constraints = constraints.get_or_init(|| dbm.minimal_constraints());
        for piece in std::mem::take(&mut rest) {
            piece.subtract_into(dbm, constraints, &mut pieces);
        }
        rest.append(&mut pieces);
        if rest.is_empty() {
            return true;
        }
    }
    false
}

/// The hull of `a` and `b` when it equals `a ∪ b`; `a_constraints` are `a`'s minimal ones.
/// `a` and `b` touch (see [`Dbm::touches`]).
fn convex_union(a: &Dbm, a_constraints: &[Constraint], b: &Dbm) -> Option<Dbm> {
    let hull = a.convex_hull(b);
    // hull = a ∪ b iff every piece of hull \ a lies in b.
    hull.difference_is_within(a, a_constraints, b).then_some(hull)
}
