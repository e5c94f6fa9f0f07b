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

    /// If `other` is an `if` with `self` as one of its branches, that branch (1 for `then`, 2
    /// for `else`) and the size of the rest of `other`: what regenerating the root as that
    /// `if` adds around `self`. This is the neighbour that grows a program by a condition and
    /// an alternative, keeping the program itself in one branch.
    pub fn wrapped_in(&self, other: &Shape) -> Option<(usize, usize)> {
        if other.label != "if" {
            return None;
        }
        let branch = (1..=2).find(|&b| other.children[b] == *self)?;
        Some((branch, other.size() - self.size()))
    }
}

/// Walks two indexed shapes together while they agree, copying `theta[j]` of each parameter
/// `?j` of `from` into `into[i]` of the parameter `?i` at the same place of `to`.
fn inherit(to: &Shape, from: &Shape, theta: &[f64], into: &mut [f64]) {
    let index = |label: &str| label.strip_prefix('?').and_then(|i| i.parse::<usize>().ok());
    match (index(&to.label), index(&from.label)) {
        (Some(i), Some(j)) => {
            if let (Some(slot), Some(value)) = (into.get_mut(i), theta.get(j)) {
                *slot = *value;
            }
        }
        (None, None) if to.label == from.label && to.children.len() == from.children.len() => {
            for (a, b) in to.children.iter().zip(&from.children) {
                inherit(a, b, theta, into);
            }
        }
        _ => {}
    }
}

/// Walks a template's indexed shape and a program's together, binding each parameter `?i` of
/// the template to the constant at its place in the program; `None` where they part.
fn bind(template: &Shape, program: &Shape, theta: &mut [Option<f64>]) -> Option<()> {
    if let Some(i) = template
        .label
        .strip_prefix('?')
        .and_then(|i| i.parse::<usize>().ok())
    {
        let value: f64 = program
            .label
            .parse()
            .ok()
            .filter(|_| program.children.is_empty())?;
        let slot = theta.get_mut(i)?;
        if slot.is_some_and(|bound| bound.to_bits() != value.to_bits()) {
            return None;
        }
        *slot = Some(value);
        return Some(());
    }
    if template.label != program.label || template.children.len() != program.children.len() {
        return None;
    }
    template
        .children
        .iter()
        .zip(&program.children)
        .try_for_each(|(t, p)| bind(t, p, theta))
}

fn node(label: impl Into<String>, children: Vec<Shape>) -> Shape {
    Shape {
        label: label.into(),
        children,
    }
}

/// How a shape labels a parameter: `?` alone to compare templates, `?i` to align their θ.
type ParamLabel = fn(usize) -> String;

fn anonymous(_: usize) -> String {
    "?".into()
}

fn indexed(i: usize) -> String {
    format!("?{i}")
}

impl Expr {
    /// The expression's shape.
    pub fn shape(&self) -> Shape {
        self.shape_with(anonymous)
    }

    /// θ for this template that keeps the values `from`'s parameters have in `theta` wherever
    /// the two trees agree, top down: what a neighbour one subtree apart inherits from the
    /// template it was regenerated from, or, if this template wraps `from` in an `if`
    /// ([`Shape::wrapped_in`]), within that branch. Parameters of the regenerated part start
    /// at 0.
    pub fn inherit_theta(&self, from: &Expr, theta: &[f64]) -> Vec<f64> {
        let mut inherited = vec![0.0; self.param_count()];
        let to = self.shape_with(indexed);
        let to = match from.shape().wrapped_in(&self.shape()) {
            Some((branch, _)) => &to.children[branch],
            None => &to,
        };
        inherit(to, &from.shape_with(indexed), theta, &mut inherited);
        inherited
    }

