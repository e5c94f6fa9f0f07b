//! Table 6 from code, on its smoke budget: the pipeline trains the five oracles, runs the eight
//! searches and PROPEL on each task (the tasks side by side), evaluates every row, and writes `table6.md` and `table6.json` into the directory
//! given (a fresh one under the system's temporary directory by default). Run it again on the
//! same directory and every stage is reused.
//!
//! ```text
//! cargo run --release -p pirl-experiments --example table6_quick [DIR]
//! ```

use pirl_experiments::pipeline::{Observer, Pipeline, Place};
use pirl_experiments::table6::Table6;
use pirl_ndps::Iteration;

/// Prints each stage and search step as it happens.
struct Printer;

impl Observer for Printer {
    fn stage_started(&mut self, stage: &str, place: Place) {
        eprintln!("{place}: {stage}");
    }

    fn iteration(&mut self, stage: &str, step: &Iteration) {
        eprintln!(
            "  {stage}, iteration {}: reward {:.2}",
            step.iteration, step.reward
        );
    }
}

fn main() -> Result<(), pirl_experiments::ExperimentError> {
    let out = std::env::args_os()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join(format!("pirl-table6-{}", std::process::id())));
    let table = Table6 {
        seed: 0,
        episodes: 20,
        quick: true,
    };
    let mut printer = Printer;
    let mut pipeline = Pipeline::new(&out, false, &mut printer);
    let report = table.run(&mut pipeline)?;
    println!("{}", report.document.to_markdown());
    for stage in &report.stages {
        eprintln!(
            "{}: {:.1} s{}",
            stage.stage,
            stage.seconds,
            if stage.reused { ", reused" } else { "" }
        );
    }
    eprintln!("written to {}", out.display());
    Ok(())
}
