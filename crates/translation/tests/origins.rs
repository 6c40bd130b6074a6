//! The origin map beside a translated network: it covers every template, edge, location and
//! clock, leaves the network as `translate` makes it, and names the constructs of the model.

use expect_test::{Expect, expect};
use pursue_semantics::model::Model;
use pursue_translation::{
    ClockOrigin, EdgeOrigin, LocationOrigin, Profile, translate, translate_with_origins,
};

fn model(text: &str) -> Model {
    let analysis = pursue_semantics::analyze(text);
    match analysis.model {
        Some(model) => model,
        None => panic!("fixture does not check: {:#?}", analysis.diagnostics),
    }
}

/// Every edge and location with its origin, one per line, in the paper profile.
fn check(fixture: &str, expect: Expect) {
    let model = model(fixture);
    let (network, origins) = translate_with_origins(&model, Profile::Paper);
    let mut out = String::new();
    for (t, template) in network.templates.iter().enumerate() {
        out.push_str(&format!("{} = {:?}\n", template.name, origins.templates[t]));
        for (l, location) in template.locations.iter().enumerate() {
            if origins.locations[t][l] != LocationOrigin::Automaton {
                out.push_str(&format!("  {} = {:?}\n", location.name, origins.locations[t][l]));
            }
        }
        for (e, edge) in template.edges.iter().enumerate() {
            let (source, target) =
                (&template.location(edge.source).name, &template.location(edge.target).name);
            out.push_str(&format!("  {source} -> {target} = {:?}\n", origins.edges[t][e]));
        }
    }
    for (c, clock) in network.clocks.iter().enumerate() {
        out.push_str(&format!("clock {} = {:?}\n", clock.name, origins.clocks[c]));
    }
    for (o, objective) in origins.objectives.iter().enumerate() {
        let print = pursue_tga::print::Printer::new(&network);
        let violated = objective.violated.as_ref().map(|p| print.predicate(p));
        let achieved = objective.achieved.as_ref().map(|p| print.predicate(p));
        out.push_str(&format!("objective {o}: violated {violated:?}, achieved {achieved:?}\n"));
    }
    expect.assert_eq(&out);
}