    /// θ with which `template` instantiates to this expression, if it does: each parameter of
    /// the template stands where this expression has a constant (the same constant wherever
    /// the template repeats a parameter), and everything else agrees. This is how a program
    /// written elsewhere finds its place among a sketch's templates, to be searched from.
    pub fn theta_in(&self, template: &Expr) -> Option<Vec<f64>> {
        let mut theta = vec![None; template.param_count()];
        bind(
            &template.shape_with(indexed),
            &self.shape_with(indexed),
            &mut theta,
        )?;
        theta.into_iter().collect()
    }

    fn shape_with(&self, param: ParamLabel) -> Shape {
        match self {
            Expr::Const(v) => node(format!("{v:?}"), vec![]),
            Expr::Param(i) => node(param(*i), vec![]),
            Expr::Action(k) => node(format!("@{k}"), vec![]),
            Expr::Peek { seq, index } => node(format!("peek{index}"), vec![seq.shape_with(param)]),
            Expr::Fold(seq) => node("fold", vec![seq.shape_with(param)]),
            Expr::Binary { op, lhs, rhs } => {
                node(op.symbol(), vec![lhs.shape_with(param), rhs.shape_with(param)])
            }
            Expr::Neg(inner) => node("neg", vec![inner.shape_with(param)]),
            Expr::If {
                cond,
                then,
                otherwise,
            } => node(
                "if",
                vec![
                    cond.shape_with(param),
                    then.shape_with(param),
                    otherwise.shape_with(param),
                ],
            ),
        }
    }

    /// The expression with each parameter `?i` replaced by the constant `theta[i]`.
    ///
    /// # Panics
    /// If `theta` is shorter than [`Expr::param_count`].
    pub fn instantiate(&self, theta: &[f64]) -> Expr {
        self.map_leaves(&mut |leaf| match leaf {
            Expr::Param(i) => Some(Expr::Const(theta[*i])),
            _ => None,
        })
    }

    /// The expression with each constant replaced by a parameter, its value in `values`: a
    /// value already there (the same float) is that parameter again, a new one is pushed, in
    /// the order [`Expr::visit`] meets them. [`Expr::instantiate`] with `values` gives the
    /// expression back, and with other values the same expression with other constants
    /// (rounded ones, say), a constant that appeared twice (a PID's set point in its
    /// proportional and integral terms) changed alike in both places.
    pub fn abstract_constants(&self, values: &mut Vec<f64>) -> Expr {
        self.map_leaves(&mut |leaf| match leaf {
            Expr::Const(c) => {
                let index = match values.iter().position(|v| v.to_bits() == c.to_bits()) {
                    Some(index) => index,
                    None => {
                        values.push(*c);
                        values.len() - 1
                    }
                };
                Some(Expr::Param(index))
            }
            _ => None,
        })
    }

    /// The expression with each leaf (constant, parameter, action) that `f` replaces
    /// replaced, conditions and sequences included, left to right.
    fn map_leaves(&self, f: &mut dyn FnMut(&Expr) -> Option<Expr>) -> Expr {
        match self {
            Expr::Param(_) | Expr::Const(_) | Expr::Action(_) => f(self).unwrap_or_else(|| self.clone()),
            Expr::Peek { seq, index } => Expr::Peek {
                seq: seq.map_leaves(f),
                index: *index,
            },
            Expr::Fold(seq) => Expr::Fold(seq.map_leaves(f)),
            Expr::Binary { op, lhs, rhs } => {
                let lhs = Box::new(lhs.map_leaves(f));
                Expr::Binary {
                    op: *op,
                    lhs,
                    rhs: Box::new(rhs.map_leaves(f)),
                }
            }
            Expr::Neg(inner) => Expr::Neg(Box::new(inner.map_leaves(f))),
            Expr::If {
                cond,
                then,
                otherwise,
            } => {
                let cond = Box::new(cond.map_leaves(f));
                let then = Box::new(then.map_leaves(f));
                Expr::If {
                    cond,
                    then,
                    otherwise: Box::new(otherwise.map_leaves(f)),
                }
            }
        }
    }
}

