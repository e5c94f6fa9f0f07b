//! `Racing-v0` driven end to end: the reference driver finishes a lap, the sensors mean what
//! SCR says they mean, and a seed fixes an episode, sensor faults included.

use pirl_core::{Action, Env};
use pirl_envs::racing::car::{CarState, Controls, Ground};
use pirl_envs::racing::driver::ReferenceDriver;
use pirl_envs::racing::env::{Racing, RacingError, RacingOptions};
use pirl_envs::racing::faults::{FaultMode, Faults};
use pirl_envs::racing::race;
use pirl_envs::racing::{find_track, scr_car_spec};
use std::sync::Arc;

fn race(options: RacingOptions) -> Racing {
    let track = Arc::new(find_track("g-track-1").unwrap().load().unwrap());
    let car = Arc::new(scr_car_spec().unwrap());
    Racing::new(track, car, options).unwrap()
}

/// Drives with the reference driver until the episode ends; every observation.
fn observations(race: &mut Racing, seed: u64, steps: usize) -> Vec<Vec<f64>> {
    let mut observation = vec![0.0; race.observation_space().dim()];
    race.reset(Some(seed), &mut observation);
    let mut driver = ReferenceDriver::new(race.track(), race.car_spec());
    let mut seen = vec![observation.clone()];
    for _ in 0..steps {
        let c = driver.controls(race.readings());
        let step = race
            .step(
                &Action::Continuous(vec![c.steer, c.accel, c.brake]),
                &mut observation,
            )
            .unwrap();
        seen.push(observation.clone());
        if step.done() {
            break;
        }
    }
    seen
}

#[test]
fn the_reference_driver_finishes_a_lap_of_cg_speedway_inside_the_track() {
    let mut env = race(RacingOptions {
        laps: 1,
        ..RacingOptions::default()
    });
    let seen = observations(&mut env, 0, 5_000);
    let record = env.record();
    assert_eq!(record.laps.len(), 1, "{record:?}");
    assert!(record.crashed_at.is_none());
    assert!((40.0..70.0).contains(&record.laps[0]), "{record:?}");
    // The 29 paper sensors; trackPos is channel 20 (after angle and the 19 range finders).
    assert_eq!(env.observation_space().dim(), 29);
    assert_eq!(env.observation_space().names()[20], "trackPos");
    assert!(
        seen.iter().all(|o| o[20].abs() <= 1.0),
        "the car stays on the track"
    );
}

#[test]
fn less_grip_is_a_slower_lap_and_a_grip_must_be_positive() {
    let lap = |grip: f64| {
        let mut env = race(RacingOptions {
            laps: 1,
            grip,
            ..RacingOptions::default()
        });
        let nominal = scr_car_spec().unwrap();
        for (tyre, car) in env.car_spec().tyres.iter().zip(&nominal.tyres) {
            assert_eq!(tyre.mu, car.mu * grip);
        }
        let mut driver = ReferenceDriver::new(env.track(), env.car_spec());
        let report = race::run(&mut env, &mut driver, 0, 120.0, &mut |_| {});
        report
            .avg_lap
            .unwrap_or_else(|| panic!("grip {grip}: {report:?}"))
    };
    let (less, as_it_is) = (lap(0.9), lap(1.0));
    assert!(
        less > as_it_is + 1.0,
        "{less} s with 10% less grip, {as_it_is} s without"
    );
    for grip in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let track = Arc::new(find_track("g-track-1").unwrap().load().unwrap());
        let error = Racing::new(
            track,
            Arc::new(scr_car_spec().unwrap()),
            RacingOptions {
                grip,
                ..RacingOptions::default()
            },
        )
        .unwrap_err();
        assert!(matches!(error, RacingError::Grip(_)), "{grip}: {error}");
    }
}

