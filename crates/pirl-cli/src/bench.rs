//! `pirl bench`: throughput of the hot paths, measured on this machine, one core.

use anyhow::Context;
use pirl_core::{rollout, Env, EnvFactory, History, SplitMix64};
use pirl_envs::{make, EnvOptions, EnvSpec, ENV_IDS};
use pirl_lang::{parse_program, CompiledExpr, HistoryBatch, ProgramPolicy, Scope, Workspace};
use pirl_neural::{train_oracle, OracleConfig, Progress, RunOptions, TrainingOutcome};
use std::time::{Duration, Instant};

#[derive(clap::Args)]
pub struct Args {
    /// How many histories the batch evaluator runs over.
    #[arg(long, default_value_t = 100_000, value_parser = crate::args::count)]
    histories: usize,
    /// Seconds to spend on each measurement.
    #[arg(long, default_value_t = 1.0, value_parser = crate::args::seconds)]
    seconds: f64,
    /// Also train every default oracle (seed 0) on one core and report the wall-clock time.
    #[arg(long)]
    oracles: bool,
    /// Print the measurements as JSON: `{"groups": [{"title", "measurements": [{"name",
    /// "value", "unit"}]}]}`.
    #[arg(long)]
    json: bool,
}

/// Where the measurements go: lines of text as they are made, or one JSON document at the end.
struct Report {
    json: bool,
    groups: Vec<Group>,
}

/// Measurements of one hot path.
#[derive(serde::Serialize)]
struct Group {
    title: String,
    measurements: Vec<Measurement>,
}

/// One number measured.
#[derive(serde::Serialize)]
struct Measurement {
    name: String,
    value: f64,
    unit: &'static str,
}

impl Report {
    /// Starts the measurements of one hot path.
    fn group(&mut self, title: &str) -> anyhow::Result<()> {
        if !self.json {
            outln!("{title}:");
        }
        self.groups.push(Group {
            title: title.to_string(),
            measurements: Vec::new(),
        });
        Ok(())
    }

    /// A line of the text report (not in JSON, which has the [`Report::value`]s).
    fn line(&self, text: &str) -> anyhow::Result<()> {
        if !self.json {
            outln!("  {text}");
        }
        Ok(())
    }

    /// A number of the current group, for JSON (its text is in a [`Report::line`]).
    fn value(&mut self, name: impl Into<String>, value: f64, unit: &'static str) {
        let group = self.groups.last_mut().expect("a group is started first");
        group.measurements.push(Measurement {
            name: name.into(),
            // Four significant digits: what a timing on a shared machine can claim.
            value: format!("{value:.3e}").parse().unwrap_or(value),
            unit,
        });
    }

    /// Prints the JSON document, when that is what was asked for.
    fn finish(&self) -> anyhow::Result<()> {
        if self.json {
            outln!("{}", serde_json::json!({ "groups": self.groups }));
        }
        Ok(())
    }
}

/// The PID template of the paper's sketch, on TrackPos.
const PID_TEMPLATE: &str = "?0 * peek((?1 - h_TrackPos), -1) + ?2 * fold(+, (?1 - h_TrackPos)) \
     + ?3 * (peek(h_TrackPos, -2) - peek(h_TrackPos, -1))";

/// The PID sketch's conditional form, with two controllers.
const PID_IF_TEMPLATE: &str = "if (?0 + ?1 * peek(h_TrackPos, -1) > 0) and (?2 + ?3 * peek(h_TrackPos, -1) > 0) \
     then ?4 * peek((?5 - h_RPM), -1) + ?6 * fold(+, (?5 - h_RPM)) + ?7 * (peek(h_RPM, -2) - peek(h_RPM, -1)) \
     else ?8 * peek((?9 - h_RPM), -1) + ?10 * fold(+, (?9 - h_RPM)) + ?11 * (peek(h_RPM, -2) - peek(h_RPM, -1))";

pub fn run(args: &Args) -> anyhow::Result<()> {
    let budget = Duration::from_secs_f64(args.seconds.max(0.01));
    let mut report = Report {
        json: args.json,
        groups: Vec::new(),
    };
    environments(&mut report, budget)?;
    program_episodes(&mut report, budget)?;
    evaluator(&mut report, args, budget)?;
    bayesian_optimisation(&mut report, budget)?;
    verification(&mut report, budget)?;
    racing(&mut report, budget)?;
    scr_loopback(&mut report)?;
    if args.oracles {
        oracles(&mut report)?;
    }
    report.finish()
}

