//! Strategies: for every discrete state the controller may meet, the zones where it waits and
//! the zones where it takes which move.
//!
//! Reachability strategies follow the first-winning rule (research notes §2.6): when points
//! become winning, each gets the first controllable move (in a fixed order) that leads into the
//! winning set as it stood then, and the rest get "wait". The order in which points became
//! winning is a ranking: a take leads to points that were winning earlier, and waiting reaches a
//! take (or a forced move of the environment) of the same rank. Rules of one discrete state are
//! merged in rank order, each keeping only the points no earlier rule of another action covers,
//! so the rules of a state are disjoint and a point's rule is the one of its lowest rank.
//!
//! Safety strategies are read off the final losing sets: where delaying may meet a losing point
//! or an invariant bound, take the first controllable move into the target's non-losing part;
//! everywhere else in the non-losing part, wait.
//!
//! Either way, only the symbolic states that a play following the strategy can reach from the
//! initial state keep their rules (see [`reached_states`]), unless the caller asks for every
//! state that can be won. When the game was played on canonical states (`symmetry`), their
//! rules are unfolded into the states of the network (see [`unfold`]).

use std::collections::VecDeque;
use std::fmt::Write;

use pursue_tga::{Edge, LocationId, Network, Synchronisation, TemplateId, VariableId};
use pursue_zones::{Dbm, Federation, Subtrahend};
use rustc_hash::{FxHashMap, FxHashSet};
use serde::Serialize;

use crate::UnknownReason;
use crate::budget::Budget;
use crate::explore::{DiscreteState, Move, MoveId};
use crate::game::{Game, Kind, StateId};
use crate::symmetry::Permutation;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StrategyKind {
    /// "Strategy to win" `A[ safe U goal ]`.
    Reachability,
    /// "Strategy to avoid losing" `A[] safe`.
    Safety,
}

/// What the controller does in a zone.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Action {
    Wait,
    Take(Move),
}

#[derive(Clone, Debug)]
pub struct Rule {
    pub zone: Federation,
    pub action: Action,
}

#[derive(Clone, Debug)]
pub struct StrategyState {
    pub state: DiscreteState,
    /// The processes that take no further part in the game (docs/solver.md, "Dead processes"),
    /// each with the locations that behave as its location in `state` does: the rules hold at
    /// all of them, whatever the variables in `any_value` hold.
    pub equivalent_locations: Vec<(TemplateId, Vec<LocationId>)>,
    /// Sorted.
    pub any_value: Vec<VariableId>,
    /// Disjoint zones.
    pub rules: Vec<Rule>,
}

impl StrategyState {
    /// Whether the rules apply in `state`, a state of the network.
    pub fn matches(&self, state: &DiscreteState) -> bool {
        let location_fits = |(process, (own, other)): (usize, (&LocationId, &LocationId))| {
            own == other
                || class_of(&self.equivalent_locations, process).is_some_and(|c| c.contains(other))
        };
        let value_fits = |(variable, (own, other)): (usize, (&i32, &i32))| {
            own == other || !value_matters(&self.any_value, variable)
        };
        self.state.locations.len() == state.locations.len()
            && self.state.values.len() == state.values.len()
            && self
                .state
                .locations
                .iter()
                .zip(state.locations.iter())
                .enumerate()
                .all(location_fits)
            && self.state.values.iter().zip(state.values.iter()).enumerate().all(value_fits)
    }
}

/// The locations of the class of `process`, when it is dead.
fn class_of(
    equivalent_locations: &[(TemplateId, Vec<LocationId>)],
    process: usize,
) -> Option<&[LocationId]> {
    let class = equivalent_locations.iter().find(|(p, _)| p.index() == process);
    class.map(|(_, class)| class.as_slice())
}

/// Whether the value of `variable` matters (it is not in the sorted `any_value`).
fn value_matters(any_value: &[VariableId], variable: usize) -> bool {
    any_value.binary_search(&VariableId(variable as u32)).is_err()
}

