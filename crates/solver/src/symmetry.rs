//! Symmetry reduction. When processes are copies of one another (the three police robots of a
//! Catch the Thief model), a state and the state with two copies swapped are the same game up
//! to a renaming, and only one of them, the canonical one, is explored.
//!
//! Detection reads the network and the query, whatever produced them. Two templates are copies
//! when one becomes the other, location by location and edge by edge, under a renaming of
//! clocks, variables and channels in which each copy owns its own. The swap of two copies, with
//! all they own, must then map the whole network and the query onto
//! themselves, up to the order of the operands of `&&` and `||`, and no broadcast may depend on
//! the order of its receivers. The swaps of the group's first member with each other one
//! generate every permutation of the group. The copies may start in different locations, with
//! different values: the initial state is a state like any other, taken to its canonical form.
//!
//! A discrete state is canonical when the members of each group are sorted by their local state
//! (location, then own variables); ties keep process order. A move into a state that is not
//! canonical carries the permutation to the canonical one (`explore`). The zone of a canonical
//! state is closed under the swaps of members with equal local states, so that every set the
//! solver computes there is symmetric too, and it does not matter which of two equal members a
//! permutation maps where (docs/solver.md).

use std::cmp::Ordering;

use pursue_tga::{
    BinaryOp, ChannelId, ClockConstraint, ClockId, Edge, Expr, Network, Synchronisation, Template,
    TemplateId, VariableId,
};
use pursue_zones::{Dbm, Federation};

use crate::Query;
use crate::condition::Condition;
use crate::explore::{DiscreteState, Move};

/// A permutation of the processes, with the clocks and variables it carries along.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Permutation {
    processes: Box<[usize]>,
    /// The image of every DBM clock; the reference clock 0 is fixed.
    clocks: Box<[usize]>,
    variables: Box<[usize]>,
    /// Channels are not part of a state: only detection renames them.
    channels: Box<[usize]>,
}

impl Permutation {
    fn identity(network: &Network) -> Permutation {
        Permutation {
            processes: (0..network.templates.len()).collect(),
            clocks: (0..=network.clock_count()).collect(),
            variables: (0..network.variables.len()).collect(),
            channels: (0..network.channels.len()).collect(),
        }
    }

    pub(crate) fn inverse(&self) -> Permutation {
        fn invert(image: &[usize]) -> Box<[usize]> {
            let mut inverse = vec![0; image.len()];
            for (from, &to) in image.iter().enumerate() {
                inverse[to] = from;
            }
            inverse.into()
        }
        Permutation {
            processes: invert(&self.processes),
            clocks: invert(&self.clocks),
            variables: invert(&self.variables),
            channels: invert(&self.channels),
        }
    }

    /// `first`, then `self`.
    pub(crate) fn after(&self, first: &Permutation) -> Permutation {
        let compose = |outer: &[usize], inner: &[usize]| inner.iter().map(|&i| outer[i]).collect();
        Permutation {
            processes: compose(&self.processes, &first.processes),
            clocks: compose(&self.clocks, &first.clocks),
            variables: compose(&self.variables, &first.variables),
            channels: compose(&self.channels, &first.channels),
        }
    }

    pub(crate) fn clock(&self, clock: usize) -> usize {
        self.clocks[clock]
    }

    // The renamings of ids in the network and the query; an id the query names but the network
    // does not declare (the solver reports it later) stays as it is.

    fn process(&self, process: TemplateId) -> TemplateId {
        TemplateId(image(&self.processes, process.index()) as u32)
    }

    fn variable(&self, variable: VariableId) -> VariableId {
        VariableId(image(&self.variables, variable.index()) as u32)
    }

    fn clock_id(&self, clock: ClockId) -> ClockId {
        ClockId(image(&self.clocks, clock.index()) as u32)
    }

    /// Per-process items moved with their processes: `out[π(p)] = items[p]`.
    pub(crate) fn locations<T: Copy>(&self, items: &[T]) -> Vec<T> {
        moved(&self.processes, items)
    }