/// Wall-clock time to train each default oracle configuration from seed 0, on one core.
fn oracles(report: &mut Report) -> anyhow::Result<()> {
    let one_core = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    report.group("oracle training, default configurations, seed 0, one core")?;
    for env in [
        "CartPole-v0",
        "Acrobot-v1",
        "MountainCar-v0",
        "MountainCarContinuous-v0",
        "Pendulum-v1",
    ] {
        let config = OracleConfig::default_for(env)?;
        let dir = std::env::temp_dir().join(format!("pirl-bench-oracle-{}-{env}", std::process::id()));
        let started = Instant::now();
        let outcome = one_core.install(|| {
            let mut go_on = |_: &Progress| true;
            let options = RunOptions {
                dir: &dir,
                checkpoint_every: usize::MAX,
                final_episodes: 100,
                progress: &mut go_on,
            };
            train_oracle(&config, 0, options)
        })?;
        let seconds = started.elapsed().as_secs_f64();
        std::fs::remove_dir_all(&dir).ok();
        if let TrainingOutcome::Trained(trained) = outcome {
            report.line(&format!(
                "{env:<16} {} {:>7} steps {seconds:>7.1} s  greedy 100 episodes {:.2} ± {:.2}",
                config.algo.name(),
                trained.steps,
                trained.evaluation.mean,
                trained.evaluation.std
            ))?;
            report.value(format!("{env} training"), seconds, "s");
            report.value(format!("{env} greedy return"), trained.evaluation.mean, "return");
        }
    }
    Ok(())
}

/// The appendix's CartPole program (Figure 9).
const CARTPOLE_PROGRAM: &str = "if (fold(+, h0) - hd(h3)) > 0 then 0 else 1";

/// Episodes per second of a program policy, as `pirl eval` plays them, on one thread.
fn program_episodes(report: &mut Report, budget: Duration) -> anyhow::Result<()> {
    let spec = EnvSpec::new("CartPole-v0", &EnvOptions::default())?;
    let probe = spec.make();
    let program = parse_program(CARTPOLE_PROGRAM).context("parsing the benchmark program")?;
    let policy = ProgramPolicy::new(&program, probe.observation_space(), probe.action_space())?;
    let one_core = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let episodes = 1000;
    let mut steps = 0;
    let per_batch = best_time(budget, || {
        let played = one_core
            .install(|| rollout(|| spec.make(), &policy, episodes, 0))
            .expect("valid program");
        steps = played.iter().map(|e| e.length).sum::<usize>();
    });
    report.group("pirl eval, appendix CartPole program on CartPole-v0, one core")?;
    report.line(&format!(
        "{:>12.3e} episodes/s  {:>12.3e} steps/s  (100 episodes in {:.3} ms)",
        episodes as f64 / per_batch,
        steps as f64 / per_batch,
        per_batch * 100.0 / episodes as f64 * 1e3
    ))?;
    report.value("episodes", episodes as f64 / per_batch, "per s");
    report.value("steps", steps as f64 / per_batch, "per s");
    Ok(())
}

/// Steps per second of each registered environment with uniformly random actions.
fn environments(report: &mut Report, budget: Duration) -> anyhow::Result<()> {
    report.group("environments, random actions, one core")?;
    for (id, _) in ENV_IDS {
        let mut env = make(id, &EnvOptions::default())?;
        let mut observation = vec![0.0; env.observation_space().dim()];
        let mut rng = SplitMix64::new(1);
        let space = env.action_space().clone();
        let mut draw = move || space.sample(&mut rng);
        env.reset(Some(0), &mut observation);
        let started = Instant::now();
        let mut steps = 0u64;
        while started.elapsed() < budget {
            for _ in 0..4096 {
                if env.step(&draw(), &mut observation)?.done() {
                    env.reset(None, &mut observation);
                }
            }
            steps += 4096;
        }
        let rate = steps as f64 / started.elapsed().as_secs_f64();
        report.line(&format!("{id:<16} {rate:>12.3e} steps/s"))?;
        report.value(*id, rate, "steps per s");
    }
    Ok(())
}

