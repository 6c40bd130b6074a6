//! Networks of timed game automata (TGA), as plain data a solver can play on.
//!
//! A [`Network`] holds bounded integer variables, clocks, broadcast channels, templates (one
//! process each) of locations and edges, and the game [`Objective`] `A[ safe U goal ]` or
//! `A[] safe`. The crate knows nothing of PuRSUE: `pursue-translation` (above) builds networks
//! from PuRSUE-ML models, the solver (above, with the zones crate beside it) plays on them, and
//! [`uppaal`] writes them for UPPAAL-TIGA and reads UPPAAL-TIGA models and `control:` queries
//! back (those of the original PuRSUE tool included). Nothing of the project sits below this
//! crate.
//!
//! Choices made for solvers: clocks are numbered `1..=n` so that index 0 can be the reference
//! clock of a DBM; clock guards are conjunctions of atoms `x - y ≺ c` kept apart from the
//! integer guard; invariants are non-strict upper bounds only, as UPPAAL-TIGA requires. A
//! template's local clocks and variables are network-level ones named `template.name`.

pub mod clock;
pub mod dump;
pub mod expr;
pub mod names;
pub mod print;
pub mod uppaal;
mod validate;

pub use clock::{ClockConstraint, DbmAtom, Relation, UpperBound};
pub use expr::{BinaryOp, EvalError, Expr, UnaryOp};
pub use validate::ValidationError;

use std::ops::RangeInclusive;

/// A clock. `ClockId(0)` is the reference clock (always 0); declared clocks are `1..=n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ClockId(pub u32);

impl ClockId {
    /// The constant-zero clock that simple constraints `x ≺ c` are relative to.
    pub const REFERENCE: ClockId = ClockId(0);

    pub fn index(self) -> usize {
        self.0 as usize
    }
}

macro_rules! index_type {
    ($($(#[$doc:meta])* $name:ident),* $(,)?) => {$(
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name(pub u32);

        impl $name {
            pub fn index(self) -> usize {
                self.0 as usize
            }
        }
    )*};
}

index_type!(
    /// Index into [`Network::variables`].
    VariableId,
    /// Index into [`Network::channels`].
    ChannelId,
    /// Index into [`Network::templates`].
    TemplateId,
    /// Index into [`Template::locations`].
    LocationId,
    /// Index into [`Template::edges`].
    EdgeId,
);

/// A network of timed game automata with its objective. Every template is instantiated exactly
/// once, in order: the process list is the template list.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Network {
    /// Declared clocks; `clocks[i]` is [`ClockId`]`(i + 1)`.
    pub clocks: Vec<Clock>,
    pub variables: Vec<Variable>,
    /// Broadcast channels (the only kind the network uses).
    pub channels: Vec<Channel>,
    pub templates: Vec<Template>,
    pub objective: Objective,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Clock {
    pub name: String,
}

/// A bounded integer variable `int[min,max] name = initial`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Variable {
    pub name: String,
    pub min: i32,
    pub max: i32,
    pub initial: i32,
}

impl Variable {
    pub fn range(&self) -> RangeInclusive<i32> {
        self.min..=self.max
    }
}

/// A broadcast channel: a sender never waits, and every process with an enabled receiving edge
/// takes part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Channel {
    pub name: String,
}

