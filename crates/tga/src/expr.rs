//! Integer expressions for guards, updates and predicates: variables, constants, `+ - *`,
//! comparisons, `&& || !`. Booleans are integers (0 is false), as in UPPAAL.

use std::fmt;

use crate::VariableId;

#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Expr {
    Const(i32),
    Bool(bool),
    Var(VariableId),
    Unary(UnaryOp, Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum UnaryOp {
    Neg,
    Not,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    And,
    Or,
}

impl BinaryOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Eq => "==",
            BinaryOp::Ne => "!=",
            BinaryOp::Lt => "<",
            BinaryOp::Le => "<=",
            BinaryOp::Gt => ">",
            BinaryOp::Ge => ">=",
            BinaryOp::And => "&&",
            BinaryOp::Or => "||",
        }
    }

    /// Binding strength as in C and UPPAAL; higher binds tighter.
    fn precedence(self) -> u8 {
        match self {
            BinaryOp::Or => 1,
            BinaryOp::And => 2,
            BinaryOp::Eq | BinaryOp::Ne => 3,
            BinaryOp::Lt | BinaryOp::Le | BinaryOp::Gt | BinaryOp::Ge => 4,
            BinaryOp::Add | BinaryOp::Sub => 5,
            BinaryOp::Mul => 6,
        }
    }
}

/// Why an expression has no value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EvalError {
    UnknownVariable(VariableId),
    Overflow,
    /// A predicate with a clock atom was evaluated without clock values.
    ClockInDiscreteState,
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::UnknownVariable(v) => write!(f, "unknown variable #{}", v.0),
            EvalError::Overflow => f.write_str("integer overflow"),
            EvalError::ClockInDiscreteState => {
                f.write_str("a clock constraint has no value in a discrete state")
            }
        }
    }
}

impl std::error::Error for EvalError {}

impl Expr {
    pub const TRUE: Expr = Expr::Bool(true);
    pub const FALSE: Expr = Expr::Bool(false);

    pub fn var(variable: VariableId) -> Expr {
        Expr::Var(variable)
    }

    pub fn int(value: i32) -> Expr {
        Expr::Const(value)
    }

    pub fn binary(op: BinaryOp, left: Expr, right: Expr) -> Expr {
        Expr::Binary(op, Box::new(left), Box::new(right))
    }

    /// `variable == value`.
    pub fn var_eq(variable: VariableId, value: i32) -> Expr {
        Expr::binary(BinaryOp::Eq, Expr::Var(variable), Expr::Const(value))
    }

    /// Left-nested conjunction without `true` operands; `false` if any operand is `false`.
    pub fn and_all(operands: impl IntoIterator<Item = Expr>) -> Expr {
        Expr::fold(operands, BinaryOp::And)
    }

    /// Left-nested disjunction without `false` operands; `true` if any operand is `true`.
    pub fn or_any(operands: impl IntoIterator<Item = Expr>) -> Expr {
        Expr::fold(operands, BinaryOp::Or)
    }

    fn fold(operands: impl IntoIterator<Item = Expr>, op: BinaryOp) -> Expr {
        let (unit, zero) = match op {
            BinaryOp::And => (true, false),
            _ => (false, true),
        };
        let mut result: Option<Expr> = None;
        for operand in operands {
            match operand {
                Expr::Bool(b) if b == unit => {}
                Expr::Bool(b) if b == zero => return Expr::Bool(zero),
                other => {
                    result = Some(match result {
                        None => other,
                        Some(acc) => Expr::binary(op, acc, other),
                    })
                }
            }
        }
        result.unwrap_or(Expr::Bool(unit))
    }

    pub fn is_true(&self) -> bool {
        matches!(self, Expr::Bool(true))
    }

    /// Evaluates with `values` indexed by [`VariableId`]; comparisons and logic give 0 or 1.
    pub fn eval(&self, values: &[i32]) -> Result<i32, EvalError> {
        Ok(match self {
            Expr::Const(c) => *c,
            Expr::Bool(b) => i32::from(*b),
            Expr::Var(v) => *values.get(v.index()).ok_or(EvalError::UnknownVariable(*v))?,
            Expr::Unary(UnaryOp::Neg, inner) => {
                inner.eval(values)?.checked_neg().ok_or(EvalError::Overflow)?
            }
            Expr::Unary(UnaryOp::Not, inner) => i32::from(inner.eval(values)? == 0),
            Expr::Binary(BinaryOp::And, l, r) => {
                i32::from(l.eval(values)? != 0 && r.eval(values)? != 0)
            }
            Expr::Binary(BinaryOp::Or, l, r) => {
                i32::from(l.eval(values)? != 0 || r.eval(values)? != 0)
            }
            Expr::Binary(op, l, r) => {
                let (a, b) = (l.eval(values)?, r.eval(values)?);
                match op {
                    BinaryOp::Add => a.checked_add(b).ok_or(EvalError::Overflow)?,
                    BinaryOp::Sub => a.checked_sub(b).ok_or(EvalError::Overflow)?,
                    BinaryOp::Mul => a.checked_mul(b).ok_or(EvalError::Overflow)?,
                    BinaryOp::Eq => i32::from(a == b),
                    BinaryOp::Ne => i32::from(a != b),
                    BinaryOp::Lt => i32::from(a < b),
                    BinaryOp::Le => i32::from(a <= b),
                    BinaryOp::Gt => i32::from(a > b),
                    BinaryOp::Ge => i32::from(a >= b),
                    BinaryOp::And | BinaryOp::Or => unreachable!("handled above"),
                }
            }
        })
    }

