//! Programs and properties over the closure of their regions: every comparison non-strict.
//!
//! Z3 4.8's optimiser mis-reports the optimum of an objective bounded by a strict inequality
//! (maximising `x` under `0 <= x < 1` answers 0), and an `if`'s else branch is always such a
//! bound (`not (x >= a)` is `x < a`). Over the closure, where every comparison is non-strict,
//! it is exact, and the supremum there is the supremum of the original region whenever that
//! region is the closure of its interior, as the regions programs and assumptions carve out
//! are. Truth values are kept as a pair (the closure of the condition, the closure of its
//! negation), so that negation never creates a strict comparison, and `if c then a else b` is
//! a fresh value equal to `a` on the closure of `c` and to `b` on the closure of `not c`.

use crate::symbolic::Reals;
use pirl_lang::{Arithmetic, BinOp, CmpOp};
use std::cell::RefCell;
use z3::ast::{Bool, Real};

/// A condition over the closure: where it may hold, and where its negation may.
#[derive(Clone, Debug)]
pub struct Relaxed {
    /// The closure of the condition.
    pub holds: Bool,
    /// The closure of its negation.
    pub fails: Bool,
}

/// Real arithmetic over closures (numbers as in [`Reals`]), collecting the side conditions
/// that define the values of `if`s.
#[derive(Debug, Default)]
pub struct Closure {
    sides: RefCell<Vec<Bool>>,
}

impl Closure {
    /// The side conditions so far: assert them with anything built here.
    pub fn sides(&self) -> Vec<Bool> {
        self.sides.borrow().clone()
    }
}

impl Arithmetic for Closure {
    type Num = Real;
    type Bool = Relaxed;

    fn constant(&self, value: f64) -> Real {
        Reals::default().constant(value)
    }

    fn binary(&self, op: BinOp, a: &Real, b: &Real) -> Real {
        Reals::default().binary(op, a, b)
    }

    fn neg(&self, a: &Real) -> Real {
        Reals::default().neg(a)
    }

    fn compare(&self, op: CmpOp, a: &Real, b: &Real) -> Relaxed {
        let (below, above) = (a.le(b), a.ge(b));
        match op {
            CmpOp::Lt | CmpOp::Le => Relaxed {
                holds: below,
                fails: above,
            },
            CmpOp::Gt | CmpOp::Ge => Relaxed {
                holds: above,
                fails: below,
            },
        }
    }

    fn and(&self, a: Relaxed, b: Relaxed) -> Relaxed {
        Relaxed {
            holds: Bool::and(&[&a.holds, &b.holds]),
            fails: Bool::or(&[&a.fails, &b.fails]),
        }
    }

    fn or(&self, a: Relaxed, b: Relaxed) -> Relaxed {
        Relaxed {
            holds: Bool::or(&[&a.holds, &b.holds]),
            fails: Bool::and(&[&a.fails, &b.fails]),
        }
    }

    fn not(&self, a: Relaxed) -> Relaxed {
        Relaxed {
            holds: a.fails,
            fails: a.holds,
        }
    }

    fn select(&self, c: Relaxed, a: Real, b: Real) -> Real {
        let mut sides = self.sides.borrow_mut();
        let value = Real::new_const(format!("closure_if{}", sides.len()));
        sides.push(Bool::or(&[
            Bool::and(&[c.holds, value.eq(&a)]),
            Bool::and(&[c.fails, value.eq(&b)]),
        ]));
        value
    }
}
