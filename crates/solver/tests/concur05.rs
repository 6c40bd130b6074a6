//! The concur05 example of the UPPAAL-TIGA manual (Fig. 2) and the seven queries of the research
//! notes §2.7, with their expected verdicts.

use expect_test::{Expect, expect};
use pursue_solver::{Condition, Query, SolveOptions, solve};
use pursue_tga::{
    ClockConstraint, ClockId, Edge, Location, LocationId, Network, Relation, Template, TemplateId,
    UpperBound,
};

struct Concur05 {
    network: Network,
    x: ClockId,
    main: TemplateId,
    l2: LocationId,
    l4: LocationId,
    goal: LocationId,
}

fn concur05() -> Concur05 {
    let mut network = Network::new();
    let x = network.add_clock("x");
    let mut main = Template::new("Main");
    let l0 = main.add_location(Location::new("L0").with_invariant(UpperBound::new(x, 2)));
    let l1 = main.add_location(Location::new("L1"));
    let l2 = main.add_location(Location::new("L2"));
    let l3 = main.add_location(Location::new("L3"));
    let l4 = main.add_location(Location::new("L4"));
    let goal = main.add_location(Location::new("goal"));
    let clock = |relation, bound| ClockConstraint::simple(x, relation, bound);
    main.add_edge(Edge::new(l0, l1, true).when_clock(clock(Relation::Le, 1)));
    main.add_edge(Edge::new(l0, l2, false).when_clock(clock(Relation::Lt, 1)).reset(x));
    main.add_edge(Edge::new(l0, l4, false).when_clock(clock(Relation::Gt, 1)));
    main.add_edge(Edge::new(l1, goal, true).when_clock(clock(Relation::Ge, 2)));
    main.add_edge(Edge::new(l1, l2, false).when_clock(clock(Relation::Lt, 1)));
    main.add_edge(Edge::new(l2, l3, true));
    main.add_edge(Edge::new(l3, l1, true).when_clock(clock(Relation::Le, 1)));
    let main = network.add_template(main);
    Concur05 { network, x, main, l2, l4, goal }
}

impl Concur05 {
    fn at(&self, location: LocationId) -> Condition {
        Condition::At { template: self.main, location }
    }

    fn x(&self, relation: Relation, bound: i32) -> Condition {
        Condition::Clock(ClockConstraint::simple(self.x, relation, bound))
    }
}

fn check(query: impl Fn(&Concur05) -> Query, full_propagation: bool, expect: Expect) {
    let model = concur05();
    let query = query(&model);
    let options = SolveOptions { full_propagation, ..SolveOptions::default() };
    let solution = solve(&model.network, &query, options).expect("concur05 is a valid network");
    let mut out = format!(
        "{}\n{}\nexplored states: {}\n",
        query.to_uppaal(&model.network),
        solution.verdict,
        solution.statistics.explored_states
    );
    if let Some(strategy) = &solution.strategy {
        out.push('\n');
        out.push_str(&strategy.to_text(&model.network));
    }
    expect.assert_eq(&out);
}

