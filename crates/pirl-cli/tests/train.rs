//! `pirl train-oracle` end to end on a tiny budget, and its refusals.

mod common;

use common::pirl;

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("pirl-train-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn a_tiny_run_writes_the_oracle_curve_and_evaluation() {
    let dir = scratch("run");
    let out = pirl(
        &[
            "train-oracle",
            "--env",
            "CartPole-v0",
            "--seed",
            "1",
            "--steps",
            "3000",
            "--out",
            dir.to_str().unwrap(),
        ],
        "",
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for file in [
        "oracle.json",
        "oracle.safetensors",
        "curve.csv",
        "curve.png",
        "eval.json",
    ] {
        assert!(dir.join(file).exists(), "{file}");
    }
    let eval: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("eval.json")).unwrap()).unwrap();
    assert_eq!(eval["env"], "CartPole-v0");
    assert_eq!(eval["episodes"], 100);
    assert_eq!(eval["returns"].as_array().unwrap().len(), 100);
    let csv = std::fs::read_to_string(dir.join("curve.csv")).unwrap();
    assert!(csv.starts_with("step,episodes,train_return,eval_return\n") && csv.lines().count() > 1);
    assert!(std::fs::read(dir.join("curve.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("greedy over 100 episodes"), "{stdout}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn unusable_requests_are_refused_with_exit_code_2() {
    let dir = scratch("refused");
    let out_dir = dir.to_str().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (
            &["--env", "CartPole-v0", "--resume", "--algo", "dqn"],
            "drop --config and --algo",
        ),
        (
            &["--env", "CartPole-v9"],
            "no default oracle configuration for `CartPole-v9`",
        ),
        (
            &["--env", "Pendulum-v1", "--algo", "dqn"],
            "needs a [dqn] section",
        ),
        (&["--env", "CartPole-v0", "--resume"], "train-state.json"),
        (
            &["--env", "CartPole-v0", "--config", "/nonexistent.toml"],
            "/nonexistent.toml: cannot read it",
        ),
    ];
    for (args, message) in cases {
        let mut full = vec!["train-oracle", "--out", out_dir];
        full.extend_from_slice(args);
        let out = pirl(&full, "");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
    let bad_config = dir.with_extension("toml");
    std::fs::write(
        &bad_config,
        "env = \"CartPole-v0\"\nalgo = \"dqn\"\n[eval]\nevery = 1\nepisodes = 1\nbogus = 2\n",
    )
    .unwrap();
    let out = pirl(
        &[
            "train-oracle",
            "--env",
            "CartPole-v0",
            "--out",
            out_dir,
            "--config",
            bad_config.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr).unwrap().contains("bogus"));
    std::fs::remove_file(bad_config).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}