#[derive(Clone, Debug)]
pub struct Strategy {
    pub kind: StrategyKind,
    /// In order of discovery.
    pub states: Vec<StrategyState>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RawAction {
    Wait,
    Take(MoveId),
}

/// A rule as found, in rank order.
pub(crate) struct RawRule {
    /// The symbolic state whose evaluation found it.
    state: StateId,
    pub(crate) zone: Federation,
    action: RawAction,
}

/// Splits the points that just became winning into takes and waits.
pub(crate) fn record_reachability(
    rules: &mut Vec<RawRule>,
    state: StateId,
    new_part: Federation,
    takes: Vec<(MoveId, Federation)>,
) {
    let mut rest = new_part;
    for (movement, into_winning) in takes {
        let part = rest.intersection_unmerged(&into_winning);
        if !part.is_empty() {
            // No inclusion tests: the extraction's merge reduces the rules. The DBMs of `rest`
            // that one move's predecessor includes are in `part` as they are.
            rest = rest.difference_unpruned(&Subtrahend::new(&part));
            rules.push(RawRule { state, zone: part, action: RawAction::Take(movement) });
        }
    }
    if !rest.is_empty() {
        rules.push(RawRule { state, zone: rest, action: RawAction::Wait });
    }
}

/// The safety rules of one state, read off the final losing sets.
fn safety_rules(game: &Game<'_>, id: StateId, rules: &mut Vec<RawRule>) {
    let state = &game.states[id];
    let Some(successors) = &state.successors else { return };
    let mut not_losing = state.undecided.clone();
    if not_losing.is_empty() {
        return;
    }
    let mut danger = state.decided.clone();
    danger.union(&game.product.time_lock(state.discrete, &state.zone));
    danger.down();
    danger.intersect_dbm(&state.zone);
    let mut urgent = not_losing.clone();
    urgent.intersect(&danger);
    let transitions = game.transitions_of(state.discrete);
    for &(index, target) in successors {
        let transition = &transitions[index];
        if !transition.controllable {
            continue;
        }
        let safe_part = &game.states[target].undecided;
        let mut part = game.product.predecessor(&state.zone, transition, safe_part);
        part.intersect(&urgent);
        if !part.is_empty() {
            urgent.subtract(&part);
            not_losing.subtract(&part);
            rules.push(RawRule { state: id, zone: part, action: RawAction::Take(transition.id) });
        }
    }
    if !not_losing.is_empty() {
        rules.push(RawRule { state: id, zone: not_losing, action: RawAction::Wait });
    }
}

/// The states a play that follows the strategy can meet, from `initial`. A rule's points lie in
/// its own state's decided set (reachability; the undecided one in safety), from which the
/// environment's moves and the rule's own move lead into their targets' sets, and so to the
/// targets' rules: the rules of these states are a strategy on their own. `taken(state)` gives
/// the moves a state's rules take, or `None` when it has no rule: such a state is met only where
/// the play has already won (the goal, which needs no rule), or never (it is lost entirely), so
/// its moves are not followed.
fn reached_states(
    game: &Game<'_>,
    initial: StateId,
    budget: &Budget,
    mut taken: impl FnMut(StateId) -> Option<Vec<MoveId>>,
) -> Result<Vec<bool>, UnknownReason> {
    let mut reached = vec![false; game.states.len()];
    reached[initial] = true;
    let mut queue = VecDeque::from([initial]);
    let mut visited: usize = 0;
    while let Some(id) = queue.pop_front() {
        visited += 1;
        if visited.is_multiple_of(256) {
            budget.check(game.memory_bytes)?;
        }
        // Without rules, a play that follows the strategy is never in the state, or has won.
        let Some(moves) = taken(id) else { continue };
        let state = &game.states[id];
        let transitions = game.transitions_of(state.discrete);
        for &(index, target) in state.successors.iter().flatten() {
            let transition = &transitions[index];
            if (!transition.controllable || moves.contains(&transition.id)) && !reached[target] {
                reached[target] = true;
                queue.push_back(target);
            }
        }
    }
    Ok(reached)
}

/// The strategy. With `everywhere`, it covers every state where the controller wins (or does
/// not lose); otherwise only those a play from `initial` that follows it can meet.
pub(crate) fn extract(
    game: &Game<'_>,
    initial: StateId,
    everywhere: bool,
    budget: &Budget,
) -> Result<Strategy, UnknownReason> {
    let (kind, safety) = match game.kind {
        Kind::Reachability => (StrategyKind::Reachability, Vec::new()),
        Kind::Safety => {
            let mut rules = Vec::new();
            if everywhere {
                for id in 0..game.states.len() {
                    safety_rules(game, id, &mut rules);
                }
            } else {
                reached_states(game, initial, budget, |id| {
                    let first = rules.len();
                    safety_rules(game, id, &mut rules);
                    let taken = rules[first..].iter().filter_map(|rule| match rule.action {
                        RawAction::Take(movement) => Some(movement),
                        RawAction::Wait => None,
                    });
                    (rules.len() > first).then(|| taken.collect())
                })?;
                rules.sort_by_key(|rule| rule.state);
            }
            (StrategyKind::Safety, rules)
        }
    };
    let raw_rules: Vec<&RawRule> = match game.kind {
        Kind::Safety => safety.iter().collect(),
        Kind::Reachability if everywhere => game.rules.iter().collect(),
        Kind::Reachability => {
            let mut moves: FxHashMap<StateId, Vec<MoveId>> = FxHashMap::default();
            for rule in &game.rules {
                let taken = moves.entry(rule.state).or_default();
                if let RawAction::Take(movement) = rule.action {
                    taken.push(movement);
                }
            }
            let reached = reached_states(game, initial, budget, |id| moves.remove(&id))?;
            game.rules.iter().filter(|rule| reached[rule.state]).collect()
        }
    };
    // Per discrete state: the merged rules. A rule keeps the points that no earlier rule of
    // another action covers; points an earlier rule of its own action covers may be added
    // again, which keeps the pieces large and the actions' zones disjoint. The rules of one
    // symbolic state are disjoint already (each evaluation splits a new part, which lies
    // outside what the state had decided), so a discrete state with one symbolic state needs
    // neither the subtraction nor the inclusion tests.
    let mut merged: Vec<Vec<(RawAction, Federation)>> =
        vec![Vec::new(); game.product.discrete_states.len()];
    for (number, rule) in raw_rules.iter().enumerate() {
        if number % 256 == 255 {
            budget.check(game.memory_bytes)?;
        }
        let discrete = game.states[rule.state].discrete;
        let disjoint = game.has_one_state(discrete);
        let rules = &mut merged[discrete.0 as usize];
        let mut zone = rule.zone.clone();
        if !disjoint {
            for (action, covered) in rules.iter() {
                if *action != rule.action {
                    zone.subtract(covered);
                }
            }
        }
        if zone.is_empty() {
            continue;
        }
        match rules.iter_mut().find(|(action, _)| *action == rule.action) {
            Some((_, existing)) if disjoint => existing.union_disjoint(zone),
            Some((_, existing)) => existing.union(&zone),
            None => rules.push((rule.action, zone)),
        }
    }
    for rules in merged.iter_mut() {
        for (_, zone) in rules.iter_mut() {
            zone.reduce();
        }
    }
    if !game.product.symmetry.is_trivial() {
        return Ok(Strategy { kind, states: unfold(game, &merged, budget)? });
    }
    let mut states = Vec::new();
    for (slot, rules) in merged.into_iter().enumerate() {
        if rules.is_empty() {
            continue;
        }
        budget.check(game.memory_bytes)?;
        let rules = rules
            .into_iter()
            .map(|(action, zone)| Rule { zone, action: network_action(game, action, None) })
            .collect();
        let state = game.product.discrete_states[slot].clone();
        let (equivalent_locations, any_value) =
            game.product.dead.describe(game.product.network, &state);
        states.push(StrategyState { state, equivalent_locations, any_value, rules });
    }
    Ok(Strategy { kind, states })
}

/// Merged rules in network terms, renamed by `permutation` when there is one.
fn renamed_rules(
    game: &Game<'_>,
    rules: &[(RawAction, Federation)],
    permutation: Option<&Permutation>,
) -> Vec<Rule> {
    let rule = |(action, zone): &(RawAction, Federation)| Rule {
        zone: permutation.map_or_else(|| zone.clone(), |p| p.federation(zone)),
        action: network_action(game, *action, permutation),
    };
    rules.iter().map(rule).collect()
}

/// An action in network terms, renamed by `permutation` when there is one.
fn network_action(game: &Game<'_>, action: RawAction, permutation: Option<&Permutation>) -> Action {
    match action {
        RawAction::Wait => Action::Wait,
        RawAction::Take(id) => {
            let movement = &game.product.moves[id.0 as usize];
            Action::Take(permutation.map_or_else(|| movement.clone(), |p| p.movement(movement)))
        }
    }
}

/// The strategy in the network's own states when the game was played on canonical ones
/// (`symmetry`). As [`reached_states`] does, it follows the environment's moves and those the
/// rules take, from symbolic state to symbolic state, here with the permutation that maps the
/// play's discrete state to the symbolic state's; each discrete state met gets the rules of its
/// canonical form, renamed back by that permutation. `merged` holds the rules of each canonical
/// discrete state.
fn unfold(
    game: &Game<'_>,
    merged: &[Vec<(RawAction, Federation)>],
    budget: &Budget,
) -> Result<Vec<StrategyState>, UnknownReason> {
    let product = &game.product;
    let start = (0, game.initial_permutation.clone());
    let mut seen = FxHashSet::from_iter([start.clone()]);
    let mut queue = VecDeque::from([start]);
    let mut met = FxHashSet::default();
    let mut states = Vec::new();
    while let Some((id, frame)) = queue.pop_front() {
        if seen.len() % 256 == 255 {
            budget.check(game.memory_bytes)?;
        }
        let discrete = game.states[id].discrete;
        let rules = &merged[discrete.0 as usize];
        if rules.is_empty() {
            continue;
        }
        let back = frame.as_ref().map(Permutation::inverse);
        let state = match &back {
            Some(back) => back.state(product.discrete(discrete)),
            None => product.discrete(discrete).clone(),
        };
        if met.insert(state.clone()) {
            let rules = renamed_rules(game, rules, back.as_ref());
            let (equivalent_locations, any_value) = (Vec::new(), Vec::new());
            states.push(StrategyState { state, equivalent_locations, any_value, rules });
        }
        let transitions = game.transitions_of(discrete);
        for &(index, target) in game.states[id].successors.iter().flatten() {
            let transition = &transitions[index];
            let taken = rules.iter().any(|(action, _)| *action == RawAction::Take(transition.id));
            if transition.controllable && !taken {
                continue;
            }
            // The play's state after the move, and the permutation to its canonical form: where
            // copies are equal, it may differ from the one the move carries, but the canonical
            // state's sets are symmetric there, so either maps the play onto them.
            let reached = product.discrete(transition.target);
            let reached = match transition.permutation {
                Some(p) => product.permutation(p).1.state(reached),
                None => reached.clone(),
            };
            let reached = match &back {
                Some(back) => back.state(&reached),
                None => reached,
            };
            let next = product.symmetry.to_canonical(&reached);
            if seen.insert((target, next.clone())) {
                queue.push_back((target, next));
            }
        }
    }
    Ok(states)
}

impl Strategy {
    /// UPPAAL-TIGA's measure: discrete states plus rules.
    pub fn size(&self) -> (usize, usize) {
        (self.states.len(), self.states.iter().map(|s| s.rules.len()).sum())
    }

