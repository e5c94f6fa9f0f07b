//! `pirl race`: a race from a standing start on a TORCS track, driven by the reference driver
//! or by a program, with its lap times and statistics.

use crate::show::read_source;
use crate::InputError;
use anyhow::Context as _;
use pirl_core::{Action, Env, History, Policy};
use pirl_envs::racing::car::Controls;
use pirl_envs::racing::driver::ReferenceDriver;
use pirl_envs::racing::env::{Racing, RacingOptions, CONTROL_HZ};
use pirl_envs::racing::sensors::Readings;
use pirl_lang::{parse_program, BindError, Program, ProgramPolicy};
use pirl_neural::{load_oracle, NeuralPolicy};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The track: a name (`g-track-1`, `aalborg`, …) or a TORCS track file.
    #[arg(long, default_value = "g-track-1")]
    track: String,
    /// Who drives: `reference`, a program file, or a trained oracle's directory.
    #[arg(long, default_value = "reference")]
    driver: String,
    /// Laps to race.
    #[arg(long, default_value_t = 3, value_parser = crate::args::laps)]
    laps: usize,
    /// Give up after this many simulated seconds.
    #[arg(long, default_value_t = 900.0, value_parser = crate::args::seconds)]
    max_seconds: f64,
    /// The seed (sensor faults are the only randomness).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Sensors that fail (read 0) at random steps, comma-separated, as Table 3 blocks
    /// `rpm,trackPos`.
    #[arg(long, value_delimiter = ',', requires = "block_p")]
    block: Vec<String>,
    /// The probability that each blocked sensor fails at a step.
    #[arg(long, requires = "block", value_parser = crate::args::probability)]
    block_p: Option<f64>,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
    /// Also write every step's readings and controls to this CSV file (SCR units).
    #[arg(long)]
    trace: Option<PathBuf>,
}

/// The columns of `--trace`: `time` is seconds from the green light on TORCS's clock (negative
/// in the countdown).
const TRACE_HEADER: &str =
    "step,time,dist_raced,dist_from_start,track_pos,angle,track_9,speed_x,rpm,gear,steer,accel,brake\n";

/// Who chooses each action: the step's readings (SCR units) are there for the reference driver,
/// the history of observations for a program or an oracle.
pub type Driver = Box<dyn FnMut(&Readings, &History) -> Controls>;

