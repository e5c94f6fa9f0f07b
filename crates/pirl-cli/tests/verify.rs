//! `pirl verify` on the paper's programs and properties, and the replay of what it refutes.

mod common;

use common::{example, pirl};

fn property(name: &str) -> String {
    format!(
        "{}/../../examples/properties/{name}.prop",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn the_paper_bounds_hold_for_its_aalborg_program_and_ours_are_tighter() {
    let out = pirl(
        &[
            "verify",
            &example("aalborg.pirl"),
            "--property",
            &property("bounds"),
            "--bounds",
        ],
        "",
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(text.matches(": proved").count(), 2, "{text}");
    assert!(text.contains("steer in [-101.08, 101.08]"), "{text}");
    assert!(text.contains("accel in [-51.192, 50.5488]"), "{text}");
}

#[test]
fn a_refuted_property_leaves_a_history_that_eval_replays_into_the_violation() {
    let dir = std::env::temp_dir().join(format!("pirl-verify-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let aalborg = example("aalborg.pirl");
    let out = pirl(
        &[
            "verify",
            &aalborg,
            "--property",
            &property("steer-smoothness"),
            "--counterexamples",
            dir.to_str().unwrap(),
            "--json",
        ],
        "",
    );
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let goal = &report["goals"][0];
    assert_eq!(goal["result"], "counterexample");
    assert_eq!(goal["replay_violates"], true);
    let line = goal["line"].as_u64().unwrap();
    let history = dir.join(format!("line-{line}.json"));
    let replayed = pirl(
        &[
            "eval",
            "--policy",
            &aalborg,
            "--history",
            history.to_str().unwrap(),
            "--json",
        ],
        "",
    );
    assert!(
        replayed.status.success(),
        "{}",
        String::from_utf8_lossy(&replayed.stderr)
    );
    let outputs: serde_json::Value = serde_json::from_slice(&replayed.stdout).unwrap();
    let change =
        outputs["next_outputs"]["steer"].as_f64().unwrap() - outputs["outputs"]["steer"].as_f64().unwrap();
    assert!(change.abs() >= 0.11, "{outputs}");
    assert_eq!(outputs["outputs"]["steer"], goal["outputs"][0]);
    // As text, the values without float noise (`1.7688`, not `1.7688000000000001`).
    let text = pirl(
        &[
            "eval",
            "--policy",
            &aalborg,
            "--history",
            history.to_str().unwrap(),
        ],
        "",
    );
    let printed = String::from_utf8(text.stdout).unwrap();
    assert!(printed.starts_with("now: steer = "), "{printed}");
    let decimals = printed
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter_map(|number| number.split_once('.'))
        .map(|(_, decimals)| decimals.len());
    assert!(decimals.max().unwrap_or(0) <= 10, "{printed}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `pirl verify` of the Aalborg program against a property file holding `text`: its exit code
/// and standard error.
fn verify_with(text: &str) -> (Option<i32>, String, String) {
    let dir = std::env::temp_dir().join(format!("pirl-verify-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.prop");
    std::fs::write(&file, text).unwrap();
    let out = pirl(
        &[
            "verify",
            &example("aalborg.pirl"),
            "--property",
            file.to_str().unwrap(),
        ],
        "",
    );
    std::fs::remove_dir_all(&dir).unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).trim().to_string();
    (out.status.code(), stderr, file.display().to_string())
}

#[test]
fn a_malformed_property_file_is_reported_with_its_place() {
    let (code, stderr, file) = verify_with("assume forall i: 0 <= h_RPM[i] <= 1\nprove accel <\n");
    assert_eq!(code, Some(2));
    assert_eq!(
        stderr,
        format!("{file}:2:14: expected a term, found the end of the file")
    );
    let (code, stderr, file) = verify_with("prove gas < 1\n");
    assert_eq!(code, Some(2));
    assert_eq!(
        stderr,
        format!("{file}:1:7: the program has no output `gas`; its outputs are steer, accel")
    );
}