    /// Per-variable items moved with their variables.
    pub(crate) fn values<T: Copy>(&self, items: &[T]) -> Vec<T> {
        moved(&self.variables, items)
    }

    /// Per-clock items (index 0 the reference clock) moved with their clocks.
    pub(crate) fn clock_values<T: Copy>(&self, items: &[T]) -> Vec<T> {
        moved(&self.clocks, items)
    }

    pub(crate) fn state(&self, state: &DiscreteState) -> DiscreteState {
        DiscreteState {
            locations: self.locations(&state.locations).into(),
            values: self.values(&state.values).into(),
        }
    }

    pub(crate) fn dbm(&self, dbm: &Dbm) -> Dbm {
        dbm.renamed(&self.clocks)
    }

    pub(crate) fn federation(&self, federation: &Federation) -> Federation {
        federation.renamed(&self.clocks)
    }

    /// The move with every edge taken by its process's image; the receivers stay in process
    /// order, as [`Move`] keeps them.
    pub(crate) fn movement(&self, movement: &Move) -> Move {
        let mut edges: Vec<_> =
            movement.edges.iter().map(|&(process, edge)| (self.process(process), edge)).collect();
        if let Some(receivers) = edges.get_mut(1..) {
            receivers.sort_unstable();
        }
        Move { edges }
    }

    fn sync(&self, sync: Synchronisation) -> Synchronisation {
        let channel = |c: ChannelId| ChannelId(image(&self.channels, c.index()) as u32);
        match sync {
            Synchronisation::None => Synchronisation::None,
            Synchronisation::Send(c) => Synchronisation::Send(channel(c)),
            Synchronisation::Receive(c) => Synchronisation::Receive(channel(c)),
        }
    }

    fn clock_constraint(&self, constraint: &ClockConstraint) -> ClockConstraint {
        ClockConstraint {
            left: self.clock_id(constraint.left),
            right: self.clock_id(constraint.right),
            ..*constraint
        }
    }
}

fn image(map: &[usize], index: usize) -> usize {
    map.get(index).copied().unwrap_or(index)
}

fn moved<T: Copy>(image: &[usize], items: &[T]) -> Vec<T> {
    let mut out = items.to_vec();
    for (from, item) in items.iter().enumerate() {
        out[image[from]] = *item;
    }
    out
}

/// Processes that are copies of one another, in process order, and what each owns.
#[derive(Clone, Debug)]
struct Group {
    members: Vec<usize>,
    /// Per member, the DBM clocks it owns, in the same order for every member.
    clocks: Vec<Vec<usize>>,
    /// Per member, the variables it owns, likewise.
    variables: Vec<Vec<usize>>,
    /// Per member, the channels it owns, likewise.
    channels: Vec<Vec<usize>>,
}

/// The groups of interchangeable processes of a network and query.
#[derive(Clone, Debug)]
pub(crate) struct Symmetry {
    groups: Vec<Group>,
    identity: Permutation,
}

impl Symmetry {
    /// No reduction.
    pub(crate) fn none(network: &Network) -> Symmetry {
        Symmetry { groups: Vec::new(), identity: Permutation::identity(network) }
    }

