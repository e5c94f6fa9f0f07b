//! Enumeration of a sketch's templates, smallest first and without duplicates.
//!
//! Bottom-up by size: the derivations of each nonterminal of size s are built from its
//! productions and the smaller derivations of the nonterminals they name. Two derivations that
//! differ only in the order of the operands of `+`, `*`, `and` or `or` are one template; the
//! first one built is kept. In a sketch with `distinct_terms`, a sum that scales one term twice
//! (`?0 * x + ?1 * x`) is not derived at all, nor anything built on it: its smaller twin
//! `?0 * x` is.

use super::Sketch;
use crate::ast::{Expr, SensorRef};
use crate::error::ParseError;
use crate::term::{Term, TermKind};
use crate::typer::Typer;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt::Write;
use thiserror::Error;

/// Derivations kept at the most before enumeration gives up: a bound on memory and time.
const MAX_DERIVATIONS: usize = 500_000;

/// A program of a sketch whose constants are parameters θ, `?0 … ?(params-1)`, numbered in the
/// order they are written.
#[derive(Clone, Debug, PartialEq)]
pub struct Template {
    /// The template's expression.
    pub expr: Expr,
    /// How many parameters it has.
    pub params: usize,
}

/// Why a sketch's templates could not be enumerated for an environment.
#[derive(Debug, Error, PartialEq)]
pub enum TemplateError {
    /// A `sensors` directive names a sensor the environment does not have.
    #[error("`sensors ${var}` lists `{sensor}`, which is not one of this environment's sensors ({known})")]
    UnknownSensor {
        /// The variable.
        var: String,
        /// The sensor listed.
        sensor: String,
        /// The environment's sensor names, comma-separated.
        known: String,
    },
    /// An `actions` directive names an action the environment does not have.
    #[error("`actions @{var}` lists action {action}, but this environment's actions are 0..{actions}")]
    ActionOutOfRange {
        /// The variable.
        var: String,
        /// The action listed.
        action: usize,
        /// How many actions the environment has.
        actions: usize,
    },
    /// Rules that only rename each other would enumerate forever.
    #[error("rules {0} only rename each other in a cycle")]
    UnitCycle(String),
    /// The bounds let through too many templates.
    #[error("the sketch derives more than {0} expressions within its bounds: lower max_size or restrict its choices")]
    TooMany(usize),
    /// A derivation mixes sorts that the sketch's rules each allow, such as an action inside
    /// arithmetic (`E ::= E + E | if B then @a else E`).
    #[error("the sketch derives an expression that is not a program: {0}")]
    IllSorted(ParseError),
}

/// One production with its variables chosen: slots (nonterminals) left to fill.
struct Instance {
    term: Term,
    slots: Vec<usize>,
    holes: usize,
    fixed: usize,
}

#[derive(Clone)]
struct Derivation {
    term: Term,
    holes: usize,
    ifs: usize,
}

impl Sketch {
    /// Every template of the sketch for an environment with these sensors and `actions`
    /// discrete actions (0 for a continuous one), smallest first, without duplicates.
    pub fn templates(&self, sensor_names: &[String], actions: usize) -> Result<Vec<Template>, TemplateError> {
        let index: HashMap<&str, usize> = self
            .order
            .iter()
            .enumerate()
            .map(|(i, n)| (n.as_str(), i))
            .collect();
        let mut instances: Vec<Vec<Instance>> = Vec::new();
        for name in &self.order {
            let mut list = Vec::new();
            for term in &self.rules[name] {
                for term in self.choose_variables(term, sensor_names, actions)? {
                    list.push(instance(term, &index));
                }
            }
            instances.push(list);
        }
        let order = unit_order(&instances, &self.order)?;
        let start = index[self.start.as_str()];
        let budget = size_budgets(&instances, start, self.max_size);
        let mut table: Vec<Vec<Vec<Derivation>>> =
            vec![vec![Vec::new(); self.max_size + 1]; self.order.len()];
        let mut seen: Vec<HashSet<String>> = vec![HashSet::new(); self.order.len()];
        let mut stored = 0;
        for size in 1..=self.max_size {
            for &nt in &order {
                if size > budget[nt] {
                    continue;
                }
                let mut found = Vec::new();
                for inst in &instances[nt] {
                    if inst.fixed > size || (inst.slots.is_empty() && inst.fixed != size) {
                        continue;
                    }
                    let mut chosen = Vec::new();
                    combine(&table, inst, size - inst.fixed, &mut chosen, &mut |fills| {
                        let derivation = fill(inst, fills);
                        if derivation.ifs <= self.max_ifs {
                            found.push(derivation);
                        }
                    });
                }
                for derivation in found {
                    if self.distinct_terms && scales_a_term_twice(&derivation.term) {
                        continue;
                    }
                    if seen[nt].insert(ac_key(&derivation.term)) {
                        stored += 1;
                        if stored > MAX_DERIVATIONS {
                            return Err(TemplateError::TooMany(MAX_DERIVATIONS));
                        }
                        table[nt][size].push(derivation);
                    }
                }
            }
        }
        let mut templates: Vec<Template> = table[start]
            .iter()
            .flatten()
            .map(|d| {
                let mut term = d.term.clone();
                let params = renumber_holes(&mut term);
                let expr = Typer::program().output(&term).map_err(TemplateError::IllSorted)?;
                Ok(Template { expr, params })
            })
            .filter(|t| t.as_ref().map_or(true, |t| t.expr.size() <= self.max_size))
            .collect::<Result<_, TemplateError>>()?;
        templates.sort_by_key(|t| t.expr.size());
        Ok(templates)
    }