/// An automaton; instantiated once as a process of the same name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Template {
    pub name: String,
    pub locations: Vec<Location>,
    pub edges: Vec<Edge>,
    pub initial: LocationId,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// Unique within the template; predicates refer to it as `template.name`.
    pub name: String,
    /// Conjunction of `x <= c`.
    pub invariant: Vec<UpperBound>,
    /// Where the UPPAAL editor draws it; writers lay out the locations without one.
    pub position: Option<Point>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Point {
    pub x: i32,
    pub y: i32,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edge {
    pub source: LocationId,
    pub target: LocationId,
    /// Taken by the controller when true, by the environment when false. A synchronisation is
    /// controllable only if every edge taking part is.
    pub controllable: bool,
    /// Conjunction of clock atoms.
    pub clock_guard: Vec<ClockConstraint>,
    /// Integer guard; [`Expr::TRUE`] when absent.
    pub guard: Expr,
    pub sync: Synchronisation,
    /// Clocks set to 0 when the edge is taken.
    pub resets: Vec<ClockId>,
    /// Assignments, run in order after the guard has been evaluated.
    pub updates: Vec<Update>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Synchronisation {
    None,
    /// `ch!`
    Send(ChannelId),
    /// `ch?`
    Receive(ChannelId),
}

/// `variable = value`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Update {
    pub variable: VariableId,
    pub value: Expr,
}

/// A state predicate over locations, integer variables and clocks.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Predicate {
    Bool(bool),
    /// The process of `template` is in `location`.
    At {
        template: TemplateId,
        location: LocationId,
    },
    /// An integer expression read as a boolean (non-zero is true).
    Expr(Expr),
    /// A clock atom, as in `control: A[ Main.x<2 U Main.goal ]`. A solver must treat it as a
    /// zone, not as a property of the discrete state; see [`Predicate::has_clocks`].
    Clock(ClockConstraint),
    Not(Box<Predicate>),
    And(Vec<Predicate>),
    Or(Vec<Predicate>),
}

impl Predicate {
    pub const TRUE: Predicate = Predicate::Bool(true);

    /// Conjunction that drops `true` operands, collapses on `false` and flattens nested `And`.
    pub fn and(operands: impl IntoIterator<Item = Predicate>) -> Predicate {
        let mut flat = Vec::new();
        for operand in operands {
            match operand {
                Predicate::Bool(true) => {}
                Predicate::Bool(false) => return Predicate::Bool(false),
                Predicate::And(inner) => flat.extend(inner),
                other => flat.push(other),
            }
        }
        match flat.len() {
            0 => Predicate::Bool(true),
            1 => flat.pop().unwrap_or(Predicate::TRUE),
            _ => Predicate::And(flat),
        }
    }

    /// Disjunction that drops `false` operands, collapses on `true` and flattens nested `Or`.
    pub fn or(operands: impl IntoIterator<Item = Predicate>) -> Predicate {
        let mut flat = Vec::new();
        for operand in operands {
            match operand {
                Predicate::Bool(false) => {}
                Predicate::Bool(true) => return Predicate::Bool(true),
                Predicate::Or(inner) => flat.extend(inner),
                other => flat.push(other),
            }
        }
        match flat.len() {
            0 => Predicate::Bool(false),
            1 => flat.pop().unwrap_or(Predicate::Bool(false)),
            _ => Predicate::Or(flat),
        }
    }

    /// Evaluates the predicate in a discrete state: one location per process and the values of
    /// all variables. A clock atom has no value there: [`EvalError::ClockInDiscreteState`].
    pub fn holds(&self, locations: &[LocationId], values: &[i32]) -> Result<bool, EvalError> {
        self.evaluate(locations, values, None)
    }

    /// Evaluates the predicate in a concrete state: locations, variable values and clock values
    /// indexed by [`ClockId`] (`clocks[0]` is the reference clock, 0).
    pub fn holds_with_clocks(
        &self,
        locations: &[LocationId],
        values: &[i32],
        clocks: &[f64],
    ) -> Result<bool, EvalError> {
        self.evaluate(locations, values, Some(clocks))
    }

    fn evaluate(
        &self,
        locations: &[LocationId],
        values: &[i32],
        clocks: Option<&[f64]>,
    ) -> Result<bool, EvalError> {
        Ok(match self {
            Predicate::Bool(b) => *b,
            Predicate::At { template, location } => {
                locations.get(template.index()) == Some(location)
            }
            Predicate::Expr(expr) => expr.eval(values)? != 0,
            Predicate::Clock(constraint) => match clocks {
                Some(clocks) => constraint.holds(clocks),
                None => return Err(EvalError::ClockInDiscreteState),
            },
            Predicate::Not(inner) => !inner.evaluate(locations, values, clocks)?,
            Predicate::And(operands) => {
                for operand in operands {
                    if !operand.evaluate(locations, values, clocks)? {
                        return Ok(false);
                    }
                }
                true
            }
            Predicate::Or(operands) => {
                for operand in operands {
                    if operand.evaluate(locations, values, clocks)? {
                        return Ok(true);
                    }
                }
                false
            }
        })
    }