#[test]
fn a_seed_fixes_the_episode_and_faults_blank_their_sensor() {
    let faulty = || {
        race(RacingOptions {
            laps: 1,
            faults: Faults::new(&["trackPos"], 0.3),
            ..RacingOptions::default()
        })
    };
    let first = observations(&mut faulty(), 7, 400);
    assert_eq!(
        first,
        observations(&mut faulty(), 7, 400),
        "same seed, same episode"
    );
    // The reference driver sees the track, not the sensors, so the car moves as without
    // faults; where trackPos reads 0 instead of its value, the sensor failed.
    let clean = observations(
        &mut race(RacingOptions {
            laps: 1,
            ..RacingOptions::default()
        }),
        7,
        400,
    );
    let readable: Vec<(f64, f64)> = first
        .iter()
        .zip(&clean)
        .filter(|(_, c)| c[20] != 0.0)
        .map(|(f, c)| (f[20], c[20]))
        .collect();
    assert!(
        readable.iter().all(|(f, c)| f == c || *f == 0.0),
        "a failed reading is 0"
    );
    assert!(
        first.iter().zip(&clean).all(|(f, c)| f[..20] == c[..20]),
        "other sensors never fail"
    );
    let failed = readable.iter().filter(|(f, _)| *f == 0.0).count() as f64 / readable.len() as f64;
    assert!(
        (0.2..0.4).contains(&failed),
        "about 30% of trackPos readings fail: {failed}"
    );
    assert_ne!(
        first,
        observations(&mut faulty(), 8, 400),
        "another seed, other faults"
    );
    // Holding instead: the same steps fail, each reading what last got through.
    let held = observations(
        &mut race(RacingOptions {
            laps: 1,
            faults: Faults::new(&["trackPos"], 0.3).reading(FaultMode::Hold),
            ..RacingOptions::default()
        }),
        7,
        400,
    );
    let mut last = 0.0;
    for ((h, f), c) in held.iter().zip(&first).zip(&clean) {
        let failed = f[20] != c[20];
        assert_eq!(h[20], if failed { last } else { c[20] });
        last = h[20];
    }
}

#[test]
fn bad_options_and_actions_are_refused() {
    let track = Arc::new(find_track("g-track-1").unwrap().load().unwrap());
    let car = Arc::new(scr_car_spec().unwrap());
    let options = RacingOptions {
        sensors: vec!["trackPos".into(), "sonar".into()],
        ..RacingOptions::default()
    };
    let Err(RacingError::UnknownSensor(name, known)) = Racing::new(track.clone(), car.clone(), options)
    else {
        panic!("refused")
    };
    assert_eq!(name, "sonar");
    assert!(known.contains("trackPos") && known.contains("wheelSpinVel"));
    let mut env = race(RacingOptions::default());
    let mut observation = vec![0.0; 29];
    assert!(
        env.step(&Action::Continuous(vec![0.0, 1.0]), &mut observation)
            .is_err(),
        "before reset"
    );
    env.reset(Some(0), &mut observation);
    assert!(env
        .step(&Action::Continuous(vec![f64::NAN, 1.0]), &mut observation)
        .is_err());
    assert!(env.step(&Action::Discrete(1), &mut observation).is_err());
}

#[test]
fn racing_is_registered_with_a_track_option() {
    use pirl_envs::{make, EnvOptions};
    let options = |track: &str| EnvOptions {
        track: Some(track.into()),
        ..EnvOptions::default()
    };
    let env = make("Racing-v0", &options("aalborg")).unwrap();
    assert_eq!(env.id(), "Racing-v0");
    assert_eq!(env.observation_space().dim(), 29);
    let Err(error) = make("Racing-v0", &options("monza")) else {
        panic!("no such track")
    };
    assert!(error.to_string().starts_with("no track `monza`"), "{error}");
}

#[test]
fn focus_range_finders_answer_once_a_second_within_ninety_degrees() {
    // From the green light: in the countdown the car is held and its sensors frozen.
    let mut env = race(RacingOptions {
        countdown: 0,
        ..RacingOptions::default()
    });
    let mut observation = vec![0.0; env.observation_space().dim()];
    env.reset(Some(0), &mut observation);
    let ahead = Controls {
        focus: Some(0.0),
        ..Controls::default()
    };
    env.step_controls(&ahead, &mut observation).unwrap();
    let readings = env.readings().clone();
    // Straight ahead the middle focus ray is the middle track ray (track_9 looks at 0°).
    assert!(readings.focus[2] > 0.0);
    assert!(
        (readings.focus[2] - readings.track[9]).abs() < 1e-9,
        "{readings:?}"
    );
    // Its neighbours look one and two degrees to either side.
    assert!(readings.focus.iter().all(|&d| d > 0.0 && d <= 200.0));
    // Asked again within the second: no reading.
    env.step_controls(&ahead, &mut observation).unwrap();
    assert_eq!(env.readings().focus, [-1.0; 5]);
    for _ in 0..48 {
        env.step_controls(&Controls::default(), &mut observation).unwrap();
    }
    env.step_controls(&ahead, &mut observation).unwrap();
    assert!(env.readings().focus[2] > 0.0, "a second later it answers again");
    for _ in 0..50 {
        env.step_controls(&Controls::default(), &mut observation).unwrap();
    }
    let beyond = Controls {
        focus: Some(120.0),
        ..Controls::default()
    };
    env.step_controls(&beyond, &mut observation).unwrap();
    assert_eq!(env.readings().focus, [-1.0; 5], "beyond 90 degrees");
}

