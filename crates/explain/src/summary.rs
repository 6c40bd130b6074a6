//! What a winning strategy does first: its rules in the initial state, read as "while t ≤ 1,
//! wait; when t > 1, bot moves from a to b".
//!
//! In the initial state no clock has been reset yet, so every clock equals the time `t` since
//! the start: each rule's zone, cut down to that diagonal, is a set of intervals of `t`.

use pursue_semantics::model::{AgentId, Model};
use pursue_solver::{Action, DiscreteState, Strategy};
use pursue_tga::Network;
use pursue_translation::Origins;
use pursue_zones::{Bound, Constraint, Dbm};

use crate::describe::{edge_sources, edge_text};
use crate::play::Source;

/// The size of a winning strategy and its first decisions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Summary {
    /// Discrete states of the strategy (UPPAAL-TIGA's "State" count).
    pub states: usize,
    /// Rules, over all its states (UPPAAL-TIGA's "When" and "While" count).
    pub rules: usize,
    /// The controller's rules in the initial state, in order of time.
    pub first_decisions: Vec<Decision>,
}

/// What the controller does during some interval of time, in the initial state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decision {
    /// The times, as a condition on `t`: `t ≤ 1`, `1 < t ≤ 3`, `t > 1`.
    pub when: String,
    /// The controller lets time pass.
    pub waits: bool,
    /// The agent that acts; `None` when the controller waits or a move of an objective
    /// automaton is taken (`do e after n` unlocking).
    pub agent: Option<AgentId>,
    pub agent_name: Option<String>,
    /// `waits`, or what is done (`moves from a to b`).
    pub action: String,
    pub sources: Vec<Source>,
}

/// An interval of `t`, lower and upper bound (constant, strict), `None` when unbounded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Interval {
    lower: Option<(i32, bool)>,
    upper: Option<(i32, bool)>,
}

impl Interval {
    fn text(self) -> String {
        match (self.lower, self.upper) {
            (None | Some((0, false)), None) => "at any time".to_string(),
            (Some((low, false)), Some((high, false))) if low == high => format!("t = {low}"),
            (None | Some((0, false)), Some((high, strict))) => {
                format!("t {} {high}", if strict { "<" } else { "≤" })
            }
            (Some((low, strict)), None) => format!("t {} {low}", if strict { ">" } else { "≥" }),
            (Some((low, low_strict)), Some((high, high_strict))) => format!(
                "{low} {} t {} {high}",
                if low_strict { "<" } else { "≤" },
                if high_strict { "<" } else { "≤" }
            ),
        }
    }

    /// For sorting: the lower bound, a strict one after a weak one of the same constant.
    fn key(self) -> (i32, bool) {
        self.lower.unwrap_or((0, false))
    }
}

/// The part of `zone` where every clock equals clock 1, as an interval of clock 1.
fn diagonal(zone: &Dbm) -> Option<Interval> {
    let mut zone = zone.clone();
    let dim = zone.dim();
    if dim < 2 {
        return Some(Interval { lower: None, upper: None });
    }
    for clock in 2..dim {
        if !zone.constrain(Constraint::new(clock, 1, Bound::le(0)))
            || !zone.constrain(Constraint::new(1, clock, Bound::le(0)))
        {
            return None;
        }
    }
    if zone.is_empty() {
        return None;
    }
    let upper = zone.bound(1, 0);
    let lower = zone.bound(0, 1);
    Some(Interval {
        upper: upper.constant().map(|c| (c, upper.is_strict())),
        lower: lower.constant().map(|c| (-c, lower.is_strict())),
    })
}

pub(crate) fn summarise(
    model: &Model,
    network: &Network,
    origins: &Origins,
    strategy: &Strategy,
) -> Summary {
    let (states, rules) = strategy.size();
    let initial = DiscreteState {
        locations: network.initial_locations().into(),
        values: network.initial_values().into(),
    };
    let mut decisions: Vec<(Interval, Decision)> = Vec::new();
    if let Some(state) = strategy.states.iter().find(|s| s.matches(&initial)) {
        for rule in &state.rules {
            let waits = rule.action == Action::Wait;
            let (agent, action, sources) = match &rule.action {
                Action::Wait => (None, "waits".to_string(), Vec::new()),
                Action::Take(movement) => {
                    let origin = movement
                        .edges
                        .first()
                        .and_then(|&(template, edge)| origins.edge(template, edge));
                    match origin {
                        Some(origin) => (
                            origin.agent(),
                            edge_text(model, origin),
                            edge_sources(model, origin)
                                .into_iter()
                                .map(|(span, label)| Source { span, label })
                                .collect(),
                        ),
                        None => (None, "moves".to_string(), Vec::new()),
                    }
                }
            };
            for interval in rule.zone.iter().filter_map(diagonal) {
                decisions.push((
                    interval,
                    Decision {
                        when: interval.text(),
                        waits,
                        agent,
                        agent_name: agent.map(|a| model.agent(a).name.clone()),
                        action: action.clone(),
                        sources: sources.clone(),
                    },
                ));
            }
        }
    }
    decisions.sort_by_key(|(interval, _)| interval.key());
    Summary { states, rules, first_decisions: decisions.into_iter().map(|(_, d)| d).collect() }
}
