//! Table 6 of the paper's appendix: the DQN oracle, NDPS-SMT and NDPS-BOPT on Acrobot-v1 (capped
//! at 200 steps, as the paper runs it), CartPole-v0 and MountainCar-v0.
//!
//! DIR receives:
//! - `oracles/<ENV>/`: each oracle, as `pirl train-oracle` writes it (reused when one trained with
//!   the default configuration and this seed is already there);
//! - `search/<ENV>-<smt|bayes>/`: each search's record, as `pirl search` writes it, and
//!   `summary.json` (reused when its seed matches and the program is there);
//! - `programs/<ENV>-<smt|bayes>.pirl`: the programs found, each with its `#!` header;
//! - `table6.md` and `table6.json`: every program and oracle evaluated over the same seeded
//!   episodes, which neither training nor the searches saw, beside the paper's figures, and the
//!   time each stage took.

use super::{oracle_in, reused_search, save_search, SearchRecord, Stage};
use crate::search::{search_into, FitterArg};
use crate::InputError;
use pirl_core::{rollout, EnvFactory, Policy, ReturnStats};
use pirl_envs::EnvSpec;
use pirl_lang::{Program, ProgramPolicy, Sketch, Style};
use pirl_ndps::{paper, SearchConfig};
use pirl_neural::{env_spec, NeuralPolicy, OracleConfig};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Where the oracles, searches, programs and tables go.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// The seed of oracle training and of the searches.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Episodes each program and oracle is evaluated over.
    #[arg(long, default_value_t = 100, value_parser = crate::args::episodes)]
    episodes: usize,
    /// Redo every stage instead of reusing what an earlier run finished.
    #[arg(long)]
    fresh: bool,
    /// A smoke run on tiny budgets (oracles of 3,000 steps, two-iteration searches over a
    /// small sketch), to check the pipeline end to end; its numbers mean nothing.
    #[arg(long)]
    quick: bool,
}

impl Args {
    fn budget(&self) -> &'static str {
        super::budget(self.quick)
    }

    fn oracle_config(&self, env: &str) -> anyhow::Result<OracleConfig> {
        super::shipped_oracle_config(env, self.quick)
    }

    fn search_config(&self, fitter: FitterArg) -> SearchConfig {
        if self.quick {
            paper::classic_smoke(fitter.into(), self.seed)
        } else {
            paper::classic(fitter.into(), Sketch::classic(), self.seed)
        }
    }
}

/// The table's columns, with the paper's rows for each: DRL, NDPS-SMT, NDPS-BOPT.
const TASKS: [(&str, [f64; 3]); 3] = [
    ("Acrobot-v1", [-63.17, -84.16, -127.21]),
    ("CartPole-v0", [197.53, 183.15, 143.21]),
    ("MountainCar-v0", [-84.73, -108.06, -143.86]),
];

/// The table's rows after the oracle's.
const METHODS: [(FitterArg, &str); 2] = [(FitterArg::Smt, "NDPS-SMT"), (FitterArg::Bayes, "NDPS-BOPT")];

/// Episode `i` of the evaluation is seeded from this and `i`: apart from the seeds training and
/// search draw from, and what `pirl eval --seed` takes to replay a row.
const EVALUATION_SEED: u64 = 12_345;

/// What `search/<ENV>-<fitter>/summary.json` holds: enough to reuse a finished search.
#[derive(Serialize, Deserialize)]
struct SearchSummary {
    env: String,
    fitter: String,
    seed: u64,
    budget: String,
    seconds: f64,
    search_reward: f64,
}

impl SearchRecord for SearchSummary {
    fn seconds(&self) -> f64 {
        self.seconds
    }
}

/// One cell of the table.
#[derive(Serialize)]
struct Cell {
    method: &'static str,
    env: &'static str,
    mean: f64,
    std: f64,
    paper: f64,
    /// For programs: how many `if`s, and the program.
    ifs: Option<usize>,
    program: Option<String>,
}

