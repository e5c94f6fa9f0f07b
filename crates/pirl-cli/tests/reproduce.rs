//! `pirl reproduce table6` end to end on its smoke budget: every file it promises, a table that
//! says what it measured, and a second run that reuses the first's work.

mod common;

use common::pirl;

#[test]
fn table6_runs_end_to_end_and_a_second_run_reuses_the_first() {
    let dir = std::env::temp_dir().join(format!("pirl-reproduce-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let args = [
        "reproduce",
        "table6",
        "--quick",
        "--episodes",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ];
    let first = pirl(&args, "");
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let printed = String::from_utf8(first.stdout).unwrap();
    for row in [
        "| DRL |",
        "| NDPS-SMT |",
        "| NDPS-BOPT |",
        "| PROPEL |",
        "(-84.16)",
        "(183.15)",
        "(-108.06)",
    ] {
        assert!(printed.contains(row), "{row} missing from\n{printed}");
    }
    let continuous = ["Pendulum-v1", "MountainCarContinuous-v0"];
    for env in ["Acrobot-v1", "CartPole-v0", "MountainCar-v0"]
        .into_iter()
        .chain(continuous)
    {
        assert!(dir.join("oracles").join(env).join("oracle.json").is_file());
        // MaxSMT fits discrete actions only; PROPEL runs on every task.
        let rows: &[&str] = if continuous.contains(&env) {
            &["bayes", "propel"]
        } else {
            &["smt", "bayes", "propel"]
        };
        for &fitter in rows {
            let path = dir.join("programs").join(format!("{env}-{fitter}.pirl"));
            let text = std::fs::read_to_string(&path).unwrap();
            assert!(text.starts_with(&format!("#! env={env} window=5\n")), "{text}");
            let record = match fitter {
                "propel" => dir.join("propel").join(env).join("rounds.jsonl"),
                _ => dir
                    .join("search")
                    .join(format!("{env}-{fitter}"))
                    .join("search.jsonl"),
            };
            assert!(record.is_file(), "{}", record.display());
        }
    }
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("table6.json")).unwrap()).unwrap();
    // 5 oracles, 8 searches, 5 loops of PROPEL; the paper has no figure for the tasks and the
    // row beyond it.
    let cells = report["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 18);
    for cell in cells {
        let beyond = cell["method"] == "PROPEL" || continuous.iter().any(|env| cell["env"] == *env);
        assert_eq!(cell["paper"].is_null(), beyond, "{cell}");
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("table6.md")).unwrap().trim_end(),
        printed.trim_end()
    );

    // The second run prints its report as JSON: what table6.json holds.
    let second = pirl(&[&args[..], &["--json"]].concat(), "");
    assert!(
        second.status.success(),
        "{}",
        String::from_utf8_lossy(&second.stderr)
    );
    let printed: serde_json::Value = serde_json::from_slice(&second.stdout).unwrap();
    let again: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("table6.json")).unwrap()).unwrap();
    assert_eq!(printed, again);
    assert_eq!(
        again["cells"], report["cells"],
        "the same programs and oracles, evaluated alike"
    );
    let progress = String::from_utf8_lossy(&second.stderr);
    assert!(
        progress.contains("stage 1 of 19: oracle Acrobot-v1 (dqn) (reused from the earlier run)")
            && progress.contains("stage 19 of 19: evaluate"),
        "{progress}"
    );
    let stages = again["stages"].as_array().unwrap();
    let reused = stages.iter().filter(|s| s["reused"] == true).count();
    assert_eq!(
        reused, 18,
        "5 oracles, 8 searches and 5 loops are reused: {stages:?}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Each line of a search's log.
fn search_log(dir: &std::path::Path, name: &str) -> Vec<serde_json::Value> {
    std::fs::read_to_string(dir.join("search").join(name).join("search.jsonl"))
        .unwrap()
        .lines()
        .map(|line| serde_json::from_str(line).unwrap())
        .collect()
}

#[test]
fn racing_runs_end_to_end_and_its_ablations_search_differently() {
    let dir = std::env::temp_dir().join(format!("pirl-reproduce-racing-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let args = ["reproduce", "racing", "--quick", "--out", dir.to_str().unwrap()];
    let first = pirl(&args, "");
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let printed = String::from_utf8(first.stdout).unwrap();
    for row in [
        "| DRL |",
        "| Naive |",
        "| NoAug |",
        "| NoSketch |",
        "| NoIF |",
        "| NDPS |",
        "| PROPEL |",
        "(1:01.56 / 115.32)",
        "(0.2483)",
    ] {
        assert!(printed.contains(row), "{row} missing from\n{printed}");
    }
    for track in ["g-track-1", "aalborg"] {
        assert!(dir
            .join("oracles")
            .join(format!("Racing-{track}"))
            .join("oracle.json")
            .is_file());
        for figure in ["figure3", "figure4"] {
            assert!(dir.join(format!("{figure}-{track}.png")).is_file());
        }
        for variant in ["naive", "noaug", "nosketch", "noif", "ndps", "propel"] {
            let text = std::fs::read_to_string(dir.join("programs").join(format!("{track}-{variant}.pirl")))
                .unwrap();
            assert!(text.starts_with("#! env=Racing-v0 window=5\nsteer = "), "{text}");
            assert!(text.contains("\naccel = "), "{text}");
            if variant == "noif" {
                assert!(!text.contains("if "), "NoIF found a conditional: {text}");
            }
        }
        // NoAug never adds histories; NDPS adds its program's race; Naive has none at all.
        let noaug = search_log(&dir, &format!("{track}-noaug"));
        assert!(
            noaug.iter().all(|s| s["histories"] == noaug[0]["histories"]),
            "{noaug:?}"
        );
        let ndps = search_log(&dir, &format!("{track}-ndps"));
        assert!(
            ndps.last().unwrap()["histories"].as_u64() > ndps[0]["histories"].as_u64(),
            "{ndps:?}"
        );
        assert!(search_log(&dir, &format!("{track}-naive"))
            .iter()
            .all(|s| s["histories"] == 0 && s["tuned"] == false));
        // Every search but Naive's ends by tuning its program.
        assert_eq!(ndps.last().unwrap()["tuned"], true, "{ndps:?}");
        assert!(ndps[..ndps.len() - 1].iter().all(|s| s["tuned"] == false));
        // NoSketch searches the unrestricted grammar, which has no PID terms (`?t - peek(h, -1)`,
        // `peek(h, -2) - peek(h, -1)`): no subtraction at all.
        let nosketch =
            std::fs::read_to_string(dir.join("programs").join(format!("{track}-nosketch.pirl"))).unwrap();
        assert!(!nosketch.contains(" - "), "{nosketch}");
        // PROPEL starts from NDPS's program: its round 0 is that program, as NDPS answered it.
        let rounds = std::fs::read_to_string(dir.join("propel").join(track).join("rounds.jsonl")).unwrap();
        let start: serde_json::Value = serde_json::from_str(rounds.lines().next().unwrap()).unwrap();
        let ndps = pirl_lang::parse_program(
            &std::fs::read_to_string(dir.join("programs").join(format!("{track}-ndps.pirl"))).unwrap(),
        )
        .unwrap();
        let ndps_text: Vec<String> = ndps
            .outputs
            .iter()
            .map(|o| o.body.to_text(pirl_lang::Style::Paper))
            .collect();
        assert_eq!(start["program"], ndps_text.join("; "), "{rounds}");
        // ... and its score, NDPS's own (its tuning's, the last step: a tuning for a margin of
        // grip may score less than a step before it): round 0 neither searches nor tunes.
        let ndps_answer = search_log(&dir, &format!("{track}-ndps")).last().unwrap()["reward"].as_f64();
        assert_eq!(start["reward"].as_f64(), ndps_answer, "{rounds}");
        assert_eq!(rounds.lines().count(), 2, "the start and one round: {rounds}");
    }
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("racing.json")).unwrap()).unwrap();
    assert_eq!(report["tuning_grip_margin"], 0.1);
    assert!(
        printed.contains("raced with 10% less and 10% more grip too"),
        "{printed}"
    );
    // Seven drivers and the paper's printed program on each training track; DRL, NDPS, PROPEL
    // and the paper's program on each transfer track.
    let table1 = report["table1"].as_array().unwrap();
    assert_eq!(table1.len(), 16);
    let propel = table1.iter().find(|e| e["driver"] == "PROPEL").unwrap();
    assert_eq!(propel["paper"], "absent", "{propel}");
    assert_eq!(
        table1
            .iter()
            .filter(|e| e["driver"] == "NDPS (paper's program)")
            .count(),
        2
    );
    // Table 3: DRL, NDPS, PROPEL and the paper's program, p = 50% and 90%, blocked readings
    // read 0 or held.
    assert_eq!(report["table3"].as_array().unwrap().len(), 32);
    assert_eq!(report["transfer"].as_array().unwrap().len(), 16);
    assert!(printed.contains("NDPS (paper's program)"), "{printed}");
    // Every program's fidelity to its oracle: an R² is at most 1 (a perfect copy).
    let imitation = report["imitation"].as_array().unwrap();
    assert_eq!(imitation.len(), 12);
    for entry in imitation {
        for r2 in ["steer_r2", "accel_r2"] {
            assert!(entry[r2].as_f64().is_some_and(|v| v <= 1.0), "{entry}");
        }
    }
    assert!(printed.contains("## Imitation"), "{printed}");

    let second = pirl(&args, "");
    assert!(
        second.status.success(),
        "{}",
        String::from_utf8_lossy(&second.stderr)
    );
    let again: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("racing.json")).unwrap()).unwrap();
    assert_eq!(again["table1"], report["table1"], "the same drivers, raced alike");
    let reused = again["stages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["reused"] == true)
        .count();
    assert_eq!(
        reused, 14,
        "2 oracles, 10 searches and 2 loops of PROPEL are reused"
    );
    for blocked in report["table3"].as_array().unwrap() {
        assert_eq!(blocked["distances"].as_array().unwrap().len(), 5, "{blocked}");
    }
    // Each of Table 3's races is `pirl race` with those sensors blocked and its seed.
    let table3 = report["table3"].as_array().unwrap();
    let program = dir.join("programs").join("g-track-1-ndps.pirl");
    for mode in ["zero", "hold"] {
        let cell = table3
            .iter()
            .find(|b| {
                b["track"] == "g-track-1" && b["driver"] == "NDPS" && b["p"] == 0.5 && b["mode"] == mode
            })
            .unwrap();
        let replay = pirl(
            &[
                "race",
                "--driver",
                program.to_str().unwrap(),
                "--block",
                "rpm,trackPos",
                "--block-p",
                "0.5",
                "--block-mode",
                mode,
                "--seed",
                "12345",
                "--json",
            ],
            "",
        );
        assert!(
            replay.status.success(),
            "{}",
            String::from_utf8_lossy(&replay.stderr)
        );
        let replayed: serde_json::Value = serde_json::from_slice(&replay.stdout).unwrap();
        assert_eq!(
            replayed["distance"], cell["distances"][0],
            "{mode}: {replayed} {cell}"
        );
    }

    // A sketch of one's own: the searches it guides run again, over it; NoSketch's is reused.
    let sketch = dir.join("trackpos.sketch");
    std::fs::write(
        &sketch,
        pirl_lang::PID_SKETCH
            .replace("sensors $h = TrackPos, RPM", "sensors $h = TrackPos")
            .replace(
                "sensors $c = TrackPos, RPM, Track_9, SpeedX",
                "sensors $c = TrackPos",
            ),
    )
    .unwrap();
    let mut own = args.to_vec();
    own.extend(["--track", "g-track-1", "--sketch", sketch.to_str().unwrap()]);
    let third = pirl(&own, "");
    assert!(
        third.status.success(),
        "{}",
        String::from_utf8_lossy(&third.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("racing.json")).unwrap()).unwrap();
    let searched: Vec<&str> = report["stages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["reused"] == false && s["stage"].as_str().unwrap().starts_with("search"))
        .map(|s| s["stage"].as_str().unwrap())
        .collect();
    assert_eq!(
        searched,
        [
            "search g-track-1 Naive",
            "search g-track-1 NoAug",
            "search g-track-1 NoIF",
            "search g-track-1 NDPS"
        ]
    );
    for variant in ["naive", "noaug", "noif", "ndps"] {
        let text =
            std::fs::read_to_string(dir.join("programs").join(format!("g-track-1-{variant}.pirl"))).unwrap();
        assert!(!text.contains("RPM"), "{variant} read RPM: {text}");
    }

    std::fs::write(&sketch, "start E\nE ::= ?c +\n").unwrap();
    let broken = pirl(&own, "");
    assert_eq!(broken.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&broken.stderr);
    assert!(
        stderr.contains("trackpos.sketch:3:1: expected an expression"),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
