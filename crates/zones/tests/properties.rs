//! Property tests: every operation against the brute-force semantics of `oracle`, on random
//! zones over 1 to 4 clocks with constants up to 10, strict and non-strict bounds, empty and
//! unbounded zones. Each result is checked at random sample points (truth ⊆ result and
//! result ⊆ truth there) and at one witness point of every DBM it holds (result ⊆ truth, which
//! catches spurious thin pieces that random points would miss).

mod oracle;

use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};

use oracle::{Point, RawConstraint, RawFederation, RawZone, sample_points, witness};
use proptest::prelude::*;
use pursue_zones::{Bound, Constraint, Dbm, Federation, Relation, Subtrahend};

const SAMPLES: usize = 120;

fn raw_constraint(dim: usize) -> impl Strategy<Value = RawConstraint> {
    let constant = 0..=oracle::MAX_CONSTANT as i32;
    prop_oneof![
        3 => (1..dim, constant.clone(), any::<bool>())
            .prop_map(|(clock, constant, strict)| RawConstraint { left: clock, right: 0, constant, strict }),
        3 => (1..dim, constant.clone(), any::<bool>())
            .prop_map(|(clock, constant, strict)| RawConstraint { left: 0, right: clock, constant: -constant, strict }),
        2 => (1..dim, 1..dim, -(oracle::MAX_CONSTANT as i32)..=oracle::MAX_CONSTANT as i32, any::<bool>())
            .prop_map(|(left, right, constant, strict)| RawConstraint { left, right, constant, strict }),
    ]
}

fn raw_zone(dim: usize) -> impl Strategy<Value = RawZone> {
    let point = proptest::collection::vec(0..=oracle::MAX_CONSTANT as i32, dim - 1).prop_map(
        move |values| {
            let constraints = values
                .iter()
                .enumerate()
                .flat_map(|(index, &value)| {
                    [
                        RawConstraint { left: index + 1, right: 0, constant: value, strict: false },
                        RawConstraint {
                            left: 0,
                            right: index + 1,
                            constant: -value,
                            strict: false,
                        },
                    ]
                })
                .collect();
            RawZone { dim, constraints }
        },
    );
    prop_oneof![
        8 => proptest::collection::vec(raw_constraint(dim), 0..=5).prop_map(move |constraints| RawZone { dim, constraints }),
        1 => point,
    ]
}

fn raw_federation(dim: usize) -> impl Strategy<Value = RawFederation> {
    proptest::collection::vec(raw_zone(dim), 0..=3)
        .prop_map(move |zones| RawFederation { dim, zones })
}

fn one_federation() -> impl Strategy<Value = (RawFederation, u64)> {
    (2usize..=5).prop_flat_map(|dim| (raw_federation(dim), any::<u64>()))
}

fn two_federations() -> impl Strategy<Value = (RawFederation, RawFederation, u64)> {
    (2usize..=5).prop_flat_map(|dim| (raw_federation(dim), raw_federation(dim), any::<u64>()))
}

fn contains(federation: &Federation, point: &Point) -> bool {
    federation.contains_scaled(&point.values, point.scale)
}

/// Checks `result` against `truth` at the samples and at a witness of each of its DBMs.
fn check_against(
    result: &Federation,
    dim: usize,
    seed: u64,
    truth: impl Fn(&Point) -> bool,
) -> Result<(), TestCaseError> {
    for point in sample_points(dim, SAMPLES, seed) {
        prop_assert_eq!(
            contains(result, &point),
            truth(&point),
            "at {:?}, result {:?}",
            point,
            result
        );
    }
    for dbm in result.dbms() {
        prop_assert_eq!(&closed(dbm), dbm, "not canonical");
        let point = witness(dbm).expect("federations hold non-empty DBMs");
        prop_assert!(
            dbm.contains_scaled(&point.values, point.scale),
            "witness {:?} outside {:?}",
            point,
            dbm
        );
        prop_assert!(truth(&point), "{:?} of {:?} is not in the true result", point, result);
    }
    Ok(())
}

