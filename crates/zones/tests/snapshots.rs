//! Snapshot tests: zones are written and printed in UPPAAL-TIGA's syntax over the clocks `x`,
//! `y`, `z`. One `check_*` helper per operation family; `UPDATE_EXPECT=1 cargo test` rewrites
//! the expectations.

use expect_test::{Expect, expect};
use pursue_zones::{Bound, Constraint, Dbm, Federation, Strictness};

const NAMES: [&str; 3] = ["x", "y", "z"];

fn clock(name: &str) -> usize {
    1 + NAMES
        .iter()
        .position(|n| *n == name.trim())
        .unwrap_or_else(|| panic!("unknown clock {name}"))
}

/// `x`, `x-y` or an integer, as (left clock, right clock) or a constant.
enum Side {
    Difference(usize, usize),
    Constant(i32),
}

fn side(text: &str) -> Side {
    let text = text.trim();
    if let Ok(constant) = text.parse() {
        return Side::Constant(constant);
    }
    match text.split_once('-') {
        Some((left, right)) => Side::Difference(clock(left), clock(right)),
        None => Side::Difference(clock(text), 0),
    }
}

fn atom(text: &str) -> Vec<Constraint> {
    let (operator, at) = ["<=", ">=", "==", "<", ">"]
        .iter()
        .find_map(|op| text.find(op).map(|at| (*op, at)))
        .unwrap_or_else(|| panic!("no comparison in {text}"));
    let (left, right) = (side(&text[..at]), side(&text[at + operator.len()..]));
    // Bring every atom to `x_i - x_j ≺ c`.
    let (i, j, c, op) = match (left, right) {
        (Side::Difference(i, j), Side::Constant(c)) => (i, j, c, operator),
        (Side::Constant(c), Side::Difference(i, j)) => {
            let flipped = match operator {
                "<" => ">",
                "<=" => ">=",
                ">" => "<",
                ">=" => "<=",
                other => other,
            };
            (i, j, c, flipped)
        }
        (Side::Difference(i, 0), Side::Difference(j, 0)) => (i, j, 0, operator),
        _ => panic!("unsupported atom {text}"),
    };
    let bound = |c: i32, strict: bool| {
        Bound::new(c, if strict { Strictness::Strict } else { Strictness::Weak })
    };
    match op {
        "<" => vec![Constraint::new(i, j, bound(c, true))],
        "<=" => vec![Constraint::new(i, j, bound(c, false))],
        ">" => vec![Constraint::new(j, i, bound(-c, true))],
        ">=" => vec![Constraint::new(j, i, bound(-c, false))],
        _ => vec![Constraint::new(i, j, bound(c, false)), Constraint::new(j, i, bound(-c, false))],
    }
}

fn zone(dim: usize, text: &str) -> Dbm {
    match text.trim() {
        "true" => Dbm::universe(dim),
        "false" => Dbm::empty(dim),
        conjunction => Dbm::from_constraints(dim, conjunction.split("&&").flat_map(atom)),
    }
}

fn federation(dim: usize, text: &str) -> Federation {
    let text = text.trim();
    if text == "false" {
        return Federation::empty(dim);
    }
    Federation::from_dbms(
        dim,
        text.split("||")
            .map(|part| zone(dim, part.trim().trim_start_matches('(').trim_end_matches(')'))),
    )
}

fn show(federation: &Federation) -> String {
    federation.display(&NAMES).to_string()
}

/// Prints `Pred_t(good, bad)`.
fn check_predt(dim: usize, good: &str, bad: &str, expect: Expect) {
    let result = federation(dim, good).predt(&federation(dim, bad));
    expect.assert_eq(&show(&result));
}

/// Prints a zone after closure: the printer shows its minimal constraints.
fn check_zone(dim: usize, text: &str, expect: Expect) {
    expect.assert_eq(&zone(dim, text).display(&NAMES).to_string());
}

/// Prints the result of a one-federation operation.
fn check_unary(dim: usize, text: &str, operation: impl FnOnce(&mut Federation), expect: Expect) {
    let mut federation = federation(dim, text);
    operation(&mut federation);
    expect.assert_eq(&show(&federation));
}

/// Prints `a \ b`.
fn check_subtract(dim: usize, a: &str, b: &str, expect: Expect) {
    let mut result = federation(dim, a);
    result.subtract(&federation(dim, b));
    expect.assert_eq(&show(&result));
}

// The rows of the table in the research notes (§2.2), as UDBM computed them; x is clock 1.

#[test]
fn predt_tie_and_closedness_rows() {
    check_predt(2, "x>=2", "x==1", expect!["1<x"]);
    check_predt(2, "x>=1", "x>1", expect!["x<=1"]);
    check_predt(2, "x>1", "x<=1", expect!["1<x"]);
    check_predt(2, "x>=1", "x==1", expect!["1<x"]);
    check_predt(2, "x==1", "x==1", expect!["false"]);
    check_predt(2, "x>1", "x>1", expect!["false"]);
    check_predt(2, "x>1", "1<x && x<2", expect!["2<=x"]);
    check_predt(2, "x>=2", "1<x && x<2", expect!["2<=x"]);
}

#[test]
fn predt_two_clock_row() {
    // UDBM: (1<x ∧ 2<y ∧ x≤y) ∪ (1<x ∧ y<x).
    check_predt(
        3,
        "x>=3",
        "(x==1) || (y==2 && x<=2)",
        expect!["(1<x && y<x) || (1<x && 2<y && x<=y)"],
    );
}

// The hand-written `classic` cases of the test vectors' README.

