//! The pirl policy language.
//!
//! A policy is a small program over per-sensor **histories** (`h_TrackPos`, or `h4` by index):
//! `peek(h, -1)` (also `hd(h)`) is the latest reading, `tl` drops it, `fold(+, h)` sums the
//! window, arithmetic can be element-wise between a number and a sequence (`(0.44 - h_RPM)`),
//! and `if … then … else …` chooses by comparisons joined with `and`, `or`, `not`. A program with
//! parameters `?0, ?1, …` is a **template**; a **sketch** is a grammar, written as data, whose
//! templates NDPS searches.
//!
//! ```
//! use pirl_lang::{parse_program, Style};
//!
//! let program = parse_program("if (fold(+, h0) - hd(h3)) > 0 then 0 else 1").unwrap();
//! assert!(program.is_discrete());
//! assert_eq!(
//!     program.to_text(Style::Appendix).trim(),
//!     "if fold(+, h0) - hd(h3) > 0.0 then 0 else 1"
//! );
//! ```
//!
//! The pieces: [`parse_program`] and the printer ([`Program::to_text`]) round-trip; the
//! interpreter ([`Expr::eval`]) defines what programs mean; [`CompiledExpr`] evaluates one
//! program, or one template under many θ, over a [`HistoryBatch`] fast; [`ProgramPolicy`] runs a
//! program in an environment; [`Sketch`] parses grammars and enumerates their templates.

#![warn(missing_docs)]

pub mod ast;
mod batch;
pub mod cursor;
mod error;
mod interp;
pub mod lex;
mod parser;
mod policy;
mod print;
mod shape;
mod simplify;
pub mod sketch;
mod term;
mod typer;

pub use ast::{BinOp, CmpOp, Cond, Expr, Header, Output, Program, SensorRef, Seq};
pub use batch::{CompiledExpr, HistoryBatch, Workspace};
pub use error::{ParseError, Pos};
pub use interp::{resolve_sensor, Arithmetic, EvalError, Float64, ReadingSource, Scope};
pub use lex::MAX_PARAMS;
pub use parser::{parse_program, MAX_WINDOW};
pub use policy::{BindError, ProgramPolicy};
pub use print::Style;
pub use shape::Shape;
pub use simplify::{simplify, Fate, Simplified};
pub use sketch::{
    Sketch, Template, TemplateError, CLASSIC_SKETCH, CONTROL_SKETCH, PID_SKETCH, UNRESTRICTED_SKETCH,
};
