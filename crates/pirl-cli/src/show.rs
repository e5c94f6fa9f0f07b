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