/// What `table6.json` holds.
#[derive(Serialize)]
struct Report {
    table: &'static str,
    seed: u64,
    budget: &'static str,
    episodes: usize,
    evaluation_seed: u64,
    cells: Vec<Cell>,
    stages: Vec<Stage>,
    seconds: f64,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let _out = crate::lock_out(&args.out)?;
    let started = Instant::now();
    let mut stages = Vec::new();
    let mut oracles = Vec::new();
    for (env, _) in TASKS {
        oracles.push(oracle(&args.out, env, args, &mut stages)?);
    }
    let mut programs = Vec::new();
    for (spec, oracle, reused) in &oracles {
        for (fitter, _) in METHODS {
            // A search of an oracle trained in this run is redone: it imitated another one.
            let reuse = *reused && !args.fresh;
            programs.push(program(
                &args.out,
                spec,
                oracle,
                fitter,
                args,
                reuse,
                &mut stages,
            )?);
        }
    }
    let evaluated = Instant::now();
    let mut cells = Vec::new();
    let mut programs = programs.into_iter();
    for ((env, paper), (spec, oracle, _)) in TASKS.into_iter().zip(&oracles) {
        let stats = evaluate(spec, oracle, args.episodes)?;
        cells.push(Cell {
            method: "DRL",
            env,
            mean: stats.mean,
            std: stats.std,
            paper: paper[0],
            ifs: None,
            program: None,
        });
        for ((fitter, method), paper) in METHODS.into_iter().zip(&paper[1..]) {
            let program = programs.next().expect("one program per task and method");
            let probe = spec.make();
            let policy = ProgramPolicy::new(&program, probe.observation_space(), probe.action_space())
                .map_err(|e| {
                    InputError(format!("{}: {e}", program_path(&args.out, env, fitter).display()))
                })?;
            let stats = evaluate(spec, &policy, args.episodes)?;
            cells.push(Cell {
                method,
                env,
                mean: stats.mean,
                std: stats.std,
                paper: *paper,
                ifs: Some(program.outputs.iter().map(|o| o.body.if_count()).sum()),
                program: Some(program.to_text(Style::Paper)),
            });
        }
    }
    stages.push(Stage {
        stage: format!(
            "evaluate 3 oracles and 6 programs, {} episodes each",
            args.episodes
        ),
        seconds: evaluated.elapsed().as_secs_f64(),
        reused: false,
    });
    let report = Report {
        table: "6",
        seed: args.seed,
        budget: args.budget(),
        episodes: args.episodes,
        evaluation_seed: EVALUATION_SEED,
        cells,
        stages,
        seconds: started.elapsed().as_secs_f64(),
    };
    let markdown = markdown(&report);
    pirl_core::write_atomically(&args.out.join("table6.md"), markdown.as_bytes())?;
    pirl_core::write_atomically(
        &args.out.join("table6.json"),
        &serde_json::to_vec_pretty(&report)?,
    )?;
    outln!("{}", markdown.trim_end());
    Ok(())
}

/// The oracle of `env`: reused from `DIR/oracles/<env>` if it was trained there with the default
/// configuration and this seed, trained otherwise; and whether it was reused.
fn oracle(
    out: &Path,
    env: &str,
    args: &Args,
    stages: &mut Vec<Stage>,
) -> anyhow::Result<(EnvSpec, NeuralPolicy, bool)> {
    let config = args.oracle_config(env)?;
    let dir = out.join("oracles").join(env);
    let name = format!("oracle {env} ({})", config.algo.name());
    let (network, reused) = oracle_in(&dir, &config, args.seed, args.fresh, name, stages)?;
    Ok((env_spec(&config)?, NeuralPolicy::new(network), reused))
}

fn program_path(out: &Path, env: &str, fitter: FitterArg) -> PathBuf {
    out.join("programs").join(format!("{env}-{}.pirl", fitter.name()))
}

