//! Templates as uniform trees, to compare their structure, and filling in their parameters.

use crate::ast::{Cond, Expr, Seq};

/// A node of any sort with its children, labelled by what it is. Parameters are one label
/// whatever their index, so two templates that differ only in θ numbering have one shape.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// What the node is: an operator, a sensor, a constant's value, `?`.
    pub label: String,
    /// Its children, left to right.
    pub children: Vec<Shape>,
}

impl Shape {
    /// The number of nodes.
    pub fn size(&self) -> usize {
        1 + self.children.iter().map(Shape::size).sum::<usize>()
    }

    /// If `self` and `other` are equal but for exactly one subtree, the size of `other`'s side
    /// of it; `Some(0)` if they are equal; `None` otherwise. This is "elide one subexpression
    /// and regenerate it": the neighbours of a template are those at `Some(_)`.
    pub fn one_subtree_apart(&self, other: &Shape) -> Option<usize> {
        if self == other {
            return Some(0);
        }
        if self.label != other.label || self.children.len() != other.children.len() {
            return Some(other.size());
        }
        let mut differing = self.children.iter().zip(&other.children).filter(|(a, b)| a != b);
        let (a, b) = differing
            .next()
            .expect("unequal nodes with equal labels differ in a child");
        if differing.next().is_some() {
            return None;
        }
        a.one_subtree_apart(b)
    }
}

fn node(label: impl Into<String>, children: Vec<Shape>) -> Shape {
    Shape {
        label: label.into(),
        children,
    }
}

impl Expr {
    /// The expression's shape.
    pub fn shape(&self) -> Shape {
        match self {
            Expr::Const(v) => node(format!("{v:?}"), vec![]),
            Expr::Param(_) => node("?", vec![]),
            Expr::Action(k) => node(format!("@{k}"), vec![]),
            Expr::Peek { seq, index } => node(format!("peek{index}"), vec![seq.shape()]),
            Expr::Fold(seq) => node("fold", vec![seq.shape()]),
            Expr::Binary { op, lhs, rhs } => node(op.symbol(), vec![lhs.shape(), rhs.shape()]),
            Expr::Neg(inner) => node("neg", vec![inner.shape()]),
            Expr::If {
                cond,
                then,
                otherwise,
            } => node("if", vec![cond.shape(), then.shape(), otherwise.shape()]),
        }
    }

    /// The expression with each parameter `?i` replaced by the constant `theta[i]`.
    ///
    /// # Panics
    /// If `theta` is shorter than [`Expr::param_count`].
    pub fn instantiate(&self, theta: &[f64]) -> Expr {
        let boxed = |e: &Expr| Box::new(e.instantiate(theta));
        match self {
            Expr::Param(i) => Expr::Const(theta[*i]),
            Expr::Const(_) | Expr::Action(_) => self.clone(),
            Expr::Peek { seq, index } => Expr::Peek {
                seq: seq.instantiate(theta),
                index: *index,
            },
            Expr::Fold(seq) => Expr::Fold(seq.instantiate(theta)),
            Expr::Binary { op, lhs, rhs } => Expr::Binary {
                op: *op,
                lhs: boxed(lhs),
                rhs: boxed(rhs),
            },
            Expr::Neg(inner) => Expr::Neg(boxed(inner)),
            Expr::If {
                cond,
                then,
                otherwise,
            } => Expr::If {
                cond: Box::new(cond.instantiate(theta)),
                then: boxed(then),
                otherwise: boxed(otherwise),
            },
        }
    }
}

impl Cond {
    /// The condition's shape.
    pub fn shape(&self) -> Shape {
        match self {
            Cond::Cmp { op, lhs, rhs } => node(op.symbol(), vec![lhs.shape(), rhs.shape()]),
            Cond::And(a, b) => node("and", vec![a.shape(), b.shape()]),
            Cond::Or(a, b) => node("or", vec![a.shape(), b.shape()]),
            Cond::Not(c) => node("not", vec![c.shape()]),
        }
    }

    fn instantiate(&self, theta: &[f64]) -> Cond {
        match self {
            Cond::Cmp { op, lhs, rhs } => Cond::Cmp {
                op: *op,
                lhs: lhs.instantiate(theta),
                rhs: rhs.instantiate(theta),
            },
            Cond::And(a, b) => Cond::And(Box::new(a.instantiate(theta)), Box::new(b.instantiate(theta))),
            Cond::Or(a, b) => Cond::Or(Box::new(a.instantiate(theta)), Box::new(b.instantiate(theta))),
            Cond::Not(c) => Cond::Not(Box::new(c.instantiate(theta))),
        }
    }
}

impl Seq {
    /// The sequence's shape.
    pub fn shape(&self) -> Shape {
        match self {
            Seq::Sensor(sensor) => node(sensor.to_string().to_ascii_lowercase(), vec![]),
            Seq::Tail(inner) => node("tl", vec![inner.shape()]),
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let (a, b) = (scalar.shape(), seq.shape());
                let children = if *scalar_left { vec![a, b] } else { vec![b, a] };
                node(format!("map{}", op.symbol()), children)
            }
        }
    }

    fn instantiate(&self, theta: &[f64]) -> Seq {
        match self {
            Seq::Sensor(_) => self.clone(),
            Seq::Tail(inner) => Seq::Tail(Box::new(inner.instantiate(theta))),
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => Seq::Map {
                op: *op,
                scalar: Box::new(scalar.instantiate(theta)),
                seq: Box::new(seq.instantiate(theta)),
                scalar_left: *scalar_left,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::parse_program;

    fn expr(text: &str) -> crate::Expr {
        parse_program(text).unwrap().outputs.remove(0).body
    }

    #[test]
    fn neighbours_differ_in_one_subtree() {
        let base = expr("if ?0 + ?1 * hd(h0) > 0 then 0 else 1").shape();
        let renumbered = expr("if ?1 + ?0 * hd(h0) > 0 then 0 else 1").shape();
        assert_eq!(base.one_subtree_apart(&renumbered), Some(0));
        // Another action in one branch: one leaf regenerated.
        assert_eq!(
            base.one_subtree_apart(&expr("if ?0 + ?1 * hd(h0) > 0 then 0 else 2").shape()),
            Some(1)
        );
        // The leaf grown into an `if`.
        let grown = expr("if ?0 + ?1 * hd(h0) > 0 then 0 else if ?2 + ?3 * hd(h1) > 0 then 1 else 0").shape();
        assert_eq!(base.one_subtree_apart(&grown), Some(11));
        // Two separate changes are not neighbours.
        assert_eq!(
            base.one_subtree_apart(&expr("if ?0 + ?1 * hd(h2) > 0 then 1 else 1").shape()),
            None
        );
    }

    #[test]
    fn instantiating_fills_every_parameter() {
        let template = expr("?0 * peek((?1 - h_RPM), -1) + ?2");
        let program = template.instantiate(&[2.0, 0.5, -1.0]);
        assert_eq!(program, expr("2.0 * peek((0.5 - h_RPM), -1) + -1.0"));
        assert_eq!(program.param_count(), 0);
    }
}