    /// The production once per choice of its sensor and action variables.
    fn choose_variables(
        &self,
        term: &Term,
        sensor_names: &[String],
        actions: usize,
    ) -> Result<Vec<Term>, TemplateError> {
        let mut vars: Vec<(bool, String)> = Vec::new();
        collect_vars(term, &mut vars);
        let mut domains: Vec<Vec<TermKind>> = Vec::new();
        for (is_sensor, var) in &vars {
            let domain = if *is_sensor {
                self.sensor_domain(var, sensor_names)?
            } else {
                self.action_domain(var, actions)?
            };
            domains.push(domain);
        }
        let mut out = Vec::new();
        let mut choice = vec![0usize; vars.len()];
        'choices: loop {
            if domains.iter().all(|d| !d.is_empty()) {
                let mut term = term.clone();
                term.walk_mut(&mut |node| {
                    let var = match &node.kind {
                        TermKind::SensorVar(v) => Some((true, v.clone())),
                        TermKind::ActionVar(v) => Some((false, v.clone())),
                        _ => None,
                    };
                    if let Some(var) = var {
                        let at = vars
                            .iter()
                            .position(|v| *v == var)
                            .expect("variable was collected");
                        node.kind = domains[at][choice[at]].clone();
                    }
                });
                out.push(term);
            } else {
                break;
            }
            for at in (0..vars.len()).rev() {
                choice[at] += 1;
                if choice[at] < domains[at].len() {
                    continue 'choices;
                }
                choice[at] = 0;
            }
            break;
        }
        Ok(out)
    }

    fn sensor_domain(&self, var: &str, sensor_names: &[String]) -> Result<Vec<TermKind>, TemplateError> {
        let Some(listed) = self.sensor_choices.get(var) else {
            return Ok(sensor_names
                .iter()
                .map(|n| TermKind::Sensor(SensorRef::Name(n.clone())))
                .collect());
        };
        listed
            .iter()
            .map(|sensor| {
                let known = match sensor {
                    SensorRef::Index(i) => *i < sensor_names.len(),
                    SensorRef::Name(n) => sensor_names.iter().any(|s| s.eq_ignore_ascii_case(n)),
                };
                if known {
                    Ok(TermKind::Sensor(sensor.clone()))
                } else {
                    Err(TemplateError::UnknownSensor {
                        var: var.to_string(),
                        sensor: sensor.to_string(),
                        known: sensor_names.join(", "),
                    })
                }
            })
            .collect()
    }

    fn action_domain(&self, var: &str, actions: usize) -> Result<Vec<TermKind>, TemplateError> {
        let listed: Vec<usize> = match self.action_choices.get(var) {
            Some(listed) => listed.clone(),
            None => (0..actions).collect(),
        };
        listed
            .into_iter()
            .map(|action| {
                if action < actions {
                    Ok(TermKind::Action(action))
                } else {
                    Err(TemplateError::ActionOutOfRange {
                        var: var.to_string(),
                        action,
                        actions,
                    })
                }
            })
            .collect()
    }
}

