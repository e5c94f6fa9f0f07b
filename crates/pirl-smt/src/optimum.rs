//! The exact optimum of a real objective, as Z3's optimiser knows it.
//!
//! The safe `z3` API runs `Optimize` but does not say what the optimum is: its model is only a
//! point near it when the optimum is not attained (a strict bound) and arbitrary when there is
//! none (unbounded). Z3 itself reports the optimum as `inf·∞ + value + eps·ε`; this module
//! reads those three coefficients through the C API, which is the only unsafe code of the
//! crate. Z3 4.8 gets the optimum wrong under strict bounds, so callers optimise over closures
//! (see `closure`).

use std::ffi::{CStr, CString};
use z3::ast::{Ast, Bool, Real};
use z3::Context;
use z3_sys::*;

/// The supremum (or infimum) of an objective.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Extremum {
    /// Reached by some point: the objective's maximum (minimum).
    Attained(f64),
    /// Approached but not reached, because a strict comparison bounds it.
    Approached(f64),
    /// A bound no point exceeds, which some come within a billionth of: found by bisection
    /// where the optimiser's own answer did not check out.
    Bound(f64),
    /// No finite bound (none below 10^12).
    Unbounded,
    /// The solver gave up (time limit, or nonlinear arithmetic it cannot optimise).
    Unknown,
}

/// The supremum of `objective` over the points satisfying every one of `constraints`; `None`
/// if no point does. `timeout_ms` bounds the solver's time.
pub fn supremum(constraints: &[Bool], objective: &Real, timeout_ms: u32) -> Option<Extremum> {
    let ctx = objective.get_ctx();
    let z3 = ctx.get_z3_context();
    // SAFETY: every handle comes from `ctx`'s live context; the optimiser and the vector the
    // API returns are reference-counted here and released before returning; strings are copied
    // out before the next call into Z3.
    unsafe {
        // Each object is referenced as soon as it is made: Z3 may reclaim one whose count is
        // still zero at the next call.
        let Some(opt) = Z3_mk_optimize(z3) else {
            return Some(Extremum::Unknown);
        };
        Z3_optimize_inc_ref(z3, opt);
        if let Some(params) = Z3_mk_params(z3) {
            Z3_params_inc_ref(z3, params);
            let key = CString::new("timeout").expect("no NUL");
            if let Some(symbol) = Z3_mk_string_symbol(z3, key.as_ptr()) {
                Z3_params_set_uint(z3, params, symbol, timeout_ms);
            }
            // SIGINT stays the caller's (see `crate::interrupt`).
            let key = CString::new("ctrl_c").expect("no NUL");
            if let Some(symbol) = Z3_mk_string_symbol(z3, key.as_ptr()) {
                Z3_params_set_bool(z3, params, symbol, false);
            }
            Z3_optimize_set_params(z3, opt, params);
            Z3_params_dec_ref(z3, params);
        }
        for constraint in constraints {
            Z3_optimize_assert(z3, opt, constraint.get_z3_ast());
        }
        let index = Z3_optimize_maximize(z3, opt, objective.get_z3_ast());
        let no_assumptions: [Z3_ast; 0] = [];
        let found = match Z3_optimize_check(z3, opt, 0, no_assumptions.as_ptr()) {
            Z3_L_FALSE => None,
            Z3_L_TRUE => Some(read_upper(ctx, opt, index)),
            _ => Some(Extremum::Unknown),
        };
        Z3_optimize_dec_ref(z3, opt);
        found
    }
}

impl Extremum {
    /// The extremum of the negated objective: a supremum of `-f` as an infimum of `f`.
    pub fn negated(self) -> Self {
        match self {
            Extremum::Attained(v) => Extremum::Attained(-v),
            Extremum::Approached(v) => Extremum::Approached(-v),
            Extremum::Bound(v) => Extremum::Bound(-v),
            other => other,
        }
    }
}

/// The optimum `inf·∞ + value + eps·ε` of objective `index`, after a satisfiable check.
///
/// # Safety
/// `opt` must be a live optimiser of `ctx` whose last check was satisfiable.
unsafe fn read_upper(ctx: &Context, opt: Z3_optimize, index: u32) -> Extremum {
    let z3 = ctx.get_z3_context();
    unsafe {
        let Some(vector) = Z3_optimize_get_upper_as_vector(z3, opt, index) else {
            return Extremum::Unknown;
        };
        Z3_ast_vector_inc_ref(z3, vector);
        let coefficient = |i: u32| {
            let ast = Z3_ast_vector_get(z3, vector, i)?;
            let text = Z3_get_numeral_string(z3, ast);
            (!text.is_null())
                .then(|| CStr::from_ptr(text).to_str().ok().and_then(rational))
                .flatten()
        };
        let found = match (coefficient(0), coefficient(1), coefficient(2)) {
            (Some(infinite), _, _) if infinite != 0.0 => Extremum::Unbounded,
            (Some(_), Some(value), Some(eps)) if eps != 0.0 => Extremum::Approached(value),
            (Some(_), Some(value), Some(_)) => Extremum::Attained(value),
            _ => Extremum::Unknown,
        };
        Z3_ast_vector_dec_ref(z3, vector);
        found
    }
}

/// A numeral as Z3 prints it (`-7`, `5303/100`) as the nearest float.
fn rational(text: &str) -> Option<f64> {
    match text.split_once('/') {
        Some((p, q)) => Some(p.trim().parse::<f64>().ok()? / q.trim().parse::<f64>().ok()?),
        None => text.trim().parse().ok(),
    }
}
