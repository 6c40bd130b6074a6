//! Objective automata (Sect. 4.2.7) and the game's `safe` and `goal` (Sect. 4.3).
//!
//! Execution objectives make up `goal` (every `win` location), the others `safe`. In the paper
//! profile no objective automaton has an invariant: a deadline passing is an uncontrollable
//! edge into `lose` (or `late`), never a bound that stops time, so no objective can be met by
//! a controller that stops the clock. The original profile keeps the original tool's `obj`
//! and `reachObj` automata as they were.

use pursue_semantics::model::{AgentId, EventId, ObjectiveId, ObjectiveKind};
use pursue_tga::{
    ClockConstraint, ClockId, Edge, Location, LocationId, Objective, Predicate, Relation, Template,
    TemplateId, UpperBound,
};

use crate::{
    ClockOrigin, EdgeOrigin, ObjectiveOrigin, ObjectiveStep, Profile, TemplateOrigin, Translator,
};

pub(crate) fn build(tr: &mut Translator<'_>) -> Objective {
    let model = tr.model;
    let mut safe = Vec::new();
    let mut goal = Vec::new();
    let mut column = 0;
    let mut next_column = || {
        column += 1;
        (column - 1) * 180
    };
    for (o, objective) in model.objectives.iter().enumerate() {
        let o = ObjectiveId(o as u32);
        let origin = match &objective.kind {
            ObjectiveKind::ExecuteAfter { event, after } => {
                let (template, clock, win) = execute_after(tr, o, *event, *after, next_column());
                let achieved = tr.at(template, win);
                goal.push(achieved.clone());
                ObjectiveOrigin {
                    template: Some(template),
                    clock,
                    violated: None,
                    achieved: Some(achieved),
                }
            }
            ObjectiveKind::ExecuteWithin { event, within } => {
                let (template, clock, win, late) =
                    execute_within(tr, o, *event, *within, next_column());
                let achieved = tr.at(template, win);
                goal.push(achieved.clone());
                // The goal is out of reach once `late`; saying so lets a solver stop early.
                let violated = tr.at(template, late);
                safe.push(!violated.clone());
                ObjectiveOrigin {
                    template: Some(template),
                    clock: Some(clock),
                    violated: Some(violated),
                    achieved: Some(achieved),
                }
            }
            ObjectiveKind::Reaction { trigger, response, within } => {
                let (template, clock, lose) =
                    reaction(tr, o, *trigger, *response, *within, next_column());
                let violated = tr.at(template, lose);
                safe.push(!violated.clone());
                ObjectiveOrigin {
                    template: Some(template),
                    clock: Some(clock),
                    violated: Some(violated),
                    achieved: None,
                }
            }
            ObjectiveKind::AvoidEvent { event } => {
                let (template, lose) = avoid_event(tr, o, *event, next_column());
                let violated = tr.at(template, lose);
                safe.push(!violated.clone());
                ObjectiveOrigin {
                    template: Some(template),
                    clock: None,
                    violated: Some(violated),
                    achieved: None,
                }
            }
            ObjectiveKind::AvoidState { condition } => {
                let violated = Predicate::Expr(tr.formula(condition));
                safe.push(!violated.clone());
                ObjectiveOrigin {
                    template: None,
                    clock: None,
                    violated: Some(violated),
                    achieved: None,
                }
            }
            ObjectiveKind::NeverWith { first, second } => {
                let violated = together(tr, *first, *second);
                safe.push(!violated.clone());
                ObjectiveOrigin {
                    template: None,
                    clock: None,
                    violated: Some(violated),
                    achieved: None,
                }
            }
        };
        tr.origins.objectives.push(origin);
    }
    Objective { safe: Predicate::and(safe), goal: (!goal.is_empty()).then(|| Predicate::and(goal)) }
}

fn place(location: Location, x: i32, y: i32) -> Location {
    location.at(x, y)
}

/// `do e after n`: AF≥n e (Fig. 10). The clock is never reset, so it measures time since the
/// start of the play.
fn execute_after(
    tr: &mut Translator<'_>,
    objective: ObjectiveId,
    event: EventId,
    after: u32,
    x: i32,
) -> (TemplateId, Option<ClockId>, LocationId) {
    let name = tr.scope.claim("reachObj");
    let channel = tr.effect_channel(event);
    let mut template = Template::new(name);
    let mut edges = Vec::new();
    let step = |step| EdgeOrigin::Objective { objective, step };
    let after = after as i32;
    let mut objective_clock = None;
    let unlocked = match (tr.profile, after) {
        (Profile::Paper, 0) => template.add_location(place(Location::new("unlocked"), x, 0)),
        (profile, _) => {
            let clock_name = tr.scope.claim("Creach");
            let clock = tr.add_clock(clock_name, ClockOrigin::Objective(objective));
            objective_clock = Some(clock);
            let initial = template.add_location(place(Location::new("initial_location"), x, 0));
            let unlocked = template.add_location(place(Location::new("unlocked"), x, 120));
            // The original tool writes `Creach > n` even where the paper writes `C_o >= n`.
            let relation = if profile == Profile::Paper { Relation::Ge } else { Relation::Gt };
            template.add_edge(
                Edge::new(initial, unlocked, true)
                    .when_clock(ClockConstraint::simple(clock, relation, after)),
            );
            edges.push(step(ObjectiveStep::Unlocked));
            unlocked
        }
    };
    let win = template.add_location(place(Location::new("win"), x, 240));
    template.add_edge(Edge::new(unlocked, win, true).receive(channel));
    edges.push(step(ObjectiveStep::Achieved));
    let template = tr.add_template(template, TemplateOrigin::Objective(objective), edges, None);
    (template, objective_clock, win)
}

