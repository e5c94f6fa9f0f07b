//! `pirl fidelity`: every recording of real TORCS driven again here by its driver, against the
//! fidelity targets that hold.

mod common;

use common::pirl;
use serde_json::Value;

#[test]
fn every_race_ends_as_torcss_and_the_reference_driver_laps_within_three_percent() {
    let out = pirl(&["fidelity", "--json"], "");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let all: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(all.len(), 71);
    let by_name = |name: &str| all.iter().find(|c| c["name"] == name).unwrap();
    // Every race ends as it did in TORCS (finished, crashed or at the cap), but five, each at
    // a knife edge that the last bits of a sum move from one side to the other. At a constant
    // 0.75 throttle both cars leave CG Speedway at 140 km/h in the bend 510 m from the line:
    // TORCS's spins back onto the track before the crash rule's count and is still moving when
    // the recording's 20 s end it, ours stays off and is out at 559 m. The PROPEL
    // program of the search on CG Speedway laps it twice and
    // leaves it at 5208 m, in its third lap, where TORCS's car finishes (every one of its
    // hand-offs alike). And three from the programs of the fits that clip a program's outputs
    // as the car does: the NDPS program of CG Speedway holds 110 km/h at the gearbox's 3rd–4th
    // threshold, where both cars hunt between the two gears (110 and 109 km/h at 10 s and at
    // 20 s), and TORCS's car leaves the track in its second lap where ours laps and finishes
    // (every one of its hand-offs alike); the PROPEL program of CG Speedway, the same at the
    // 4th–5th threshold on CG track 2 (140 against 167 km/h at 10 s), and on E-Road ours
    // leaves the track at 1760 m where TORCS's car finishes (ours is the less forgiving in 12
    // of its 280 hand-offs).
    let misses = [
        "straight-a075.g-track-1",
        "propel-corners-cg-speedway-1.g-track-1",
        "ndps-clip-cg-speedway-1.g-track-1",
        "propel-clip-cg-speedway-1.g-track-2",
        "propel-clip-cg-speedway-1.eroad",
    ];
    for c in &all {
        let name = c["name"].as_str().unwrap();
        let same = c["ours"]["end"] == c["torcs"]["end"];
        assert_eq!(same, !misses.contains(&name), "{name}: {c}");
    }
    // The paper's Aalborg program laps within 5% of TORCS's 157.28 s.
    let paper = by_name("paper-aalborg.aalborg")["verdict"]["lap_error"]
        .as_f64()
        .unwrap();
    assert!(paper.abs() <= 0.05, "{paper:+.4}");
    let within = all.iter().filter(|c| c["verdict"]["within"] == true).count();
    assert!(within >= 55, "{within} of 71 within the fidelity targets");
    // Put in TORCS's car's place every 5 s and driven a second with its answers, ours stays
    // with it wherever the races went: within 8 km/h and 1.5 m at the 90th percentile for
    // every driver but one, 0.5 km/h and 0.8 m for the reference driver's laps. The one is
    // NDPS's CG Speedway program on Alpine 2, whose car slides at full lock over the crest at
    // 1270 m, the road falling away under it at about half a g: TORCS's car and ours spin at rates that
    // part within the second (14 km/h apart at its end; 7 km/h while the body rode a plane
    // that hills did not bend, and its spin was slower than TORCS's, where now it is faster).
    for c in &all {
        let name = c["name"].as_str().unwrap();
        let r = &c["restarts"];
        let (speed, across) = (r["speed"].as_f64().unwrap(), r["across"].as_f64().unwrap());
        let (most_speed, most_across) = if name.starts_with("reference.") {
            (0.5, 0.8)
        } else if name == "ndps-corners-cg-speedway-1.alpine-2" {
            (15.0, 1.5)
        } else {
            (8.0, 1.5)
        };
        assert!(r["count"].as_u64().unwrap() >= 1, "{name}: {r}");
        assert!(speed <= most_speed && across <= most_across, "{name}: {r}");
    }
    // Handed TORCS's car's motion every second of every race and driven on by the race's own
    // driver, ours leaves the track within the next 10 s where TORCS's car does, and stays on
    // where it stays on, in 98% of the hand-offs; and it is seldom kinder than TORCS, staying
    // on where TORCS's car left (15 of 10426 hand-offs; 34 of the first 9885 while the body
    // rode a plane under the car that hills did not bend, so that Ruudskogen's dip at 265 m did
    // not press the car onto its springs nor its crest at 320 m lift it off them, and TORCS's
    // car left the bend beyond where ours got round).
    let (mut count, mut agree, mut torcs_only) = (0, 0, 0);
    for c in &all {
        let h = &c["handoffs"];
        let n = |key: &str| h[key].as_u64().unwrap();
        count += n("count");
        agree += n("agree");
        torcs_only += n("torcs_only");
        assert_eq!(n("agree") + n("ours_only") + n("torcs_only"), n("count"), "{h}");
    }
    assert!(count > 10400, "{count} hand-offs");
    assert!(agree as f64 >= 0.98 * count as f64, "{agree} of {count} alike");
    assert!(
        torcs_only <= 20,
        "{torcs_only} of {count}: only TORCS's car left the track"
    );
    // The reference driver's laps within 3% on all six tracks.
    for track in pirl_envs::racing::SHIPPED_TRACKS {
        let c = by_name(&format!("reference.{track}"));
        let error = c["verdict"]["lap_error"].as_f64().unwrap();
        assert!(error.abs() <= 0.03, "{track}: {error:+.4}");
    }
    // The PID programs that lap CG Speedway hold the car within 10% of TORCS's lap time,
    // driving through the same engine-speed jumps.
    for name in [
        "pid1.g-track-1",
        "pid2.g-track-1",
        "pid3.g-track-1",
        "pid4.g-track-1",
    ] {
        let error = by_name(name)["verdict"]["lap_error"].as_f64().unwrap();
        assert!(error.abs() <= 0.10, "{name}: {error:+.4}");
    }
    // The NDPS programs of the racing tables lap their training tracks within 5% of TORCS.
    for name in [
        "ndps-cg-speedway-1.g-track-1",
        "ndps-aalborg.aalborg",
        "ndps-clip-aalborg.aalborg",
    ] {
        assert_eq!(by_name(name)["verdict"]["within"], true, "{name}");
    }
    // Table 3's first races (fault seed 12345, RPM and TrackPos blocked at p = 50%, read as 0
    // and held), their faults applied by the client in TORCS and by the simulator here: the
    // paper's Aalborg program and both NDPS programs, all within the targets.
    for driver in ["paper-aalborg", "ndps-cg-speedway-1", "ndps-aalborg"] {
        for mode in ["zero", "hold"] {
            let name = format!("{driver}-blocked-{mode}.");
            let c = all
                .iter()
                .find(|c| c["name"].as_str().unwrap().starts_with(&name))
                .unwrap();
            assert_eq!(c["verdict"]["within"], true, "{c}");
        }
    }
    // Where a car leaves the road at Aalborg's 830 m hairpin, ours leaves as TORCS's does:
    // sliding on after it spins past a standstill, and between segments (where the track's
    // loop closes) on the verge that is there, not the far end's. (The small budget's program
    // holds 50 km/h at the 1st–2nd threshold: TORCS's car gets out into 2nd at 720 m and
    // reaches the hairpin at 77 km/h, ours hunts on at 50 km/h, gets round, and crashes in the
    // next lap.)
    for name in [
        "ndps-grip-margin-aalborg.aalborg",
        "pid2.aalborg",
        "pid3.aalborg",
        "pid4.aalborg",
    ] {
        assert_eq!(by_name(name)["verdict"]["within"], true, "{name}");
    }
    // At full throttle the car crashes at CG Speedway's first bend, as in TORCS.
    assert_eq!(by_name("straight-a100.g-track-1")["verdict"]["within"], true);
}

#[test]
fn an_unknown_recording_folder_is_the_users_error() {
    let out = pirl(&["fidelity", "--recordings", "/nonexistent"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("index.json"));
}
