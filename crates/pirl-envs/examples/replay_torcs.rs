//! Replays a race recorded in real TORCS through `Racing-v0` and prints both, step by step:
//! time, speed, engine speed, gear and the rear wheels' spin.
//!
//! `cargo run -p pirl-envs --example replay_torcs -- pid1.g-track-1 150 200`
//! (a recording's name from `data/torcs-recordings/index.json`, and a range of its rows).

use pirl_envs::racing::recording::{recordings, recordings_dir};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("straight-a050.g-track-1", String::as_str);
    let from: usize = args.get(1).map_or(Ok(45), |a| a.parse())?;
    let to: usize = args.get(2).map_or(Ok(from + 30), |a| a.parse())?;
    let all = recordings(&recordings_dir())?;
    let Some(recording) = all.iter().find(|r| r.name == name) else {
        return Err(format!("no recording `{name}`").into());
    };
    let rows = recording.rows()?;
    let mut race = recording.race()?;
    let replayed = recording.replay(&mut race, &rows);
    println!("row  time     speed TORCS/pirl   rpm TORCS/pirl  gear  accel  pirl rear spin");
    for (k, (row, ours)) in rows.iter().zip(&replayed).enumerate().take(to).skip(from) {
        let torcs = &row.readings;
        let accel = row.action.map_or(f64::NAN, |a| a.accel);
        println!(
            "{:>4} {:>6.3}  {:>7.2} {:>7.2}  {:>6.0} {:>6.0}  {}/{}  {accel:>5.2}  {:.2} {:.2}",
            k + 1,
            torcs.cur_lap_time,
            torcs.speed[0],
            ours.speed[0],
            torcs.rpm,
            ours.rpm,
            torcs.gear,
            ours.gear,
            ours.wheel_spin[2],
            ours.wheel_spin[3],
        );
    }
    Ok(())
}