    pub(crate) fn detect(network: &Network, query: &Query) -> Symmetry {
        let mut symmetry = Symmetry::none(network);
        let mut grouped = vec![false; network.templates.len()];
        for first in 0..network.templates.len() {
            if grouped[first] {
                continue;
            }
            let mut group = Group {
                members: vec![first],
                clocks: Vec::new(),
                variables: Vec::new(),
                channels: Vec::new(),
            };
            let others = network.templates.iter().zip(&grouped).enumerate().skip(first + 1);
            for (other, (template, &taken)) in others {
                if taken {
                    continue;
                }
                let Some(renaming) =
                    Renaming::between(network, &network.templates[first], template)
                else {
                    continue;
                };
                let [clocks, variables, channels] = renaming.moved();
                let mut candidate = group.clone();
                let sources =
                    |pairs: &[(usize, usize)]| pairs.iter().map(|&(from, _)| from).collect();
                let images = |pairs: &[(usize, usize)]| pairs.iter().map(|&(_, to)| to).collect();
                if candidate.clocks.is_empty() {
                    candidate.clocks.push(sources(&clocks));
                    candidate.variables.push(sources(&variables));
                    candidate.channels.push(sources(&channels));
                }
                // Every copy renames the same clocks, variables and channels of the first member.
                let same_owned = candidate.clocks[0] == sources(&clocks)
                    && candidate.variables[0] == sources(&variables)
                    && candidate.channels[0] == sources(&channels);
                candidate.members.push(other);
                candidate.clocks.push(images(&clocks));
                candidate.variables.push(images(&variables));
                candidate.channels.push(images(&channels));
                let last = candidate.members.len() - 1;
                if same_owned
                    && candidate.owns_disjointly()
                    && is_automorphism(network, query, &symmetry.swap(&candidate, 0, last))
                {
                    group = candidate;
                }
            }
            if group.members.len() > 1 {
                for &member in &group.members {
                    grouped[member] = true;
                }
                symmetry.groups.push(group);
            }
        }
        symmetry
    }

    pub(crate) fn is_trivial(&self) -> bool {
        self.groups.is_empty()
    }

    /// The processes that belong to a group.
    pub(crate) fn interchangeable_processes(&self) -> usize {
        self.groups.iter().map(|group| group.members.len()).sum()
    }

    /// The permutation that maps `state` to its canonical form; `None` when `state` is
    /// canonical.
    pub(crate) fn to_canonical(&self, state: &DiscreteState) -> Option<Permutation> {
        let orders: Vec<Vec<usize>> = self
            .groups
            .iter()
            .map(|group| {
                let mut order: Vec<usize> = (0..group.members.len()).collect();
                order.sort_by(|&a, &b| group.compare(state, a, b));
                order
            })
            .collect();
        let sorted = |order: &Vec<usize>| order.iter().enumerate().all(|(i, &m)| i == m);
        if orders.iter().all(sorted) {
            return None;
        }
        let mut permutation = self.identity.clone();
        for (group, order) in self.groups.iter().zip(&orders) {
            // The member at sorted position `position` moves to the process there.
            for (position, &member) in order.iter().enumerate() {
                permutation.processes[group.members[member]] = group.members[position];
                for (slot, &clock) in group.clocks[member].iter().enumerate() {
                    permutation.clocks[clock] = group.clocks[position][slot];
                }
                for (slot, &variable) in group.variables[member].iter().enumerate() {
                    permutation.variables[variable] = group.variables[position][slot];
                }
            }
        }
        Some(permutation)
    }

    /// The swaps of two adjacent members with the same local state: they generate every
    /// permutation that leaves the canonical `state` as it is.
    pub(crate) fn stabiliser(&self, state: &DiscreteState) -> Vec<Permutation> {
        let mut swaps = Vec::new();
        for group in &self.groups {
            for member in 1..group.members.len() {
                if group.compare(state, member - 1, member).is_eq() {
                    swaps.push(self.swap(group, member - 1, member));
                }
            }
        }
        swaps
    }

    fn swap(&self, group: &Group, a: usize, b: usize) -> Permutation {
        let mut swap = self.identity.clone();
        swap.processes.swap(group.members[a], group.members[b]);
        for (&x, &y) in group.clocks[a].iter().zip(&group.clocks[b]) {
            swap.clocks.swap(x, y);
        }
        for (&x, &y) in group.variables[a].iter().zip(&group.variables[b]) {
            swap.variables.swap(x, y);
        }
        for (&x, &y) in group.channels[a].iter().zip(&group.channels[b]) {
            swap.channels.swap(x, y);
        }
        swap
    }
}

