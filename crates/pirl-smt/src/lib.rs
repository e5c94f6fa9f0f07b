//! Symbolic execution of pirl programs into Z3 terms, and MaxSMT fitting of template
//! parameters.
//!
//! A template evaluated on a concrete history is a term over its parameters θ alone:
//! [`symbolic`] builds it, with every reading a constant. [`fit_maxsmt`] asks Z3's `Optimize`
//! for the θ that satisfies the most weight of soft constraints "on history h the template
//! gives the oracle's action", as the paper's NDPS-SMT does. Z3's context is per thread, so
//! parallel fits each own their solver.

#![warn(missing_docs)]

mod maxsmt;
mod number;
mod symbolic;

pub use maxsmt::{fit_maxsmt, MaxSmtError, MaxSmtFit, MaxSmtOptions, Target};
pub use symbolic::{symbolic, SymbolicError};
