//! Table 6 of the paper's appendix: the DQN oracle, NDPS-SMT and NDPS-BOPT on Acrobot-v1 (capped
//! at 200 steps, as the paper runs it), CartPole-v0 and MountainCar-v0; and beyond the paper,
//! two tasks with continuous actions (Pendulum-v1 and MountainCarContinuous-v0, a TD3 oracle
//! and NDPS-BOPT over the continuous-control sketch), and a PROPEL row: lift and project
//! (`pirl_propel`) from the better NDPS program by its search's score, on every task, each
//! projection ending with a tuning of its program on the return (`classic_projection`).
//!
//! The pipeline's directory receives:
//! - `oracles/<ENV>/`: each oracle, as `pirl train-oracle` writes it;
//! - `search/<ENV>-<smt|bayes>/`: each search's record, as `pirl search` writes it;
//! - `propel/<ENV>/`: each loop's rounds, as `pirl propel` writes them;
//! - `programs/<ENV>-<smt|bayes|propel>.pirl`: the programs found, each with its `#!` header,
//!   and `programs/<ENV>-<smt|bayes|propel>-rounded.pirl`, the same with its constants rounded;
//! - `table6.md` and `table6.json`: every program and oracle evaluated over the same seeded
//!   episodes, which neither training nor the searches saw, beside the paper's figures, and the
//!   time each stage took.

use crate::error::{ExperimentError, Result};
use crate::pipeline::{oracle_stages, search_key, OracleStage, Pipeline, Stage};
use crate::propel::PropelStage;
use crate::record::{finished_programs, search_into, write, write_program};
use crate::table::{Document, Listing, Table};
use crate::{budget_name, read_programs, shipped_oracle_config, Programs, EVALUATION_SEED};
use pirl_core::{rollout, ActionSpace, EnvFactory, Policy, ReturnStats};
use pirl_envs::EnvSpec;
use pirl_lang::{Program, ProgramPolicy, Sketch, Style, CLASSIC_SKETCH, CONTROL_SKETCH};
use pirl_ndps::paper::{self, ClassicFitter};
use pirl_ndps::{Runner, SearchConfig, Tuning};
use pirl_neural::{env_spec, Network, NeuralPolicy, OracleConfig};
use pirl_propel::store::LoopIdentity;
use pirl_propel::PropelConfig;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// A run of Table 6: its seed, how many episodes evaluate each row, and the budget.
#[derive(Clone, Debug, PartialEq)]
pub struct Table6 {
    /// The seed of oracle training and of the searches.
    pub seed: u64,
    /// Episodes each program and oracle is evaluated over.
    pub episodes: usize,
    /// A smoke run on tiny budgets (oracles of 3,000 steps, two-iteration searches over a
    /// small sketch), to check the pipeline end to end; its numbers mean nothing.
    pub quick: bool,
}

/// The table's columns, with the paper's rows for each (DRL, NDPS-SMT, NDPS-BOPT) if it has
/// the task.
const TASKS: [(&str, Option<[f64; 3]>); 5] = [
    ("Acrobot-v1", Some([-63.17, -84.16, -127.21])),
    ("CartPole-v0", Some([197.53, 183.15, 143.21])),
    ("MountainCar-v0", Some([-84.73, -108.06, -143.86])),
    ("Pendulum-v1", None),
    ("MountainCarContinuous-v0", None),
];

/// The table's NDPS rows. MaxSMT fits discrete actions only.
const METHODS: [(ClassicFitter, &str); 2] = [
    (ClassicFitter::MaxSmt, "NDPS-SMT"),
    (ClassicFitter::Bayes, "NDPS-BOPT"),
];

/// The table's rows, in order.
const ROWS: [&str; 4] = ["DRL", "NDPS-SMT", "NDPS-BOPT", "PROPEL"];

/// PROPEL's rounds of lift and project, and each lift's environment steps, on the default
/// budget and on the smoke budget.
const PROPEL_BUDGET: (usize, usize) = (2, 10_000);
/// A projection's patience and pool: NDPS's own search gives up after 3 iterations that do not
/// improve its reward and fits pools of 60 templates, but a projection starts from a program
/// that search already chose, so it gives up after one and fits 20 (the smallest changes to the
/// current program), and PROPEL adds little to Table 6 (its five loops took 2:34 one after the
/// other on seed 0, of the table's 12:53 then).
const PROJECTION: (usize, usize) = (1, 20);
const PROPEL_SMOKE_BUDGET: (usize, usize) = (1, 500);

