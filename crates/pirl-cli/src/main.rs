//! `pirl`: programmatically interpretable reinforcement learning from the command line.

/// `println!` that returns the write's error instead of panicking, so that a closed pipe
/// (`pirl bench | head`) ends the output quietly.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout(), $($arg)*)?
    }};
}

mod args;
mod bench;
mod eval;
mod fidelity;
mod interrupt;
mod list;
mod progress;
mod propel;
mod race;
mod render;
mod reproduce;
mod scr;
mod search;
mod show;
mod train;
mod verify;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "pirl",
    version,
    about = "Programmatically interpretable reinforcement learning"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Parse a policy program and print it in canonical form (or as JSON).
    Show(show::Args),
    /// Run a program for seeded episodes of an environment and report its return.
    Eval(eval::Args),
    /// Train a neural oracle (dueling double DQN, DDPG or TD3) on an environment.
    TrainOracle(train::Args),
    /// Search for a program that imitates a trained oracle (NDPS).
    Search(search::Args),
    /// Improve a program by lift and project (PROPEL): a neural residual on it, projected back.
    Propel(propel::Args),
    /// Re-run one of the paper's tables and print our numbers beside the paper's.
    Reproduce(reproduce::Args),
    /// Race on a TORCS track with the reference driver or a program, and report lap times.
    Race(race::Args),
    /// Draw a track, and a race driven on it coloured by speed, as SVG.
    Render(render::Args),
    /// Serve the racing simulator to SCR clients over UDP, as a patched TORCS does.
    ScrServer(scr::ServerArgs),
    /// Drive an SCR server with the reference driver, a program or an oracle.
    Drive(scr::DriveArgs),
    /// Prove properties of a program, or refute them with a concrete history; bound its outputs.
    Verify(verify::Args),
    /// Measure the speed of pirl's hot paths on this machine.
    Bench(bench::Args),
    /// Compare the racing simulator with recordings of real TORCS, recording by recording.
    Fidelity(fidelity::Args),
    /// List the environments pirl makes.
    Envs(list::EnvsArgs),
    /// List an environment's observation channels, with their ranges and meanings.
    Sensors(list::SensorsArgs),
    /// List the tracks pirl ships.
    Tracks(list::TracksArgs),
}

/// An error the user caused with their input: reported as is, with exit code 2.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// Takes `dir` for this run (see `pirl_core::lock_dir`): another run writing into it is the
/// user's to fix, with another `--out`.
pub fn lock_out(dir: &std::path::Path) -> anyhow::Result<pirl_core::DirLock> {
    use anyhow::Context as _;
    match pirl_core::lock_dir(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
            Err(InputError(format!("{e}: give this run another --out, or wait for that one")).into())
        }
        locked => locked.with_context(|| format!("taking {} for this run", dir.display())),
    }
}

/// A library's experiment error as the command line reports it: the user's input (exit code
/// 2), a stop (130), or a failure with its causes.
pub fn experiment_error(error: pirl_experiments::ExperimentError) -> anyhow::Error {
    use pirl_experiments::ExperimentError as E;
    use pirl_neural::{CheckpointError, TrainError};
    match error {
        E::Input(message) => InputError(message).into(),
        E::Interrupted | E::Search(pirl_ndps::SearchError::Stopped { .. }) => Interrupted.into(),
        // A search the oracle or sketch cannot drive, or a checkpoint that does not read back
        // (damaged, or not pirl's), is the user's to fix.
        E::Search(e) => InputError(e.to_string()).into(),
        E::Train(TrainError::Checkpoint(
            e @ (CheckpointError::Manifest { .. } | CheckpointError::Tensors { .. }),
        )) => InputError(e.to_string()).into(),
        e => e.into(),
    }
}

/// The user stopped a long run (Ctrl-C) after it saved what it had: exit code 130, as for SIGINT.
#[derive(Debug)]
pub struct Interrupted;

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("interrupted")
    }
}

impl std::error::Error for Interrupted {}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(error) = interrupt::install() {
        eprintln!("error: {error:#}");
        return ExitCode::FAILURE;
    }
    let result = match cli.command {
        Command::Show(args) => show::run(&args),
        Command::Eval(args) => eval::run(&args),
        Command::TrainOracle(args) => train::run(&args),
        Command::Search(args) => search::run(&args),
        Command::Propel(args) => propel::run(&args),
        Command::Reproduce(args) => reproduce::run(&args),
        Command::Race(args) => race::run(&args),
        Command::Render(args) => render::run(&args),
        Command::ScrServer(args) => scr::run_server(&args),
        Command::Drive(args) => scr::run_drive(&args),
        Command::Verify(args) => verify::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Fidelity(args) => fidelity::run(&args),
        Command::Envs(args) => list::envs(&args),
        Command::Sensors(args) => list::sensors(&args),
        Command::Tracks(args) => list::tracks(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) if is_closed_pipe(&error) => ExitCode::SUCCESS,
        Err(error) if error.is::<Interrupted>() || interrupt::requested() => {
            ExitCode::from(interrupt::EXIT_CODE as u8)
        }
        Err(error) if error.is::<verify::Unproved>() => ExitCode::FAILURE,
        Err(error) => match error.downcast_ref::<InputError>() {
            Some(input) => {
                eprintln!("{input}");
                ExitCode::from(2)
            }
            None => {
                eprintln!("error: {}", chain(&error));
                ExitCode::FAILURE
            }
        },
    }
}

/// The error and its causes, `: `-separated, each said once: a library error that names its
/// cause in its own message (`{path}: {source}`) is not followed by that cause again.
fn chain(error: &anyhow::Error) -> String {
    let mut message = String::new();
    for cause in error.chain() {
        let text = cause.to_string();
        if !message.ends_with(&text) {
            if !message.is_empty() {
                message.push_str(": ");
            }
            message.push_str(&text);
        }
    }
    message
}

/// Whether the error is the reader of our output having gone away.
fn is_closed_pipe(error: &anyhow::Error) -> bool {
    error
        .downcast_ref::<std::io::Error>()
        .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
}