impl Cond {
    /// The condition's shape.
    pub fn shape(&self) -> Shape {
        self.shape_with(anonymous)
    }

    fn shape_with(&self, param: ParamLabel) -> Shape {
        match self {
            Cond::Cmp { op, lhs, rhs } => {
                node(op.symbol(), vec![lhs.shape_with(param), rhs.shape_with(param)])
            }
            Cond::And(a, b) => node("and", vec![a.shape_with(param), b.shape_with(param)]),
            Cond::Or(a, b) => node("or", vec![a.shape_with(param), b.shape_with(param)]),
            Cond::Not(c) => node("not", vec![c.shape_with(param)]),
        }
    }

    fn map_leaves(&self, f: &mut dyn FnMut(&Expr) -> Option<Expr>) -> Cond {
        match self {
            Cond::Cmp { op, lhs, rhs } => {
                let lhs = lhs.map_leaves(f);
                Cond::Cmp {
                    op: *op,
                    lhs,
                    rhs: rhs.map_leaves(f),
                }
            }
            Cond::And(a, b) => {
                let a = Box::new(a.map_leaves(f));
                Cond::And(a, Box::new(b.map_leaves(f)))
            }
            Cond::Or(a, b) => {
                let a = Box::new(a.map_leaves(f));
                Cond::Or(a, Box::new(b.map_leaves(f)))
            }
            Cond::Not(c) => Cond::Not(Box::new(c.map_leaves(f))),
        }
    }
}

impl Seq {
    /// The sequence's shape.
    pub fn shape(&self) -> Shape {
        self.shape_with(anonymous)
    }

