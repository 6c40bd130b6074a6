//! Model constructs in words: objectives and formulas as the user would write them, and the
//! edges of a network as what an agent does.

use pursue_semantics::model::{Formula, Model, ObjectiveId, ObjectiveKind, PoiId, Span};
use pursue_translation::{EdgeOrigin, ObjectiveStep, Place, TemplateOrigin};

/// An objective in PuRSUE-ML syntax: `if catch then report within 5`.
pub fn objective_text(model: &Model, objective: ObjectiveId) -> String {
    let Some(objective) = model.objectives.get(objective.index()) else {
        return "an objective".to_string();
    };
    let event = |e: pursue_semantics::model::EventId| model.event(e).name.clone();
    match &objective.kind {
        ObjectiveKind::ExecuteAfter { event: e, after: 0 } => format!("do {}", event(*e)),
        ObjectiveKind::ExecuteAfter { event: e, after } => {
            format!("do {} after {after}", event(*e))
        }
        ObjectiveKind::ExecuteWithin { event: e, within } => {
            format!("do {} within {within}", event(*e))
        }
        ObjectiveKind::Reaction { trigger, response, within } => {
            format!("if {} then {} within {within}", event(*trigger), event(*response))
        }
        ObjectiveKind::AvoidEvent { event: e } => format!("avoid {}", event(*e)),
        ObjectiveKind::AvoidState { condition } => {
            format!("avoid {}", formula_text(model, condition))
        }
        ObjectiveKind::NeverWith { first, second } => {
            format!("{} never_with {}", model.agent(*first).name, model.agent(*second).name)
        }
    }
}

/// A formula over states, with the parentheses the precedence (`not` > `and` > `or`) needs.
pub fn formula_text(model: &Model, formula: &Formula) -> String {
    fn write(model: &Model, formula: &Formula, level: u8, out: &mut String) {
        // Levels: 0 inside `or`, 1 inside `and`, 2 under `not`.
        match formula {
            Formula::Is(state, true) => out.push_str(&model.state(*state).name),
            Formula::Is(state, false) => {
                let text = format!("{} is_false", model.state(*state).name);
                if level == 2 {
                    out.push_str(&format!("({text})"));
                } else {
                    out.push_str(&text);
                }
            }
            Formula::Not(inner) => {
                out.push_str("not ");
                write(model, inner, 2, out);
            }
            Formula::And(parts) | Formula::Or(parts) => {
                let (own, separator) =
                    if matches!(formula, Formula::And(_)) { (1, " and ") } else { (0, " or ") };
                let open = level > own;
                if open {
                    out.push('(');
                }
                for (i, part) in parts.iter().enumerate() {
                    if i > 0 {
                        out.push_str(separator);
                    }
                    write(model, part, own, out);
                }
                if open {
                    out.push(')');
                }
            }
        }
    }
    let mut out = String::new();
    write(model, formula, 0, &mut out);
    out
}

fn poi(model: &Model, poi: PoiId) -> &str {
    &model.poi(poi).name
}

/// Where an instantaneous event happens, as a phrase: `at lab`, `between lab and kitchen`.
pub(crate) fn place_text(model: &Model, place: Place) -> String {
    match place {
        Place::At(x) => format!("at {}", poi(model, x)),
        Place::Moving { from, to, .. } => {
            format!("between {} and {}", poi(model, from), poi(model, to))
        }
    }
}

