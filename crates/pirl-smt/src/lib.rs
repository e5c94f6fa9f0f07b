//! Symbolic execution of pirl programs into Z3 terms, MaxSMT fitting of template parameters,
//! verification of programs against property files, and conditions decided over the readings
//! an environment can give ([`decide`]).
//!
//! A template evaluated on a concrete history is a term over its parameters θ alone:
//! [`symbolic`] builds it, with every reading a constant. [`fit_maxsmt`] asks Z3's `Optimize`
//! for the θ that satisfies the most weight of soft constraints "on history h the template
//! gives the oracle's action", as the paper's NDPS-SMT does. Z3's context is per thread, so
//! parallel fits each own their solver.
//!
//! A program over unknown readings is a term over them: [`prove`] checks a [`Property`] file's
//! goals under its assumptions (proved, or refuted by a concrete history replayed through the
//! interpreter, or unknown), and [`bounds`] and [`smoothness`] compute the tightest range of each
//! output, and of its change between steps, with Z3's optimiser.

#![warn(missing_docs)]

mod closure;
mod decide;
mod interrupt;
mod maxsmt;
mod number;
mod optimum;
mod property;
mod sensors;
mod symbolic;
mod verify;

pub use decide::{decide, simplify_in_ranges, Decision, ReadingRanges, DECISION_MARGIN};
pub use interrupt::interrupt;
pub use maxsmt::{fit_maxsmt, MaxSmtError, MaxSmtFit, MaxSmtOptions, Target};
pub use optimum::{supremum, Extremum};
pub use property::{Formula, Index, Property, Relation, Statement, Term};
pub use sensors::{sensors_read, SensorsError};
pub use symbolic::{symbolic, Reals, SolverReadings};
pub use verify::{
    bounds, contradictory, prove, smoothness, Counterexample, Outcome, Range, Subject, Verdict, VerifyError,
};
