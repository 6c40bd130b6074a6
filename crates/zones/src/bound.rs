//! Bounds `≺ c` with `≺ ∈ {<, ≤}`, packed in one `i32` as UDBM does.
//!
//! The raw value is `2c | 1` for `≤ c` and `2c` for `< c`. Comparing raw values compares
//! tightness: `< c` is tighter than `≤ c`, which is tighter than `< c + 1`. The sum of two finite
//! bounds is `a + b - ((a | b) & 1)`: the constants add, and the sum is non-strict only when both
//! are. `i32::MAX` stands for "no bound" (`< ∞`); it absorbs every sum.

use std::fmt;
use std::ops::Add;

/// Raw value of `< ∞`.
pub(crate) const INFINITY: i32 = i32::MAX;
/// Raw value of `≤ 0`.
pub(crate) const LE_ZERO: i32 = 1;
/// Raw value of `< 0`.
pub(crate) const LT_ZERO: i32 = 0;

/// Whether a bound admits its constant (`≤`) or not (`<`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Strictness {
    /// `< c`
    Strict,
    /// `≤ c`
    Weak,
}

/// An upper bound `≺ c` on a clock difference `x_i - x_j`, or `< ∞`.
///
/// The order is tightness: `Bound::lt(3) < Bound::le(3) < Bound::lt(4) < Bound::INFINITY`.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Bound(i32);

impl Bound {
    /// No bound at all.
    pub const INFINITY: Bound = Bound(INFINITY);
    /// `≤ 0`, the bound of a clock difference with itself.
    pub const LE_ZERO: Bound = Bound(LE_ZERO);
    /// `< 0`.
    pub const LT_ZERO: Bound = Bound(LT_ZERO);
    /// The largest absolute constant a bound may hold.
    ///
    /// Closure adds up to `dim` bounds, so constants stay far below `i32::MAX / 2` to rule out
    /// overflow for any dimension a solver can afford.
    pub const MAX_CONSTANT: i32 = 1 << 20;

    /// `≺ constant`.
    ///
    /// # Panics
    /// When `|constant| > Bound::MAX_CONSTANT`; use [`Bound::checked_new`] for untrusted input.
    pub fn new(constant: i32, strictness: Strictness) -> Bound {
        Bound::checked_new(constant, strictness)
            .expect("bound constant exceeds Bound::MAX_CONSTANT")
    }

    /// `≺ constant`, or `None` when `|constant| > Bound::MAX_CONSTANT`.
    pub fn checked_new(constant: i32, strictness: Strictness) -> Option<Bound> {
        if constant.checked_abs()? > Bound::MAX_CONSTANT {
            return None;
        }
        let weak = match strictness {
            Strictness::Strict => 0,
            Strictness::Weak => 1,
        };
        Some(Bound((2 * constant) | weak))
    }

    /// `< constant`.
    pub fn lt(constant: i32) -> Bound {
        Bound::new(constant, Strictness::Strict)
    }

    /// `≤ constant`.
    pub fn le(constant: i32) -> Bound {
        Bound::new(constant, Strictness::Weak)
    }

    /// The packed value: `2c | 1` for `≤ c`, `2c` for `< c`, `i32::MAX` for infinity.
    pub fn raw(self) -> i32 {
        self.0
    }

    pub(crate) fn from_raw(raw: i32) -> Bound {
        Bound(raw)
    }

    /// Whether this is `< ∞`.
    pub fn is_infinite(self) -> bool {
        self.0 == INFINITY
    }

    /// The constant `c` of `≺ c`, or `None` for infinity.
    pub fn constant(self) -> Option<i32> {
        (!self.is_infinite()).then_some(self.0 >> 1)
    }

    /// `<` or `≤` (infinity counts as strict).
    pub fn strictness(self) -> Strictness {
        if self.0 & 1 == 1 && !self.is_infinite() { Strictness::Weak } else { Strictness::Strict }
    }

    /// Whether the bound is `< c` (or infinity).
    pub fn is_strict(self) -> bool {
        self.strictness() == Strictness::Strict
    }