#[test]
fn eventually_goal_is_won() {
    check(
        |m| Query { safe: Condition::Bool(true), goal: Some(m.at(m.goal)) },
        false,
        expect![[r#"
            control: A<> Main.goal
            feasible
            explored states: 6

            Strategy to win:

            State: ( Main.L0 )
            When you are in (x==1), take transition Main.L0->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.

            State: ( Main.L1 )
            When you are in (2<=x), take transition Main.L1->Main.goal { x >= 2, tau, 1 }
            While you are in (1<=x && x<2), wait.

            State: ( Main.L2 )
            When you are in (x<=1), take transition Main.L2->Main.L3 { 1, tau, 1 }

            State: ( Main.L3 )
            When you are in (x==1), take transition Main.L3->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.
        "#]],
    );
}

#[test]
fn eventually_goal_with_full_propagation_gives_the_manuals_strategy() {
    check(
        |m| Query { safe: Condition::Bool(true), goal: Some(m.at(m.goal)) },
        true,
        expect![[r#"
            control: A<> Main.goal
            feasible
            explored states: 6

            Strategy to win:

            State: ( Main.L0 )
            When you are in (x==1), take transition Main.L0->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.

            State: ( Main.L1 )
            When you are in (2<=x), take transition Main.L1->Main.goal { x >= 2, tau, 1 }
            While you are in (x<2), wait.

            State: ( Main.L2 )
            When you are in (x<=1), take transition Main.L2->Main.L3 { 1, tau, 1 }

            State: ( Main.L3 )
            When you are in (x==1), take transition Main.L3->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.
        "#]],
    );
}

#[test]
fn goal_avoiding_l4_is_won() {
    check(
        |m| Query { safe: Condition::negation(m.at(m.l4)), goal: Some(m.at(m.goal)) },
        false,
        expect![[r#"
            control: A[ !Main.L4 U Main.goal ]
            feasible
            explored states: 6

            Strategy to win:

            State: ( Main.L0 )
            When you are in (x==1), take transition Main.L0->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.

            State: ( Main.L1 )
            When you are in (2<=x), take transition Main.L1->Main.goal { x >= 2, tau, 1 }
            While you are in (1<=x && x<2), wait.

            State: ( Main.L2 )
            When you are in (x<=1), take transition Main.L2->Main.L3 { 1, tau, 1 }

            State: ( Main.L3 )
            When you are in (x==1), take transition Main.L3->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.
        "#]],
    );
}

#[test]
fn goal_keeping_x_below_2_is_lost() {
    check(
        |m| Query { safe: m.x(Relation::Lt, 2), goal: Some(m.at(m.goal)) },
        false,
        expect![[r#"
            control: A[ x < 2 U Main.goal ]
            unfeasible
            explored states: 6
        "#]],
    );
}

#[test]
fn goal_states_win_even_where_safe_fails() {
    check(
        |m| Query {
            safe: Condition::negation(Condition::And(vec![m.at(m.goal), m.x(Relation::Gt, 2)])),
            goal: Some(m.at(m.goal)),
        },
        false,
        expect![[r#"
            control: A[ !(Main.goal && x > 2) U Main.goal ]
            feasible
            explored states: 6

            Strategy to win:

            State: ( Main.L0 )
            When you are in (x==1), take transition Main.L0->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.

            State: ( Main.L1 )
            When you are in (2<=x), take transition Main.L1->Main.goal { x >= 2, tau, 1 }
            While you are in (1<=x && x<2), wait.

            State: ( Main.L2 )
            When you are in (x<=1), take transition Main.L2->Main.L3 { 1, tau, 1 }

            State: ( Main.L3 )
            When you are in (x==1), take transition Main.L3->Main.L1 { x <= 1, tau, 1 }
            While you are in (x<1), wait.
        "#]],
    );
}

#[test]
fn always_avoiding_l4_is_won() {
    check(
        |m| Query { safe: Condition::negation(m.at(m.l4)), goal: None },
        false,
        expect![[r#"
            control: A[] !Main.L4
            feasible
            explored states: 6

            Strategy to avoid losing:

            State: ( Main.L0 )
            When you are in (x<=1), take transition Main.L0->Main.L1 { x <= 1, tau, 1 }

            State: ( Main.L1 )
            While you are in (true), wait.

            State: ( Main.L2 )
            While you are in (true), wait.
        "#]],
    );
}

#[test]
fn always_avoiding_l2_is_lost_to_the_tie_at_zero() {
    check(
        |m| Query { safe: Condition::negation(m.at(m.l2)), goal: None },
        false,
        expect![[r#"
            control: A[] !Main.L2
            unfeasible
            explored states: 4
        "#]],
    );
}

#[test]
fn always_x_at_most_1_is_lost() {
    check(
        |m| Query { safe: m.x(Relation::Le, 1), goal: None },
        false,
        expect![[r#"
            control: A[] x <= 1
            unfeasible
            explored states: 5
        "#]],
    );
}

/// The same seven queries, read with the UPPAAL reader from the fixture of `pursue-tga`.
#[test]
fn the_uppaal_fixture_gives_the_seven_verdicts_of_the_notes() {
    let folder = concat!(env!("CARGO_MANIFEST_DIR"), "/../tga/tests/data/");
    let xml = std::fs::read_to_string(format!("{folder}concur05.xml")).expect("the fixture exists");
    let queries =
        std::fs::read_to_string(format!("{folder}concur05.q")).expect("the fixture exists");
    let network = pursue_tga::uppaal::read_xml(&xml).expect("the fixture is valid");
    let objectives =
        pursue_tga::uppaal::read_queries(&queries, &network).expect("the queries are valid");
    let mut out = String::new();
    for objective in &objectives {
        let mut network = network.clone();
        network.objective = objective.clone();
        let query = Query::of_network(&network);
        let solution =
            solve(&network, &query, SolveOptions::default()).expect("concur05 is a valid network");
        out.push_str(&format!("{}: {}\n", query.to_uppaal(&network), solution.verdict));
    }
    expect![[r#"
        control: A<> Main.goal: feasible
        control: A[ !Main.L4 U Main.goal ]: feasible
        control: A[ Main.x < 2 U Main.goal ]: unfeasible
        control: A[ !(Main.goal && Main.x > 2) U Main.goal ]: feasible
        control: A[] !Main.L4: feasible
        control: A[] !Main.L2: unfeasible
        control: A[] Main.x <= 1: unfeasible
    "#]]
    .assert_eq(&out);
}
