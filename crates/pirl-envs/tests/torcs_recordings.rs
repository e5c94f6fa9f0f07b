//! The racing simulator against real TORCS: the recorded actions of TORCS races (the shipped
//! recordings) replayed through `Racing-v0`, step for step.

use pirl_envs::racing::recording::{recordings, recordings_dir, Recording, Row};
use pirl_envs::racing::sensors::Readings;

fn recording(name: &str) -> (Recording, Vec<Row>) {
    let all = recordings(&recordings_dir()).unwrap();
    let recording = all.into_iter().find(|r| r.name == name).unwrap();
    let rows = recording.rows().unwrap();
    (recording, rows)
}

fn replay(name: &str) -> (Vec<Row>, Vec<Readings>) {
    let (recording, rows) = recording(name);
    let mut race = recording.race().unwrap();
    let replayed = recording.replay(&mut race, &rows);
    (rows, replayed)
}

#[test]
fn every_recording_reads_and_replays() {
    let all = recordings(&recordings_dir()).unwrap();
    assert_eq!(all.len(), 71);
    for recording in &all {
        let rows = recording.rows().unwrap();
        let answered = rows.iter().filter(|r| r.action.is_some()).count();
        assert!(answered + 1 >= rows.len(), "{}", recording.name);
        let mut race = recording.race().unwrap();
        let replayed = recording.replay(&mut race, &rows);
        // Open loop, a closed-loop driver's actions drift off our track sooner or later; the
        // first 8 s after the green light they all still drive (or to within 10 steps of a
        // race that ended sooner in TORCS).
        assert!(
            replayed.len() > 450 || replayed.len() + 10 >= rows.len(),
            "{}: {} steps",
            recording.name,
            replayed.len()
        );
    }
}

#[test]
fn the_countdown_and_the_start_read_as_in_torcs() {
    // On the grid the engine revs in neutral with the throttle; the first gear goes in at the
    // green light, the clutch opens for the shift and closes onto the standing wheels. The
    // distance raced counts from the grid, 5 m behind the line.
    let (rows, replayed) = replay("straight-a050.g-track-1");
    for (k, (row, ours)) in rows.iter().zip(&replayed).take(58).enumerate() {
        let torcs = &row.readings;
        assert!(
            (ours.dist_raced - torcs.dist_raced).abs() < 0.01,
            "row {}: {} m, TORCS {} m",
            k + 1,
            ours.dist_raced,
            torcs.dist_raced
        );
        assert!(
            (ours.rpm - torcs.rpm).abs() <= 1e-5 * torcs.rpm,
            "row {}: {ours:?}",
            k + 1
        );
        assert_eq!(ours.gear, torcs.gear, "row {}", k + 1);
        assert!(
            (ours.cur_lap_time - torcs.cur_lap_time).abs() < 1e-9 + 5e-4,
            "row {}",
            k + 1
        );
    }
}

#[test]
fn control_steps_last_as_long_as_on_torcss_clock() {
    // TORCS's clock sums 2 ms steps: some control steps last 22 ms, at the same steps in every
    // race; lap one's clock is the same step for step.
    let (rows, replayed) = replay("straight-a020.g-track-1");
    let long = rows
        .windows(2)
        .filter(|w| w[1].readings.cur_lap_time - w[0].readings.cur_lap_time > 0.021)
        .count();
    assert!(long > 200, "{long} steps of 22 ms");
    for (row, ours) in rows.iter().zip(&replayed) {
        assert!(
            (ours.cur_lap_time - row.readings.cur_lap_time).abs() < 1e-3,
            "{} against {}",
            ours.cur_lap_time,
            row.readings.cur_lap_time
        );
    }
}

