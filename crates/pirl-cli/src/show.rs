//! `pirl show`: the canonical text or JSON of a program.

use crate::InputError;
use anyhow::Context;
use pirl_lang::{parse_program, Style};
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
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum StyleArg {
    Paper,
    Appendix,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let (name, text) = read_source(&args.file)?;
    let program = parse_program(&text).map_err(|e| InputError(format!("{name}:{e}")))?;
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&program)?);
    } else {
        let style = match args.style {
            StyleArg::Paper => Style::Paper,
            StyleArg::Appendix => Style::Appendix,
        };
        outln!("{}", program.to_text(style).trim_end());
    }
    Ok(())
}

/// The text of `path` (or of standard input for `-`), with the name to report it under.
pub fn read_source(path: &PathBuf) -> anyhow::Result<(String, String)> {
    if path.as_os_str() == "-" {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .context("reading standard input")?;
        Ok(("<stdin>".to_string(), text))
    } else {
        let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        Ok((path.display().to_string(), text))
    }
}