#[test]
fn at_walking_pace_the_car_rolls_round_its_steering() {
    // Below 1 m/s the tyres do not slide: the car turns about its rear axle's line, the rear
    // axle moving straight ahead and the centre of gravity, ahead of it, sideways with the turn.
    let spec = scr_car_spec().unwrap();
    let mut car = CarState::at_rest(&spec, [0.0, 0.0], 0.0);
    car.velocity = [0.8, 0.0];
    let ground = Ground::level(1.0, 0.0);
    let mut controls = Controls {
        steer: 0.8,
        gear: Some(0),
        ..Controls::default()
    };
    for _ in 0..100 {
        car.substep(&spec, &mut controls, &ground, 0.002);
    }
    let [_, behind] = spec.axles;
    let wheelbase = spec.axles[0] + behind;
    let [ahead, sideways] = car.velocity;
    assert!(car.steer > 0.1 && ahead > 0.1 && ahead < 1.0, "{car:?}");
    // The yaw rate is the last substep's, from the speed it started at: within 2% of the
    // speed the tyres' scrubbing has left at its end.
    let turning = ahead * car.steer.tan() / wheelbase;
    assert!((car.yaw_rate - turning).abs() < 0.02 * turning, "{car:?}");
    let rear_axle = sideways - car.yaw_rate * behind;
    assert!(
        rear_axle.abs() < 1e-9,
        "the rear axle slides sideways at {rear_axle} m/s"
    );

    // A car spun round, barely moving along its own axis but sliding sideways at 10 m/s, is
    // not at walking pace: it slides on, its tyres slowing it, as TORCS's does.
    let mut spun = CarState::at_rest(&spec, [0.0, 0.0], 0.0);
    spun.velocity = [0.3, 10.0];
    spun.substep(&spec, &mut controls, &ground, 0.002);
    let [_, sideways] = spun.velocity;
    assert!(sideways > 9.0 && sideways < 10.0, "{spun:?}");
}

/// The car put beside CG Speedway's left barrier on the first straight, `centre_gap` metres
/// from it, heading into it at `into` radians, at 100 km/h; its readings for `steps` steps of
/// steady throttle, straight ahead.
fn into_the_barrier(centre_gap: f64, into: f64, steps: usize) -> Vec<pirl_envs::racing::sensors::Readings> {
    let mut env = race(RacingOptions::default());
    let half = env.track().width / 2.0;
    let verge = env.track().segments[0].side_width(0, 0.0);
    let snapshot = pirl_envs::racing::env::Snapshot {
        from_start: 60.0,
        track_pos: (half + verge - centre_gap) / half,
        angle: -into,
        speed: [100.0, 0.0],
        yaw_rate: 0.0,
        steer: 0.0,
        gear: 3,
        rpm: 6000.0,
        wheel_spin: [100.0 / 3.6 / 0.33; 4],
        time: 10.0,
        gear_changed: None,
    };
    let mut observation = vec![0.0; env.observation_space().dim()];
    env.restart_at(&snapshot, &mut observation).unwrap();
    let controls = Controls {
        accel: 0.3,
        ..Controls::default()
    };
    let mut seen = Vec::new();
    for _ in 0..steps {
        env.step_controls(&controls, &mut observation).unwrap();
        seen.push(env.readings().clone());
    }
    seen
}

#[test]
fn a_car_glancing_off_a_barrier_meets_it_at_its_corner_and_runs_along_it() {
    // TORCS meets a barrier at the body's corners: the front corner that strikes it stops at
    // the barrier, losing its speed into it, and the car, turned by its tyres and by the
    // impulse at the corner, comes to run along the barrier, damaged, at most of its speed.
    // (Met at the side, as the barrier once was, the nose went 0.5 m into it.)
    let track = find_track("g-track-1").unwrap().load().unwrap();
    let [_, front_left, _, _] = scr_car_spec().unwrap().corners;
    let (half, barrier) = (
        track.width / 2.0,
        track.width / 2.0 + track.segments[0].side_width(0, 0.0),
    );
    let seen = into_the_barrier(1.2, 0.25, 60);
    assert!(seen[0].damage > 0.0, "the car meets the barrier at once");
    for r in &seen {
        // The straight runs along x: the corner's offset from the centre line.
        let (s, c) = (-r.angle).sin_cos();
        let corner = r.track_pos * half + front_left[0] * s + front_left[1] * c;
        assert!(
            corner < barrier + 0.05,
            "the corner {corner:.3} m out, the barrier {barrier} m"
        );
    }
    let last = seen.last().unwrap();
    assert!(last.angle.abs() < 0.05, "still {:.3} rad askew", last.angle);
    assert!(last.speed[0] > 85.0, "{} km/h", last.speed[0]);
}
