//! `pirl verify`: a program's properties proved or refuted, and the tightest bounds of its
//! outputs, by symbolic execution into Z3.
//!
//! Exit code 0 when every goal is proved, 1 when one is refuted or unknown, 2 for bad input.
//! A counterexample's history can be written with `--counterexamples DIR` and replayed with
//! `pirl eval --policy POLICY --history FILE`.

use crate::show::read_source;
use crate::{InputError, Interrupted};
use anyhow::Context;
use pirl_core::EnvFactory;
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, Program};
use pirl_smt::{
    bounds, contradictory, prove, sensors_read, smoothness, Extremum, Outcome, Property, Range, Subject,
    Verdict,
};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// The program file, or `-` for standard input.
    policy: PathBuf,
    /// A property file: `assume …` and `prove …` statements.
    #[arg(long)]
    property: Option<PathBuf>,
    /// Also compute the tightest bounds of each output under the assumptions.
    #[arg(long)]
    bounds: bool,
    /// Also compute the tightest step-to-step change of each output under the assumptions.
    #[arg(long)]
    smoothness: bool,
    /// The environment whose sensors the histories hold (default: the header's `env`, or the
    /// sensors the program and the property name).
    #[arg(long)]
    env: Option<String>,
    /// Seconds the solver may spend on each question.
    #[arg(long, default_value_t = 10.0, value_parser = crate::args::seconds)]
    timeout: f64,
    /// Write each counterexample's history to DIR/line-N.json, for `pirl eval --history`.
    #[arg(long)]
    counterexamples: Option<PathBuf>,
    /// Print the results as JSON.
    #[arg(long)]
    json: bool,
}

/// A history `pirl eval --history` replays: per sensor, its readings oldest first.
#[derive(Serialize, serde::Deserialize)]
pub struct HistoryFile {
    /// The sensors, in channel order.
    pub sensors: Vec<String>,
    /// Per sensor, its readings, oldest first: the window's, and the next step's last.
    pub readings: Vec<Vec<f64>>,
}

#[derive(Serialize)]
struct Report<'a> {
    policy: &'a str,
    property: Option<&'a str>,
    sensors: &'a [String],
    window: usize,
    /// The assumptions contradict each other: every goal holds, vacuously.
    contradictory: bool,
    goals: Vec<GoalReport>,
    bounds: Vec<RangeReport>,
    smoothness: Vec<RangeReport>,
    seconds: f64,
}

#[derive(Serialize)]
struct GoalReport {
    goal: String,
    line: u32,
    result: &'static str,
    seconds: f64,
    reason: Option<String>,
    history: Option<HistoryFile>,
    outputs: Option<Vec<f64>>,
    next_outputs: Option<Vec<f64>>,
    replay_violates: Option<bool>,
}

#[derive(Serialize)]
struct RangeReport {
    quantity: String,
    low: Option<f64>,
    low_attained: bool,
    high: Option<f64>,
    high_attained: bool,
    text: String,
    seconds: f64,
}

/// Raised when a goal is refuted or unknown: exit code 1, after the report.
#[derive(Debug)]
pub struct Unproved;

impl std::fmt::Display for Unproved {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("not every goal was proved")
    }
}

impl std::error::Error for Unproved {}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let started = Instant::now();
    let (name, text) = read_source(&args.policy)?;
    let program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
    let (property_name, property) = match &args.property {
        Some(path) => {
            let (name, text) = read_source(path)?;
            let property = Property::parse(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
            (Some(name), property)
        }
        None => (
            None,
            Property {
                assumptions: Vec::new(),
                goals: Vec::new(),
            },
        ),
    };
    if property.goals.is_empty() && !args.bounds && !args.smoothness {
        return Err(InputError(
            "nothing to do: give a --property with `prove` goals, or --bounds or --smoothness".into(),
        )
        .into());
    }
    let timeout_ms = (args.timeout * 1000.0).min(f64::from(u32::MAX)) as u32;
    let sensors = sensors(args.env.as_deref(), &program, &property, &name)?;
    let window = program.header.window.unwrap_or(pirl_core::DEFAULT_WINDOW);
    let subject = Subject {
        program: &program,
        sensors: &sensors,
        window,
    };
    let located = |e: pirl_smt::VerifyError| -> anyhow::Error {
        let file = match &e {
            pirl_smt::VerifyError::Property(_) => property_name.as_deref().unwrap_or(&name),
            pirl_smt::VerifyError::Program(_) => &name,
            pirl_smt::VerifyError::TooLarge => property_name.as_deref().unwrap_or(&name),
            pirl_smt::VerifyError::Interrupted => return Interrupted.into(),
        };
        InputError(format!("{file}:{e}")).into()
    };
    let verdicts = prove(&subject, &property, timeout_ms).map_err(located)?;
    let ranges = if args.bounds {
        bounds(&subject, &property.assumptions, timeout_ms).map_err(located)?
    } else {
        Vec::new()
    };
    let changes = if args.smoothness {
        smoothness(&subject, &property.assumptions, timeout_ms).map_err(located)?
    } else {
        Vec::new()
    };
    if let Some(dir) = &args.counterexamples {
        save_counterexamples(dir, &sensors, &verdicts)?;
    }
    let contradictory = !property.assumptions.is_empty()
        && contradictory(&subject, &property, timeout_ms).map_err(located)? == Some(true);
    let report = Report {
        contradictory,
        policy: &name,
        property: property_name.as_deref(),
        sensors: &sensors,
        window,
        goals: verdicts.iter().map(|v| goal_report(v, &sensors)).collect(),
        bounds: ranges.iter().map(range_report).collect(),
        smoothness: changes.iter().map(range_report).collect(),
        seconds: started.elapsed().as_secs_f64(),
    };
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_text(&report)?;
    }
    if verdicts.iter().all(|v| v.outcome == Outcome::Proved) {
        Ok(())
    } else {
        Err(Unproved.into())
    }
}

