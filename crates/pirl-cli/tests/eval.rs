//! `pirl eval` end to end: statistics, determinism across thread counts, and bad input.

mod common;

use common::{example, pirl, pirl_with};

fn report(args: &[&str], vars: &[(&str, &str)]) -> serde_json::Value {
    let out = pirl_with(args, "", vars);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn reports_statistics_of_the_returns() {
    let cartpole = example("cartpole.pirl");
    let json = report(
        &[
            "eval",
            "--policy",
            &cartpole,
            "--episodes",
            "30",
            "--seed",
            "4",
            "--json",
        ],
        &[],
    );
    assert_eq!(json["env"], "CartPole-v0", "the header names the environment");
    assert_eq!(json["episodes"], 30);
    let returns: Vec<f64> = json["returns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_f64().unwrap())
        .collect();
    assert_eq!(returns.len(), 30);
    let mean = returns.iter().sum::<f64>() / 30.0;
    // Reported to 4 decimals.
    assert!((json["mean"].as_f64().unwrap() - mean).abs() <= 5e-5);
    let max = returns.iter().cloned().fold(f64::MIN, f64::max);
    assert_eq!(json["max"].as_f64().unwrap(), max);
    assert!(returns.iter().all(|&r| (1.0..=200.0).contains(&r)));
    assert!(returns.iter().any(|&r| r != returns[0]), "seeded episodes differ");
}

#[test]
fn the_same_seed_gives_the_same_returns_whatever_the_thread_count() {
    let acrobot = example("acrobot.pirl");
    let args = [
        "eval",
        "--policy",
        &acrobot,
        "--episodes",
        "24",
        "--seed",
        "11",
        "--max-steps",
        "200",
        "--json",
    ];
    let one = report(&args, &[("RAYON_NUM_THREADS", "1")]);
    let two = report(&args, &[("RAYON_NUM_THREADS", "2")]);
    let five = report(&args, &[("RAYON_NUM_THREADS", "5")]);
    assert_eq!(one, two);
    assert_eq!(one, five);
    assert!(one["min"].as_f64().unwrap() >= -200.0, "the step cap holds");
    let other_seed = report(
        &[
            "eval",
            "--policy",
            &acrobot,
            "--episodes",
            "24",
            "--seed",
            "12",
            "--json",
        ],
        &[],
    );
    assert_ne!(one["returns"], other_seed["returns"]);
}

#[test]
fn bad_input_is_refused_before_any_episode_with_exit_code_2() {
    let cases: [(&[&str], &str, &str); 5] = [
        (
            &["--env", "CartPole-v9"],
            "if hd(h0) > 0 then 1 else 0",
            "known: CartPole-v0, CartPole-v1",
        ),
        (
            &["--env", "CartPole-v0"],
            "if hd(h_speed) > 0 then 1 else 0",
            "sensor `h_speed`",
        ),
        (
            &["--env", "CartPole-v0"],
            "if hd(h0) > 0 then 3 else 0",
            "returns action 3",
        ),
        (&[], "if hd(h0) > 0 then 1 else 0", "--env"),
        (
            &["--env", "Pendulum-v1"],
            "steer = hd(h0)",
            "output `steer` is not an action",
        ),
    ];
    for (extra, program, message) in cases {
        let mut args = vec!["eval", "--policy", "-"];
        args.extend_from_slice(extra);
        let out = pirl(&args, program);
        assert_eq!(out.status.code(), Some(2), "{program}");
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(stderr.contains(message), "{program}: {stderr}");
        assert!(out.stdout.is_empty());
    }
}
