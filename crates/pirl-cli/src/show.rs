//! `pirl show`: the canonical text or JSON of a program, simplified if asked.

use crate::InputError;
use anyhow::Context;
use pirl_core::EnvFactory;
use pirl_envs::{EnvOptions, EnvSpec};
use pirl_lang::{parse_program, Program, Style};
use pirl_smt::{simplify_in_ranges, ReadingRanges};
use std::io::Read;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The program file, or `-` for standard input.
    file: PathBuf,
    /// Which notation to print: `paper` (peek) or `appendix` (hd/tl).
    #[arg(long, value_enum, default_value = "paper")]
    style: StyleArg,
    /// Print the syntax tree as JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Simplify it first (constants folded, zero terms dropped, conditions decided over the
    /// environment's sensor ranges), with what was removed as `#` comments above it.
    #[arg(long)]
    simplify: bool,
    /// The environment whose sensor ranges decide conditions (default: the program's header's).
    #[arg(long)]
    env: Option<String>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum StyleArg {
    Paper,
    Appendix,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let (name, text) = read_source(&args.file)?;
    let mut program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
    let mut removed = Vec::new();
    if args.simplify {
        (program, removed) = simplified(&program, args.env.as_deref())?;
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&program)?);
    } else {
        let style = match args.style {
            StyleArg::Paper => Style::Paper,
            StyleArg::Appendix => Style::Appendix,
        };
        outln!("{}", program.to_text(style).trim_end());
        // After the program, whose `#!` header must come first; comments, so it still parses.
        for line in removed {
            outln!("# removed: {line}");
        }
    }
    Ok(())
}

/// `program` simplified over the sensor ranges of `env` (or of its header's environment; with
/// neither, only what holds for any reading), and what was removed.
fn simplified(program: &Program, env: Option<&str>) -> anyhow::Result<(Program, Vec<String>)> {
    let env = env.or(program.header.env.as_deref());
    let (names, low, high) = match env {
        Some(id) => {
            let spec = EnvSpec::new(id, &EnvOptions::default()).map_err(|e| InputError(e.to_string()))?;
            let space = spec.make().observation_space().clone();
            (
                space.names().to_vec(),
                space.low().to_vec(),
                space.high().to_vec(),
            )
        }
        None => {
            let mut names = Vec::new();
            for output in &program.outputs {
                output.body.visit(&mut |node| {
                    if let pirl_lang::ast::Node::Seq(pirl_lang::Seq::Sensor(pirl_lang::SensorRef::Name(n))) =
                        node
                    {
                        if !names.contains(n) {
                            names.push(n.clone());
                        }
                    }
                });
            }
            let count = names.len();
            (names, vec![f64::NEG_INFINITY; count], vec![f64::INFINITY; count])
        }
    };
    let ranges = ReadingRanges {
        sensors: &names,
        low: &low,
        high: &high,
        window: program.header.window.unwrap_or(pirl_core::DEFAULT_WINDOW),
    };
    let done = simplify_in_ranges(program, &ranges, 10_000);
    Ok((done.program, done.removed))
}

/// The text of `path` (or of standard input for `-`), with the name to report it under.
pub fn read_source(path: &PathBuf) -> anyhow::Result<(String, String)> {
    let (name, bytes) = if path.as_os_str() == "-" {
        let mut bytes = Vec::new();
        std::io::stdin()
            .read_to_end(&mut bytes)
            .context("reading standard input")?;
        ("<stdin>".to_string(), bytes)
    } else {
        let name = path.display().to_string();
        // A file that is missing, a directory or unreadable is the user's to fix.
        let bytes = std::fs::read(path).map_err(|e| InputError(format!("{name}: cannot read it: {e}")))?;
        (name, bytes)
    };
    match String::from_utf8(bytes) {
        Ok(text) => Ok((name, text)),
        Err(e) => {
            let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
            let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
            let start = valid.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            let col = String::from_utf8_lossy(&valid[start..]).chars().count() + 1;
            Err(InputError(format!("{name}:{line}:{col}: the text is not UTF-8")).into())
        }
    }
}