#[test]
fn predt_classic_vector_rows() {
    check_predt(2, "x>=2", "1<=x && x<=2", expect!["2<x"]);
    check_predt(2, "x>=2", "false", expect!["true"]);
    check_predt(2, "false", "x<=1", expect!["false"]);
    check_predt(2, "(2<=x && x<=3) || (x>5)", "3<x && x<=5", expect!["(x<=3) || (5<x)"]);
    check_predt(3, "x>=2", "y==1", expect!["(1<y) || (y<1 && y-x<-1)"]);
    check_predt(3, "x>=2 && y>=2", "x==y && x<=1", expect!["(y<x) || (x<y) || (1<x && x==y)"]);
    check_predt(3, "x==3", "1<y && y<2", expect!["(x<=3 && 2<=y) || (x<=3 && y-x<=-2)"]);
    // The left end of an open goal interval is reached without touching B.
    check_predt(2, "4<x && x<=8", "x<4", expect!["4<=x && x<=8"]);
}

#[test]
fn predt_restricted_to_a_state_zone() {
    let good = federation(2, "x>=2");
    let bad = federation(2, "x==1");
    let restricted = good.predt_restricted(&bad, &zone(2, "x<=5"));
    expect!["1<x && x<=5"].assert_eq(&show(&restricted));
}

#[test]
fn printing_minimal_constraints() {
    check_zone(3, "true", expect!["true"]);
    check_zone(3, "false", expect!["false"]);
    check_zone(3, "1<x && x<=3 && y-x<2", expect!["1<x && x<=3 && y-x<2"]);
    check_zone(3, "x==1 && y==1", expect!["x==1 && y==1"]);
    check_zone(3, "x==y && x<=1", expect!["x<=1 && x==y"]);
    check_zone(3, "x-y==2", expect!["2<=x && x-y==2"]);
    check_zone(3, "x<=y && y<=4", expect!["y<=4 && x<=y"]);
    check_zone(3, "x<2 && y<2 && y>x", expect!["y<2 && x<y"]);
    check_zone(4, "x<=1 && y<=2 && z<=3 && x>=1", expect!["x==1 && y<=2 && z<=3"]);
}

#[test]
fn up_down_free_reset() {
    check_unary(3, "x==1 && y==3", Federation::up, expect!["1<=x && y-x==2"]);
    check_unary(3, "x==1 && y==3", Federation::down, expect!["x<=1 && y-x==2"]);
    check_unary(3, "1<x && x<2 && y<=5", |f| f.free(1), expect!["y<=5"]);
    check_unary(3, "1<x && x<2 && y<=5", |f| f.reset(1, 0), expect!["x==0 && y<=5"]);
    check_unary(3, "1<x && x<2 && y-x<=1", |f| f.reset(2, 3), expect!["1<x && x<2 && y==3"]);
    check_unary(2, "(x<=1) || (x==2)", Federation::up, expect!["true"]);
}

#[test]
fn subtraction_and_complement() {
    check_subtract(2, "x<=5", "2<x && x<3", expect!["(x<=2) || (3<=x && x<=5)"]);
    check_subtract(3, "x<=2 && y<=2", "x==y", expect!["(x<=2 && y<x) || (y<=2 && x<y)"]);
    check_subtract(2, "x<=2", "x<=3", expect!["false"]);
    check_unary(2, "(x<1) || (x>2)", |f| *f = f.complement(), expect!["1<=x && x<=2"]);
}

#[test]
fn reduce_merges_convex_unions() {
    check_unary(2, "(x<1) || (1<=x && x<2) || (2<=x)", Federation::reduce, expect!["true"]);
    check_unary(
        3,
        "(x<=1 && y<=1) || (x<=1 && 1<=y && y<=2)",
        Federation::reduce,
        expect!["x<=1 && y<=2"],
    );
    // Not convex: stays split.
    check_unary(2, "(x<1) || (x>1)", Federation::reduce, expect!["(x<1) || (1<x)"]);
}

#[test]
fn drop_covered_keeps_the_set_with_fewer_dbms() {
    // `y<=4` lies in the union of the other two, though in neither.
    check_unary(
        3,
        "(x<=2 && y<=5) || (x>=1 && y<=5) || y<=4",
        Federation::drop_covered,
        expect!["(x<=2 && y<=5) || (1<=x && y<=5)"],
    );
    // Which DBMs go depends on their order: here the first, which the other two cover.
    check_unary(
        3,
        "(x<=2 && y<=5) || (x>=1 && y<=5) || (x<=1 && y<=6)",
        Federation::drop_covered,
        expect!["(1<=x && y<=5) || (x<=1 && y<=6)"],
    );
}

#[test]
fn extrapolation_and_points() {
    // The diagonal ties x to y, whose constant 7 is below its maximum.
    check_unary(
        3,
        "x==5 && y==7",
        |f| f.extrapolate_max_bounds(&[0, 3, 10]),
        expect!["x==5 && y==7"],
    );
    check_unary(
        3,
        "x==5 && y==7",
        |f| f.extrapolate_max_bounds(&[0, 3, 3]),
        expect!["3<x && y-x==2"],
    );
    check_unary(
        3,
        "x==1 && y==7",
        |f| f.extrapolate_max_bounds(&[0, 3, 3]),
        expect!["x==1 && 4<y"],
    );
    let point = zone(3, "x==1 && y==2");
    assert!(point.is_point() && point.contains(&[1, 2]) && !point.contains(&[1, 1]));
    assert!(point.contains_scaled(&[8, 16], 8) && !point.contains_scaled(&[9, 16], 8));
    assert!(!zone(3, "x==1 && y<=2").is_point());
}