/// What a race gives, as `--json` prints it.
#[derive(Serialize)]
pub struct RaceReport {
    /// The track's name.
    pub track: String,
    /// Each completed lap's time (s).
    pub laps: Vec<f64>,
    /// Their mean, if every lap was completed.
    pub avg_lap: Option<f64>,
    /// Mean reward per step.
    pub reward_per_step: f64,
    /// Metres raced.
    pub distance: f64,
    /// Whether the race ended early, and where (metres from the start line).
    pub crashed: bool,
    /// See `crashed`.
    pub crashed_at: Option<f64>,
    /// Population standard deviation of the steering command over the race.
    pub steer_std: f64,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let options = RacingOptions {
        laps: args.laps,
        faults: (args.block.clone(), args.block_p.unwrap_or(0.0)),
        ..RacingOptions::default()
    };
    let mut race = race_with(&args.track, options)?;
    let mut driver = driver(&args.driver, &race)?;
    let mut trace = String::from(TRACE_HEADER);
    let mut step = 0;
    let report = drive(
        &mut race,
        &mut *driver,
        args.seed,
        args.max_seconds,
        &mut |race| {
            if args.trace.is_some() {
                step += 1;
                let (r, c) = (race.readings(), race.controls());
                let time = r.cur_lap_time + race.record().laps.iter().sum::<f64>();
                trace.push_str(&format!(
                    "{step},{time:.3},{:.3},{:.3},{:.5},{:.5},{:.3},{:.3},{:.1},{},{:.5},{:.5},{:.5}\n",
                    r.dist_raced,
                    r.dist_from_start,
                    r.track_pos,
                    r.angle,
                    r.track[9],
                    r.speed[0],
                    r.rpm,
                    r.gear,
                    c.steer,
                    c.accel,
                    c.brake
                ));
            }
        },
    );
    if let Some(path) = &args.trace {
        pirl_core::write_atomically(path, trace.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
    }
    print_report(&report, args.json)
}

/// The race of `laps` on `track` (a name or a file) with the SCR car.
pub fn race_on(track: &str, laps: usize) -> anyhow::Result<Racing> {
    race_with(
        track,
        RacingOptions {
            laps,
            ..RacingOptions::default()
        },
    )
}

/// The race on `track` (a name or a file) with the SCR car and `options`; a track, sensor or
/// fault probability the race refuses is the user's error.
pub fn race_with(track: &str, options: RacingOptions) -> anyhow::Result<Racing> {
    if options.laps == 0 {
        return Err(InputError("--laps must be at least 1".into()).into());
    }
    Ok(pirl_envs::racing::race_on(track, options).map_err(|e| InputError(e.to_string()))?)
}

/// `reference`, a trained oracle's directory, or the program in file `who`, bound to the race's
/// sensors and actions.
pub fn driver(who: &str, race: &Racing) -> anyhow::Result<Driver> {
    if std::path::Path::new(who).is_dir() {
        let (manifest, network) =
            load_oracle(std::path::Path::new(who)).map_err(|e| InputError(e.to_string()))?;
        if manifest.config.env != "Racing-v0" {
            return Err(InputError(format!(
                "the oracle in {who} was trained on {}, not Racing-v0",
                manifest.config.env
            ))
            .into());
        }
        return Ok(oracle_driver(NeuralPolicy::new(network)));
    }
    if who == "reference" {
        let mut reference = ReferenceDriver::new(race.track(), race.car_spec());
        return Ok(Box::new(move |readings: &Readings, _: &History| {
            reference.controls(readings)
        }));
    }
    let (name, text) = read_source(&PathBuf::from(who))?;
    let program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
    program_driver(&program, race).map_err(|e| InputError(format!("{name}: {e}")).into())
}

/// A trained oracle as a driver.
pub fn oracle_driver(mut oracle: NeuralPolicy) -> Driver {
    Box::new(move |_: &Readings, history: &History| as_controls(oracle.act(history)))
}

/// A program as a driver of `race`.
pub fn program_driver(program: &Program, race: &Racing) -> Result<Driver, BindError> {
    let mut policy = ProgramPolicy::new(program, race.observation_space(), race.action_space())?;
    Ok(Box::new(move |_: &Readings, history: &History| {
        as_controls(policy.act(history))
    }))
}

fn as_controls(action: Action) -> Controls {
    match action {
        Action::Continuous(values) => Controls::from_action(&values).unwrap_or_default(),
        Action::Discrete(_) => Controls::default(),
    }
}

pub fn print_report(report: &RaceReport, json: bool) -> anyhow::Result<()> {
    if json {
        outln!("{}", serde_json::to_string(&report)?);
    } else {
        let laps: Vec<String> = report.laps.iter().map(|t| format!("{t:.2}")).collect();
        outln!("{}: laps {} s", report.track, laps.join(", "));
        match report.avg_lap {
            Some(avg) => outln!("  average lap {avg:.2} s"),
            None => outln!("  the race was not finished"),
        }
        outln!(
            "  reward per step {:.2}, {:.0} m raced, steering std {:.4}",
            report.reward_per_step,
            report.distance,
            report.steer_std
        );
        if let Some(at) = report.crashed_at {
            outln!("  crashed {at:.0} m from the start line");
        }
    }
    Ok(())
}

/// Runs a race to its end with `driver` choosing each action; `watch` sees the race after every
/// step.
pub fn drive(
    race: &mut Racing,
    driver: &mut dyn FnMut(&Readings, &History) -> Controls,
    seed: u64,
    max_seconds: f64,
    watch: &mut dyn FnMut(&Racing),
) -> RaceReport {
    let mut observation = vec![0.0; race.observation_space().dim()];
    race.reset(Some(seed), &mut observation);
    let mut history = History::new(observation.len(), pirl_core::DEFAULT_WINDOW);
    history.reset(&observation);
    let mut tally = Tally::default();
    // The time cap counts the steps after the green light, as TORCS's does.
    let max_steps = (max_seconds * CONTROL_HZ) as usize + race.countdown_steps();
    for _ in 0..max_steps {
        let controls = driver(race.readings(), &history);
        let Ok(step) = race.drive(&controls, &mut observation) else {
            break;
        };
        if race.record().steps > 0 {
            tally.step(controls.steer, step.reward);
        }
        history.push(&observation);
        watch(race);
        if step.done() {
            break;
        }
    }
    let record = race.record();
    tally.report(
        &race.track().name,
        &record.laps,
        race.options().laps,
        record.distance,
        record.crashed_at,
    )
}

/// A race's statistics as its steps go by, wherever they are driven.
#[derive(Default)]
pub struct Tally {
    reward: f64,
    steers: Vec<f64>,
}

impl Tally {
    /// One step, driven with `steer`, that earned `reward`.
    pub fn step(&mut self, steer: f64, reward: f64) {
        self.steers.push(steer);
        self.reward += reward;
    }

    /// The steps counted so far.
    pub fn steps(&self) -> usize {
        self.steers.len()
    }

    /// The report of a race on `track` that completed `laps` of the `wanted`.
    pub fn report(
        &self,
        track: &str,
        laps: &[f64],
        wanted: usize,
        distance: f64,
        crashed_at: Option<f64>,
    ) -> RaceReport {
        let n = self.steers.len().max(1) as f64;
        let mean = self.steers.iter().sum::<f64>() / n;
        let variance = self.steers.iter().map(|s| (s - mean).powi(2)).sum::<f64>() / n;
        RaceReport {
            track: track.to_string(),
            laps: laps.to_vec(),
            avg_lap: (laps.len() >= wanted).then(|| laps.iter().sum::<f64>() / laps.len() as f64),
            reward_per_step: self.reward / n,
            distance,
            crashed: crashed_at.is_some(),
            crashed_at,
            steer_std: variance.sqrt(),
        }
    }
}
