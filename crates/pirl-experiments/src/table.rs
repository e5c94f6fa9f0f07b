//! The one table type the experiments report in: each table is built once, as cells of text,
//! and the same value is written to Markdown (`racing.md`, `table6.md`) and to JSON (the
//! `tables` of `racing.json`, `table6.json`), beside the records it was built from.

use crate::pipeline::Stage;
use serde::Serialize;
use std::fmt::Write as _;

/// A table: a header row and rows of cells, with an optional heading and note.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Table {
    /// The heading, if the table has one of its own.
    pub title: Option<String>,
    /// What to know to read it, printed under the heading.
    pub note: Option<String>,
    /// The header row (its first cell heads the rows' labels).
    pub header: Vec<String>,
    /// The rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with `header`, no rows, heading or note.
    pub fn new(header: Vec<String>) -> Self {
        Self {
            title: None,
            note: None,
            header,
            rows: Vec::new(),
        }
    }

    /// The table with a heading.
    pub fn titled(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// The table with a note.
    pub fn noted(mut self, note: impl Into<String>) -> Self {
        self.note = Some(note.into());
        self
    }

    /// Adds a row.
    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }

    /// The table in Markdown: heading (`##`), note, then the table, each followed by a blank
    /// line.
    pub fn to_markdown(&self) -> String {
        let mut md = String::new();
        if let Some(title) = &self.title {
            let _ = writeln!(md, "## {title}\n");
        }
        if let Some(note) = &self.note {
            let _ = writeln!(md, "{note}\n");
        }
        let _ = writeln!(md, "{}", markdown_row(&self.header));
        let _ = writeln!(md, "|{}", "---|".repeat(self.header.len()));
        for row in &self.rows {
            let _ = writeln!(md, "{}", markdown_row(row));
        }
        md.push('\n');
        md
    }

    /// The time-per-stage table of a run that took `seconds` in all.
    pub fn of_stages(stages: &[Stage], seconds: f64) -> Self {
        let mut table = Self::new(vec!["stage".into(), "seconds".into()]).titled("Time per stage");
        for stage in stages {
            let reused = if stage.reused {
                " (reused from an earlier run)"
            } else {
                ""
            };
            table.push(vec![
                format!("{}{reused}", stage.stage),
                format!("{:.1}", stage.seconds),
            ]);
        }
        table.push(vec!["total, this run".into(), format!("{seconds:.1}")]);
        table
    }
}

/// `| a | b |`, an empty cell as `| |`.
fn markdown_row(cells: &[String]) -> String {
    let cells: Vec<String> = cells
        .iter()
        .map(|c| {
            if c.is_empty() {
                " ".into()
            } else {
                format!(" {c} ")
            }
        })
        .collect();
    format!("|{}|", cells.join("|"))
}

/// A program as a report lists it: a caption and its text.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Listing {
    /// What it is and how it did, in a line.
    pub caption: String,
    /// The program, in the paper's notation.
    pub text: String,
}

/// A whole report: a title and introduction, its tables, the programs, and the time per
/// stage last.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Document {
    /// The report's heading.
    pub title: String,
    /// The paragraph under it.
    pub intro: String,
    /// The tables, in order.
    pub tables: Vec<Table>,
    /// The programs, after the tables, under their own heading.
    pub programs: Vec<Listing>,
    /// How long each stage took.
    pub stages: Table,
}

impl Document {
    /// The report in Markdown.
    pub fn to_markdown(&self) -> String {
        let mut md = format!("# {}\n\n{}\n\n", self.title, self.intro);
        for table in &self.tables {
            md.push_str(&table.to_markdown());
        }
        md.push_str("## The programs\n\n");
        for listing in &self.programs {
            let _ = writeln!(md, "{}\n```\n{}\n```\n", listing.caption, listing.text.trim_end());
        }
        md.push_str(&self.stages.to_markdown());
        md
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_reads_as_markdown_with_its_heading_and_note() {
        let mut table = Table::new(vec!["".into(), "CartPole-v0".into()])
            .titled("Rewards")
            .noted("Over 100 episodes.");
        table.push(vec!["DRL".into(), "200.00 (197.53)".into()]);
        assert_eq!(
            table.to_markdown(),
            "## Rewards\n\nOver 100 episodes.\n\n| | CartPole-v0 |\n|---|---|\n| DRL | 200.00 (197.53) |\n\n"
        );
    }

    #[test]
    fn the_stage_table_marks_reused_stages_and_ends_with_the_total() {
        let stages = [
            Stage {
                stage: "oracle".into(),
                seconds: 12.0,
                reused: true,
            },
            Stage {
                stage: "search".into(),
                seconds: 3.0,
                reused: false,
            },
        ];
        let table = Table::of_stages(&stages, 3.5);
        assert_eq!(table.rows[0][0], "oracle (reused from an earlier run)");
        assert_eq!(table.rows[1], ["search", "3.0"]);
        assert_eq!(table.rows[2], ["total, this run", "3.5"]);
    }
}