/// The tuning that ends each of PROPEL's projections: the classic tasks' (`CLASSIC_TUNING`), or
/// a few tries on the smoke budget. Imitation of the mixed policy chooses the structure; the
/// tuning climbs its θ on the return, which NDPS's rows, the paper's search, leave as fitted.
fn projection_tuning(quick: bool) -> Option<Tuning> {
    if quick {
        paper::CLASSIC_TUNING.with_evaluations(4)
    } else {
        Some(paper::CLASSIC_TUNING)
    }
}

/// The fitters that can fit `actions`: MaxSMT and Bayesian optimisation for discrete actions,
/// Bayesian optimisation for continuous ones.
fn fitters_for(actions: &ActionSpace) -> &'static [(ClassicFitter, &'static str)] {
    match actions {
        ActionSpace::Discrete { .. } => &METHODS,
        ActionSpace::Continuous(_) => &METHODS[1..],
    }
}

/// Table 6's search with `fitter` for `actions` (on the smoke budget if `quick`): the classic
/// sketch for discrete actions, the continuous-control sketch for continuous ones; and the
/// sketch's text, for stage keys.
pub fn classic_search(
    actions: &ActionSpace,
    fitter: ClassicFitter,
    seed: u64,
    quick: bool,
) -> (SearchConfig, &'static str) {
    let (sketch, text) = match actions {
        ActionSpace::Discrete { .. } => (Sketch::classic(), CLASSIC_SKETCH),
        ActionSpace::Continuous(_) => (Sketch::control(), CONTROL_SKETCH),
    };
    let config = if quick {
        SearchConfig {
            sketch: sketch.with_max_size(16).with_max_ifs(1),
            ..paper::classic_smoke(fitter, seed)
        }
    } else {
        paper::classic(fitter, sketch, seed)
    };
    (config, text)
}

/// PROPEL's projection for `actions` with `fitter`: [`classic_search`] ending with a tuning of
/// the projected program on the return (`projection_tuning`); and the sketch's text.
pub fn classic_projection(
    actions: &ActionSpace,
    fitter: ClassicFitter,
    seed: u64,
    quick: bool,
) -> (SearchConfig, &'static str) {
    let (search, text) = classic_search(actions, fitter, seed, quick);
    let projection = SearchConfig {
        tuning: projection_tuning(quick),
        ..search
    };
    (projection, text)
}

/// The fitter's name in file names.
fn fitter_name(fitter: ClassicFitter) -> &'static str {
    match fitter {
        ClassicFitter::MaxSmt => "smt",
        ClassicFitter::Bayes => "bayes",
    }
}

/// One cell of the table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Cell {
    /// The row: DRL, NDPS-SMT, NDPS-BOPT or PROPEL.
    pub method: &'static str,
    /// The column: the environment.
    pub env: &'static str,
    /// The mean return over the evaluation episodes.
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub mean: f64,
    /// Its standard deviation.
    #[serde(serialize_with = "pirl_core::round_to::one::<4, _>")]
    pub std: f64,
    /// For programs: the mean return of the program with its constants rounded, over the same
    /// episodes.
    #[serde(serialize_with = "pirl_core::round_to::option::<4, _>")]
    pub rounded_mean: Option<f64>,
    /// The paper's figure, if it has the cell.
    pub paper: Option<f64>,
    /// For programs: how many `if`s.
    pub ifs: Option<usize>,
    /// For programs: the program, with its constants rounded (as the table prints it).
    pub program: Option<String>,
    /// For programs: the program as the search answered it.
    pub unrounded: Option<String>,
}

/// What `table6.json` holds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table6Report {
    /// Which table.
    pub table: &'static str,
    /// The run's seed.
    pub seed: u64,
    /// `default` or `quick`.
    pub budget: &'static str,
    /// Episodes per cell.
    pub episodes: usize,
    /// The seed of the evaluation episodes.
    pub evaluation_seed: u64,
    /// Every cell.
    pub cells: Vec<Cell>,
    /// How long each stage took.
    pub stages: Vec<Stage>,
    /// The run's seconds.
    #[serde(serialize_with = "pirl_core::round_to::one::<1, _>")]
    pub seconds: f64,
    /// The report as it reads: the tables rendered to `table6.md`.
    pub document: Document,
}