fn collect_vars(term: &Term, vars: &mut Vec<(bool, String)>) {
    let var = match &term.kind {
        TermKind::SensorVar(v) => Some((true, v.clone())),
        TermKind::ActionVar(v) => Some((false, v.clone())),
        _ => None,
    };
    if let Some(var) = var {
        if !vars.contains(&var) {
            vars.push(var);
        }
    }
    term.children().into_iter().for_each(|c| collect_vars(c, vars));
}

/// Numbers a production's holes by first appearance and lists its slots.
fn instance(mut term: Term, index: &HashMap<&str, usize>) -> Instance {
    let mut names: Vec<String> = Vec::new();
    let mut slots = Vec::new();
    term.walk_mut(&mut |node| match &node.kind {
        TermKind::Hole(name) => {
            let at = names.iter().position(|n| n == name).unwrap_or_else(|| {
                names.push(name.clone());
                names.len() - 1
            });
            node.kind = TermKind::Param(at);
        }
        TermKind::NonTerminal(name) => slots.push(index[name.as_str()]),
        _ => {}
    });
    let fixed = size(&term);
    Instance {
        term,
        slots,
        holes: names.len(),
        fixed,
    }
}

/// Orders nonterminals so that each comes after those it merely renames (`E ::= C`), whose
/// derivations of the same size it uses.
fn unit_order(instances: &[Vec<Instance>], names: &[String]) -> Result<Vec<usize>, TemplateError> {
    let n = instances.len();
    let renames: Vec<Vec<usize>> = instances
        .iter()
        .map(|list| {
            list.iter()
                .filter(|i| i.fixed == 0)
                .flat_map(|i| i.slots.clone())
                .collect()
        })
        .collect();
    let mut order = Vec::new();
    let mut state = vec![0u8; n];
    fn visit(
        v: usize,
        renames: &[Vec<usize>],
        state: &mut [u8],
        order: &mut Vec<usize>,
        path: &mut Vec<usize>,
    ) -> Result<(), Vec<usize>> {
        match state[v] {
            2 => return Ok(()),
            1 => return Err(path.clone()),
            _ => {}
        }
        state[v] = 1;
        path.push(v);
        for &w in &renames[v] {
            visit(w, renames, state, order, path)?;
        }
        path.pop();
        state[v] = 2;
        order.push(v);
        Ok(())
    }
    for v in 0..n {
        let mut path = Vec::new();
        visit(v, &renames, &mut state, &mut order, &mut path).map_err(|cycle| {
            TemplateError::UnitCycle(
                cycle
                    .iter()
                    .map(|&i| format!("`{}`", names[i]))
                    .collect::<Vec<_>>()
                    .join(", "),
            )
        })?;
    }
    Ok(order)
}

/// The largest size worth deriving for each nonterminal: `max_size` less the smallest context
/// that any derivation from the start puts around it. Without this bound, conditions and
/// sums would be built up to the whole program's size only to be thrown away.
fn size_budgets(instances: &[Vec<Instance>], start: usize, max_size: usize) -> Vec<usize> {
    let n = instances.len();
    let unreachable = usize::MAX / 4;
    let mut smallest = vec![unreachable; n];
    let mut changed = true;
    while changed {
        changed = false;
        for (nt, list) in instances.iter().enumerate() {
            for inst in list {
                let size = inst.fixed + inst.slots.iter().map(|&s| smallest[s]).sum::<usize>();
                if size < smallest[nt] {
                    smallest[nt] = size;
                    changed = true;
                }
            }
        }
    }
    let mut context = vec![unreachable; n];
    context[start] = 0;
    changed = true;
    while changed {
        changed = false;
        for (nt, list) in instances.iter().enumerate() {
            if context[nt] >= unreachable {
                continue;
            }
            for inst in list {
                let all: usize = inst.fixed + inst.slots.iter().map(|&s| smallest[s]).sum::<usize>();
                for &slot in &inst.slots {
                    let around = context[nt] + all - smallest[slot];
                    if around < context[slot] {
                        context[slot] = around;
                        changed = true;
                    }
                }
            }
        }
    }
    context.iter().map(|&c| max_size.saturating_sub(c)).collect()
}