/// The DBM rebuilt from its own entries and closed: equal to it exactly when it was canonical.
fn closed(dbm: &Dbm) -> Dbm {
    let dim = dbm.dim();
    let entries = (0..dim).flat_map(|i| (0..dim).map(move |j| (i, j)));
    Dbm::from_constraints(
        dim,
        entries
            .filter(|&(i, j)| i != j && !dbm.bound(i, j).is_infinite())
            .map(|(i, j)| Constraint::new(i, j, dbm.bound(i, j))),
    )
}

fn assert_disjoint(federation: &Federation) -> Result<(), TestCaseError> {
    for (i, first) in federation.iter().enumerate() {
        for second in federation.iter().skip(i + 1) {
            prop_assert!(!first.intersects(second), "{:?} meets {:?}", first, second);
        }
    }
    Ok(())
}

fn hash_of(dbm: &Dbm) -> u64 {
    let mut hasher = DefaultHasher::new();
    dbm.hash(&mut hasher);
    hasher.finish()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn closure_matches_raw_constraints((raw, seed) in (2usize..=5).prop_flat_map(|dim| (raw_zone(dim), any::<u64>()))) {
        let dbm = raw.to_dbm();
        let federation = Federation::from(dbm.clone());
        check_against(&federation, raw.dim, seed, |p| raw.contains(&p.values, p.scale))?;
        // Incremental closure, one constraint at a time, reaches the same canonical matrix.
        let mut incremental = Dbm::universe(raw.dim);
        let constraints = raw.to_dbm_constraints();
        incremental.constrain_all(constraints.iter().copied());
        prop_assert_eq!(&incremental, &dbm);
        // The same set built another way (reversed, with a redundant looser copy) is equal and
        // hashes equally.
        let mut other = constraints.clone();
        other.reverse();
        if let Some(first) = constraints.first()
            && let Some(looser) = first.bound.constant()
        {
            other.push(Constraint::new(first.left, first.right, Bound::le(looser + 1)));
        }
        let rebuilt = Dbm::from_constraints(raw.dim, other);
        prop_assert_eq!(&rebuilt, &dbm);
        prop_assert_eq!(hash_of(&rebuilt), hash_of(&dbm));
    }

    #[test]
    fn minimal_constraints_are_equivalent_and_minimal((raw, _seed) in (2usize..=5).prop_flat_map(|dim| (raw_zone(dim), any::<u64>()))) {
        let dbm = raw.to_dbm();
        prop_assume!(!dbm.is_empty());
        let minimal = dbm.minimal_constraints();
        prop_assert_eq!(&Dbm::from_constraints(raw.dim, minimal.iter().copied()), &dbm);
        for dropped in 0..minimal.len() {
            let fewer = minimal.iter().enumerate().filter(|(i, _)| *i != dropped).map(|(_, c)| *c);
            prop_assert_ne!(&Dbm::from_constraints(raw.dim, fewer), &dbm, "{:?} is redundant", minimal[dropped]);
        }
    }

    #[test]
    fn up_matches_definition((raw, seed) in one_federation()) {
        let mut federation = raw.to_federation();
        federation.up();
        check_against(&federation, raw.dim, seed, |p| oracle::in_up(&raw, p))?;
    }

    #[test]
    fn down_matches_definition((raw, seed) in one_federation()) {
        let mut federation = raw.to_federation();
        federation.down();
        check_against(&federation, raw.dim, seed, |p| oracle::in_down(&raw, p))?;
    }

    #[test]
    fn free_and_reset_match_definition((raw, seed) in one_federation(), clock_choice in 0usize..4, value in 0i32..=3) {
        let clock = 1 + clock_choice % (raw.dim - 1);
        let mut freed = raw.to_federation();
        freed.free(clock);
        check_against(&freed, raw.dim, seed, |p| oracle::in_free(&raw, p, clock))?;
        let mut reset = raw.to_federation();
        reset.reset(clock, value);
        check_against(&reset, raw.dim, seed, |p| oracle::in_reset(&raw, p, clock, i64::from(value)))?;
    }

    #[test]
    fn boolean_operations_match_definition((a, b, seed) in two_federations()) {
        let (fa, fb) = (a.to_federation(), b.to_federation());
        let mut intersection = fa.clone();
        intersection.intersect(&fb);
        check_against(&intersection, a.dim, seed, |p| a.contains(&p.values, p.scale) && b.contains(&p.values, p.scale))?;
        let mut union = fa.clone();
        union.union(&fb);
        check_against(&union, a.dim, seed, |p| a.contains(&p.values, p.scale) || b.contains(&p.values, p.scale))?;
        let mut difference = fa.clone();
        difference.subtract(&fb);
        check_against(&difference, a.dim, seed, |p| a.contains(&p.values, p.scale) && !b.contains(&p.values, p.scale))?;
        let mut unpruned = fa.clone();
        for dbm in fb.iter() {
            unpruned.add_unpruned(dbm.clone());
        }
        prop_assert_eq!(unpruned.len(), fa.len() + fb.len());
        check_against(&unpruned, a.dim, seed, |p| a.contains(&p.values, p.scale) || b.contains(&p.values, p.scale))?;
        let mut disjoint_union = fb.clone();
        disjoint_union.union_disjoint(difference.clone());
        prop_assert_eq!(disjoint_union.len(), fb.len() + difference.len());
        check_against(&disjoint_union, a.dim, seed, |p| a.contains(&p.values, p.scale) || b.contains(&p.values, p.scale))?;
        check_against(&fa.complement(), a.dim, seed, |p| !a.contains(&p.values, p.scale))?;
        let pieces = fa.intersection_unmerged(&fb);
        check_against(&pieces, a.dim, seed, |p| a.contains(&p.values, p.scale) && b.contains(&p.values, p.scale))?;
        prop_assert_eq!(fa.intersects(&fb), !intersection.is_empty());
        let mut reduced = union.clone();
        reduced.reduce();
        prop_assert!(reduced.len() <= union.len());
        check_against(&reduced, a.dim, seed, |p| a.contains(&p.values, p.scale) || b.contains(&p.values, p.scale))?;
        // Fully reduced: no two of its DBMs have a convex union.
        for (i, first) in reduced.iter().enumerate() {
            for second in reduced.iter().skip(i + 1) {
                let pair = Federation::from_dbms(a.dim, [first.clone(), second.clone()]);
                prop_assert!(!Federation::from(first.convex_hull(second)).is_subset_of(&pair));
            }
        }
    }

    #[test]
    fn drop_covered_keeps_the_set((a, b, seed) in two_federations()) {
        // Each DBM of `a` cut in two along `x1 = k`, overlapping on the cut, and its pieces
        // inside `b`'s DBMs: those are covered by the two halves without lying in either.
        let dim = a.dim;
        let k = (seed % (oracle::MAX_CONSTANT as u64 + 1)) as i32;
        let fb = b.to_federation();
        let mut dbms = Vec::new();
        for dbm in a.to_federation().iter() {
            for half in [Constraint::upper(1, Bound::le(k)), Constraint::lower(1, Bound::le(k))] {
                let mut piece = dbm.clone();
                if piece.constrain(half) {
                    dbms.push(piece);
                }
            }
            for inside in fb.iter() {
                let mut piece = dbm.clone();
                if piece.intersect(inside) {
                    dbms.push(piece);
                }
            }
        }
        let covered = Federation::from_dbms(dim, dbms);
        let mut dropped = covered.clone();
        dropped.drop_covered();
        prop_assert!(dropped.len() <= covered.len());
        check_against(&dropped, dim, seed, |p| contains(&covered, p))?;
        prop_assert!(dropped.set_eq(&covered));
        for (index, dbm) in dropped.iter().enumerate() {
            let others = dropped.iter().enumerate().filter(|&(other, _)| other != index);
            let others = Federation::from_dbms(dim, others.map(|(_, d)| d.clone()));
            prop_assert!(!others.includes_dbm(dbm), "{:?} is covered by the others", dbm);
        }
    }

    #[test]
    fn zone_minus_is_subtraction_in_disjoint_pieces((a, b, seed) in two_federations()) {
        let (fa, fb) = (a.to_federation(), b.to_federation());
        let zone = fa.convex_hull();
        let difference = Federation::zone_minus(&zone, &Subtrahend::new(&fb));
        let outside_b = |p: &Point| zone.contains_scaled(&p.values, p.scale) && !b.contains(&p.values, p.scale);
        check_against(&difference, a.dim, seed, outside_b)?;
        assert_disjoint(&difference)?;
        // Taking more away from disjoint pieces keeps them disjoint.
        let mut smaller = difference.clone();
        smaller.subtract_unpruned(&Subtrahend::new(&fa));
        check_against(&smaller, a.dim, seed, |p| outside_b(p) && !a.contains(&p.values, p.scale))?;
        assert_disjoint(&smaller)?;
    }

    #[test]
    fn difference_leaves_shared_dbms_out((a, b, seed) in two_federations()) {
        // The slices of `a`'s DBMs along `x1` (`j ≤ x1 ≤ j + 1`, and `x1 ≥ MAX_CONSTANT`) are in
        // both federations as they are, up to 33 of them, so that the subtraction finds them by
        // comparing or by hashing; the subtrahend holds the upper halves of `b`'s DBMs (cut
        // along `x1 = k`) too, which cut `b`'s own.
        let dim = a.dim;
        let k = (seed % (oracle::MAX_CONSTANT as u64 + 1)) as i32;
        let piece = |dbm: &Dbm, constraints: &[Constraint]| {
            let mut piece = dbm.clone();
            constraints.iter().all(|&c| piece.constrain(c)).then_some(piece)
        };
        let slices: Vec<Dbm> = a
            .to_federation()
            .iter()
            .flat_map(|dbm| {
                let top = oracle::MAX_CONSTANT as i32;
                (0..=top).filter_map(move |j| {
                    let lower = Constraint::lower(1, Bound::le(j));
                    let upper = Constraint::upper(1, Bound::le(j + 1));
                    if j == top { piece(dbm, &[lower]) } else { piece(dbm, &[lower, upper]) }
                })
            })
            .collect();
        let fb = b.to_federation();
        let mut minuend = Federation::from_dbms(dim, slices.clone());
        for dbm in fb.iter() {
            minuend.add_unpruned(dbm.clone());
        }
        let upper_halves = fb.iter().filter_map(|dbm| piece(dbm, &[Constraint::upper(1, Bound::le(k))]));
        let subtrahend = Federation::from_dbms(dim, slices.into_iter().chain(upper_halves));
        let difference = minuend.difference_unpruned(&Subtrahend::new(&subtrahend));
        let mut expected = minuend.clone();
        expected.subtract_unpruned(&Subtrahend::new(&subtrahend));
        prop_assert_eq!(difference.dbms(), expected.dbms());
        check_against(&difference, dim, seed, |p| contains(&minuend, p) && !contains(&subtrahend, p))?;
    }

    #[test]
    fn renaming_moves_every_point((raw, seed) in one_federation(), keys in prop::collection::vec(any::<u32>(), 4)) {
        // The clocks sorted by their key: a permutation of 1..dim.
        let mut clocks: Vec<usize> = (1..raw.dim).collect();
        clocks.sort_by_key(|&clock| keys[clock - 1]);
        let image: Vec<usize> = std::iter::once(0).chain(clocks).collect();
        let renamed = raw.to_federation().renamed(&image);
        check_against(&renamed, raw.dim, seed, |p| {
            let values: Vec<i64> = (1..raw.dim).map(|clock| p.values[image[clock] - 1]).collect();
            raw.contains(&values, p.scale)
        })?;
    }

    #[test]
    fn inclusion_is_exact((a, b, seed) in two_federations()) {
        let (fa, fb) = (a.to_federation(), b.to_federation());
        // Make inclusion likely half of the time: B ∪ (A ∩ B) ⊆ B, and A ∩ B ⊆ A.
        let mut meet = fa.clone();
        meet.intersect(&fb);
        for (small, big, raw_small, raw_big) in [(&fa, &fb, &a, &b), (&meet, &fa, &a, &a), (&meet, &fb, &b, &b)] {
            let included = small.is_subset_of(big);
            let mut difference = small.clone();
            difference.subtract(big);
            prop_assert_eq!(included, difference.is_empty());
            if let Some(dbm) = difference.dbms().first() {
                let point = witness(dbm).expect("non-empty");
                prop_assert!(!raw_big.contains(&point.values, point.scale), "{:?} is in the superset", point);
                prop_assert!(contains(small, &point));
                let _ = raw_small;
            }
            for point in sample_points(a.dim, SAMPLES, seed) {
                if included && contains(small, &point) {
                    prop_assert!(raw_big.contains(&point.values, point.scale));
                }
            }
        }
        prop_assert!(meet.is_subset_of(&fa) && meet.is_subset_of(&fb));
        let relation = fa.relation(&fb);
        let expected = match (fa.is_subset_of(&fb), fb.is_subset_of(&fa)) {
            (true, true) => Relation::Equal,
            (true, false) => Relation::Subset,
            (false, true) => Relation::Superset,
            (false, false) => Relation::Different,
        };
        prop_assert_eq!(relation, expected);
        prop_assert_eq!(fa.set_eq(&fb), relation == Relation::Equal);
    }

    #[test]
    fn dbm_relation_and_intersection_agree(
        (a, b) in (2usize..=5).prop_flat_map(|dim| (raw_zone(dim), raw_zone(dim))),
    ) {
        let (da, db) = (a.to_dbm(), b.to_dbm());
        let as_federations = Federation::from(da.clone()).relation(&Federation::from(db.clone()));
        prop_assert_eq!(da.relation(&db), as_federations);
        let mut meet = da.clone();
        let non_empty = meet.intersect(&db);
        prop_assert_eq!(da.intersects(&db), non_empty);
        prop_assert_eq!(non_empty, !meet.is_empty());
        let hull = da.convex_hull(&db);
        prop_assert!(da.is_subset_of(&hull) && db.is_subset_of(&hull));
        let pieces = Federation::from_dbms(a.dim, da.subtract(&db));
        for (i, p) in pieces.dbms().iter().enumerate() {
            for q in &pieces.dbms()[i + 1..] {
                prop_assert!(!p.intersects(q), "subtraction pieces overlap");
            }
        }
    }

    #[test]
    fn predt_matches_definition((good, bad, seed) in two_federations()) {
        let (fg, fb) = (good.to_federation(), bad.to_federation());
        let result = fg.predt(&fb);
        check_against(&result, good.dim, seed, |p| oracle::in_predt(&good, &bad, p))?;
        // Restricting early equals intersecting at the end.
        if let Some(zone) = fb.dbms().first().or(fg.dbms().first()) {
            let mut restrict = zone.clone();
            restrict.up();
            let mut expected = result.clone();
            expected.intersect_dbm(&restrict);
            prop_assert!(fg.predt_restricted(&fb, &restrict).set_eq(&expected));
        }
    }

    #[test]
    fn predt_with_bad_on_the_way(
        (good, seed) in (2usize..=5).prop_flat_map(|dim| (raw_federation(dim), any::<u64>())),
        shift in 0i32..=2,
        strict in any::<bool>(),
    ) {
        // Bad sets just below G's lower bounds, where ties and closedness matter most.
        let dim = good.dim;
        let zones = good.zones.iter().map(|zone| {
            let constraints = zone.constraints.iter().filter(|c| c.left == 0).map(|c| {
                RawConstraint { left: c.right, right: 0, constant: -c.constant - shift, strict }
            }).chain(zone.constraints.iter().filter(|c| c.left == 0).map(|c| {
                RawConstraint { left: 0, right: c.right, constant: c.constant + shift - 1, strict: !strict }
            })).collect();
            RawZone { dim, constraints }
        }).collect();
        let bad = RawFederation { dim, zones };
        let result = good.to_federation().predt(&bad.to_federation());
        check_against(&result, dim, seed, |p| oracle::in_predt(&good, &bad, p))?;
    }

    #[test]
    fn extrapolation_enlarges_and_follows_the_rule(
        (raw, seed, max) in (2usize..=5).prop_flat_map(|dim| (raw_zone(dim), any::<u64>(), proptest::collection::vec(0i32..=8, dim))),
    ) {
        let mut max = max;
        max[0] = 0;
        let dbm = raw.to_dbm();
        let mut extrapolated = dbm.clone();
        extrapolated.extrapolate_max_bounds(&max);
        prop_assert!(dbm.is_subset_of(&extrapolated));
        for point in sample_points(raw.dim, SAMPLES, seed) {
            if raw.contains(&point.values, point.scale) {
                prop_assert!(extrapolated.contains_scaled(&point.values, point.scale));
            }
        }
        // The rule, applied entry by entry to the canonical matrix, then closed.
        if !dbm.is_empty() {
            let mut constraints = Vec::new();
            for i in 0..raw.dim {
                for j in 0..raw.dim {
                    let bound = dbm.bound(i, j);
                    let Some(constant) = bound.constant() else { continue };
                    if i == j || constant > max[i] { continue; }
                    let relaxed = if constant < -max[j] { Bound::lt(-max[j]) } else { bound };
                    constraints.push(Constraint::new(i, j, relaxed));
                }
            }
            prop_assert_eq!(&Dbm::from_constraints(raw.dim, constraints), &extrapolated);
        } else {
            prop_assert!(extrapolated.is_empty());
        }
    }
}

