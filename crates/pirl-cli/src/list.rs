//! `pirl envs`, `pirl sensors ENV` and `pirl tracks`: what pirl offers, as text or JSON.

use crate::InputError;
use pirl_core::ActionSpace;
use pirl_envs::catalog;

#[derive(clap::Args)]
pub struct EnvsArgs {
    /// Print the list as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
pub struct SensorsArgs {
    /// The environment id.
    env: String,
    /// Print the list as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
pub struct TracksArgs {
    /// Print the list as JSON.
    #[arg(long)]
    json: bool,
}

pub fn envs(args: &EnvsArgs) -> anyhow::Result<()> {
    let envs = catalog::envs();
    if args.json {
        outln!("{}", serde_json::to_string(&envs)?);
        return Ok(());
    }
    outln!(
        "{:<16} {:>9} {:>12}  {:<40} what",
        "id",
        "max steps",
        "observations",
        "actions"
    );
    for env in &envs {
        let actions = match &env.actions {
            ActionSpace::Discrete { names } => names.join(" | "),
            ActionSpace::Continuous(space) => format!("{} in a box", space.names().join(", ")),
        };
        outln!(
            "{:<16} {:>9} {:>12}  {:<40} {}",
            env.id,
            env.max_steps,
            env.observations,
            actions,
            env.summary
        );
    }
    Ok(())
}

pub fn sensors(args: &SensorsArgs) -> anyhow::Result<()> {
    let sensors = catalog::sensors(&args.env).map_err(|e| InputError(e.to_string()))?;
    if args.json {
        outln!("{}", serde_json::to_string(&sensors)?);
        return Ok(());
    }
    // Gymnasium's "unbounded" is the largest float32, which reads better as a power of ten.
    let bound = |v: Option<f64>, infinite: &str| match v {
        None => infinite.to_string(),
        Some(v) if v.abs() >= 1e6 => format!("{v:.3e}"),
        Some(v) => pirl_core::trimmed_decimal(v, 4),
    };
    outln!("{:<16} {:>9} {:>9}  meaning", "name", "low", "high");
    for sensor in &sensors {
        outln!(
            "{:<16} {:>9} {:>9}  {}",
            sensor.name,
            bound(sensor.low, "-inf"),
            bound(sensor.high, "inf"),
            sensor.meaning
        );
    }
    Ok(())
}

pub fn tracks(args: &TracksArgs) -> anyhow::Result<()> {
    let tracks = catalog::tracks()?;
    if args.json {
        outln!("{}", serde_json::to_string(&tracks)?);
        return Ok(());
    }
    outln!(
        "{:<12} {:<22} {:>9} {:>7}  role",
        "name",
        "title",
        "length m",
        "width m"
    );
    for track in &tracks {
        outln!(
            "{:<12} {:<22} {:>9.1} {:>7.1}  {}",
            track.name,
            track.title,
            track.length_m,
            track.width_m,
            track.role
        );
    }
    outln!("Any other TORCS track: give its file, or its name with TORCS installed ($TORCS_DATA).");
    Ok(())
}