    /// Whether any clock atom occurs in the predicate.
    pub fn has_clocks(&self) -> bool {
        match self {
            Predicate::Clock(_) => true,
            Predicate::Bool(_) | Predicate::At { .. } | Predicate::Expr(_) => false,
            Predicate::Not(inner) => inner.has_clocks(),
            Predicate::And(operands) | Predicate::Or(operands) => {
                operands.iter().any(Predicate::has_clocks)
            }
        }
    }
}

impl std::ops::Not for Predicate {
    type Output = Predicate;

    /// Negation that folds constants and double negations.
    fn not(self) -> Predicate {
        match self {
            Predicate::Bool(b) => Predicate::Bool(!b),
            Predicate::Not(inner) => *inner,
            other => Predicate::Not(Box::new(other)),
        }
    }
}

/// The game: the controller must keep `safe` until `goal` holds (`A[ safe U goal ]`), or keep
/// `safe` forever when there is no goal (`A[] safe`). `A<> goal` is `safe = true`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Objective {
    pub safe: Predicate,
    pub goal: Option<Predicate>,
}

impl Default for Objective {
    fn default() -> Objective {
        Objective { safe: Predicate::TRUE, goal: None }
    }
}

impl Network {
    pub fn new() -> Network {
        Network::default()
    }

    pub fn add_clock(&mut self, name: impl Into<String>) -> ClockId {
        self.clocks.push(Clock { name: name.into() });
        ClockId(self.clocks.len() as u32)
    }

    pub fn add_variable(
        &mut self,
        name: impl Into<String>,
        range: RangeInclusive<i32>,
        initial: i32,
    ) -> VariableId {
        let id = VariableId(self.variables.len() as u32);
        self.variables.push(Variable {
            name: name.into(),
            min: *range.start(),
            max: *range.end(),
            initial,
        });
        id
    }

    pub fn add_channel(&mut self, name: impl Into<String>) -> ChannelId {
        let id = ChannelId(self.channels.len() as u32);
        self.channels.push(Channel { name: name.into() });
        id
    }

    pub fn add_template(&mut self, template: Template) -> TemplateId {
        let id = TemplateId(self.templates.len() as u32);
        self.templates.push(template);
        id
    }

    /// Number of declared clocks, the reference clock not counted.
    pub fn clock_count(&self) -> usize {
        self.clocks.len()
    }

    /// The declared clocks, `1..=n`.
    pub fn clock_ids(&self) -> impl Iterator<Item = ClockId> + use<> {
        (1..=self.clocks.len() as u32).map(ClockId)
    }

    /// The name of a clock; `"0"` for the reference clock.
    pub fn clock_name(&self, id: ClockId) -> &str {
        match id.index().checked_sub(1).and_then(|i| self.clocks.get(i)) {
            Some(clock) => &clock.name,
            None => "0",
        }
    }

    pub fn variable(&self, id: VariableId) -> &Variable {
        &self.variables[id.index()]
    }

    pub fn channel(&self, id: ChannelId) -> &Channel {
        &self.channels[id.index()]
    }

    pub fn template(&self, id: TemplateId) -> &Template {
        &self.templates[id.index()]
    }

    pub fn template_ids(&self) -> impl Iterator<Item = TemplateId> + use<> {
        (0..self.templates.len() as u32).map(TemplateId)
    }

    pub fn find_template(&self, name: &str) -> Option<TemplateId> {
        self.templates.iter().position(|t| t.name == name).map(|i| TemplateId(i as u32))
    }

    pub fn find_variable(&self, name: &str) -> Option<VariableId> {
        self.variables.iter().position(|v| v.name == name).map(|i| VariableId(i as u32))
    }