/// Calls `f` with every choice of derivations for `inst`'s slots whose sizes add up to `rest`.
fn combine<'t>(
    table: &'t [Vec<Vec<Derivation>>],
    inst: &Instance,
    rest: usize,
    chosen: &mut Vec<&'t Derivation>,
    f: &mut impl FnMut(&[&'t Derivation]),
) {
    let k = chosen.len();
    if k == inst.slots.len() {
        if rest == 0 {
            f(chosen);
        }
        return;
    }
    let slot = inst.slots[k];
    let others = inst.slots.len() - k - 1;
    let largest = if others == 0 {
        rest
    } else {
        rest.saturating_sub(others)
    };
    for slot_size in 1..=largest.min(table[slot].len() - 1) {
        if others == 0 && slot_size != rest {
            continue;
        }
        for derivation in &table[slot][slot_size] {
            chosen.push(derivation);
            combine(table, inst, rest - slot_size, chosen, f);
            chosen.pop();
        }
    }
}

/// The instance with its slots filled, each filling's parameters moved past those before.
fn fill(inst: &Instance, fills: &[&Derivation]) -> Derivation {
    let mut term = inst.term.clone();
    let mut offset = inst.holes;
    let mut next = 0;
    term.walk_mut(&mut |node| {
        if let TermKind::NonTerminal(_) = node.kind {
            let mut filling = fills[next].term.clone();
            next += 1;
            let shift = offset;
            filling.walk_mut(&mut |n| {
                if let TermKind::Param(i) = &mut n.kind {
                    *i += shift;
                }
            });
            offset += fills[next - 1].holes;
            // The filling has no slots, so walking into it changes nothing more.
            *node = filling;
        }
    });
    term.refresh_depth();
    let ifs = if_depth(&term);
    Derivation {
        term,
        holes: offset,
        ifs,
    }
}

/// Renumbers parameters by first appearance in the text; returns how many there are.
fn renumber_holes(term: &mut Term) -> usize {
    let mut map: BTreeMap<usize, usize> = BTreeMap::new();
    term.walk_mut(&mut |node| {
        if let TermKind::Param(i) = &mut node.kind {
            let next = map.len();
            *i = *map.entry(*i).or_insert(next);
        }
    });
    map.len()
}

/// Nodes of the typed tree the term becomes: `hd(tl(h))` counts as `peek(h, -2)`; slots count 0.
fn size(term: &Term) -> usize {
    match &term.kind {
        TermKind::NonTerminal(_) => 0,
        TermKind::Peek(seq, index) if *index < 0 => {
            let mut seq = &**seq;
            while let TermKind::Tail(inner) = &seq.kind {
                seq = inner;
            }
            1 + size(seq)
        }
        _ => 1 + term.children().into_iter().map(size).sum::<usize>(),
    }
}

fn if_depth(term: &Term) -> usize {
    let below = term.children().into_iter().map(if_depth).max().unwrap_or(0);
    below + usize::from(matches!(term.kind, TermKind::If(..)))
}

/// Whether a chain of `+` anywhere in `term` has two operands that scale the same
/// parameter-free term by a parameter each (`?i * x` and `?j * x`, either way round).
fn scales_a_term_twice(term: &Term) -> bool {
    let is_add = |kind: &TermKind| matches!(kind, TermKind::Binary(crate::ast::BinOp::Add, ..));
    if is_add(&term.kind) {
        let mut operands = Vec::new();
        flatten(term, &is_add, &mut operands);
        let mut scaled = HashSet::new();
        for operand in &operands {
            if let Some(scaled_term) = scaled_term(operand) {
                if !scaled.insert(anonymous_key(scaled_term)) {
                    return true;
                }
            }
        }
        return operands.into_iter().any(scales_a_term_twice);
    }
    term.children().into_iter().any(scales_a_term_twice)
}

/// `x` if `term` is `?i * x` or `x * ?i` with no parameter in `x`.
fn scaled_term(term: &Term) -> Option<&Term> {
    let TermKind::Binary(crate::ast::BinOp::Mul, a, b) = &term.kind else {
        return None;
    };
    fn has_param(t: &Term) -> bool {
        matches!(t.kind, TermKind::Param(_)) || t.children().into_iter().any(has_param)
    }
    match (&a.kind, &b.kind) {
        (TermKind::Param(_), _) if !has_param(b) => Some(b),
        (_, TermKind::Param(_)) if !has_param(a) => Some(a),
        _ => None,
    }
}

/// A key equal for terms equal up to the order of commutative operands and the numbering of
/// their parameters.
fn ac_key(term: &Term) -> String {
    let sorted = ac_sorted(term);
    let mut numbering = HashMap::new();
    let mut out = String::new();
    write_key(&sorted, Some(&mut numbering), &mut out);
    out
}

fn anonymous_key(term: &Term) -> String {
    let mut out = String::new();
    write_key(term, None, &mut out);
    out
}

/// The term with chains of `+`, `*`, `and` and `or` flattened and their operands sorted.
fn ac_sorted(term: &Term) -> Term {
    let same = |a: &TermKind, b: &TermKind| {
        std::mem::discriminant(a) == std::mem::discriminant(b)
            && match (a, b) {
                (TermKind::Binary(x, ..), TermKind::Binary(y, ..)) => x == y,
                _ => true,
            }
    };
    let commutative = matches!(
        term.kind,
        TermKind::Binary(crate::ast::BinOp::Add | crate::ast::BinOp::Mul, ..)
            | TermKind::And(..)
            | TermKind::Or(..)
    );
    let mut out = term.clone();
    if commutative {
        let mut operands = Vec::new();
        flatten(term, &|k| same(k, &term.kind), &mut operands);
        let mut operands: Vec<(String, Term)> = operands
            .into_iter()
            .map(|t| {
                let sorted = ac_sorted(t);
                (anonymous_key(&sorted), sorted)
            })
            .collect();
        operands.sort_by(|a, b| a.0.cmp(&b.0));
        let mut iter = operands.into_iter().map(|(_, t)| t);
        let mut acc = iter.next().expect("a chain has operands");
        for operand in iter {
            let mut node = term.clone();
            match &mut node.kind {
                TermKind::Binary(_, a, b) | TermKind::And(a, b) | TermKind::Or(a, b) => {
                    **a = acc;
                    **b = operand;
                }
                _ => unreachable!("commutative kinds are binary"),
            }
            acc = node;
        }
        return acc;
    }
    for child in out.children_mut() {
        *child = ac_sorted(child);
    }
    out
}

fn flatten<'t>(term: &'t Term, same: &impl Fn(&TermKind) -> bool, out: &mut Vec<&'t Term>) {
    if same(&term.kind) {
        for child in term.children() {
            flatten(child, same, out);
        }
    } else {
        out.push(term);
    }
}

