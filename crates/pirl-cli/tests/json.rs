//! Every command that reports prints JSON that parses, with the fields the README documents.
//! (`show`, `eval`, `verify`, `race`, `drive`, `render`, `fidelity` and `reproduce` are checked
//! beside their other behaviour, in their own tests.)

mod common;

use common::{json, pirl, scratch};
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

/// Whether `value` is an object with every one of `fields`.
fn has_fields(value: &serde_json::Value, fields: &[&str]) -> bool {
    fields.iter().all(|f| value.get(f).is_some())
}

#[test]
fn the_listings_list_every_env_sensor_and_track() {
    let envs = json(&pirl(&["envs", "--json"], ""));
    let envs = envs.as_array().unwrap();
    assert_eq!(envs.len(), 7);
    assert!(envs
        .iter()
        .all(|e| has_fields(e, &["id", "summary", "max_steps", "observations", "actions"])));
    let sensors = json(&pirl(&["sensors", "Racing-v0", "--json"], ""));
    let sensors = sensors.as_array().unwrap();
    assert_eq!(sensors.len(), 29, "the paper's 29 readings");
    let track_pos = sensors.iter().find(|s| s["name"] == "trackPos").unwrap();
    assert!(track_pos["low"].is_null() && track_pos["meaning"].as_str().unwrap().contains("axis"));
    let tracks = json(&pirl(&["tracks", "--json"], ""));
    assert_eq!(tracks.as_array().unwrap().len(), 6);
    assert_eq!(tracks[1]["name"], "aalborg");
    // As text: a header and a line each.
    let text = pirl(&["sensors", "CartPole-v1"], "");
    assert_eq!(String::from_utf8_lossy(&text.stdout).lines().count(), 5);
    let unknown = pirl(&["sensors", "Nope-v0"], "");
    assert_eq!(unknown.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("unknown environment `Nope-v0`"));
}

#[test]
fn bench_reports_every_measurement() {
    let report = json(&pirl(
        &["bench", "--seconds", "0.01", "--histories", "200", "--json"],
        "",
    ));
    let groups = report["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 7, "{report}");
    for group in groups {
        let measurements = group["measurements"].as_array().unwrap();
        assert!(!measurements.is_empty(), "{group}");
        for m in measurements {
            assert!(m["value"].as_f64().unwrap() > 0.0 && m["unit"].is_string(), "{m}");
        }
    }
    let racing = groups
        .iter()
        .find(|g| g["title"].as_str().unwrap().starts_with("racing"))
        .unwrap();
    assert_eq!(racing["measurements"][0]["name"], "control steps");
    let bayes = groups
        .iter()
        .find(|g| g["title"].as_str().unwrap().starts_with("Bayesian optimisation"))
        .unwrap();
    assert_eq!(bayes["measurements"][1]["unit"], "ms per minimisation");
}

#[test]
fn train_oracle_and_search_report_their_results() {
    let dir = scratch("json", "train-search");
    let oracle = dir.join("oracle");
    let trained = json(&pirl(
        &[
            "train-oracle",
            "--env",
            "CartPole-v0",
            "--steps",
            "3000",
            "--out",
            oracle.to_str().unwrap(),
            "--json",
        ],
        "",
    ));
    assert_eq!(trained["env"], "CartPole-v0");
    assert_eq!(trained["algo"], "dqn");
    assert_eq!(trained["evaluation"]["episodes"], 100);
    assert!(has_fields(&trained, &["seed", "steps", "seconds", "out"]));
    let out = dir.join("search");
    let found = json(&pirl(
        &[
            "search",
            "--oracle",
            oracle.to_str().unwrap(),
            "--fitter",
            "bayes",
            "--iterations",
            "1",
            "--reward-episodes",
            "5",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ],
        "",
    ));
    assert_eq!(found["env"], "CartPole-v0");
    assert_eq!(found["episodes"], 5);
    let program = found["program"].as_str().unwrap();
    assert_eq!(
        std::fs::read_to_string(out.join("program.pirl")).unwrap(),
        program
    );
    assert_eq!(
        std::fs::read_to_string(out.join("program-rounded.pirl")).unwrap(),
        found["rounded"]["program"].as_str().unwrap()
    );
    assert!(found["removed"].is_array() && found["stop"].is_string());
    assert!(found["score"].as_f64().unwrap() >= 1.0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_scr_server_reports_its_address_then_its_race() {
    let mut server = Command::new(env!("CARGO_BIN_EXE_pirl"))
        .args([
            "scr-server",
            "--port",
            "0",
            "--laps",
            "1",
            "--max-steps",
            "100",
            "--timeout-ms",
            "5000",
            "--json",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(server.stdout.take().unwrap()).lines();
    let start: serde_json::Value = serde_json::from_str(&lines.next().unwrap().unwrap()).unwrap();
    assert_eq!(start["track"], "CG Speedway number 1");
    let address = start["listening"].as_str().unwrap().to_string();
    let driven = pirl(
        &[
            "drive",
            "--scr",
            &address,
            "--policy",
            "reference",
            "--laps",
            "1",
            "--json",
        ],
        "",
    );
    assert!(
        driven.status.success(),
        "{}",
        String::from_utf8_lossy(&driven.stderr)
    );
    let summary: serde_json::Value = serde_json::from_str(&lines.next().unwrap().unwrap()).unwrap();
    assert!(server.wait().unwrap().success());
    assert!(
        has_fields(
            &summary,
            &[
                "steps",
                "client",
                "seconds",
                "laps",
                "distance_m",
                "crashed_at_m",
                "timeouts",
                "restarts"
            ]
        ),
        "{summary}"
    );
    assert_eq!(summary["ignored"]["malformed"], 0);
    assert!(summary["distance_m"].as_f64().unwrap() > 0.0);
}