    /// Every variable the expression reads, in order of appearance, with repeats.
    pub fn variables(&self, out: &mut Vec<VariableId>) {
        match self {
            Expr::Const(_) | Expr::Bool(_) => {}
            Expr::Var(v) => out.push(*v),
            Expr::Unary(_, inner) => inner.variables(out),
            Expr::Binary(_, l, r) => {
                l.variables(out);
                r.variables(out);
            }
        }
    }

    /// Writes the expression in UPPAAL syntax, naming variables with `name`.
    pub fn write(
        &self,
        f: &mut dyn fmt::Write,
        name: &dyn Fn(VariableId) -> String,
    ) -> fmt::Result {
        self.write_at(f, name, 0)
    }

    fn write_at(
        &self,
        f: &mut dyn fmt::Write,
        name: &dyn Fn(VariableId) -> String,
        context: u8,
    ) -> fmt::Result {
        match self {
            Expr::Const(c) => write!(f, "{c}"),
            Expr::Bool(b) => write!(f, "{b}"),
            Expr::Var(v) => f.write_str(&name(*v)),
            Expr::Unary(op, inner) => {
                f.write_str(match op {
                    UnaryOp::Neg => "-",
                    UnaryOp::Not => "!",
                })?;
                inner.write_at(f, name, 7)
            }
            Expr::Binary(op, l, r) => {
                let own = op.precedence();
                let parenthesise = own < context;
                if parenthesise {
                    f.write_str("(")?;
                }
                l.write_at(f, name, own)?;
                write!(f, " {} ", op.symbol())?;
                // Operators are left-associative: a right operand of equal strength needs
                // parentheses, except for the associative && and ||.
                let right_context = match op {
                    BinaryOp::And | BinaryOp::Or => own,
                    _ => own + 1,
                };
                r.write_at(f, name, right_context)?;
                if parenthesise {
                    f.write_str(")")?;
                }
                Ok(())
            }
        }
    }

    /// The expression in UPPAAL syntax.
    pub fn to_uppaal(&self, name: &dyn Fn(VariableId) -> String) -> String {
        let mut out = String::new();
        // Writing into a String cannot fail.
        let _ = self.write(&mut out, name);
        out
    }
}

impl std::ops::Not for Expr {
    type Output = Expr;

    /// Negation that folds constants and double negations.
    fn not(self) -> Expr {
        match self {
            Expr::Bool(b) => Expr::Bool(!b),
            Expr::Unary(UnaryOp::Not, inner) => *inner,
            other => Expr::Unary(UnaryOp::Not, Box::new(other)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn show(e: &Expr) -> String {
        e.to_uppaal(&|v| format!("v{}", v.0))
    }

    #[test]
    fn prints_with_minimal_parentheses() {
        let a = Expr::var_eq(VariableId(0), 1);
        let b = Expr::var_eq(VariableId(1), -12);
        let c = Expr::var_eq(VariableId(2), 3);
        let e = Expr::and_all([Expr::or_any([a.clone(), b.clone()]), c.clone()]);
        assert_eq!(show(&e), "(v0 == 1 || v1 == -12) && v2 == 3");
        let e = Expr::or_any([a, Expr::and_all([b, c])]);
        assert_eq!(show(&e), "v0 == 1 || v1 == -12 && v2 == 3");
        let e = Expr::binary(
            BinaryOp::Sub,
            Expr::int(1),
            Expr::binary(BinaryOp::Sub, Expr::int(2), Expr::int(3)),
        );
        assert_eq!(show(&e), "1 - (2 - 3)");
        assert_eq!(e.eval(&[]), Ok(2));
    }

    #[test]
    fn folds_constants_in_conjunctions() {
        assert_eq!(Expr::and_all([Expr::TRUE, Expr::TRUE]), Expr::TRUE);
        assert_eq!(Expr::and_all([Expr::var_eq(VariableId(0), 1), Expr::FALSE]), Expr::FALSE);
        assert_eq!(Expr::or_any([]), Expr::FALSE);
        let e = Expr::and_all([Expr::var_eq(VariableId(0), 1), Expr::TRUE]);
        assert_eq!(e.eval(&[1]), Ok(1));
        assert_eq!(e.eval(&[2]), Ok(0));
        assert_eq!(
            Expr::var(VariableId(3)).eval(&[]),
            Err(EvalError::UnknownVariable(VariableId(3)))
        );
    }
}