/// What happens on an edge, as a phrase whose subject is the edge's agent (if it has one):
/// `moves from lab to kitchen`, `starts catch at lab`; for automata without an agent, a whole
/// sentence.
pub(crate) fn edge_text(model: &Model, origin: &EdgeOrigin) -> String {
    match *origin {
        EdgeOrigin::Depart { from, to, .. } => {
            format!("moves from {} to {}", poi(model, from), poi(model, to))
        }
        EdgeOrigin::Arrive { from, to, forced: false, .. } => {
            format!("arrives at {} from {}", poi(model, to), poi(model, from))
        }
        EdgeOrigin::Arrive { from, to, forced: true, .. } => {
            format!("arrives at {} from {} (at the latest)", poi(model, to), poi(model, from))
        }
        EdgeOrigin::StartEvent { event, at, .. } => {
            format!("starts {} at {}", model.event(event).name, poi(model, at))
        }
        EdgeOrigin::EndEvent { event, at, forced, .. } => {
            let latest = if forced { " (at the latest)" } else { "" };
            format!("ends {} at {}{latest}", model.event(event).name, poi(model, at))
        }
        EdgeOrigin::Event { event, at, .. } => {
            format!("does {} {}", model.event(event).name, place_text(model, at))
        }
        EdgeOrigin::React { event, at, .. } => {
            format!("reacts to {} at {}", model.event(event).name, poi(model, at))
        }
        EdgeOrigin::ReactEnd { event, .. } => {
            format!("is released as {} ends", model.event(event).name)
        }
        EdgeOrigin::RuleStep { rule, event, end } => {
            let rule = match rule {
                TemplateOrigin::Rule(r) => format!("rule {}", model.rule(r).name),
                _ => format!("the rule of {}", model.event(event).name),
            };
            let what = if end { "end" } else { "start" };
            format!("{rule} follows the {what} of {}", model.event(event).name)
        }
        EdgeOrigin::StateChange { state, value, .. } => {
            format!("{} becomes {value}", model.state(state).name)
        }
        EdgeOrigin::Objective { objective, step } => {
            let text = objective_text(model, objective);
            match step {
                ObjectiveStep::Unlocked => format!("`{text}` counts from now on"),
                ObjectiveStep::Achieved => format!("`{text}` is achieved"),
                ObjectiveStep::Late => format!("the deadline of `{text}` passes"),
                ObjectiveStep::Triggered => format!("the deadline of `{text}` starts"),
                ObjectiveStep::Responded => format!("the deadline of `{text}` is met"),
                ObjectiveStep::DeadlineMissed => format!("the deadline of `{text}` passes"),
                ObjectiveStep::Happened => format!("`{text}` is violated"),
            }
        }
    }
}

/// The declaration an edge comes from, and others it involves, each with a label; the first
/// is the main one.
pub(crate) fn edge_sources(model: &Model, origin: &EdgeOrigin) -> Vec<(Span, String)> {
    let agent = origin.agent().map(|a| {
        let agent = model.agent(a);
        (agent.name_span, format!("agent {}", agent.name))
    });
    let event = |e: pursue_semantics::model::EventId| {
        (model.event(e).name_span, format!("event {}", model.event(e).name))
    };
    let connection = |c: usize| {
        model.connections.get(c).map(|connection| {
            let text = format!(
                "connection {} and {}",
                poi(model, connection.from),
                poi(model, connection.to)
            );
            (connection.span, text)
        })
    };
    let objective = |o: ObjectiveId| {
        model
            .objectives
            .get(o.index())
            .map(|objective| (objective.span, format!("objective {}", objective_text(model, o))))
    };
    let mut sources: Vec<(Span, String)> = match *origin {
        EdgeOrigin::Depart { connection: c, .. } | EdgeOrigin::Arrive { connection: c, .. } => {
            connection(c).into_iter().collect()
        }
        EdgeOrigin::Event { event: e, at: Place::Moving { connection: c, .. }, .. } => {
            std::iter::once(event(e)).chain(connection(c)).collect()
        }
        EdgeOrigin::StartEvent { event: e, .. }
        | EdgeOrigin::EndEvent { event: e, .. }
        | EdgeOrigin::Event { event: e, .. }
        | EdgeOrigin::React { event: e, .. }
        | EdgeOrigin::ReactEnd { event: e, .. } => vec![event(e)],
        EdgeOrigin::RuleStep { rule: TemplateOrigin::Rule(r), event: e, .. } => {
            let rule = model.rule(r);
            vec![(rule.name_span, format!("rule {}", rule.name)), event(e)]
        }
        EdgeOrigin::RuleStep { event: e, .. } => vec![event(e)],
        EdgeOrigin::StateChange { state, event: e, .. } => {
            let state = model.state(state);
            vec![(state.name_span, format!("state {}", state.name)), event(e)]
        }
        EdgeOrigin::Objective { objective: o, .. } => objective(o).into_iter().collect(),
    };
    sources.extend(agent);
    sources
}