impl Group {
    /// Orders two members by their local state: location, then own variables.
    fn compare(&self, state: &DiscreteState, a: usize, b: usize) -> Ordering {
        let location = |m: usize| state.locations[self.members[m]];
        let values = |m: usize| self.variables[m].iter().map(|&v| state.values[v]);
        location(a).cmp(&location(b)).then_with(|| values(a).cmp(values(b)))
    }

    /// No clock, variable or channel is owned by two members.
    fn owns_disjointly(&self) -> bool {
        [&self.clocks, &self.variables, &self.channels].iter().all(|owned| {
            let mut all: Vec<usize> = owned.iter().flatten().copied().collect();
            let count = all.len();
            all.sort_unstable();
            all.dedup();
            all.len() == count
        })
    }
}

/// A renaming of clocks and variables found by reading two templates side by side.
struct Renaming {
    clocks: Vec<Option<usize>>,
    clocks_back: Vec<Option<usize>>,
    variables: Vec<Option<usize>>,
    variables_back: Vec<Option<usize>>,
    channels: Vec<Option<usize>>,
    channels_back: Vec<Option<usize>>,
}

impl Renaming {
    /// The renaming under which `a` reads as `b`, if there is one.
    fn between(network: &Network, a: &Template, b: &Template) -> Option<Renaming> {
        let clocks = network.clock_count() + 1;
        let variables = network.variables.len();
        let channels = network.channels.len();
        let mut renaming = Renaming {
            clocks: vec![None; clocks],
            clocks_back: vec![None; clocks],
            variables: vec![None; variables],
            variables_back: vec![None; variables],
            channels: vec![None; channels],
            channels_back: vec![None; channels],
        };
        let same_shape = a.locations.len() == b.locations.len() && a.edges.len() == b.edges.len();
        if !same_shape {
            return None;
        }
        for (x, y) in a.locations.iter().zip(&b.locations) {
            if x.invariant.len() != y.invariant.len() {
                return None;
            }
            for (p, q) in x.invariant.iter().zip(&y.invariant) {
                if p.bound != q.bound || !renaming.pair_clock(p.clock, q.clock) {
                    return None;
                }
            }
        }
        for (x, y) in a.edges.iter().zip(&b.edges) {
            if !renaming.pair_edges(x, y) {
                return None;
            }
        }
        Some(renaming)
    }

    fn pair_edges(&mut self, x: &Edge, y: &Edge) -> bool {
        let same = x.source == y.source
            && x.target == y.target
            && x.controllable == y.controllable
            && self.pair_syncs(x.sync, y.sync)
            && x.clock_guard.len() == y.clock_guard.len()
            && x.resets.len() == y.resets.len()
            && x.updates.len() == y.updates.len();
        same && x.clock_guard.iter().zip(&y.clock_guard).all(|(p, q)| {
            p.relation == q.relation
                && p.bound == q.bound
                && self.pair_clock(p.left, q.left)
                && self.pair_clock(p.right, q.right)
        }) && x.resets.iter().zip(&y.resets).all(|(&p, &q)| self.pair_clock(p, q))
            && self.pair_exprs(&x.guard, &y.guard)
            && x.updates.iter().zip(&y.updates).all(|(p, q)| {
                self.pair_variable(p.variable, q.variable) && self.pair_exprs(&p.value, &q.value)
            })
    }

    fn pair_clock(&mut self, x: ClockId, y: ClockId) -> bool {
        pair(&mut self.clocks, &mut self.clocks_back, x.index(), y.index())
    }

    fn pair_syncs(&mut self, x: Synchronisation, y: Synchronisation) -> bool {
        let mut channels = |p: ChannelId, q: ChannelId| {
            pair(&mut self.channels, &mut self.channels_back, p.index(), q.index())
        };
        match (x, y) {
            (Synchronisation::None, Synchronisation::None) => true,
            (Synchronisation::Send(p), Synchronisation::Send(q))
            | (Synchronisation::Receive(p), Synchronisation::Receive(q)) => channels(p, q),
            _ => false,
        }
    }