    /// The rule whose zone holds the valuation `values[k - 1] / scale` of clock `k`.
    pub fn rule_at(&self, state: &DiscreteState, values: &[i64], scale: i64) -> Option<&Rule> {
        let strategy_state = self.states.iter().find(|s| s.matches(state))?;
        strategy_state.rules.iter().find(|rule| rule.zone.contains_scaled(values, scale))
    }

    /// The text UPPAAL-TIGA prints with `-t0`.
    pub fn to_text(&self, network: &Network) -> String {
        let names = clock_names(network);
        let mut out = String::new();
        out.push_str(match self.kind {
            StrategyKind::Reachability => "Strategy to win:\n",
            StrategyKind::Safety => "Strategy to avoid losing:\n",
        });
        for state in &self.states {
            let state_text =
                state_text(network, &state.state, &state.equivalent_locations, &state.any_value);
            let _ = write!(out, "\nState: {state_text}\n");
            for rule in &state.rules {
                let zone = zone_text(&rule.zone, &names);
                match &rule.action {
                    Action::Wait => {
                        let _ = writeln!(out, "While you are in {zone}, wait.");
                    }
                    Action::Take(movement) => {
                        let _ = writeln!(
                            out,
                            "When you are in {zone}, take transition {}",
                            move_text(network, movement)
                        );
                    }
                }
            }
        }
        out
    }