impl Table6 {
    /// Runs the table's stages in `pipeline` (reusing what an earlier run finished), evaluates
    /// every row, and writes `table6.md` and `table6.json` into its directory.
    pub fn run(&self, pipeline: &mut Pipeline) -> Result<Table6Report> {
        let started = Instant::now();
        let mut tasks = Vec::new();
        for (env, _) in TASKS {
            tasks.push(Task::new(env, self.quick)?);
        }
        // An oracle for each task (the oracles trained side by side), a search per fitter and a
        // loop of PROPEL for each, then the evaluation.
        let searches: usize = tasks.iter().map(|t| fitters_for(&t.actions).len()).sum();
        pipeline.plan(2 * TASKS.len() + searches + 1);
        let stages: Vec<OracleStage> = tasks.iter().map(|task| task.oracle_stage(pipeline)).collect();
        let oracles = oracle_stages(pipeline, &stages, self.seed)?;
        for (task, (oracle, key)) in tasks.iter_mut().zip(oracles) {
            task.trained = Some((env_spec(&task.config)?, oracle, key));
        }
        // Then each task's searches and PROPEL, the tasks side by side (a search fits on every
        // core, but simulates and lifts on fewer).
        let jobs = tasks
            .iter()
            .map(|task| {
                let stages = fitters_for(&task.actions).len() + 1;
                (stages, move |pipeline: &mut Pipeline<'_>| {
                    self.task_stages(pipeline, task)
                })
            })
            .collect();
        let found: Vec<Vec<ProgramRow>> = pipeline.side_by_side(jobs)?;
        let name = format!(
            "evaluate {} oracles and {} programs, {} episodes each",
            tasks.len(),
            found.iter().map(Vec::len).sum::<usize>(),
            self.episodes
        );
        let out = pipeline.out().to_path_buf();
        let cells = pipeline.always(name, || self.evaluate_all(&out, &tasks, &found))?;
        let stages = pipeline.stages().to_vec();
        let seconds = started.elapsed().as_secs_f64();
        let document = self.document(&cells, &stages, seconds);
        let report = Table6Report {
            table: "6",
            seed: self.seed,
            budget: budget_name(self.quick),
            episodes: self.episodes,
            evaluation_seed: EVALUATION_SEED,
            cells,
            stages,
            seconds,
            document,
        };
        write(&out.join("table6.md"), report.document.to_markdown().as_bytes())?;
        write(&out.join("table6.json"), &serde_json::to_vec_pretty(&report)?)?;
        Ok(report)
    }

    /// `task`'s rows of programs: NDPS's with each fitter, one after the other, then PROPEL's
    /// from the better of them.
    fn task_stages(&self, pipeline: &mut Pipeline, task: &Task) -> Result<Vec<ProgramRow>> {
        let mut rows = fitters_for(&task.actions)
            .iter()
            .map(|(fitter, method)| {
                Ok(ProgramRow {
                    method,
                    file: fitter_name(*fitter),
                    programs: self.program(pipeline, task, *fitter)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let programs = self.propel(pipeline, task, &rows)?;
        rows.push(ProgramRow {
            method: "PROPEL",
            file: "propel",
            programs,
        });
        Ok(rows)
    }

    /// The programs NDPS finds with `fitter` imitating `task`'s oracle (reused if an earlier
    /// run with the same oracle and search finished it), also written to `programs/`.
    fn program(&self, pipeline: &mut Pipeline, task: &Task, fitter: ClassicFitter) -> Result<Programs> {
        let (spec, oracle, oracle_key) = task.trained();
        let env = spec.id();
        let (config, sketch_text) = classic_search(&task.actions, fitter, self.seed, self.quick);
        let key = search_key(&config, sketch_text, oracle_key, spec);
        let dir = pipeline
            .out()
            .join("search")
            .join(format!("{env}-{}", fitter_name(fitter)));
        let stage = format!("search {env} {}", fitter_name(fitter));
        let (program, _) = pipeline.stage(
            stage.clone(),
            &dir,
            &key,
            |dir| read_programs(dir).filter(|p| p.program.header.env.as_deref() == Some(env)),
            |dir, observer| {
                let runner = Runner::new(config);
                let found = search_into(&stage, dir, runner, observer, |runner| {
                    runner.run(spec, &mut oracle.clone())
                })?;
                finished_programs(found)
            },
        )?;
        write_programs(pipeline.out(), env, fitter_name(fitter), &program)?;
        Ok(program)
    }

    /// PROPEL on `task` from the best of its NDPS programs `ndps` by the projection's own
    /// score (over the search's reward episodes, never the evaluation's): lifts by the task's
    /// oracle algorithm (a DQN lift goes on training the oracle's Q-network), projections by
    /// the task's first search (NDPS-SMT's for discrete actions).
    fn propel(&self, pipeline: &mut Pipeline, task: &Task, ndps: &[ProgramRow]) -> Result<Programs> {
        let (spec, oracle, oracle_key) = task.trained();
        let env = spec.id();
        let (rounds, lift_steps) = if self.quick {
            PROPEL_SMOKE_BUDGET
        } else {
            PROPEL_BUDGET
        };
        let fitter = fitters_for(&task.actions)[0].0;
        let (search, sketch_text) = classic_projection(&task.actions, fitter, self.seed, self.quick);
        let projection = SearchConfig {
            patience: search.patience.min(PROJECTION.0),
            pool_size: search.pool_size.min(PROJECTION.1),
            ..search
        };
        let mut best: Option<(&Program, f64)> = None;
        for row in ndps {
            let score = projection.score(spec, &row.programs.program)?;
            if best.is_none_or(|(_, top)| score > top) {
                best = Some((&row.programs.program, score));
            }
        }
        let (start, _) = best.expect("every task has an NDPS program");
        let q = match oracle.network() {
            Network::Q(q) => Some(q.clone()),
            Network::Actor(_) => None,
        };
        let programs = PropelStage {
            name: format!("propel {env} (projections by {})", fitter_name(fitter)),
            dir: pipeline.out().join("propel").join(env),
            identity: LoopIdentity::new(env, self.seed),
            projection_key: search_key(&projection, sketch_text, &serde_json::Value::Null, spec),
            config: PropelConfig {
                lift_steps,
                ..PropelConfig::new(task.config.clone(), projection, rounds, self.seed)
            },
            env: Arc::new(spec.clone()),
        }
        .run(pipeline, start, (q, oracle_key))?;
        write_programs(pipeline.out(), env, "propel", &programs)?;
        Ok(programs)
    }

    /// Every cell: each oracle and its programs over the evaluation episodes.
    fn evaluate_all(&self, out: &Path, tasks: &[Task], found: &[Vec<ProgramRow>]) -> Result<Vec<Cell>> {
        let mut cells = Vec::new();
        for (((env, paper), task), rows) in TASKS.into_iter().zip(tasks).zip(found) {
            let (spec, oracle, _) = task.trained();
            let paper_of = |row: usize| paper.map(|figures| figures[row]);
            let stats = evaluate(spec, oracle, self.episodes)?;
            cells.push(Cell {
                method: "DRL",
                env,
                mean: stats.mean,
                std: stats.std,
                rounded_mean: None,
                paper: paper_of(0),
                ifs: None,
                program: None,
                unrounded: None,
            });
            for ProgramRow {
                method,
                file,
                programs: found,
            } in rows
            {
                let probe = spec.make();
                let bind = |program: &Program, suffix: &str| {
                    ProgramPolicy::new(program, probe.observation_space(), probe.action_space()).map_err(
                        |e| {
                            let path = program_path(out, env, file, suffix);
                            ExperimentError::Input(format!("{}: {e}", path.display()))
                        },
                    )
                };
                let stats = evaluate(spec, &bind(&found.program, "")?, self.episodes)?;
                let rounded = evaluate(spec, &bind(&found.rounded, "-rounded")?, self.episodes)?;
                cells.push(Cell {
                    method,
                    env,
                    mean: stats.mean,
                    std: stats.std,
                    rounded_mean: Some(rounded.mean),
                    paper: ROWS[1..3]
                        .iter()
                        .position(|row| row == method)
                        .and_then(|k| paper_of(k + 1)),
                    ifs: Some(found.rounded.outputs.iter().map(|o| o.body.if_count()).sum()),
                    program: Some(found.rounded.to_text(Style::Paper)),
                    unrounded: Some(found.program.to_text(Style::Paper)),
                });
            }
        }
        Ok(cells)
    }

    /// The report as it reads.
    fn document(&self, cells: &[Cell], stages: &[Stage], seconds: f64) -> Document {
        let envs: Vec<&str> = TASKS.iter().map(|(env, _)| *env).collect();
        let mut header = vec![String::new()];
        header.extend(envs.iter().map(|e| e.to_string()));
        let mut table = Table::new(header);
        for method in ROWS {
            let mut row = vec![method.to_string()];
            row.extend(envs.iter().map(|env| {
                let cell = cells.iter().find(|c| c.method == method && c.env == *env);
                cell.map_or("-".into(), |c| match c.paper {
                    Some(paper) => format!("{:.2} ({paper:.2})", c.mean),
                    None => format!("{:.2}", c.mean),
                })
            }));
            table.push(row);
        }
        let programs = cells
            .iter()
            .filter_map(|cell| {
                let (program, ifs, rounded) = (cell.program.as_ref()?, cell.ifs?, cell.rounded_mean?);
                Some(Listing {
                    caption: format!(
                        "{} {}: {:.2} ± {:.2} (constants rounded as printed: {rounded:.2}), {ifs} `if`{}",
                        cell.env,
                        cell.method,
                        cell.mean,
                        cell.std,
                        if ifs == 1 { "" } else { "s" }
                    ),
                    text: program.trim_end().to_string(),
                })
            })
            .collect();
        Document {
            title: format!("Table 6: average reward over {} episodes", self.episodes),
            intro: format!(
                "Ours, with the paper's figure in parentheses where it has one. Episode i is \
                 seeded from {EVALUATION_SEED} and i (`pirl eval --seed {EVALUATION_SEED}` replays \
                 a row), episodes neither training nor search saw; Acrobot-v1 is capped at 200 \
                 steps as in the paper. Pendulum-v1 and MountainCarContinuous-v0 are beyond the \
                 paper: a TD3 oracle, and NDPS-BOPT over the continuous-control sketch (MaxSMT \
                 fits discrete actions only). PROPEL is lift and project from the better NDPS \
                 program by its search's score, {} rounds, each projection ending by tuning its \
                 program's constants on the return ({} tries). Seed {}, {} budgets.",
                if self.quick {
                    PROPEL_SMOKE_BUDGET.0
                } else {
                    PROPEL_BUDGET.0
                },
                projection_tuning(self.quick).map_or(0, |t| t.evaluations),
                self.seed,
                budget_name(self.quick)
            ),
            tables: vec![table],
            programs,
            stages: Table::of_stages(stages, seconds),
        }
    }
}

/// A program row's programs on one task: the row's name, the name its files go by
/// (`programs/<ENV>-<file>.pirl`), and the programs.
struct ProgramRow {
    method: &'static str,
    file: &'static str,
    programs: Programs,
}

/// One column of the table: its oracle's configuration and, once trained, the oracle, its
/// environment and its stage's key.
struct Task {
    config: OracleConfig,
    actions: ActionSpace,
    trained: Option<(EnvSpec, NeuralPolicy, serde_json::Value)>,
}

impl Task {
    /// The task `env`, its oracle's configuration the shipped one (on the smoke budget if
    /// `quick`).
    fn new(env: &str, quick: bool) -> Result<Self> {
        let config = shipped_oracle_config(env, quick)?;
        let actions = env_spec(&config)?.make().action_space().clone();
        Ok(Self {
            config,
            actions,
            trained: None,
        })
    }

    /// The stage of its oracle, which the table trains with the other tasks' side by side
    /// (or reuses, where one trained with the same configuration and seed is there).
    fn oracle_stage(&self, pipeline: &Pipeline) -> OracleStage {
        let env = &self.config.env;
        OracleStage {
            name: format!("oracle {env} ({})", self.config.algo.name()),
            dir: pipeline.out().join("oracles").join(env),
            config: self.config.clone(),
        }
    }

    /// The oracle, its environment and its stage's key.
    fn trained(&self) -> (&EnvSpec, &NeuralPolicy, &serde_json::Value) {
        let (spec, oracle, key) = self.trained.as_ref().expect("the oracles are trained first");
        (spec, oracle, key)
    }
}

/// Writes `programs` to `programs/<env>-<file>.pirl` and its `-rounded` twin.
fn write_programs(out: &Path, env: &str, file: &str, programs: &Programs) -> Result<()> {
    write_program(&program_path(out, env, file, ""), &programs.program)?;
    write_program(&program_path(out, env, file, "-rounded"), &programs.rounded)
}

/// Where a program goes: `file` names its row (`smt`, `bayes`, `propel`), and `suffix` is empty
/// for the answer, `-rounded` for it rounded.
fn program_path(out: &Path, env: &str, file: &str, suffix: &str) -> PathBuf {
    out.join("programs").join(format!("{env}-{file}{suffix}.pirl"))
}

/// Mean return over the evaluation episodes.
fn evaluate<P: Policy + Clone + Send + Sync>(
    spec: &EnvSpec,
    policy: &P,
    episodes: usize,
) -> Result<ReturnStats> {
    let played = rollout(|| spec.make(), policy, episodes, EVALUATION_SEED)?;
    Ok(ReturnStats::of(&played).expect("at least one episode"))
}
