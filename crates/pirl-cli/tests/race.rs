//! `pirl race` and `pirl render` on the shipped tracks.

mod common;

use common::{example, pirl};

#[test]
fn a_reference_race_reports_its_laps_as_json() {
    let out = pirl(&["race", "--track", "g-track-1", "--laps", "1", "--json"], "");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["track"], "CG Speedway number 1");
    assert_eq!(report["laps"].as_array().unwrap().len(), 1);
    assert_eq!(report["crashed"], false);
    let lap = report["avg_lap"].as_f64().unwrap();
    assert!((40.0..70.0).contains(&lap), "{report}");
    assert!(report["distance"].as_f64().unwrap() > 2_000.0);
    assert!(report["steer_std"].as_f64().unwrap() > 0.0);
}

#[test]
fn the_papers_aalborg_program_drives_aalborg() {
    let program = example("aalborg.pirl");
    let out = pirl(
        &[
            "race", "--track", "aalborg", "--laps", "1", "--driver", &program, "--json",
        ],
        "",
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["laps"].as_array().unwrap().len(), 1, "{report}");
}

#[test]
fn unknown_tracks_and_wrong_outputs_are_refused() {
    let out = pirl(&["race", "--track", "monza"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("no track `monza`"));
    let out = pirl(&["render", "--track", "aalborg", "--out", "aalborg.png"], "");
    assert_eq!(out.status.code(), Some(2));
    let out = pirl(&["race", "--laps", "0"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--laps must be at least 1"));
}

#[test]
fn render_draws_the_edges_and_the_trajectory() {
    let file = std::env::temp_dir().join(format!("pirl-render-{}.svg", std::process::id()));
    let out = pirl(
        &["render", "--track", "g-track-1", "--out", file.to_str().unwrap()],
        "",
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(&file).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<polyline").count(), 2, "two edges");
    assert!(svg.matches("<line").count() > 500, "a lap of trajectory");
    std::fs::remove_file(&file).unwrap();
}