    /// The bound of the negated constraint, read in the opposite direction:
    /// `¬(x_i - x_j ≺ c)` is `x_j - x_i ≺' -c`, where `≺'` flips `<` and `≤`.
    ///
    /// # Panics
    /// On infinity, which has no negation.
    pub fn negated(self) -> Bound {
        assert!(!self.is_infinite(), "the negation of an infinite bound is empty");
        Bound(negate_raw(self.0))
    }

    /// Whether the value `difference / scale` satisfies this bound.
    pub fn admits_scaled(self, difference: i64, scale: i64) -> bool {
        admits_scaled(self.0, difference, scale)
    }
}

impl Add for Bound {
    type Output = Bound;

    fn add(self, other: Bound) -> Bound {
        Bound(add_raw(self.0, other.0))
    }
}

impl fmt::Debug for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.constant() {
            None => write!(f, "<inf"),
            Some(c) if self.is_strict() => write!(f, "<{c}"),
            Some(c) => write!(f, "<={c}"),
        }
    }
}

#[inline]
pub(crate) fn add_raw(a: i32, b: i32) -> i32 {
    if a == INFINITY || b == INFINITY { INFINITY } else { a + b - ((a | b) & 1) }
}

/// Whether `a + b` is tighter than `≤ 0` (a negative cycle of two edges). In 64 bits an
/// infinite bound makes the sum huge, so no test for infinity is needed.
#[inline]
pub(crate) fn sum_is_negative(a: i32, b: i32) -> bool {
    i64::from(a) + i64::from(b) - i64::from((a | b) & 1) < i64::from(LE_ZERO)
}

/// Negation of a finite raw bound: `≤ c` becomes `< -c` and `< c` becomes `≤ -c`.
#[inline]
pub(crate) fn negate_raw(raw: i32) -> i32 {
    1 - raw
}

#[inline]
pub(crate) fn raw_constant(raw: i32) -> i32 {
    raw >> 1
}

#[inline]
pub(crate) fn raw_is_weak(raw: i32) -> bool {
    raw & 1 == 1
}

#[inline]
pub(crate) fn admits_scaled(raw: i32, difference: i64, scale: i64) -> bool {
    if raw == INFINITY {
        return true;
    }
    let limit = i64::from(raw_constant(raw)) * scale;
    if raw_is_weak(raw) { difference <= limit } else { difference < limit }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packing_orders_by_tightness() {
        assert!(Bound::lt(3) < Bound::le(3));
        assert!(Bound::le(3) < Bound::lt(4));
        assert!(Bound::le(-1) < Bound::LT_ZERO);
        assert!(Bound::le(Bound::MAX_CONSTANT) < Bound::INFINITY);
        assert_eq!(Bound::le(-4).constant(), Some(-4));
        assert_eq!(Bound::lt(-3).constant(), Some(-3));
        assert!(Bound::lt(-3).is_strict());
        assert!(!Bound::le(-3).is_strict());
    }

    #[test]
    fn addition_keeps_strictness_of_either_side() {
        assert_eq!(Bound::le(2) + Bound::le(3), Bound::le(5));
        assert_eq!(Bound::le(2) + Bound::lt(3), Bound::lt(5));
        assert_eq!(Bound::lt(-2) + Bound::lt(3), Bound::lt(1));
        assert_eq!(Bound::lt(-2) + Bound::INFINITY, Bound::INFINITY);
    }

    #[test]
    fn negation_flips_strictness() {
        assert_eq!(Bound::le(3).negated(), Bound::lt(-3));
        assert_eq!(Bound::lt(3).negated(), Bound::le(-3));
        assert_eq!(Bound::le(-2).negated(), Bound::lt(2));
    }

    #[test]
    fn checked_new_rejects_huge_constants() {
        assert_eq!(Bound::checked_new(i32::MIN, Strictness::Weak), None);
        assert_eq!(Bound::checked_new(Bound::MAX_CONSTANT + 1, Strictness::Weak), None);
        assert!(Bound::checked_new(-Bound::MAX_CONSTANT, Strictness::Strict).is_some());
    }
}