    fn pair_variable(&mut self, x: VariableId, y: VariableId) -> bool {
        pair(&mut self.variables, &mut self.variables_back, x.index(), y.index())
    }

    fn pair_exprs(&mut self, x: &Expr, y: &Expr) -> bool {
        match (x, y) {
            (Expr::Var(p), Expr::Var(q)) => self.pair_variable(*p, *q),
            (Expr::Unary(op, p), Expr::Unary(oq, q)) => op == oq && self.pair_exprs(p, q),
            (Expr::Binary(op, pl, pr), Expr::Binary(oq, ql, qr)) => {
                op == oq && self.pair_exprs(pl, ql) && self.pair_exprs(pr, qr)
            }
            (Expr::Const(_) | Expr::Bool(_), _) => x == y,
            _ => false,
        }
    }

    /// The clocks, the variables and the channels the renaming moves, each with its image.
    fn moved(&self) -> [Vec<(usize, usize)>; 3] {
        let moved = |map: &[Option<usize>]| {
            let pairs = map.iter().enumerate().filter_map(|(from, to)| Some((from, (*to)?)));
            pairs.filter(|(from, to)| from != to).collect()
        };
        [moved(&self.clocks), moved(&self.variables), moved(&self.channels)]
    }
}

/// Records `x ↦ y`; false when it contradicts an earlier pair.
fn pair(forward: &mut [Option<usize>], back: &mut [Option<usize>], x: usize, y: usize) -> bool {
    match (forward[x], back[y]) {
        (None, None) => {
            forward[x] = Some(y);
            back[y] = Some(x);
            true
        }
        (Some(to), Some(from)) => to == y && from == x,
        _ => false,
    }
}

/// Whether `permutation` maps the network and the query onto themselves.
fn is_automorphism(network: &Network, query: &Query, permutation: &Permutation) -> bool {
    let variables_match = network.variables.iter().enumerate().all(|(index, variable)| {
        let image = &network.variables[permutation.variables[index]];
        (variable.min, variable.max) == (image.min, image.max)
    });
    let identity = Permutation::identity(network);
    let templates_match = network.templates.iter().enumerate().all(|(process, template)| {
        let image = &network.templates[permutation.processes[process]];
        template.locations.len() == image.locations.len()
            && template.edges.len() == image.edges.len()
            && template.locations.iter().zip(&image.locations).all(|(mine, theirs)| {
                let mut renamed: Vec<_> = mine
                    .invariant
                    .iter()
                    .map(|b| (permutation.clock_id(b.clock), b.bound))
                    .collect();
                let mut expected: Vec<_> =
                    theirs.invariant.iter().map(|b| (b.clock, b.bound)).collect();
                renamed.sort_unstable();
                expected.sort_unstable();
                renamed == expected
            })
            && template.edges.iter().zip(&image.edges).all(|(mine, theirs)| {
                normal_edge(mine, permutation) == normal_edge(theirs, &identity)
            })
    });
    let conditions_match = |condition: &Condition| {
        normal_condition(condition, permutation) == normal_condition(condition, &identity)
    };
    variables_match
        && templates_match
        && conditions_match(&query.safe)
        && query.goal.as_ref().is_none_or(conditions_match)
        && receivers_commute(network, permutation)
}

