//! Dead processes: a process whose moves can no longer affect any other process, nor the query,
//! still moves, but where it is matters only up to what it can still do. Once it is dead, its
//! location is replaced by the first of the locations that behave alike (a bisimulation of its
//! automaton that ignores its variables) and its variables by their initial values. The thief of
//! Catch the Thief once caught, while the rule that orders the catches has moved past its catch,
//! is such a process: it keeps running round the corridor, but only "at a point of interest" or
//! "on a connection" (with its clock) still matters, not which one.
//!
//! A process can die only if, in the network, it is *self-contained* ([`Candidate`]): its edges
//! are the environment's, have no integer guard, synchronise with nobody (τ, or sends on channels
//! no template receives), write only variables that no other template writes, with constants
//! within range, and use clocks of its own; the query names none of its locations, variables
//! or clocks.
//!
//! Such a process is dead in a discrete state when no edge of the other processes that reads its
//! variables can fire again. That is decided by an over-approximation of the future of the
//! other processes, without clocks: the locations each can reach and the values each variable
//! can take, from the current ones, along edges whose integer guard may hold for those values
//! (a conjunct that reads a candidate's variable may always hold). In a reachability game,
//! a move into the goal ends the play, so what it does is not followed (what it reads is): the
//! edges of a process `P` into `L` when `P.L` is (a disjunct of) the goal, and the broadcasts on
//! a channel that `P` must receive into `L` from every location it can still be in.
//!
//! The game with the dead process in the first location of its class is bisimilar to the game
//! with it where it is: nobody reads its variables, it reads none, and locations of one class
//! have the same invariant and the same edges (guard, resets, controllability, target class).
//! Its clocks, invariants and moves stay in the game, so forced moves and ties are unchanged.

use pursue_tga::{
    ClockId, EdgeId, Expr, LocationId, Network, Synchronisation, Template, TemplateId, VariableId,
};
use rustc_hash::FxHashMap;

use crate::Query;
use crate::condition::Condition;
use crate::explore::DiscreteState;

/// More values than this and a variable may hold any value of its range.
const MAX_VALUES: usize = 64;

/// A self-contained process, the variables it owns and the classes of its locations.
struct Candidate {
    process: usize,
    variables: Vec<VariableId>,
    /// Per location: the first location of its class.
    class: Vec<LocationId>,
}

/// An edge of another process that reads candidates' variables.
struct Reader {
    process: usize,
    edge: usize,
    /// Indices into [`DeadProcesses::candidates`].
    reads: Vec<usize>,
}

pub(crate) struct DeadProcesses {
    candidates: Vec<Candidate>,
    /// Per process: whether it is a candidate.
    is_candidate: Vec<bool>,
    /// Per variable: whether a candidate owns it.
    owned: Vec<bool>,
    readers: Vec<Reader>,
    /// Per process that is not a candidate, per edge: what its guard and its updates read.
    reads: Vec<Vec<EdgeReads>>,
    /// `(P, L)`: the goal holds when process `P` is in `L`.
    goal_locations: Vec<(usize, LocationId)>,
    /// Per goal location, per location of its process: per channel, whether every broadcast on
    /// it takes the process into the goal ([`must_receive_into`]).
    winning_channels: Vec<Vec<Vec<bool>>>,
    /// Per live key (the locations and values of the other processes): the dead candidates.
    cache: FxHashMap<LivePart, Box<[usize]>>,
}

/// An expression and the variables it reads, sorted.
struct Reading {
    expr: Expr,
    variables: Vec<VariableId>,
}

impl Reading {
    fn new(expr: &Expr) -> Reading {
        let mut variables = Vec::new();
        expr.variables(&mut variables);
        variables.sort();
        variables.dedup();
        Reading { expr: expr.clone(), variables }
    }
}

/// The conjuncts of an edge's integer guard, and its updates.
struct EdgeReads {
    conjuncts: Vec<Reading>,
    updates: Vec<(VariableId, Reading)>,
}

impl EdgeReads {
    fn new(edge: &pursue_tga::Edge) -> EdgeReads {
        let mut conjuncts = Vec::new();
        split_conjuncts(&edge.guard, &mut conjuncts);
        EdgeReads {
            conjuncts: conjuncts.into_iter().map(Reading::new).collect(),
            updates: edge.updates.iter().map(|u| (u.variable, Reading::new(&u.value))).collect(),
        }
    }
}