/// `do e within n`: AF≤n e (Fig. 11). UPPAAL forbids a clock guard on the receiving edge, so
/// the deadline is an uncontrollable move to `late` once `C > n`.
fn execute_within(
    tr: &mut Translator<'_>,
    objective: ObjectiveId,
    event: EventId,
    within: u32,
    x: i32,
) -> (TemplateId, ClockId, LocationId, LocationId) {
    let name = tr.scope.claim("reachObj");
    let clock_name = tr.scope.claim("Creach");
    let clock = tr.add_clock(clock_name, ClockOrigin::Objective(objective));
    let channel = tr.effect_channel(event);
    let mut template = Template::new(name);
    let initial = template.add_location(place(Location::new("initial_location"), x, 0));
    let win = template.add_location(place(Location::new("win"), x, 120));
    let late = template.add_location(place(Location::new("late"), x + 120, 60));
    template.add_edge(Edge::new(initial, win, true).receive(channel));
    template.add_edge(Edge::new(initial, late, false).when_clock(ClockConstraint::simple(
        clock,
        Relation::Gt,
        within as i32,
    )));
    let edges = [ObjectiveStep::Achieved, ObjectiveStep::Late]
        .map(|step| EdgeOrigin::Objective { objective, step })
        .to_vec();
    let template = tr.add_template(template, TemplateOrigin::Objective(objective), edges, None);
    (template, clock, win, late)
}

/// `if e1 then e2 within n` (Fig. 12).
fn reaction(
    tr: &mut Translator<'_>,
    objective: ObjectiveId,
    trigger: EventId,
    response: EventId,
    within: u32,
    x: i32,
) -> (TemplateId, ClockId, LocationId) {
    let name = tr.scope.claim("obj");
    let clock_name = tr.scope.claim("Cobj");
    let clock = tr.add_clock(clock_name, ClockOrigin::Objective(objective));
    let (trigger, response) = (tr.effect_channel(trigger), tr.effect_channel(response));
    let within = within as i32;
    let mut template = Template::new(name);
    let idle = template.add_location(place(Location::new("idle"), x, 0));
    let mut at_risk = place(Location::new("atRisk"), x, 120);
    if tr.profile == Profile::Original {
        at_risk = at_risk.with_invariant(UpperBound::new(clock, within));
    }
    let at_risk = template.add_location(at_risk);
    let lose = template.add_location(place(Location::new("lose"), x, 240));
    template.add_edge(Edge::new(idle, at_risk, true).receive(trigger).reset(clock));
    template.add_edge(Edge::new(at_risk, idle, true).receive(response));
    template.add_edge(match tr.profile {
        // The deadline is the environment's move: it may take it as soon as `C > n`.
        Profile::Paper => Edge::new(at_risk, lose, false).when_clock(ClockConstraint::simple(
            clock,
            Relation::Gt,
            within,
        )),
        // The original's unguarded, controllable edge: the controller never takes it, and the
        // invariant stops time instead (docs/semantics.md, "Time-locks").
        Profile::Original => Edge::new(at_risk, lose, true),
    });
    let edges = [ObjectiveStep::Triggered, ObjectiveStep::Responded, ObjectiveStep::DeadlineMissed]
        .map(|step| EdgeOrigin::Objective { objective, step })
        .to_vec();
    let template = tr.add_template(template, TemplateOrigin::Objective(objective), edges, None);
    (template, clock, lose)
}

/// `avoid e` (Fig. 13).
fn avoid_event(
    tr: &mut Translator<'_>,
    objective: ObjectiveId,
    event: EventId,
    x: i32,
) -> (TemplateId, LocationId) {
    let name = tr.scope.claim("obj");
    let channel = tr.effect_channel(event);
    let mut template = Template::new(name);
    let idle = template.add_location(place(Location::new("idle"), x, 0));
    let lose = template.add_location(place(Location::new("lose"), x, 120));
    template.add_edge(Edge::new(idle, lose, true).receive(channel));
    let edges = vec![EdgeOrigin::Objective { objective, step: ObjectiveStep::Happened }];
    let template = tr.add_template(template, TemplateOrigin::Objective(objective), edges, None);
    (template, lose)
}

/// ℓ(a) ≈ ℓ(b): both in the same POI (idle or busy with a durable event there), or moving
/// head-on along the same connection (φ_same-pos ∨ φ_same-move of Sect. 4.2.7).
fn together(tr: &Translator<'_>, a: AgentId, b: AgentId) -> Predicate {
    let (Some(first), Some(second)) = (tr.agent_template(a), tr.agent_template(b)) else {
        return Predicate::Bool(false);
    };
    let standing_in = |agent: &crate::agents::AgentTemplate, x: usize| {
        let idle = agent.poi.get(x).copied().flatten();
        let busy = agent.busy.iter().filter(|(p, _)| p.index() == x).map(|(_, l)| *l);
        Predicate::or(idle.into_iter().chain(busy).map(|l| tr.at(agent.template, l)))
    };
    let mut cases = Vec::new();
    for x in 0..tr.model.pois.len() {
        let (p, q) = (standing_in(first, x), standing_in(second, x));
        if p != Predicate::Bool(false) && q != Predicate::Bool(false) {
            cases.push(Predicate::and([p, q]));
        }
    }
    for &(x, y, connection, location) in &first.moving {
        for &(x2, y2, connection2, location2) in &second.moving {
            if x2 == y && y2 == x && connection2 == connection {
                cases.push(Predicate::and([
                    tr.at(first.template, location),
                    tr.at(second.template, location2),
                ]));
            }
        }
    }
    Predicate::or(cases)
}