#[test]
fn constant_throttle_keeps_torcss_speed_and_engine_speed() {
    // Recorded throttle and gear on the straight: speed within 2% at 2 and 5 s after the green
    // light, for every throttle, and engine speed within 5% at 5 s. At 2 s the engine speed
    // still differs by up to 15%: in first gear the rear wheels slip, and TORCS's slip at a
    // standing start (its two rear wheels apart, each on its own suspension) is not all ours.
    // The engine speed is the mean over a fifth of a second: in first gear it jumps by 100 to
    // 200 rpm from step to step in both, with the rear wheels' spin on the rough asphalt.
    let mean_rpm =
        |readings: &[Readings]| readings.iter().map(|r| r.rpm).sum::<f64>() / readings.len() as f64;
    for name in ["a020", "a035", "a050", "a075", "a100"] {
        let (rows, replayed) = replay(&format!("straight-{name}.g-track-1"));
        let recorded: Vec<Readings> = rows.iter().map(|r| r.readings.clone()).collect();
        for (at, rpm_tolerance) in [(2.0, 0.2), (5.0, 0.05)] {
            let k = rows.iter().position(|r| r.readings.cur_lap_time >= at).unwrap();
            let (torcs, ours) = (&rows[k].readings, &replayed[k]);
            let speed = (ours.speed[0] - torcs.speed[0]) / torcs.speed[0];
            let (ours_rpm, torcs_rpm) = (
                mean_rpm(&replayed[k - 5..k + 5]),
                mean_rpm(&recorded[k - 5..k + 5]),
            );
            let rpm = (ours_rpm - torcs_rpm) / torcs_rpm;
            assert!(
                speed.abs() < 0.02,
                "{name} at {at} s: {} km/h against {}",
                ours.speed[0],
                torcs.speed[0]
            );
            assert!(
                rpm.abs() < rpm_tolerance,
                "{name} at {at} s: rpm {ours_rpm} against {torcs_rpm}"
            );
            assert_eq!(ours.gear, torcs.gear, "{name} at {at} s");
        }
    }
}

#[test]
fn a_throttle_that_alternates_spins_the_wheels_up_as_in_torcs() {
    // The PID programs' throttle jumps between 0 and 1 from step to step in first gear; in TORCS
    // the rear wheels then spin up and down with it, and the engine speed jumps by about a
    // thousand (SCR's units) each step. The recorded throttle must move ours likewise.
    let (rows, replayed) = replay("pid1.g-track-1");
    let (mut theirs, mut ours) = (0.0, 0.0);
    for k in 160..190 {
        theirs += (rows[k + 1].readings.rpm - rows[k].readings.rpm).abs();
        ours += (replayed[k + 1].rpm - replayed[k].rpm).abs();
    }
    assert!(theirs > 30.0 * 800.0, "TORCS's jumps: {theirs}");
    assert!(
        (ours - theirs).abs() < 0.25 * theirs,
        "ours {ours} against TORCS's {theirs}"
    );
}

#[test]
fn the_body_rides_the_roads_ripple_as_in_torcs() {
    // CG Speedway's asphalt has a ripple of 1 cm at a 1 m wavelength, Aalborg's none: at speed,
    // the height TORCS reads under the car jumps by millimetres from step to step on the one
    // and stays smooth on the other. The suspension is what carries the ripple to the tyres.
    let mean_jump = |z: &[f64]| z.windows(2).map(|w| (w[1] - w[0]).abs()).sum::<f64>() / (z.len() - 1) as f64;
    for name in [
        "straight-a050.g-track-1",
        "straight-a075.g-track-1",
        "pid2.aalborg",
    ] {
        let (rows, replayed) = replay(name);
        let torcs: Vec<f64> = rows[300..500].iter().map(|r| r.readings.z).collect();
        let ours: Vec<f64> = replayed[300..500].iter().map(|r| r.z).collect();
        let (torcs, ours) = (mean_jump(&torcs), mean_jump(&ours));
        if name.ends_with("aalborg") {
            assert!(torcs < 5e-4 && ours < 5e-4, "{name}: {torcs} / {ours}");
        } else {
            assert!(
                ours > torcs / 2.0 && ours < torcs * 2.0,
                "{name}: {torcs} / {ours}"
            );
        }
    }
}

#[test]
fn the_road_rises_and_falls_under_the_car_as_in_torcs() {
    // TORCS's vertical speed over the forward speed is the road's slope where the car is, plus
    // the banking's rise as the car moves across it. Ours, from the track's profile (TORCS's
    // spline between the segments' heights, its first value where a file gives one twice),
    // must agree with what TORCS measured all round each reference lap, every hill included.
    let all = recordings(&recordings_dir()).unwrap();
    for recording in all.iter().filter(|r| r.name.starts_with("reference.")) {
        let rows = recording.rows().unwrap();
        let track = pirl_envs::racing::find_track(&recording.track)
            .unwrap()
            .load()
            .unwrap();
        let half = track.width / 2.0;
        let mut errors = Vec::new();
        let mut hint = 0;
        for w in rows.windows(3).step_by(5) {
            let torcs = &w[1].readings;
            if torcs.speed[0] < 20.0 || torcs.track_pos.abs() > 0.9 {
                continue;
            }
            let (segment, along) = track.segment_at(torcs.dist_from_start);
            let at = track.point(segment, along, torcs.track_pos * half);
            let location = track.locate(at, hint);
            hint = location.segment;
            let piece = &track.segments[location.segment];
            let into = track.along_segment(&location);
            let banking = piece.profile.banking(into, piece.length, track.width);
            let across = (w[2].readings.track_pos - w[0].readings.track_pos) * half;
            let travelled = w[2].readings.dist_raced - w[0].readings.dist_raced;
            let ours = track.slope_at(&location) + across / travelled * banking.tan();
            errors.push((ours - torcs.speed[2] / torcs.speed[0]).abs());
        }
        errors.sort_by(f64::total_cmp);
        let share = |p: f64| errors[((errors.len() - 1) as f64 * p) as usize];
        let (median, p90) = (share(0.5), share(0.9));
        assert!(
            errors.len() > 1000,
            "{}: {} samples",
            recording.name,
            errors.len()
        );
        assert!(
            median < 0.001 && p90 < 0.004,
            "{}: the slope is off by {median} at the median and {p90} at 90%",
            recording.name
        );
    }
}