#[test]
fn every_construct_has_its_origin() {
    check(
        r#"
poi a, b
connect a and b distance 2
event e duration 2
event ping
event help: collaborative location b
rule order: e before ping
state done: initially false, true_if ping
agent bot controllable mobile 1 location a can_do e, ping
agent human mobile 1 location b can_do help
agent helper location b reacts_to help
objective: if e then ping within 5, avoid help, bot never_with human, avoid done
reach_objective: do ping within 9
"#,
        expect![[r#"
            order = Rule(RuleId(0))
              q0 -> q1 = RuleStep { rule: Rule(RuleId(0)), event: EventId(0), end: false }
              q1 -> q2 = RuleStep { rule: Rule(RuleId(0)), event: EventId(0), end: true }
              q2 -> q0 = RuleStep { rule: Rule(RuleId(0)), event: EventId(1), end: false }
            states = States
              base -> base = StateChange { state: StateId(0), event: EventId(1), value: true }
            bot = Agent(AgentId(0))
              a = At(PoiId(0))
              b = At(PoiId(1))
              going_a_to_b = Moving { from: PoiId(0), to: PoiId(1), connection: 0 }
              going_b_to_a = Moving { from: PoiId(1), to: PoiId(0), connection: 0 }
              doing_e_in_a = Doing { event: EventId(0), at: PoiId(0) }
              doing_e_in_b = Doing { event: EventId(0), at: PoiId(1) }
              a -> going_a_to_b = Depart { agent: AgentId(0), from: PoiId(0), to: PoiId(1), connection: 0 }
              going_a_to_b -> b = Arrive { agent: AgentId(0), from: PoiId(0), to: PoiId(1), connection: 0, forced: false }
              going_a_to_b -> b = Arrive { agent: AgentId(0), from: PoiId(0), to: PoiId(1), connection: 0, forced: true }
              b -> going_b_to_a = Depart { agent: AgentId(0), from: PoiId(1), to: PoiId(0), connection: 0 }
              going_b_to_a -> a = Arrive { agent: AgentId(0), from: PoiId(1), to: PoiId(0), connection: 0, forced: false }
              going_b_to_a -> a = Arrive { agent: AgentId(0), from: PoiId(1), to: PoiId(0), connection: 0, forced: true }
              a -> doing_e_in_a = StartEvent { agent: AgentId(0), event: EventId(0), at: PoiId(0) }
              doing_e_in_a -> a = EndEvent { agent: AgentId(0), event: EventId(0), at: PoiId(0), forced: false }
              doing_e_in_a -> a = EndEvent { agent: AgentId(0), event: EventId(0), at: PoiId(0), forced: true }
              b -> doing_e_in_b = StartEvent { agent: AgentId(0), event: EventId(0), at: PoiId(1) }
              doing_e_in_b -> b = EndEvent { agent: AgentId(0), event: EventId(0), at: PoiId(1), forced: false }
              doing_e_in_b -> b = EndEvent { agent: AgentId(0), event: EventId(0), at: PoiId(1), forced: true }
              a -> a = Event { agent: AgentId(0), event: EventId(1), at: At(PoiId(0)) }
              b -> b = Event { agent: AgentId(0), event: EventId(1), at: At(PoiId(1)) }
              going_a_to_b -> going_a_to_b = Event { agent: AgentId(0), event: EventId(1), at: Moving { from: PoiId(0), to: PoiId(1), connection: 0 } }
              going_b_to_a -> going_b_to_a = Event { agent: AgentId(0), event: EventId(1), at: Moving { from: PoiId(1), to: PoiId(0), connection: 0 } }
            human = Agent(AgentId(1))
              a = At(PoiId(0))
              b = At(PoiId(1))
              going_a_to_b = Moving { from: PoiId(0), to: PoiId(1), connection: 0 }
              going_b_to_a = Moving { from: PoiId(1), to: PoiId(0), connection: 0 }
              a -> going_a_to_b = Depart { agent: AgentId(1), from: PoiId(0), to: PoiId(1), connection: 0 }
              going_a_to_b -> b = Arrive { agent: AgentId(1), from: PoiId(0), to: PoiId(1), connection: 0, forced: false }
              b -> going_b_to_a = Depart { agent: AgentId(1), from: PoiId(1), to: PoiId(0), connection: 0 }
              going_b_to_a -> a = Arrive { agent: AgentId(1), from: PoiId(1), to: PoiId(0), connection: 0, forced: false }
              b -> b = Event { agent: AgentId(1), event: EventId(2), at: At(PoiId(1)) }
            helper = Agent(AgentId(2))
              b = At(PoiId(1))
            obj = Objective(ObjectiveId(0))
              idle -> atRisk = Objective { objective: ObjectiveId(0), step: Triggered }
              atRisk -> idle = Objective { objective: ObjectiveId(0), step: Responded }
              atRisk -> lose = Objective { objective: ObjectiveId(0), step: DeadlineMissed }
            obj_2 = Objective(ObjectiveId(1))
              idle -> lose = Objective { objective: ObjectiveId(1), step: Happened }
            reachObj = Objective(ObjectiveId(4))
              initial_location -> win = Objective { objective: ObjectiveId(4), step: Achieved }
              initial_location -> late = Objective { objective: ObjectiveId(4), step: Late }
            clock Cbot = Agent(AgentId(0))
            clock Chuman = Agent(AgentId(1))
            clock Chelper = Agent(AgentId(2))
            clock Cobj = Objective(ObjectiveId(0))
            clock Creach = Objective(ObjectiveId(4))
            objective 0: violated Some("obj.lose"), achieved None
            objective 1: violated Some("obj_2.lose"), achieved None
            objective 2: violated Some("(bot.a || bot.doing_e_in_a) && human.a || (bot.b || bot.doing_e_in_b) && human.b || bot.going_a_to_b && human.going_b_to_a || bot.going_b_to_a && human.going_a_to_b"), achieved None
            objective 3: violated Some("Sdone == 1"), achieved None
            objective 4: violated Some("reachObj.late"), achieved Some("reachObj.win")
        "#]],
    );
}

#[test]
fn origins_leave_the_network_unchanged_and_cover_it() {
    let examples = format!("{}/../../examples", env!("CARGO_MANIFEST_DIR"));
    let mut checked = 0;
    for entry in std::fs::read_dir(examples).expect("examples folder") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "pml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("example reads");
        let Some(model) = pursue_semantics::analyze(&text).model else { continue };
        for profile in [Profile::Paper, Profile::Original] {
            let (network, origins) = translate_with_origins(&model, profile);
            assert_eq!(network, translate(&model, profile), "{}", path.display());
            assert_eq!(origins.templates.len(), network.templates.len());
            assert_eq!(origins.clocks.len(), network.clocks.len());
            for clock in network.clock_ids() {
                // Agent clocks are named after their agent (docs/semantics.md §1).
                match origins.clock(clock) {
                    Some(ClockOrigin::Agent(a)) => {
                        let name = network.clock_name(clock);
                        assert!(name.starts_with('C'), "{name}");
                        assert!(name.contains(model.agent(*a).name.as_str()), "{name}");
                    }
                    Some(ClockOrigin::Objective(o)) => assert!(o.index() < model.objectives.len()),
                    None => panic!("clock {clock:?} has no origin"),
                }
            }
            assert_eq!(origins.objectives.len(), model.objectives.len());
            for (t, template) in network.templates.iter().enumerate() {
                assert_eq!(origins.edges[t].len(), template.edges.len(), "{}", template.name);
                assert_eq!(origins.locations[t].len(), template.locations.len());
                for (e, edge) in template.edges.iter().enumerate() {
                    // An agent's own move is controllable exactly when the agent is, but for
                    // the forced twins and the neutral receiving edges of reactors.
                    let origin = &origins.edges[t][e];
                    let expected = match origin {
                        EdgeOrigin::Arrive { forced: true, .. }
                        | EdgeOrigin::EndEvent { forced: true, .. } => Some(false),
                        EdgeOrigin::React { .. } | EdgeOrigin::ReactEnd { .. } => Some(true),
                        other => other.agent().map(|a| model.agent(a).controllable),
                    };
                    if let Some(expected) = expected {
                        assert_eq!(edge.controllable, expected, "{}: {origin:?}", template.name);
                    }
                }
            }
            checked += 1;
        }
    }
    assert!(checked >= 8, "only {checked} example networks checked");
}