    pub fn find_channel(&self, name: &str) -> Option<ChannelId> {
        self.channels.iter().position(|c| c.name == name).map(|i| ChannelId(i as u32))
    }

    /// The initial value of every variable, indexed by [`VariableId`].
    pub fn initial_values(&self) -> Vec<i32> {
        self.variables.iter().map(|v| v.initial).collect()
    }

    /// The initial location of every process, indexed by [`TemplateId`].
    pub fn initial_locations(&self) -> Vec<LocationId> {
        self.templates.iter().map(|t| t.initial).collect()
    }

    pub fn location_count(&self) -> usize {
        self.templates.iter().map(|t| t.locations.len()).sum()
    }

    pub fn edge_count(&self) -> usize {
        self.templates.iter().map(|t| t.edges.len()).sum()
    }

    /// Checks every id, range and name: what a solver or a writer relies on.
    pub fn validate(&self) -> Result<(), Vec<ValidationError>> {
        validate::validate(self)
    }
}

impl Template {
    /// An empty template; its initial location is the first one added.
    pub fn new(name: impl Into<String>) -> Template {
        Template {
            name: name.into(),
            locations: Vec::new(),
            edges: Vec::new(),
            initial: LocationId(0),
        }
    }

    pub fn add_location(&mut self, location: Location) -> LocationId {
        self.locations.push(location);
        LocationId(self.locations.len() as u32 - 1)
    }

    pub fn add_edge(&mut self, edge: Edge) -> EdgeId {
        self.edges.push(edge);
        EdgeId(self.edges.len() as u32 - 1)
    }

    pub fn location(&self, id: LocationId) -> &Location {
        &self.locations[id.index()]
    }

    pub fn edge(&self, id: EdgeId) -> &Edge {
        &self.edges[id.index()]
    }

    pub fn find_location(&self, name: &str) -> Option<LocationId> {
        self.locations.iter().position(|l| l.name == name).map(|i| LocationId(i as u32))
    }

    /// Edges leaving `location`, with their ids.
    pub fn outgoing(&self, location: LocationId) -> impl Iterator<Item = (EdgeId, &Edge)> + '_ {
        self.edges
            .iter()
            .enumerate()
            .filter(move |(_, e)| e.source == location)
            .map(|(i, e)| (EdgeId(i as u32), e))
    }
}

impl Location {
    pub fn new(name: impl Into<String>) -> Location {
        Location { name: name.into(), invariant: Vec::new(), position: None }
    }

    pub fn with_invariant(mut self, bound: UpperBound) -> Location {
        self.invariant.push(bound);
        self
    }

    pub fn at(mut self, x: i32, y: i32) -> Location {
        self.position = Some(Point { x, y });
        self
    }
}

impl Edge {
    /// An edge with no guard, no synchronisation and no effect.
    pub fn new(source: LocationId, target: LocationId, controllable: bool) -> Edge {
        Edge {
            source,
            target,
            controllable,
            clock_guard: Vec::new(),
            guard: Expr::TRUE,
            sync: Synchronisation::None,
            resets: Vec::new(),
            updates: Vec::new(),
        }
    }

    pub fn when_clock(mut self, constraint: ClockConstraint) -> Edge {
        self.clock_guard.push(constraint);
        self
    }

    /// Conjoins `guard` to the integer guard.
    pub fn when(mut self, guard: Expr) -> Edge {
        let current = std::mem::replace(&mut self.guard, Expr::TRUE);
        self.guard = Expr::and_all([current, guard]);
        self
    }

    pub fn send(mut self, channel: ChannelId) -> Edge {
        self.sync = Synchronisation::Send(channel);
        self
    }

    pub fn receive(mut self, channel: ChannelId) -> Edge {
        self.sync = Synchronisation::Receive(channel);
        self
    }

    pub fn reset(mut self, clock: ClockId) -> Edge {
        self.resets.push(clock);
        self
    }

    pub fn assign(mut self, variable: VariableId, value: Expr) -> Edge {
        self.updates.push(Update { variable, value });
        self
    }
}