fn write_key(term: &Term, mut numbering: Option<&mut HashMap<usize, usize>>, out: &mut String) {
    match &term.kind {
        TermKind::Param(i) => match numbering.as_deref_mut() {
            Some(map) => {
                let next = map.len();
                let _ = write!(out, "?{}", map.entry(*i).or_insert(next));
            }
            None => out.push('?'),
        },
        TermKind::Number { value, .. } => {
            let _ = write!(out, "{value:?}");
        }
        TermKind::Action(k) => {
            let _ = write!(out, "@{k}");
        }
        TermKind::Sensor(s) => {
            let _ = write!(out, "{}", s.to_string().to_ascii_lowercase());
        }
        TermKind::Peek(seq, index) if *index < 0 => {
            let mut seq = &**seq;
            let mut index = *index;
            while let TermKind::Tail(inner) = &seq.kind {
                seq = inner;
                index -= 1;
            }
            out.push_str("(peek ");
            write_key(seq, numbering, out);
            let _ = write!(out, " {index})");
        }
        kind => {
            let _ = write!(out, "({}", node_name(kind));
            for child in term.children() {
                out.push(' ');
                write_key(child, numbering.as_deref_mut(), out);
            }
            out.push(')');
        }
    }
}

fn node_name(kind: &TermKind) -> String {
    match kind {
        TermKind::Peek(_, index) => format!("peek{index}"),
        TermKind::Tail(_) => "tl".into(),
        TermKind::Fold(_) => "fold".into(),
        TermKind::Binary(op, ..) => op.symbol().into(),
        TermKind::Neg(_) => "neg".into(),
        TermKind::Cmp(op, ..) => op.symbol().into(),
        TermKind::And(..) => "and".into(),
        TermKind::Or(..) => "or".into(),
        TermKind::Not(_) => "not".into(),
        TermKind::If(..) => "if".into(),
        other => format!("{other:?}"),
    }
}