#[test]
fn the_body_follows_the_hills_as_in_torcs() {
    // TORCS moves the body up and down in the world over a road whose heights rise and fall
    // under it: a dip presses the car onto its springs, a crest lifts it off them. Put in
    // TORCS's car's motion every second of each reference lap and driven on with the recorded
    // answers, ours must rise and fall at TORCS's vertical speed and ride as high over the
    // road, apart from the 4 to 6 mm TORCS's body stands lower on every track, even at rest.
    let all = recordings(&recordings_dir()).unwrap();
    for recording in all.iter().filter(|r| r.name.starts_with("reference.")) {
        let rows = recording.rows().unwrap();
        let mut race = recording.race().unwrap();
        let (mut climb, mut height, mut torcs_climb) = (Vec::new(), Vec::new(), 0.0f64);
        for k in (1..rows.len().saturating_sub(25)).step_by(50) {
            if rows[k..=k + 25].iter().any(|r| r.readings.track_pos.abs() > 0.9) {
                continue;
            }
            let Some(ours) = Recording::replay_from(&mut race, &rows, k, 25) else {
                continue;
            };
            // From the tenth message on, once the springs have taken up the downforce.
            for (ours, row) in ours.iter().zip(&rows[k + 1..]).skip(10) {
                let torcs = &row.readings;
                climb.push((ours.speed[2] - torcs.speed[2]).abs());
                height.push(ours.z - torcs.z);
                torcs_climb = torcs_climb.max(torcs.speed[2].abs());
            }
        }
        let share = |v: &mut Vec<f64>, p: f64| {
            v.sort_by(f64::total_cmp);
            v[((v.len() - 1) as f64 * p) as usize]
        };
        let bias = share(&mut height, 0.5);
        let mut height: Vec<f64> = height.iter().map(|h| (h - bias).abs()).collect();
        let (climb, height) = (share(&mut climb, 0.9), share(&mut height, 0.9));
        let name = &recording.name;
        assert!(
            climb > 0.0 && climb < 0.25,
            "{name}: vertical speed off by {climb} km/h at 90%"
        );
        assert!(
            (0.003..0.007).contains(&bias),
            "{name}: {bias} m higher than TORCS's"
        );
        assert!(height < 0.003, "{name}: height off by {height} m at 90%");
        if name.ends_with("ruudskogen") {
            assert!(
                torcs_climb > 10.0,
                "{name}: TORCS's car climbs at most {torcs_climb} km/h"
            );
        }
    }
}