    fn shape_with(&self, param: ParamLabel) -> Shape {
        match self {
            Seq::Sensor(sensor) => node(sensor.to_string().to_ascii_lowercase(), vec![]),
            Seq::Tail(inner) => node("tl", vec![inner.shape_with(param)]),
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let (a, b) = (scalar.shape_with(param), seq.shape_with(param));
                let children = if *scalar_left { vec![a, b] } else { vec![b, a] };
                node(format!("map{}", op.symbol()), children)
            }
        }
    }

    fn map_leaves(&self, f: &mut dyn FnMut(&Expr) -> Option<Expr>) -> Seq {
        match self {
            Seq::Sensor(_) => self.clone(),
            Seq::Tail(inner) => Seq::Tail(Box::new(inner.map_leaves(f))),
            Seq::Map {
                op,
                scalar,
                seq,
                scalar_left,
            } => {
                let scalar = Box::new(scalar.map_leaves(f));
                Seq::Map {
                    op: *op,
                    scalar,
                    seq: Box::new(seq.map_leaves(f)),
                    scalar_left: *scalar_left,
                }
            }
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
    fn a_constant_met_twice_is_one_parameter() {
        let pid = expr("0.5 * peek((0.3258 - h_RPM), -1) + 0.01 * fold(+, (0.3258 - h_RPM))");
        let mut values = Vec::new();
        let template = pid.abstract_constants(&mut values);
        assert_eq!(values, vec![0.5, 0.3258, 0.01]);
        assert_eq!(template.instantiate(&values), pid);
        // Changed once, the set point changes in both terms.
        assert_eq!(
            template.instantiate(&[0.5, 0.33, 0.01]),
            expr("0.5 * peek((0.33 - h_RPM), -1) + 0.01 * fold(+, (0.33 - h_RPM))")
        );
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
    fn a_neighbour_inherits_the_parameters_outside_its_regenerated_subtree() {
        let from = expr("if ?0 + ?1 * hd(h0) > 0 then 0 else 1");
        let grown = expr("if ?1 + ?0 * hd(h0) > 0 then 0 else if ?2 + ?3 * hd(h1) > 0 then 1 else 0");
        assert_eq!(grown.inherit_theta(&from, &[0.5, -2.0]), [-2.0, 0.5, 0.0, 0.0]);
        // A regenerated condition keeps nothing of the old one below where they part.
        let other = expr("if ?0 * hd(h2) > 0 then 0 else 1");
        assert_eq!(other.inherit_theta(&from, &[0.5, -2.0]), [0.0]);
        // Where only the sensor changed, the weight in front of it keeps its place and value.
        let shifted = expr("if ?0 + ?1 * hd(h2) > 0 then 0 else 1");
        assert_eq!(shifted.inherit_theta(&from, &[0.5, -2.0]), [0.5, -2.0]);
    }

    #[test]
    fn a_template_grown_into_a_branch_of_an_if_keeps_its_parameters_there() {
        let pid = expr("?0 * peek((?1 - h0), -1) + ?2 * (peek(h0, -2) - peek(h0, -1))");
        let theta = [12.0, 0.1, 101.0];
        let grown = expr(
            "if ?0 + ?1 * hd(h1) > 0 then ?2 else ?3 * peek((?4 - h0), -1) + ?5 * (peek(h0, -2) - peek(h0, -1))",
        );
        // What the `if` adds: the condition (8 nodes), the `then` leaf and the `if` itself.
        assert_eq!(pid.shape().wrapped_in(&grown.shape()), Some((2, 10)));
        assert_eq!(
            grown.inherit_theta(&pid, &theta),
            [0.0, 0.0, 0.0, 12.0, 0.1, 101.0]
        );
        // An `if` whose branches are both something else does not wrap it.
        let other = expr("if ?0 + ?1 * hd(h1) > 0 then ?2 else ?3 * peek((?4 - h1), -1)");
        assert_eq!(pid.shape().wrapped_in(&other.shape()), None);
        // Nor is a program a branch of itself.
        assert_eq!(grown.shape().wrapped_in(&grown.shape()), None);
    }

    #[test]
    fn ifs_whose_branches_agree_are_dropped() {
        let nested = expr("if hd(h0) > 0 then (if hd(h1) > 0 then 1 else 1) else 0");
        assert_eq!(nested.without_idle_ifs(), expr("if hd(h0) > 0 then 1 else 0"));
        assert_eq!(expr("if hd(h0) > 0 then 2 else 2").without_idle_ifs(), expr("2"));
        let busy = expr("if hd(h0) > 0 then 1 else 0");
        assert_eq!(busy.without_idle_ifs(), busy);
    }

    #[test]
    fn a_program_finds_its_parameters_in_a_template() {
        let template = expr("?0 * peek((?1 - h_RPM), -1) + ?2 * fold(+, (?1 - h_RPM))");
        let program = template.instantiate(&[2.0, 0.5, -1.5]);
        assert_eq!(program.theta_in(&template), Some(vec![2.0, 0.5, -1.5]));
        // A repeated parameter must be one constant.
        let apart = expr("2.0 * peek((0.5 - h_RPM), -1) + -1.5 * fold(+, (0.25 - h_RPM))");
        assert_eq!(apart.theta_in(&template), None);
        // Another structure, or another sensor, is not this template.
        assert_eq!(expr("2.0 * peek((0.5 - h_RPM), -1)").theta_in(&template), None);
        let other = expr("2.0 * peek((0.5 - h_Speed), -1) + -1.5 * fold(+, (0.5 - h_Speed))");
        assert_eq!(other.theta_in(&template), None);
        // A template's own constants must be the program's.
        let fixed = expr("if ?0 + ?1 * hd(h0) > 0 then 0 else 1");
        assert_eq!(
            expr("if 0.1 + 2.0 * hd(h0) > 0 then 0 else 1").theta_in(&fixed),
            Some(vec![0.1, 2.0])
        );
        assert_eq!(
            expr("if 0.1 + 2.0 * hd(h0) > 0.5 then 0 else 1").theta_in(&fixed),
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