/// Node-evaluations per second of the batch evaluator and of the interpreter.
fn evaluator(report: &mut Report, args: &Args, budget: Duration) -> anyhow::Result<()> {
    let sensors = vec!["TrackPos".to_string(), "RPM".to_string()];
    let window = 5;
    let histories = random_histories(args.histories, sensors.len(), window);
    let batch = HistoryBatch::from_histories(sensors.len(), window, &histories);
    report.group(&format!(
        "batch evaluator, {} histories, one core",
        args.histories
    ))?;
    for (name, text) in [
        ("PID template", PID_TEMPLATE),
        ("PID template with if", PID_IF_TEMPLATE),
    ] {
        let program = parse_program(text).context("parsing a built-in benchmark template")?;
        let expr = &program.outputs[0].body;
        let compiled = CompiledExpr::new(expr, &sensors, window)?;
        let mut workspace = Workspace::new();
        let mut out = vec![0.0; batch.len()];
        let mut theta = vec![0.5; compiled.params()];
        let per_call = best_time(budget, || {
            theta[0] += 1e-3;
            compiled.eval(&batch, &theta, &mut workspace, &mut out);
        });
        let rate = (compiled.nodes() * batch.len()) as f64 / per_call;
        report.line(&format!(
            "{name:<22} {:>3} nodes  {:>8.3} ms/call  {:>8.2e} node-evaluations/s",
            compiled.nodes(),
            per_call * 1e3,
            rate
        ))?;
        report.value(format!("{name}, batch evaluator"), rate, "node-evaluations per s");
        let sample = &histories[..histories.len().min(10_000)];
        let per_history = best_time(budget, || {
            for history in sample {
                let scope = Scope {
                    history,
                    sensor_names: &sensors,
                    params: &theta,
                };
                std::hint::black_box(expr.eval(&scope).ok());
            }
        }) / sample.len() as f64;
        report.line(&format!(
            "{:<22}            {:>8.3} ms/call  {:>8.2e} node-evaluations/s (reference interpreter)",
            "",
            per_history * batch.len() as f64 * 1e3,
            compiled.nodes() as f64 / per_history
        ))?;
        report.value(
            format!("{name}, interpreter"),
            compiled.nodes() as f64 / per_history,
            "node-evaluations per s",
        );
    }
    Ok(())
}

/// Milliseconds per Bayesian minimisation of a cheap function on the default budget (8 design
/// points, then 40 by expected improvement over 2,000 candidates each): the surrogate's own
/// cost, which every template fit of NDPS-BOPT and of the racing searches pays.
fn bayesian_optimisation(report: &mut Report, budget: Duration) -> anyhow::Result<()> {
    report.group("Bayesian optimisation, default budget, one core")?;
    for dimensions in [2, 5] {
        let low = vec![-1.0; dimensions];
        let high = vec![1.0; dimensions];
        let start = vec![0.5; dimensions];
        let bowl = |x: &[f64]| {
            x.iter()
                .enumerate()
                .map(|(i, v)| (v - 0.1 * i as f64).powi(2))
                .sum::<f64>()
        };
        let per_call = best_time(budget, || {
            std::hint::black_box(pirl_ndps::minimize(
                bowl,
                &low,
                &high,
                &start,
                &pirl_ndps::BayesConfig::default(),
            ));
        });
        report.line(&format!(
            "{dimensions} parameters            {:>8.1} ms per minimisation",
            per_call * 1e3
        ))?;
        report.value(
            format!("{dimensions} parameters"),
            per_call * 1e3,
            "ms per minimisation",
        );
    }
    Ok(())
}

/// Control steps per second of `Racing-v0` on CG Speedway number 1 with the 29 paper sensors,
/// replaying the reference driver's actions over its first lap (the driver's own time apart).
fn racing(report: &mut Report, budget: Duration) -> anyhow::Result<()> {
    use pirl_envs::racing::{driver::ReferenceDriver, env, find_track, scr_car_spec};
    let track = std::sync::Arc::new(
        find_track("g-track-1")
            .context("the shipped CG Speedway")?
            .load()?,
    );
    let car = std::sync::Arc::new(scr_car_spec()?);
    let options = env::RacingOptions {
        laps: 1,
        ..env::RacingOptions::default()
    };
    let mut race = env::Racing::new(track, car, options)?;
    let mut observation = vec![0.0; race.observation_space().dim()];
    race.reset(Some(0), &mut observation);
    let mut driver = ReferenceDriver::new(race.track(), race.car_spec());
    let mut actions = Vec::new();
    loop {
        let controls = driver.controls(race.readings());
        let done = race.step_controls(&controls, &mut observation)?.done();
        actions.push(controls);
        if done {
            break;
        }
    }
    let per_lap = best_time(budget, || {
        race.reset(Some(0), &mut observation);
        for controls in &actions {
            std::hint::black_box(race.step_controls(controls, &mut observation).ok());
        }
    });
    let rate = actions.len() as f64 / per_lap;
    report.group("racing, Racing-v0 on CG Speedway number 1, 29 sensors, one core")?;
    report.line(&format!(
        "{rate:>12.3e} control steps/s  ({:.0}x real time; a lap of {} steps in {:.1} ms)",
        rate / env::CONTROL_HZ,
        actions.len(),
        per_lap * 1e3
    ))?;
    report.value("control steps", rate, "per s");
    Ok(())
}

