//! `pirl search` end to end on a tiny budget: from an oracle trained by `pirl train-oracle`
//! to a program file that `pirl eval` runs.

mod common;

use common::pirl;

#[test]
fn a_search_writes_a_program_that_eval_runs() {
    let dir = std::env::temp_dir().join(format!("pirl-search-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (oracle, out) = (dir.join("oracle"), dir.join("search"));
    common::tiny_cartpole_oracle(&oracle);
    let sketch = dir.join("small.sketch");
    std::fs::write(
        &sketch,
        "max_size 11\nmax_ifs 1\nE ::= @a | if B then E else E\nB ::= ?b + ?w * peek($s, -1) > 0\n",
    )
    .unwrap();
    let args = [
        "search",
        "--oracle",
        oracle.to_str().unwrap(),
        "--fitter",
        "bayes",
        "--iterations",
        "1",
        "--reward-episodes",
        "5",
        "--sketch",
        sketch.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    let searched = pirl(&args, "");
    assert!(
        searched.status.success(),
        "{}",
        String::from_utf8_lossy(&searched.stderr)
    );
    for file in [
        "program.pirl",
        "program.json",
        "search.jsonl",
        "reward.png",
        "distance.png",
    ] {
        assert!(out.join(file).exists(), "{file}");
    }
    let log = std::fs::read_to_string(out.join("search.jsonl")).unwrap();
    assert!((1..=2).contains(&log.lines().count()), "{log}");
    for line in log.lines() {
        let step: serde_json::Value = serde_json::from_str(line).unwrap();
        assert!(
            step["program"].as_str().unwrap().starts_with("if ")
                || step["program"].as_str().unwrap().len() == 1
        );
    }
    let program = out.join("program.pirl");
    let evaluated = pirl(
        &["eval", "--policy", program.to_str().unwrap(), "--episodes", "5"],
        "",
    );
    assert!(
        evaluated.status.success(),
        "{}",
        String::from_utf8_lossy(&evaluated.stderr)
    );

    // Input that does not suit the oracle: another env, a race's option.
    for (option, value, says) in [
        ("--env", "Acrobot-v1", "trained on CartPole-v0"),
        ("--grip-margin", "0.03", "are for a race"),
        ("--objective", "reward-per-step", "are for a race"),
        ("--tune-grip-margin", "0.1", "are for a race"),
    ] {
        let oracle = oracle.to_str().unwrap();
        let args = [
            "search",
            "--oracle",
            oracle,
            option,
            value,
            "--out",
            out.to_str().unwrap(),
        ];
        let refused = pirl(&args, "");
        assert_eq!(refused.status.code(), Some(2), "{option}");
        assert!(
            String::from_utf8_lossy(&refused.stderr).contains(says),
            "{option}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// A racing oracle is searched as the racing tables search: the PID sketch, both outputs, the
/// race from the grid; MaxSMT, which fits discrete actions, is refused.
#[test]
fn a_racing_oracle_gets_the_racing_tables_search() {
    let dir = common::scratch("search-cli", "racing");
    let (oracle, out) = (dir.join("oracle"), dir.join("search"));
    common::tiny_oracle("Racing-v0", 300, &oracle);
    let oracle = oracle.to_str().unwrap();
    let refused = pirl(
        &[
            "search",
            "--oracle",
            oracle,
            "--fitter",
            "smt",
            "--out",
            out.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--fitter bayes"));
    let searched = pirl(
        &[
            "search",
            "--oracle",
            oracle,
            "--iterations",
            "1",
            "--out",
            out.to_str().unwrap(),
        ],
        "",
    );
    assert!(
        searched.status.success(),
        "{}",
        String::from_utf8_lossy(&searched.stderr)
    );
    let printed = String::from_utf8_lossy(&searched.stdout);
    assert!(printed.contains("(1 episode; the search ended:"), "{printed}");
    let program = std::fs::read_to_string(out.join("program.pirl")).unwrap();
    assert!(
        program.contains("steer = ") && program.contains("accel = "),
        "{program}"
    );
    assert!(
        program.contains("h_TrackPos") || program.contains("h_RPM"),
        "{program}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