impl RawZone {
    fn to_dbm_constraints(&self) -> Vec<Constraint> {
        self.constraints
            .iter()
            .map(|c| {
                let bound = if c.strict { Bound::lt(c.constant) } else { Bound::le(c.constant) };
                Constraint::new(c.left, c.right, bound)
            })
            .collect()
    }
}

/// Found by `dbm_relation_and_intersection_agree`: disjoint, though no negative 2-cycle runs
/// through the two matrices (the cycle `0 -> 1 -> 2 -> 3 -> 0` alternates between them).
#[test]
fn zones_disjoint_through_a_longer_cycle_do_not_intersect() {
    let a = Dbm::from_constraints(
        4,
        [Constraint::new(0, 1, Bound::le(-6)), Constraint::new(2, 3, Bound::le(0))],
    );
    let b = Dbm::from_constraints(
        4,
        [Constraint::new(3, 0, Bound::le(3)), Constraint::new(1, 2, Bound::le(0))],
    );
    assert!(!a.intersects(&b));
    assert!(!Federation::from(a).intersects(&Federation::from(b)));
}

/// Dropped DBMs leave their matrices for later clones: a clone, in a matrix of its own size that
/// held another zone or after DBMs of other sizes were dropped, is a copy of its own zone.
#[test]
fn clones_in_spare_matrices_are_copies() {
    let zone = |dim: usize, constant: i32| {
        Dbm::from_constraints(dim, [Constraint::upper(dim - 1, Bound::le(constant))])
    };
    for (index, dim) in [3, 4, 5, 4, 4, 2].into_iter().enumerate() {
        let dropped: Vec<Dbm> = (0..4).map(|k| zone(dim, k)).collect();
        drop(dropped);
        let original = zone(4, index as i32 + 1);
        let copy = original.clone();
        assert_eq!(copy.dim(), 4);
        assert_eq!(copy, original);
        assert_eq!(copy.relation(&zone(4, index as i32 + 1)), Relation::Equal);
    }
}
