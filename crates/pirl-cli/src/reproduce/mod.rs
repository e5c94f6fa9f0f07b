//! `pirl reproduce`: the paper's tables re-run here, our numbers printed beside the paper's.
//!
//! Each table is a module. A table's run keeps everything it makes under one directory and
//! reuses what an earlier run of the same settings finished (trained oracles, programs found),
//! so an interrupted run picks up where it stopped and a finished one re-prints at once.

mod table6;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    table: Table,
}

#[derive(clap::Subcommand)]
enum Table {
    /// Table 6: NDPS-SMT and NDPS-BOPT against the DQN oracle on classic control.
    Table6(table6::Args),
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    match &args.table {
        Table::Table6(args) => table6::run(args),
    }
}