/// The locations of the processes that are not candidates, and the variables no candidate owns.
type LivePart = (Box<[LocationId]>, Box<[i32]>);

/// The values a variable may take: a few, or any.
#[derive(Clone, PartialEq, Eq)]
enum Values {
    Some(Vec<i32>),
    Any,
}

impl DeadProcesses {
    pub(crate) fn none() -> DeadProcesses {
        DeadProcesses {
            candidates: Vec::new(),
            is_candidate: Vec::new(),
            owned: Vec::new(),
            readers: Vec::new(),
            reads: Vec::new(),
            goal_locations: Vec::new(),
            winning_channels: Vec::new(),
            cache: FxHashMap::default(),
        }
    }

    pub(crate) fn detect(network: &Network, query: &Query) -> DeadProcesses {
        let mut in_query = QueryUse::default();
        in_query.note(&query.safe);
        if let Some(goal) = &query.goal {
            in_query.note(goal);
        }
        let mut writers = vec![Vec::new(); network.variables.len()];
        let mut clock_users = vec![Vec::new(); network.clock_count() + 1];
        let mut received = vec![false; network.channels.len()];
        for (process, template) in network.templates.iter().enumerate() {
            let mut clocks: Vec<ClockId> = Vec::new();
            for location in &template.locations {
                clocks.extend(location.invariant.iter().map(|bound| bound.clock));
            }
            for edge in &template.edges {
                for update in &edge.updates {
                    writers[update.variable.index()].push(process);
                }
                clocks.extend(edge.resets.iter().copied());
                clocks.extend(edge.clock_guard.iter().flat_map(|c| [c.left, c.right]));
                if let Synchronisation::Receive(channel) = edge.sync {
                    received[channel.index()] = true;
                }
            }
            for clock in clocks {
                if let Some(users) = clock_users.get_mut(clock.index())
                    && !users.contains(&process)
                {
                    users.push(process);
                }
            }
        }
        let mut candidates = Vec::new();
        for (process, template) in network.templates.iter().enumerate() {
            let variables: Vec<VariableId> = (0..network.variables.len())
                .filter(|&v| !writers[v].is_empty() && writers[v].iter().all(|&w| w == process))
                .map(|v| VariableId(v as u32))
                .collect();
            let own_clock = |c: ClockId| {
                c == ClockId::REFERENCE
                    || (clock_users.get(c.index()) == Some(&vec![process])
                        && !in_query.clocks.contains(&c))
            };
            let silent = |sync: Synchronisation| match sync {
                Synchronisation::None => true,
                Synchronisation::Send(channel) => !received[channel.index()],
                Synchronisation::Receive(_) => false,
            };
            let self_contained = !in_query.processes.contains(&process)
                && variables.iter().all(|v| !in_query.variables.contains(v))
                && template.edges.iter().all(|edge| {
                    !edge.controllable
                        && edge.guard.is_true()
                        && silent(edge.sync)
                        && edge.resets.iter().all(|&c| own_clock(c))
                        && edge.clock_guard.iter().all(|c| own_clock(c.left) && own_clock(c.right))
                        && edge.updates.iter().all(|update| {
                            let range = network.variable(update.variable).range();
                            let mut read = Vec::new();
                            update.value.variables(&mut read);
                            read.is_empty()
                                && variables.contains(&update.variable)
                                && update.value.eval(&[]).is_ok_and(|v| range.contains(&v))
                        })
                })
                && template
                    .locations
                    .iter()
                    .all(|location| location.invariant.iter().all(|bound| own_clock(bound.clock)));
            if self_contained {
                candidates.push(Candidate { process, variables, class: classes(template) });
            }
        }
        if candidates.is_empty() {
            return DeadProcesses::none();
        }
        let mut is_candidate = vec![false; network.templates.len()];
        let mut owned = vec![false; network.variables.len()];
        for candidate in &candidates {
            is_candidate[candidate.process] = true;
            candidate.variables.iter().for_each(|v| owned[v.index()] = true);
        }
        let mut readers = Vec::new();
        for (process, template) in network.templates.iter().enumerate() {
            if is_candidate[process] {
                continue;
            }
            for (edge, e) in template.edges.iter().enumerate() {
                let mut read = Vec::new();
                e.guard.variables(&mut read);
                e.updates.iter().for_each(|u| u.value.variables(&mut read));
                let reads: Vec<usize> = (0..candidates.len())
                    .filter(|&c| read.iter().any(|v| candidates[c].variables.contains(v)))
                    .collect();
                if !reads.is_empty() {
                    readers.push(Reader { process, edge, reads });
                }
            }
        }
        let goal_locations = match &query.goal {
            Some(Condition::At { template, location }) => vec![(template.index(), *location)],
            Some(Condition::Or(operands)) => operands
                .iter()
                .filter_map(|operand| match operand {
                    Condition::At { template, location } => Some((template.index(), *location)),
                    _ => None,
                })
                .collect(),
            _ => Vec::new(),
        };
        // A query may name processes the network lacks; such an atom never holds.
        let goal_locations: Vec<(usize, LocationId)> = goal_locations
            .into_iter()
            .filter(|&(process, _)| is_candidate.get(process) == Some(&false))
            .collect();
        let winning_channels = goal_locations
            .iter()
            .map(|&(process, goal)| {
                (0..network.templates[process].locations.len() as u32)
                    .map(|from| {
                        (0..network.channels.len())
                            .map(|c| must_receive_into(network, process, LocationId(from), c, goal))
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let reads = network
            .templates
            .iter()
            .enumerate()
            .map(|(process, template)| match is_candidate[process] {
                true => Vec::new(),
                false => template.edges.iter().map(EdgeReads::new).collect(),
            })
            .collect();
        DeadProcesses {
            candidates,
            is_candidate,
            owned,
            readers,
            reads,
            goal_locations,
            winning_channels,
            cache: FxHashMap::default(),
        }
    }

    pub(crate) fn self_contained_processes(&self) -> usize {
        self.candidates.len()
    }

    /// Moves the processes that are dead in `state` to the first location of their class and
    /// sets their variables to their initial values.
    pub(crate) fn collapse(&mut self, network: &Network, state: &mut DiscreteState) {
        for candidate in self.dead(network, state) {
            let candidate = &self.candidates[candidate];
            let location = &mut state.locations[candidate.process];
            if let Some(&first) = candidate.class.get(location.index()) {
                *location = first;
            }
            for variable in &candidate.variables {
                state.values[variable.index()] = network.variable(*variable).initial;
            }
        }
    }

    /// The dead processes of `state` (which need not be collapsed), each with the locations of
    /// the class it is in, and the variables whose values do not matter there, sorted.
    pub(crate) fn describe(
        &self,
        network: &Network,
        state: &DiscreteState,
    ) -> (Vec<(TemplateId, Vec<LocationId>)>, Vec<VariableId>) {
        let mut classes = Vec::new();
        let mut variables = Vec::new();
        if self.candidates.is_empty() {
            return (classes, variables);
        }
        let dead = match self.cache.get(&self.live_part(state)) {
            Some(dead) => dead.clone(),
            None => self.dead_in(network, state),
        };
        for &candidate in dead.iter() {
            let candidate = &self.candidates[candidate];
            let first = candidate.class.get(state.locations[candidate.process].index()).copied();
            let class = (0..candidate.class.len() as u32)
                .map(LocationId)
                .filter(|l| Some(candidate.class[l.index()]) == first)
                .collect();
            classes.push((TemplateId(candidate.process as u32), class));
            variables.extend(candidate.variables.iter().copied());
        }
        variables.sort();
        (classes, variables)
    }

    /// The edge of dead `process` from `location` that does what `edge` does from the first
    /// location of their class: same clock guard and resets, into the same class.
    pub(crate) fn corresponding_edge(
        &self,
        network: &Network,
        process: usize,
        edge: EdgeId,
        location: LocationId,
    ) -> Option<EdgeId> {
        let candidate = self.candidates.iter().find(|c| c.process == process)?;
        let template = &network.templates[process];
        let signature = |e: &pursue_tga::Edge| edge_signature(e, &candidate.class);
        let wanted = signature(template.edges.get(edge.index())?);
        template.outgoing(location).find(|(_, e)| signature(e) == wanted).map(|(id, _)| id)
    }

    /// The candidates (indices) that are dead in `state`, remembered by its live part.
    fn dead(&mut self, network: &Network, state: &DiscreteState) -> Box<[usize]> {
        if self.candidates.is_empty() {
            return Box::new([]);
        }
        let key = self.live_part(state);
        if let Some(dead) = self.cache.get(&key) {
            return dead.clone();
        }
        let dead = self.dead_in(network, state);
        self.cache.insert(key, dead.clone());
        dead
    }

    fn live_part(&self, state: &DiscreteState) -> LivePart {
        let locations = state.locations.iter().enumerate();
        let values = state.values.iter().enumerate();
        (
            locations.filter(|&(p, _)| !self.is_candidate[p]).map(|(_, &l)| l).collect(),
            values.filter(|&(v, _)| !self.owned[v]).map(|(_, &value)| value).collect(),
        )
    }

    /// The candidates (indices) that no reading edge of another process can follow any more.
    /// It reads only the other processes' locations and variables.
    fn dead_in(&self, network: &Network, state: &DiscreteState) -> Box<[usize]> {
        if self.goal_locations.iter().any(|&(p, l)| state.locations[p] == l) {
            return Box::new([]);
        }
        let mut future = Future::new(self, network, state);
        // Most live candidates have a reader that may fire now: no need for the fixpoint then.
        let mut alive = vec![false; self.candidates.len()];
        for reader in &self.readers {
            let edge = &network.templates[reader.process].edges[reader.edge];
            if state.locations[reader.process] == edge.source
                && !matches!(edge.sync, Synchronisation::Receive(_))
                && reader.reads.iter().any(|&c| !alive[c])
                && future.may_hold(reader.process, reader.edge)
            {
                reader.reads.iter().for_each(|&c| alive[c] = true);
            }
        }
        if alive.iter().all(|&a| a) {
            return Box::new([]);
        }
        future.run();
        let mut dead: Vec<usize> = (0..self.candidates.len()).collect();
        for reader in &self.readers {
            if future.fired[reader.process][reader.edge] {
                dead.retain(|c| !reader.reads.contains(c));
            }
        }
        dead.into_boxed_slice()
    }
}

/// What an edge does, its target by class.
fn edge_signature(
    edge: &pursue_tga::Edge,
    class: &[LocationId],
) -> (Vec<pursue_tga::ClockConstraint>, Vec<ClockId>, Option<LocationId>) {
    let mut guard = edge.clock_guard.clone();
    guard.sort();
    let mut resets = edge.resets.clone();
    resets.sort();
    (guard, resets, class.get(edge.target.index()).copied())
}

/// Per location, the first location of its class in the coarsest partition where locations of
/// one class have the same invariant and edges with the same guard and resets into the same
/// classes (partition refinement; variables and channels are left out, nobody reads them).
fn classes(template: &Template) -> Vec<LocationId> {
    let invariant = |l: usize| {
        let mut bounds: Vec<(u32, i32)> =
            template.locations[l].invariant.iter().map(|b| (b.clock.0, b.bound)).collect();
        bounds.sort();
        bounds
    };
    let count = template.locations.len();
    let mut class: Vec<LocationId> = (0..count)
        .map(|l| LocationId((0..=l).find(|&k| invariant(k) == invariant(l)).unwrap_or(l) as u32))
        .collect();
    loop {
        let behaviour = |l: usize, class: &[LocationId]| {
            let mut edges: Vec<_> = template
                .outgoing(LocationId(l as u32))
                .map(|(_, e)| edge_signature(e, class))
                .collect();
            edges.sort();
            edges.dedup();
            (class[l], edges)
        };
        let behaviours: Vec<_> = (0..count).map(|l| behaviour(l, &class)).collect();
        let refined: Vec<LocationId> = (0..count)
            .map(|l| {
                LocationId((0..=l).find(|&k| behaviours[k] == behaviours[l]).unwrap_or(l) as u32)
            })
            .collect();
        if refined == class {
            return class;
        }
        class = refined;
    }
}

/// The processes, variables and clocks the query mentions.
#[derive(Default)]
struct QueryUse {
    processes: Vec<usize>,
    variables: Vec<VariableId>,
    clocks: Vec<ClockId>,
}

impl QueryUse {
    fn note(&mut self, condition: &Condition) {
        match condition {
            Condition::Bool(_) => {}
            Condition::At { template, .. } => self.processes.push(template.index()),
            Condition::Expr(e) => e.variables(&mut self.variables),
            Condition::Clock(c) => self.clocks.extend([c.left, c.right]),
            Condition::Not(inner) => self.note(inner),
            Condition::And(operands) | Condition::Or(operands) => {
                operands.iter().for_each(|o| self.note(o))
            }
        }
    }
}

/// The over-approximated future of the processes that are not candidates.
struct Future<'a> {
    dead: &'a DeadProcesses,
    network: &'a Network,
    reached: Vec<Vec<bool>>,
    fired: Vec<Vec<bool>>,
    values: Vec<Values>,
    /// Per channel: some edge that sends on it may fire.
    sent: Vec<bool>,
    /// Per channel: every broadcast on it takes a process into the goal.
    winning: Vec<bool>,
    /// A valuation to evaluate expressions in, one variable changed at a time.
    scratch: Vec<i32>,
}

impl<'a> Future<'a> {
    fn new(dead: &'a DeadProcesses, network: &'a Network, state: &DiscreteState) -> Future<'a> {
        let mut reached = Vec::new();
        let mut fired = Vec::new();
        for (process, template) in network.templates.iter().enumerate() {
            let mut here = vec![false; template.locations.len()];
            if !dead.is_candidate[process]
                && let Some(slot) = here.get_mut(state.locations[process].index())
            {
                *slot = true;
            }
            reached.push(here);
            fired.push(vec![false; template.edges.len()]);
        }
        let values = state
            .values
            .iter()
            .enumerate()
            .map(|(v, &value)| if dead.owned[v] { Values::Any } else { Values::Some(vec![value]) })
            .collect();
        let mut winning = vec![false; network.channels.len()];
        for (&(process, _), per_location) in dead.goal_locations.iter().zip(&dead.winning_channels)
        {
            if let Some(channels) = per_location.get(state.locations[process].index()) {
                winning.iter_mut().zip(channels).for_each(|(slot, &w)| *slot |= w);
            }
        }
        Future {
            dead,
            network,
            reached,
            fired,
            values,
            sent: vec![false; network.channels.len()],
            winning,
            scratch: state.values.to_vec(),
        }
    }

    fn run(&mut self) {
        let network = self.network;
        let mut changed = true;
        while changed {
            changed = false;
            for (process, template) in network.templates.iter().enumerate() {
                if self.dead.is_candidate[process] {
                    continue;
                }
                for (index, edge) in template.edges.iter().enumerate() {
                    if self.fired[process][index] || !self.reached[process][edge.source.index()] {
                        continue;
                    }
                    let ready = match edge.sync {
                        Synchronisation::Receive(channel) => self.sent[channel.index()],
                        _ => true,
                    };
                    if !ready || !self.may_hold(process, index) {
                        continue;
                    }
                    self.fired[process][index] = true;
                    changed = true;
                    if let Synchronisation::Send(channel) = edge.sync {
                        self.sent[channel.index()] = true;
                    }
                    // A move into the goal ends the play: what it reads matters, not what it
                    // does.
                    let into_goal = self
                        .dead
                        .goal_locations
                        .iter()
                        .any(|&(p, l)| p == process && edge.target == l);
                    let winning = match edge.sync {
                        Synchronisation::Send(channel) | Synchronisation::Receive(channel) => {
                            self.winning[channel.index()]
                        }
                        Synchronisation::None => false,
                    };
                    if into_goal || winning {
                        continue;
                    }
                    self.reached[process][edge.target.index()] = true;
                    for (written_variable, value) in &self.dead.reads[process][index].updates {
                        let written = outcomes(value, &self.values, &mut self.scratch);
                        let variable = network.variable(*written_variable);
                        let slot = &mut self.values[written_variable.index()];
                        match (slot, written) {
                            (Values::Any, _) => {}
                            (slot, Values::Any) => *slot = Values::Any,
                            (Values::Some(known), Values::Some(new)) => {
                                for value in new {
                                    if variable.range().contains(&value) && !known.contains(&value)
                                    {
                                        known.push(value);
                                    }
                                }
                                if known.len() > MAX_VALUES {
                                    self.values[written_variable.index()] = Values::Any;
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    /// Whether no conjunct of the guard of `edge` of `process` is false for every value its
    /// variables may take.
    fn may_hold(&mut self, process: usize, edge: usize) -> bool {
        let conjuncts = &self.dead.reads[process][edge].conjuncts;
        conjuncts.iter().all(|conjunct| {
            // A combination that fails to evaluate may be true too.
            let stopped = each_value(conjunct, &self.values, &mut self.scratch, |v| v != Ok(0));
            stopped != Some(false)
        })
    }
}

/// Evaluates `reading` for every combination of the values its variables may take (in
/// `values`), until `visit` returns true. `None` when one of them may take any value or there
/// are too many combinations; otherwise whether `visit` stopped it. `scratch` is a valuation to
/// evaluate in.
fn each_value(
    reading: &Reading,
    values: &[Values],
    scratch: &mut [i32],
    mut visit: impl FnMut(Result<i32, pursue_tga::EvalError>) -> bool,
) -> Option<bool> {
    const MAX_READ: usize = 8;
    let variables = &reading.variables;
    let mut domains: [&[i32]; MAX_READ] = [&[]; MAX_READ];
    if variables.len() > MAX_READ {
        return None;
    }
    let mut combinations = 1usize;
    for (slot, variable) in variables.iter().enumerate() {
        match &values[variable.index()] {
            Values::Any => return None,
            Values::Some(domain) => {
                combinations = combinations.saturating_mul(domain.len());
                domains[slot] = domain;
            }
        }
    }
    if combinations > MAX_VALUES * 4 {
        return None;
    }
    let mut choice = [0usize; MAX_READ];
    loop {
        for (slot, variable) in variables.iter().enumerate() {
            scratch[variable.index()] = domains[slot][choice[slot]];
        }
        if visit(reading.expr.eval(scratch)) {
            return Some(true);
        }
        let mut slot = 0;
        loop {
            if slot == variables.len() {
                return Some(false);
            }
            choice[slot] += 1;
            if choice[slot] < domains[slot].len() {
                break;
            }
            choice[slot] = 0;
            slot += 1;
        }
    }
}

/// The values `reading` may take; [`Values::Any`] where [`each_value`] cannot tell, or when
/// some combination fails to evaluate.
fn outcomes(reading: &Reading, values: &[Values], scratch: &mut [i32]) -> Values {
    let mut outcomes = Vec::new();
    let stopped = each_value(reading, values, scratch, |value| match value {
        Ok(value) => {
            if !outcomes.contains(&value) {
                outcomes.push(value);
            }
            false
        }
        Err(_) => true,
    });
    match stopped {
        Some(false) => Values::Some(outcomes),
        _ => Values::Any,
    }
}

fn split_conjuncts<'e>(expr: &'e Expr, out: &mut Vec<&'e Expr>) {
    match expr {
        Expr::Binary(pursue_tga::BinaryOp::And, left, right) => {
            split_conjuncts(left, out);
            split_conjuncts(right, out);
        }
        Expr::Bool(true) => {}
        other => out.push(other),
    }
}

/// Whether process `process`, from `from` and wherever it can go from there without entering
/// `goal`, always has an unguarded edge receiving `channel`, and every such edge enters `goal`.
fn must_receive_into(
    network: &Network,
    process: usize,
    from: LocationId,
    channel: usize,
    goal: LocationId,
) -> bool {
    let template = &network.templates[process];
    let mut seen = vec![false; template.locations.len()];
    let mut stack = vec![from];
    while let Some(location) = stack.pop() {
        let Some(slot) = seen.get_mut(location.index()) else { return false };
        if *slot || location == goal {
            continue;
        }
        *slot = true;
        let mut receives = false;
        for (_, edge) in template.outgoing(location) {
            if edge.sync == Synchronisation::Receive(pursue_tga::ChannelId(channel as u32)) {
                if edge.target != goal || !edge.guard.is_true() {
                    return false;
                }
                receives = true;
            } else if edge.target != goal {
                stack.push(edge.target);
            }
        }
        if !receives {
            return false;
        }
    }
    true
}
