//! State conditions of a query: locations, integer expressions and clock constraints, combined
//! with `!`, `&&`, `||`. In a discrete state a condition is a set of clock valuations.

use pursue_tga::print::Printer;
use pursue_tga::{ClockConstraint, Expr, LocationId, Network, Predicate, TemplateId};
use pursue_zones::{Dbm, Federation};

use crate::SolveError;
use crate::explore::{DiscreteState, dbm_constraints};

#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Condition {
    Bool(bool),
    At {
        template: TemplateId,
        location: LocationId,
    },
    /// Non-zero is true.
    Expr(Expr),
    /// A clock comparison, as UPPAAL-TIGA queries allow (`Main.x < 2`).
    Clock(ClockConstraint),
    Not(Box<Condition>),
    And(Vec<Condition>),
    Or(Vec<Condition>),
}

impl From<&Predicate> for Condition {
    fn from(predicate: &Predicate) -> Condition {
        match predicate {
            Predicate::Bool(b) => Condition::Bool(*b),
            Predicate::At { template, location } => {
                Condition::At { template: *template, location: *location }
            }
            Predicate::Expr(e) => Condition::Expr(e.clone()),
            Predicate::Clock(c) => Condition::Clock(*c),
            Predicate::Not(inner) => Condition::Not(Box::new(Condition::from(&**inner))),
            Predicate::And(operands) => {
                Condition::And(operands.iter().map(Condition::from).collect())
            }
            Predicate::Or(operands) => {
                Condition::Or(operands.iter().map(Condition::from).collect())
            }
        }
    }
}

impl Condition {
    pub fn negation(inner: Condition) -> Condition {
        Condition::Not(Box::new(inner))
    }

    /// The clock valuations where the condition holds in `state`.
    pub(crate) fn valuations(
        &self,
        state: &DiscreteState,
        dim: usize,
    ) -> Result<Federation, SolveError> {
        let all =
            |holds: bool| if holds { Federation::universe(dim) } else { Federation::empty(dim) };
        Ok(match self {
            Condition::Bool(b) => all(*b),
            Condition::At { template, location } => {
                all(state.locations.get(template.index()) == Some(location))
            }
            Condition::Expr(e) => {
                let value = e
                    .eval(&state.values)
                    .map_err(|error| SolveError::Evaluation(format!("the query: {error}")))?;
                all(value != 0)
            }
            Condition::Clock(constraint) => {
                let constraints = dbm_constraints(std::slice::from_ref(constraint), dim - 1)?;
                Federation::from(Dbm::from_constraints(dim, constraints))
            }
            Condition::Not(inner) => inner.valuations(state, dim)?.complement(),
            Condition::And(operands) => {
                let mut result = Federation::universe(dim);
                for operand in operands {
                    result.intersect(&operand.valuations(state, dim)?);
                }
                result
            }
            Condition::Or(operands) => {
                let mut result = Federation::empty(dim);
                for operand in operands {
                    result.union(&operand.valuations(state, dim)?);
                }
                result
            }
        })
    }

    /// The clock constraints the condition mentions (for the extrapolation constants).
    pub(crate) fn clock_constraints(&self, out: &mut Vec<ClockConstraint>) {
        match self {
            Condition::Clock(c) => out.push(*c),
            Condition::Not(inner) => inner.clock_constraints(out),
            Condition::And(operands) | Condition::Or(operands) => {
                operands.iter().for_each(|o| o.clock_constraints(out))
            }
            Condition::Bool(_) | Condition::At { .. } | Condition::Expr(_) => {}
        }
    }

    /// UPPAAL query syntax.
    pub fn to_uppaal(&self, network: &Network) -> String {
        self.write(network, 0)
    }

    fn write(&self, network: &Network, context: u8) -> String {
        let print = Printer::new(network);
        let (text, own) = match self {
            Condition::Bool(b) => (b.to_string(), 9),
            Condition::At { template, location } => {
                let predicate = Predicate::At { template: *template, location: *location };
                (print.predicate(&predicate), 9)
            }
            Condition::Expr(e) => (print.predicate(&Predicate::Expr(e.clone())), 3),
            Condition::Clock(c) => (print.clock_constraint(c), 3),
            Condition::Not(inner) => (format!("!{}", inner.write(network, 8)), 8),
            Condition::And(operands) => {
                let parts: Vec<String> = operands.iter().map(|o| o.write(network, 2)).collect();
                (parts.join(" && "), 2)
            }
            Condition::Or(operands) => {
                let parts: Vec<String> = operands.iter().map(|o| o.write(network, 1)).collect();
                (parts.join(" || "), 1)
            }
        };
        if own < context { format!("({text})") } else { text }
    }
}