/// The sensors the program and the property read, in the channel order of the environment
/// (`--env`, else the header's) where pirl has it.
fn sensors(
    env: Option<&str>,
    program: &Program,
    property: &Property,
    name: &str,
) -> anyhow::Result<Vec<String>> {
    let channels = match env.or(program.header.env.as_deref()) {
        Some(id) => match EnvSpec::new(id, &EnvOptions::default()) {
            Ok(spec) => Some(spec.make().observation_space().names().to_vec()),
            Err(e) if env.is_some() => return Err(InputError(e.to_string()).into()),
            // A header naming an environment pirl does not have: the names read are the sensors.
            Err(_) => None,
        },
        None => None,
    };
    sensors_read(program, property, channels.as_deref())
        .map_err(|e| InputError(format!("{name}: {e} with --env")).into())
}

fn save_counterexamples(dir: &Path, sensors: &[String], verdicts: &[Verdict]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    for verdict in verdicts {
        if let Outcome::Refuted(c) = &verdict.outcome {
            let file = HistoryFile {
                sensors: sensors.to_vec(),
                readings: c.readings.clone(),
            };
            let path = dir.join(format!("line-{}.json", verdict.pos.line));
            pirl_core::write_atomically(&path, &serde_json::to_vec_pretty(&file)?)
                .with_context(|| format!("writing {}", path.display()))?;
        }
    }
    Ok(())
}

fn goal_report(verdict: &Verdict, sensors: &[String]) -> GoalReport {
    let mut report = GoalReport {
        goal: verdict.goal.clone(),
        line: verdict.pos.line,
        result: "proved",
        seconds: verdict.seconds,
        reason: None,
        history: None,
        outputs: None,
        next_outputs: None,
        replay_violates: None,
    };
    match &verdict.outcome {
        Outcome::Proved => {}
        Outcome::Unknown(reason) => {
            report.result = "unknown";
            report.reason = Some(reason.clone());
        }
        Outcome::Refuted(c) => {
            report.result = "counterexample";
            report.history = Some(HistoryFile {
                sensors: sensors.to_vec(),
                readings: c.readings.clone(),
            });
            report.outputs = Some(c.outputs.clone());
            report.next_outputs = Some(c.next_outputs.clone());
            report.replay_violates = Some(c.replay_violates);
        }
    }
    report
}

fn range_report(range: &Range) -> RangeReport {
    let value = |e: Extremum| match e {
        Extremum::Attained(v) | Extremum::Approached(v) | Extremum::Bound(v) => Some(v),
        Extremum::Unbounded | Extremum::Unknown => None,
    };
    let low = match range.low {
        Extremum::Attained(v) => format!("[{}", decimal(v)),
        Extremum::Approached(v) => format!("({}", decimal(v)),
        Extremum::Bound(v) => format!("[~{}", decimal(v)),
        Extremum::Unbounded => "(-inf".into(),
        Extremum::Unknown => "(unknown".into(),
    };
    let high = match range.high {
        Extremum::Attained(v) => format!("{}]", decimal(v)),
        Extremum::Approached(v) => format!("{})", decimal(v)),
        Extremum::Bound(v) => format!("~{}]", decimal(v)),
        Extremum::Unbounded => "+inf)".into(),
        Extremum::Unknown => "unknown)".into(),
    };
    RangeReport {
        quantity: range.quantity.clone(),
        low: value(range.low),
        low_attained: matches!(range.low, Extremum::Attained(_)),
        high: value(range.high),
        high_attained: matches!(range.high, Extremum::Attained(_)),
        text: format!("{low}, {high}"),
        seconds: range.seconds,
    }
}

/// A value to the precision that tells it apart, without float noise (`101.08`, not
/// `101.07999999999998`).
pub(crate) fn decimal(v: f64) -> String {
    pirl_core::trimmed_decimal(v, 10)
}

fn print_text(report: &Report) -> anyhow::Result<()> {
    let under = report.property.map_or(String::new(), |p| format!(" under {p}"));
    outln!(
        "{}{under} (window {}, sensors {})",
        report.policy,
        report.window,
        report.sensors.join(", ")
    );
    if report.contradictory {
        outln!("  warning: the assumptions contradict each other, so every goal holds vacuously");
    }
    for goal in &report.goals {
        outln!("  prove {}: {} ({:.3} s)", goal.goal, goal.result, goal.seconds);
        if let Some(reason) = &goal.reason {
            outln!("    the solver gave up: {reason}");
        }
        if let (Some(history), Some(outputs), Some(next)) = (&goal.history, &goal.outputs, &goal.next_outputs)
        {
            for (sensor, readings) in history.sensors.iter().zip(&history.readings) {
                let shown: Vec<String> = readings.iter().map(|v| decimal(*v)).collect();
                outln!(
                    "    h_{sensor} = [{}]  (oldest first, the next step's last)",
                    shown.join(", ")
                );
            }
            let shown = |values: &[f64]| values.iter().map(|v| decimal(*v)).collect::<Vec<_>>().join(", ");
            outln!(
                "    outputs now: {}; at the next step: {}",
                shown(outputs),
                shown(next)
            );
            if goal.replay_violates == Some(false) {
                outln!("    (replayed in float64 the goal holds: the violation is within rounding)");
            }
        }
    }
    for (title, ranges) in [("bounds", &report.bounds), ("smoothness", &report.smoothness)] {
        for range in ranges {
            outln!(
                "  {title}: {} in {} ({:.3} s)",
                range.quantity,
                range.text,
                range.seconds
            );
        }
    }
    Ok(())
}