#[test]
fn a_restart_puts_the_car_where_the_recording_has_it() {
    // Restarted from a recorded message, the car reads as TORCS's did there, and drives on
    // with the recorded answers from it.
    let (recording, rows) = recording("reference.ruudskogen");
    let k = rows.iter().position(|r| r.readings.dist_raced >= 1000.0).unwrap();
    let snapshot = Recording::snapshot(&rows, k).unwrap();
    let mut race = recording.race().unwrap();
    let mut observation = vec![0.0; pirl_core::Env::observation_space(&race).dim()];
    race.restart_at(&snapshot, &mut observation).unwrap();
    let (ours, torcs) = (race.readings(), &rows[k].readings);
    assert!((ours.dist_from_start - torcs.dist_from_start).abs() < 0.01);
    assert!((ours.track_pos - torcs.track_pos).abs() < 1e-3);
    assert!((ours.angle - torcs.angle).abs() < 1e-3);
    assert!((ours.speed[0] - torcs.speed[0]).abs() < 1e-9);
    assert!((ours.speed[1] - torcs.speed[1]).abs() < 1e-9);
    assert_eq!((ours.gear, ours.wheel_spin), (torcs.gear, torcs.wheel_spin));
    assert!((ours.rpm - torcs.rpm).abs() < 1e-6);
    assert_eq!((ours.dist_raced, ours.cur_lap_time), (0.0, 0.0));
    // TORCS's clock from there: the next 50 control steps as long as TORCS's.
    let driven = Recording::replay_from(&mut race, &rows, k, 50).unwrap();
    assert_eq!(driven.len(), 50);
    let torcs_took = rows[k + 50].readings.cur_lap_time - rows[k].readings.cur_lap_time;
    assert!(
        (driven[49].cur_lap_time - torcs_took).abs() < 1e-6,
        "{}",
        driven[49].cur_lap_time
    );
    // No snapshot on the grid, nor one a car cannot be in.
    assert!(Recording::snapshot(&rows, 10).is_none());
    let broken = pirl_envs::racing::env::Snapshot { gear: 9, ..snapshot };
    assert!(race.restart_at(&broken, &mut observation).is_err());
    let timeless = pirl_envs::racing::env::Snapshot {
        time: f64::NAN,
        ..snapshot
    };
    assert!(race.restart_at(&timeless, &mut observation).is_err());
    let supersonic = pirl_envs::racing::env::Snapshot {
        speed: [5000.0, 0.0],
        ..snapshot
    };
    let refusal = race.restart_at(&supersonic, &mut observation).unwrap_err();
    assert!(
        refusal.to_string().contains("beyond what a car does"),
        "{refusal}"
    );
}

#[test]
fn a_slide_at_full_lock_follows_torcss() {
    // The paper's Aalborg program into the 12 m hairpin on its third lap in real TORCS: full
    // lock at 75 km/h, the car sliding out to the track's edge. Put in its place and given
    // its answers, ours slides as TORCS's does: its sideways speed, its angle to the track and
    // its place across it stay with TORCS's for two seconds. (With the outer front wheel
    // turned further than the inner, ours slid at half TORCS's sideways speed.)
    let (recording, rows) = recording("paper-aalborg.aalborg");
    let mut race = recording.race().unwrap();
    let two_laps = 2.0 * race.track().length;
    let k = rows
        .iter()
        .position(|r| r.readings.dist_raced >= two_laps + 1340.0)
        .unwrap();
    let driven = Recording::replay_from(&mut race, &rows, k, 100).unwrap();
    assert_eq!(driven.len(), 100);
    let mut widest = 0.0_f64;
    for (j, ours) in driven.iter().enumerate() {
        let torcs = &rows[k + j + 1].readings;
        widest = widest.max(torcs.speed[1].abs());
        assert!(
            (ours.speed[1] - torcs.speed[1]).abs() < 2.0,
            "step {j}: sideways {} against {}",
            ours.speed[1],
            torcs.speed[1]
        );
        assert!((ours.angle - torcs.angle).abs() < 0.05, "step {j}: angle");
        assert!(
            (ours.track_pos - torcs.track_pos).abs() < 0.06,
            "step {j}: trackPos"
        );
        assert!((ours.speed[0] - torcs.speed[0]).abs() < 2.0, "step {j}: speed");
    }
    assert!(widest > 15.0, "TORCS's car slides at {widest} km/h");
}

#[test]
fn gear_changes_fall_on_torcss_messages() {
    // Every recording replayed: wherever TORCS's gear changes, and while our car is within
    // 1 km/h of TORCS's, ours reads the gear TORCS's does at the messages either side of the
    // change. Where the gearbox hunts, a change asked for while the clutch is still open for
    // the last one waits for it to close, and TORCS counts that wait in single precision (the
    // 0.15 s shift time lasts 76 substeps of 2 ms there, not 75): counted in double precision,
    // 17 of these messages read another gear.
    let mut checked = 0;
    for recording in recordings(&recordings_dir()).unwrap() {
        let rows = recording.rows().unwrap();
        let mut race = recording.race().unwrap();
        let replayed = recording.replay(&mut race, &rows);
        for (k, ours) in replayed.iter().enumerate() {
            let torcs = &rows[k].readings;
            if (torcs.speed[0] - ours.speed[0]).abs() > 1.0 {
                break;
            }
            let changes = |j: usize| rows.get(j).is_some_and(|r| r.readings.gear != torcs.gear);
            if torcs.cur_lap_time >= 0.0 && ((k > 0 && changes(k - 1)) || changes(k + 1)) {
                checked += 1;
                assert_eq!(
                    ours.gear, torcs.gear,
                    "{} at {} s",
                    recording.name, torcs.cur_lap_time
                );
            }
        }
    }
    assert!(checked > 200, "{checked} messages next to a change");
}

