//! Clock constraints: guard atoms `x - y ≺ c` and invariant bounds `x <= c`.

use crate::ClockId;

/// The comparison of a clock atom. Guards may use all five; invariants only `<=`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Relation {
    Lt,
    Le,
    Eq,
    Ge,
    Gt,
}

impl Relation {
    pub fn symbol(self) -> &'static str {
        match self {
            Relation::Lt => "<",
            Relation::Le => "<=",
            Relation::Eq => "==",
            Relation::Ge => ">=",
            Relation::Gt => ">",
        }
    }

    pub fn holds(self, left: f64, right: f64) -> bool {
        match self {
            Relation::Lt => left < right,
            Relation::Le => left <= right,
            Relation::Eq => left == right,
            Relation::Ge => left >= right,
            Relation::Gt => left > right,
        }
    }
}

/// `left - right ≺ bound`; a simple constraint `x ≺ c` has `right == ClockId::REFERENCE`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ClockConstraint {
    pub left: ClockId,
    pub right: ClockId,
    pub relation: Relation,
    pub bound: i32,
}

/// One DBM entry: `x_i - x_j < bound` when `strict`, else `<=`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DbmAtom {
    pub i: ClockId,
    pub j: ClockId,
    pub bound: i32,
    pub strict: bool,
}

impl ClockConstraint {
    /// `clock ≺ bound`.
    pub fn simple(clock: ClockId, relation: Relation, bound: i32) -> ClockConstraint {
        ClockConstraint { left: clock, right: ClockId::REFERENCE, relation, bound }
    }

    /// `left - right ≺ bound`.
    pub fn diagonal(
        left: ClockId,
        right: ClockId,
        relation: Relation,
        bound: i32,
    ) -> ClockConstraint {
        ClockConstraint { left, right, relation, bound }
    }

    pub fn is_diagonal(&self) -> bool {
        self.left != ClockId::REFERENCE && self.right != ClockId::REFERENCE
    }

    /// The constraint as upper bounds on differences, the form a DBM stores: one atom, or two
    /// for `==`. `x - y >= c` becomes `y - x <= -c`.
    pub fn dbm_atoms(&self) -> Vec<DbmAtom> {
        let upper = |strict| DbmAtom { i: self.left, j: self.right, bound: self.bound, strict };
        let lower = |strict| DbmAtom { i: self.right, j: self.left, bound: -self.bound, strict };
        match self.relation {
            Relation::Lt => vec![upper(true)],
            Relation::Le => vec![upper(false)],
            Relation::Eq => vec![upper(false), lower(false)],
            Relation::Ge => vec![lower(false)],
            Relation::Gt => vec![lower(true)],
        }
    }

    /// Whether the constraint holds for clock values indexed by [`ClockId`] (`values[0]` is the
    /// reference clock, 0).
    pub fn holds(&self, values: &[f64]) -> bool {
        let value = |c: ClockId| values.get(c.index()).copied().unwrap_or(0.0);
        self.relation.holds(value(self.left) - value(self.right), f64::from(self.bound))
    }
}

/// An invariant atom `clock <= bound`: non-strict upper bounds only, as UPPAAL-TIGA rejects
/// strict invariants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct UpperBound {
    pub clock: ClockId,
    pub bound: i32,
}

impl UpperBound {
    pub fn new(clock: ClockId, bound: i32) -> UpperBound {
        UpperBound { clock, bound }
    }

    pub fn as_constraint(&self) -> ClockConstraint {
        ClockConstraint::simple(self.clock, Relation::Le, self.bound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dbm_atoms_put_lower_bounds_on_the_reverse_difference() {
        let x = ClockId(1);
        let gt = ClockConstraint::simple(x, Relation::Gt, 3).dbm_atoms();
        assert_eq!(gt, vec![DbmAtom { i: ClockId::REFERENCE, j: x, bound: -3, strict: true }]);
        let eq = ClockConstraint::simple(x, Relation::Eq, 2).dbm_atoms();
        assert_eq!(eq.len(), 2);
        assert!(ClockConstraint::simple(x, Relation::Gt, 3).holds(&[0.0, 3.5]));
        assert!(!ClockConstraint::simple(x, Relation::Gt, 3).holds(&[0.0, 3.0]));
    }
}