/// Steps per second through the SCR protocol on the loopback: a server thread serving a lap of
/// CG Speedway number 1 to a client driving it with the reference driver, both in this process.
fn scr_loopback(report: &mut Report) -> anyhow::Result<()> {
    use pirl_envs::racing::{driver::ReferenceDriver, env::RacingOptions, race_on};
    use pirl_scr::{client::Client, codec, server};
    let options = RacingOptions {
        laps: 1,
        ..RacingOptions::default()
    };
    let race = race_on("g-track-1", options.clone())?;
    let mut driver = ReferenceDriver::new(race.track(), race.car_spec());
    let serving = server::ServerOptions {
        timeout: Duration::from_secs(5),
        ..server::ServerOptions::default()
    };
    let mut server = server::Server::bind("127.0.0.1:0", race, serving)?;
    let address = server.local_addr()?.to_string();
    let served = std::thread::spawn(move || server.serve(&|| false, &mut |_| {}));
    let never = || false;
    let mut client = Client::new(&address, "SCR", options.track_angles)?;
    client.handshake(Duration::from_secs(5), &never)?;
    let started = Instant::now();
    while let codec::ServerMessage::Sensors(readings) = client.next(&never)? {
        let c = driver.controls(&readings);
        client.send(&codec::ScrAction::driving(&c, c.gear.unwrap_or(1)))?;
    }
    let seconds = started.elapsed().as_secs_f64();
    let served = served
        .join()
        .map_err(|_| anyhow::anyhow!("the server thread panicked"))??;
    let rate = served.steps as f64 / seconds;
    report.group("SCR protocol on the loopback, a lap of CG Speedway number 1, reference driver")?;
    report.line(&format!(
        "{rate:>12.3e} steps/s  ({:.0}x real time; {} steps in {:.1} ms, {} on the last action)",
        rate / pirl_envs::racing::env::CONTROL_HZ,
        served.steps,
        seconds * 1e3,
        served.timeouts
    ))?;
    report.value("steps", rate, "per s");
    Ok(())
}

/// The paper's Aalborg program and its three properties, as shipped in `examples/`.
const AALBORG: &str = include_str!("../../../examples/policies/aalborg.pirl");
const PROPERTIES: [(&str, &str); 3] = [
    ("bounds", include_str!("../../../examples/properties/bounds.prop")),
    (
        "accel-smoothness",
        include_str!("../../../examples/properties/accel-smoothness.prop"),
    ),
    (
        "steer-smoothness",
        include_str!("../../../examples/properties/steer-smoothness.prop"),
    ),
];

/// Seconds per `pirl verify` question on the paper's Aalborg program: each property's goals,
/// and the tightest bounds or changes under its assumptions.
fn verification(report: &mut Report, budget: Duration) -> anyhow::Result<()> {
    let program = parse_program(AALBORG).context("parsing the shipped Aalborg program")?;
    let sensors = vec!["TrackPos".to_string(), "RPM".to_string()];
    let subject = pirl_smt::Subject {
        program: &program,
        sensors: &sensors,
        window: 5,
    };
    report.group("verification, the paper's Aalborg program (steer and accel), one core")?;
    for (name, text) in PROPERTIES {
        let property = pirl_smt::Property::parse(text).context("parsing a shipped property")?;
        let goals = best_time(budget, || {
            std::hint::black_box(pirl_smt::prove(&subject, &property, 10_000).ok());
        });
        let ranges = best_time(budget, || {
            let ranges = if name == "bounds" {
                pirl_smt::bounds(&subject, &property.assumptions, 10_000)
            } else {
                pirl_smt::smoothness(&subject, &property.assumptions, 10_000)
            };
            std::hint::black_box(ranges.ok());
        });
        let tightest = if name == "bounds" { "bounds" } else { "changes" };
        report.line(&format!(
            "{name:<18} goals {:>8.1} ms   tightest {tightest:<10} {:>8.1} ms",
            goals * 1e3,
            ranges * 1e3
        ))?;
        report.value(format!("{name} goals"), goals * 1e3, "ms");
        report.value(format!("{name} tightest {tightest}"), ranges * 1e3, "ms");
    }
    Ok(())
}

fn random_histories(n: usize, sensors: usize, window: usize) -> Vec<History> {
    let mut rng = SplitMix64::new(0x5eed);
    let mut observation = vec![0.0; sensors];
    (0..n)
        .map(|_| {
            let mut history = History::new(sensors, window);
            observation
                .iter_mut()
                .for_each(|v| *v = rng.next_f64() * 2.0 - 1.0);
            history.reset(&observation);
            for _ in 1..window {
                observation
                    .iter_mut()
                    .for_each(|v| *v = rng.next_f64() * 2.0 - 1.0);
                history.push(&observation);
            }
            history
        })
        .collect()
}

/// The fastest of repeated runs of `f` within `budget`, in seconds.
fn best_time(budget: Duration, mut f: impl FnMut()) -> f64 {
    let started = Instant::now();
    let mut best = f64::INFINITY;
    while started.elapsed() < budget || best.is_infinite() {
        let t = Instant::now();
        f();
        best = best.min(t.elapsed().as_secs_f64());
    }
    best
}