#[test]
fn a_restart_in_a_gear_change_keeps_the_clutch_open() {
    // At full throttle on CG Speedway's straight the gearbox hunts between 4th and 5th at
    // 140 km/h. Restarted 40 ms after a change down to 4th, with the clutch still open for the
    // rest of its 0.15 s, the car coasts as TORCS's did, and drives on when the clutch closes.
    let (recording, rows) = recording("straight-a100.g-track-1");
    let k = rows.iter().position(|r| r.readings.cur_lap_time >= 9.6).unwrap();
    let snapshot = Recording::snapshot(&rows, k).unwrap();
    let since = snapshot.gear_changed.expect("the gear changed 40 ms before");
    assert!(since > 0.0 && since < 0.15, "{since}");
    let mut race = recording.race().unwrap();
    let driven = Recording::replay_from(&mut race, &rows, k, 4).unwrap();
    for (j, ours) in driven.iter().enumerate() {
        let torcs = &rows[k + j + 1].readings;
        assert!(torcs.speed[0] < rows[k].readings.speed[0], "TORCS's car coasts");
        assert!(
            (ours.speed[0] - torcs.speed[0]).abs() < 0.05,
            "step {j}: {} against {}",
            ours.speed[0],
            torcs.speed[0]
        );
        assert!(
            (ours.rpm - torcs.rpm).abs() < 1.0,
            "step {j}: rpm {} against {}",
            ours.rpm,
            torcs.rpm
        );
    }
}

#[test]
fn the_wheels_ride_the_ripple_in_step_with_torcss() {
    // Half throttle on CG Speedway's rough straight in 3rd gear: put in TORCS's car's place,
    // our wheels' spin rises and falls with the ripple from step to step as TORCS's does (the
    // ripple measured from the wrong edge put them in opposition, at -0.8).
    let (recording, rows) = recording("straight-a050.g-track-1");
    let mut race = recording.race().unwrap();
    let detrended = |spin: &[f64]| -> Vec<f64> {
        (5..spin.len() - 5)
            .map(|i| spin[i] - spin[i - 5..=i + 5].iter().sum::<f64>() / 11.0)
            .collect()
    };
    for at in [9.0, 10.0, 11.0] {
        let k = rows.iter().position(|r| r.readings.cur_lap_time >= at).unwrap();
        let ours = Recording::replay_from(&mut race, &rows, k, 40).unwrap();
        for wheel in [0, 2] {
            let theirs: Vec<f64> = rows[k + 1..=k + 40]
                .iter()
                .map(|r| r.readings.wheel_spin[wheel])
                .collect();
            let ours: Vec<f64> = ours.iter().map(|r| r.wheel_spin[wheel]).collect();
            let (a, b) = (detrended(&theirs), detrended(&ours));
            let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
            let correlation = dot(&a, &b) / (dot(&a, &a) * dot(&b, &b)).sqrt();
            assert!(correlation > 0.7, "at {at} s, wheel {wheel}: {correlation:+.2}");
        }
    }
}

#[test]
fn shifts_cost_the_speed_they_cost_in_torcs() {
    // Put in TORCS's car's place every half second and driven a second on its answers, ours
    // keeps its speed through the gearbox's hunting at a shift threshold (two changes or more
    // in the second), where TORCS's car loses speed to each change's held throttle until the
    // driver's next answer. With the throttle held only while the clutch is open, ours came
    // out 0.22 km/h faster on average.
    let mut drift = Vec::new();
    for name in [
        "straight-a050.g-track-1",
        "straight-a075.g-track-1",
        "ndps-cg-speedway-1.g-track-1",
        "pid2.g-track-1",
    ] {
        let (recording, rows) = recording(name);
        let mut race = recording.race().unwrap();
        for k in (60..rows.len().saturating_sub(51)).step_by(25) {
            let window = &rows[k..=k + 50];
            let changes = window
                .windows(2)
                .filter(|w| w[0].readings.gear != w[1].readings.gear)
                .count();
            if changes < 2 || window.iter().any(|r| r.readings.track_pos.abs() > 0.9) {
                continue;
            }
            if let Some(ours) = Recording::replay_from(&mut race, &rows, k, 50) {
                if ours.len() == 50 {
                    drift.push(ours[49].speed[0] - rows[k + 50].readings.speed[0]);
                }
            }
        }
    }
    let mean = drift.iter().sum::<f64>() / drift.len() as f64;
    assert!(drift.len() >= 50, "{} restarts", drift.len());
    assert!(mean.abs() < 0.1, "ours {mean:+.3} km/h faster after a second");
}