/// A broadcast runs its receivers' updates in process order, which a permutation changes: no
/// receiving edge of a moved process may write a variable that another process's receiving edge
/// of the same channel reads or writes, nor read one that it writes.
fn receivers_commute(network: &Network, permutation: &Permutation) -> bool {
    let receivers: Vec<(usize, &Edge)> = network
        .templates
        .iter()
        .enumerate()
        .flat_map(|(process, t)| t.edges.iter().map(move |edge| (process, edge)))
        .filter(|(_, edge)| matches!(edge.sync, Synchronisation::Receive(_)))
        .collect();
    let effects = |edge: &Edge| {
        let writes: Vec<VariableId> = edge.updates.iter().map(|u| u.variable).collect();
        let mut reads = Vec::new();
        for update in &edge.updates {
            update.value.variables(&mut reads);
        }
        (writes, reads)
    };
    receivers.iter().all(|&(process, edge)| {
        if permutation.processes[process] == process {
            return true;
        }
        let (writes, reads) = effects(edge);
        receivers.iter().all(|&(other, other_edge)| {
            if other == process || other_edge.sync != edge.sync {
                return true;
            }
            let (other_writes, other_reads) = effects(other_edge);
            let meets = |a: &[VariableId], b: &[VariableId]| a.iter().any(|v| b.contains(v));
            !meets(&writes, &other_writes)
                && !meets(&writes, &other_reads)
                && !meets(&reads, &other_writes)
        })
    })
}

/// An edge renamed by `permutation`, with its conjunctions and the operands of `&&` and `||`
/// in a fixed order.
fn normal_edge(edge: &Edge, permutation: &Permutation) -> Edge {
    let mut clock_guard: Vec<ClockConstraint> =
        edge.clock_guard.iter().map(|c| permutation.clock_constraint(c)).collect();
    clock_guard.sort_unstable();
    let mut resets: Vec<ClockId> = edge.resets.iter().map(|&c| permutation.clock_id(c)).collect();
    resets.sort_unstable();
    let updates = edge
        .updates
        .iter()
        .map(|update| pursue_tga::Update {
            variable: permutation.variable(update.variable),
            value: normal_expr(&update.value, permutation),
        })
        .collect();
    Edge {
        clock_guard,
        guard: normal_expr(&edge.guard, permutation),
        sync: permutation.sync(edge.sync),
        resets,
        updates,
        ..edge.clone()
    }
}

fn normal_expr(expr: &Expr, permutation: &Permutation) -> Expr {
    match expr {
        Expr::Binary(op @ (BinaryOp::And | BinaryOp::Or), ..) => {
            let mut operands = Vec::new();
            flatten(expr, *op, &mut operands);
            let mut operands: Vec<Expr> =
                operands.into_iter().map(|e| normal_expr(e, permutation)).collect();
            operands.sort_unstable();
            let folded = operands.into_iter().reduce(|left, right| Expr::binary(*op, left, right));
            folded.unwrap_or_else(|| expr.clone())
        }
        Expr::Binary(op, left, right) => {
            Expr::binary(*op, normal_expr(left, permutation), normal_expr(right, permutation))
        }
        Expr::Unary(op, inner) => Expr::Unary(*op, Box::new(normal_expr(inner, permutation))),
        Expr::Var(variable) => Expr::Var(permutation.variable(*variable)),
        Expr::Const(_) | Expr::Bool(_) => expr.clone(),
    }
}

fn flatten<'e>(expr: &'e Expr, op: BinaryOp, out: &mut Vec<&'e Expr>) {
    match expr {
        Expr::Binary(inner, left, right) if *inner == op => {
            flatten(left, op, out);
            flatten(right, op, out);
        }
        other => out.push(other),
    }
}

fn normal_condition(condition: &Condition, permutation: &Permutation) -> Condition {
    match condition {
        Condition::Bool(_) => condition.clone(),
        Condition::At { template, location } => {
            Condition::At { template: permutation.process(*template), location: *location }
        }
        Condition::Expr(expr) => Condition::Expr(normal_expr(expr, permutation)),
        Condition::Clock(constraint) => Condition::Clock(permutation.clock_constraint(constraint)),
        Condition::Not(inner) => Condition::Not(Box::new(normal_condition(inner, permutation))),
        Condition::And(operands) | Condition::Or(operands) => {
            let mut operands: Vec<Condition> =
                operands.iter().map(|o| normal_condition(o, permutation)).collect();
            operands.sort_unstable();
            match condition {
                Condition::And(_) => Condition::And(operands),
                _ => Condition::Or(operands),
            }
        }
    }
}
