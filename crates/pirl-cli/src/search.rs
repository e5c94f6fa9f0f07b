//! `pirl search`: NDPS from a trained oracle, writing the program and the search's record.
//!
//! DIR receives `program.pirl` (with its `#!` header) and `program.json`, `search.jsonl` (one
//! JSON line per iteration, written as it happens), and `reward.png` and `distance.png` (per
//! iteration).

use crate::plot::{LineChart, Series};
use crate::show::read_source;
use crate::InputError;
use anyhow::Context;
use pirl_lang::{Sketch, Style};
use pirl_ndps::{search, BayesConfig, Fitter, Iteration, MaxSmtOptions, SearchConfig, Weighting};
use pirl_neural::{env_spec, load_oracle, NeuralPolicy};
use std::io::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The environment id (default: the oracle's).
    #[arg(long)]
    env: Option<String>,
    /// The directory of a trained oracle (`pirl train-oracle --out`).
    #[arg(long)]
    oracle: PathBuf,
    /// How template parameters are fitted.
    #[arg(long, value_enum, default_value = "smt")]
    fitter: FitterArg,
    /// The search's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where the program and the record go.
    #[arg(long)]
    out: PathBuf,
    /// A sketch file (default: the classic-control sketch for discrete actions).
    #[arg(long)]
    sketch: Option<PathBuf>,
    /// Iterations at most.
    #[arg(long, default_value_t = 10)]
    iterations: usize,
    /// Episodes each program's reward is averaged over.
    #[arg(long, default_value_t = 50)]
    reward_episodes: usize,
    /// Every template parameter is searched within ±this.
    #[arg(long, default_value_t = 2.0)]
    bound: f64,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum FitterArg {
    Smt,
    Bayes,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let (manifest, network) = load_oracle(&args.oracle).map_err(|e| InputError(e.to_string()))?;
    if let Some(env) = &args.env {
        if *env != manifest.config.env {
            return Err(InputError(format!(
                "the oracle in {} was trained on {}, not {env}",
                args.oracle.display(),
                manifest.config.env
            ))
            .into());
        }
    }
    if !(args.bound > 0.0 && args.bound.is_finite()) {
        return Err(InputError(format!("--bound must be a positive number, not {}", args.bound)).into());
    }
    let spec = env_spec(&manifest.config)?;
    let sketch = match &args.sketch {
        Some(path) => {
            let (name, text) = read_source(path)?;
            Sketch::parse(&text).map_err(|e| InputError(format!("{name}:{e}")))?
        }
        None => Sketch::classic(),
    };
    let fitter = match args.fitter {
        FitterArg::Smt => Fitter::MaxSmt {
            options: MaxSmtOptions {
                rlimit: 500_000,
                ..MaxSmtOptions::default()
            },
            max_histories: 150,
            tolerance: 0.05,
        },
        FitterArg::Bayes => Fitter::Bayes(BayesConfig {
            initial: 8,
            iterations: 30,
            candidates: 1_000,
            seed: 0,
        }),
    };
    let config = SearchConfig {
        sketch,
        window: pirl_core::DEFAULT_WINDOW,
        capacity: 20_000,
        create_episodes: 10,
        update_episodes: 5,
        reward_episodes: args.reward_episodes,
        initial_templates: 200,
        initial_simulated: 10,
        pool_size: 60,
        simulated_per_iteration: 1,
        max_iterations: args.iterations,
        fitter,
        weighting: Weighting::QGap,
        bound: args.bound,
        seed: args.seed,
    };
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let log_path = args.out.join("search.jsonl");
    let mut log =
        std::fs::File::create(&log_path).with_context(|| format!("writing {}", log_path.display()))?;
    let mut failure = None;
    let oracle = NeuralPolicy::new(network);
    let found = search(&spec, &oracle, &config, &mut |step: &Iteration| {
        eprintln!(
            "iteration {}: {} histories, {} candidates, distance {:.1}, reward {:.2}: {}",
            step.iteration, step.histories, step.candidates, step.distance, step.reward, step.program
        );
        let line = serde_json::to_string(step).expect("plain data serialises");
        if let Err(e) = writeln!(log, "{line}").and_then(|()| log.flush()) {
            failure.get_or_insert(e);
        }
    })
    .map_err(|e| InputError(e.to_string()))?;
    if let Some(e) = failure {
        return Err(e).with_context(|| format!("writing {}", log_path.display()));
    }
    let text = found.program.to_text(Style::Paper);
    pirl_core::write_atomically(&args.out.join("program.pirl"), text.as_bytes())?;
    pirl_core::write_atomically(
        &args.out.join("program.json"),
        &serde_json::to_vec_pretty(&found.program)?,
    )?;
    let per_iteration =
        |f: fn(&Iteration) -> f64| found.log.iter().map(|s| (s.iteration as f64, f(s))).collect();
    for (file, label, f) in [
        (
            "reward.png",
            "mean reward",
            (|s: &Iteration| s.reward) as fn(&Iteration) -> f64,
        ),
        ("distance.png", "imitation distance", |s: &Iteration| s.distance),
    ] {
        let title = format!("NDPS on {} ({} seed {})", spec.id(), label, args.seed);
        LineChart {
            title: &title,
            x_label: "iteration",
            y_label: label,
            series: vec![Series {
                label,
                color: [31, 119, 180],
                points: per_iteration(f),
            }],
        }
        .write_png(&args.out.join(file))?;
    }
    outln!(
        "{}: reward {:.2} over {} episodes\n{}",
        spec.id(),
        found.reward,
        config.reward_episodes,
        text.trim_end()
    );
    Ok(())
}