    /// A machine-readable form: every zone as a union of conjunctions of
    /// `left - right < bound` (or `<=`), with clock 0 the constant zero.
    pub fn to_json(&self, network: &Network) -> serde_json::Value {
        let names = clock_names(network);
        let states = self
            .states
            .iter()
            .map(|state| JsonState {
                locations: state
                    .state
                    .locations
                    .iter()
                    .enumerate()
                    .map(|(process, location)| {
                        let template = &network.templates[process];
                        let class = class_of(&state.equivalent_locations, process);
                        let name = |&l: &LocationId| template.location(l).name.clone();
                        JsonLocation {
                            process: template.name.clone(),
                            location: name(location),
                            equivalent: class
                                .map_or_else(Vec::new, |c| c.iter().map(name).collect()),
                        }
                    })
                    .collect(),
                variables: network
                    .variables
                    .iter()
                    .zip(state.state.values.iter())
                    .enumerate()
                    .map(|(index, (variable, value))| JsonVariable {
                        name: variable.name.clone(),
                        value: value_matters(&state.any_value, index).then_some(*value),
                    })
                    .collect(),
                rules: state
                    .rules
                    .iter()
                    .map(|rule| JsonRule {
                        action: match rule.action {
                            Action::Wait => "wait",
                            Action::Take(_) => "take",
                        },
                        edges: match &rule.action {
                            Action::Wait => Vec::new(),
                            Action::Take(movement) => movement
                                .edges
                                .iter()
                                .map(|&(process, edge)| {
                                    let template = network.template(process);
                                    let e = template.edge(edge);
                                    JsonEdge {
                                        process: template.name.clone(),
                                        edge: edge.0,
                                        source: template.location(e.source).name.clone(),
                                        target: template.location(e.target).name.clone(),
                                    }
                                })
                                .collect(),
                        },
                        text: zone_text(&rule.zone, &names),
                        zone: rule.zone.iter().map(|dbm| dbm_json(dbm, &names)).collect(),
                    })
                    .collect(),
            })
            .collect();
        let json = JsonStrategy {
            kind: match self.kind {
                StrategyKind::Reachability => "reachability",
                StrategyKind::Safety => "safety",
            },
            clocks: names[1..].to_vec(),
            states,
        };
        serde_json::to_value(json).unwrap_or(serde_json::Value::Null)
    }
}

#[derive(Serialize)]
struct JsonStrategy {
    kind: &'static str,
    clocks: Vec<String>,
    states: Vec<JsonState>,
}

#[derive(Serialize)]
struct JsonState {
    locations: Vec<JsonLocation>,
    variables: Vec<JsonVariable>,
    rules: Vec<JsonRule>,
}

#[derive(Serialize)]
struct JsonLocation {
    process: String,
    location: String,
    /// For a dead process: every location where the rules hold too, `location` among them.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    equivalent: Vec<String>,
}

#[derive(Serialize)]
struct JsonVariable {
    name: String,
    /// `null` where the value does not matter.
    value: Option<i32>,
}

#[derive(Serialize)]
struct JsonRule {
    action: &'static str,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    edges: Vec<JsonEdge>,
    text: String,
    zone: Vec<Vec<JsonConstraint>>,
}

#[derive(Serialize)]
struct JsonEdge {
    process: String,
    /// Index into the template's edge list.
    edge: u32,
    source: String,
    target: String,
}

/// `x_left - x_right < bound` (`<=` unless strict); index 0 is the constant zero.
#[derive(Serialize)]
struct JsonConstraint {
    left: usize,
    right: usize,
    bound: i32,
    strict: bool,
}

fn dbm_json(dbm: &Dbm, _names: &[String]) -> Vec<JsonConstraint> {
    dbm.minimal_constraints()
        .into_iter()
        .filter_map(|c| {
            Some(JsonConstraint {
                left: c.left,
                right: c.right,
                bound: c.bound.constant()?,
                strict: c.bound.is_strict(),
            })
        })
        .collect()
}

pub(crate) fn clock_names(network: &Network) -> Vec<String> {
    std::iter::once("0".to_string()).chain(network.clocks.iter().map(|c| c.name.clone())).collect()
}

fn zone_text(zone: &Federation, names: &[String]) -> String {
    let text = zone.display(&names[1..]).to_string();
    if zone.len() == 1 { format!("({text})") } else { text }
}

/// `( P.l Q.m ) v=1 w=0`, as UPPAAL-TIGA prints a discrete state; `P.(l|m)` for the locations
/// of a dead process where the rules hold alike, and `v=*` where the value does not matter.
pub(crate) fn state_text(
    network: &Network,
    state: &DiscreteState,
    equivalent_locations: &[(TemplateId, Vec<LocationId>)],
    any_value: &[VariableId],
) -> String {
    let mut out = String::from("(");
    for (process, location) in state.locations.iter().enumerate() {
        let template = &network.templates[process];
        match class_of(equivalent_locations, process) {
            Some(class) if class.len() > 1 => {
                let names: Vec<&str> =
                    class.iter().map(|&l| template.location(l).name.as_str()).collect();
                let _ = write!(out, " {}.({})", template.name, names.join("|"));
            }
            _ => {
                let _ = write!(out, " {}.{}", template.name, template.location(*location).name);
            }
        }
    }
    out.push_str(" )");
    for (index, (variable, value)) in network.variables.iter().zip(state.values.iter()).enumerate()
    {
        if value_matters(any_value, index) {
            let _ = write!(out, " {}={value}", variable.name);
        } else {
            let _ = write!(out, " {}=*", variable.name);
        }
    }
    out
}

/// `P.l->P.m { guard, sync, updates }` for every edge of the move.
pub(crate) fn move_text(network: &Network, movement: &Move) -> String {
    let parts: Vec<String> = movement
        .edges
        .iter()
        .map(|&(process, edge)| {
            let template = network.template(process);
            edge_text(network, &template.name, template, template.edge(edge))
        })
        .collect();
    parts.join(" ")
}

fn edge_text(
    network: &Network,
    process: &str,
    template: &pursue_tga::Template,
    edge: &Edge,
) -> String {
    let print = pursue_tga::print::Printer::new(network);
    let guard = print.guard(edge);
    let guard = if guard.is_empty() { "1".to_string() } else { guard };
    let sync = match edge.sync {
        Synchronisation::None => "tau".to_string(),
        _ => print.sync(edge),
    };
    let mut updates: Vec<String> = edge
        .updates
        .iter()
        .map(|u| format!("{} := {}", network.variable(u.variable).name, print.expr(&u.value)))
        .collect();
    updates.extend(edge.resets.iter().map(|&c| format!("{} := 0", network.clock_name(c))));
    let updates = if updates.is_empty() { "1".to_string() } else { updates.join(", ") };
    format!(
        "{process}.{}->{process}.{} {{ {guard}, {sync}, {updates} }}",
        template.location(edge.source).name,
        template.location(edge.target).name
    )
}