/// The program NDPS finds with `fitter`: reused, if `reuse`, when an earlier run with this seed
/// and budget finished it.
fn program(
    out: &Path,
    spec: &EnvSpec,
    oracle: &NeuralPolicy,
    fitter: FitterArg,
    args: &Args,
    reuse: bool,
    stages: &mut Vec<Stage>,
) -> anyhow::Result<Program> {
    let env = spec.id();
    let path = program_path(out, env, fitter);
    let dir = out.join("search").join(format!("{env}-{}", fitter.name()));
    let summary_path = dir.join("summary.json");
    let stage = format!("search {env} {}", fitter.name());
    if reuse {
        let same = |summary: &SearchSummary, program: &Program| {
            summary.seed == args.seed
                && summary.budget == args.budget()
                && program.header.env.as_deref() == Some(env)
        };
        if let Some(program) = reused_search(&summary_path, &path, &stage, stages, same) {
            return Ok(program);
        }
    }
    let started = Instant::now();
    let config = args.search_config(fitter);
    let found = search_into(spec, &mut oracle.clone(), &config, &dir)?;
    let seconds = started.elapsed().as_secs_f64();
    let summary = SearchSummary {
        env: env.to_string(),
        fitter: fitter.name().to_string(),
        seed: args.seed,
        budget: args.budget().to_string(),
        seconds,
        search_reward: found.reward,
    };
    save_search(
        &found.program,
        &path,
        &summary,
        &summary_path,
        stage,
        seconds,
        stages,
    )?;
    Ok(found.program)
}

/// Mean return over the evaluation episodes.
fn evaluate<P: Policy + Clone + Send + Sync>(
    spec: &EnvSpec,
    policy: &P,
    episodes: usize,
) -> anyhow::Result<ReturnStats> {
    let played = rollout(|| spec.make(), policy, episodes, EVALUATION_SEED)?;
    Ok(ReturnStats::of(&played).expect("at least one episode"))
}

fn markdown(report: &Report) -> String {
    let mut md = String::new();
    let envs: Vec<&str> = TASKS.iter().map(|(env, _)| *env).collect();
    let _ = writeln!(
        md,
        "# Table 6: average reward over {} episodes\n",
        report.episodes
    );
    let _ = writeln!(
        md,
        "Ours, with the paper's figure in parentheses. Episode i is seeded from {} and i \
         (`pirl eval --seed {}` replays a row), episodes neither training nor search saw; \
         Acrobot-v1 is capped at 200 steps as in the paper. Seed {}, {} budgets.\n",
        report.evaluation_seed, report.evaluation_seed, report.seed, report.budget
    );
    let _ = writeln!(md, "| | {} |", envs.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(envs.len()));
    for method in ["DRL", "NDPS-SMT", "NDPS-BOPT"] {
        let row: Vec<String> = envs
            .iter()
            .map(|env| {
                let cell = report.cells.iter().find(|c| c.method == method && c.env == *env);
                cell.map_or("-".into(), |c| format!("{:.2} ({:.2})", c.mean, c.paper))
            })
            .collect();
        let _ = writeln!(md, "| {method} | {} |", row.join(" | "));
    }
    let _ = writeln!(md, "\n## Programs\n");
    for cell in &report.cells {
        if let (Some(program), Some(ifs)) = (&cell.program, cell.ifs) {
            let _ = writeln!(
                md,
                "{} {}: {:.2} ± {:.2}, {ifs} `if`{}\n```\n{}\n```\n",
                cell.env,
                cell.method,
                cell.mean,
                cell.std,
                if ifs == 1 { "" } else { "s" },
                program.trim_end()
            );
        }
    }
    let _ = writeln!(md, "## Time per stage\n\n| stage | seconds |\n|---|---|");
    for stage in &report.stages {
        let note = if stage.reused {
            " (reused from an earlier run)"
        } else {
            ""
        };
        let _ = writeln!(md, "| {}{note} | {:.1} |", stage.stage, stage.seconds);
    }
    let _ = writeln!(md, "| total, this run | {:.1} |", report.seconds);
    md
}
